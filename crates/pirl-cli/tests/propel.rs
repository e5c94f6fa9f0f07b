//! `pirl propel` end to end on tiny budgets: rounds written, resumed, refused where they would
//! be overwritten, and a program that `pirl eval` runs.

mod common;

use common::{example, json, pirl, scratch};

#[test]
fn a_loop_writes_its_rounds_and_resumes_them() {
    let out = scratch("propel", "cartpole");
    let out_arg = out.to_str().unwrap();
    let cartpole = example("cartpole.pirl");
    let args = |rounds: &'static str, extra: &[&'static str]| -> Vec<String> {
        let mut args: Vec<String> = [
            "propel",
            "--env",
            "CartPole-v0",
            "--from",
            &cartpole,
            "--rounds",
            rounds,
            "--lift-steps",
            "300",
            "--smoke",
            "--json",
            "--out",
            out_arg,
        ]
        .iter()
        .map(|s| s.to_string())
        .collect();
        args.extend(extra.iter().map(|s| s.to_string()));
        args
    };
    let run = |args: &[String]| pirl(&args.iter().map(String::as_str).collect::<Vec<_>>(), "");
    let first = json(&run(&args("1", &[])));
    assert_eq!(first["rounds"].as_array().unwrap().len(), 2, "{first}");
    for file in [
        "program.pirl",
        "rounds.jsonl",
        "rounds.png",
        "propel.json",
        "q.json",
        "q.safetensors",
    ] {
        assert!(out.join(file).exists(), "{file}");
    }
    let best = first["score"].as_f64().unwrap();
    assert!(best >= first["rounds"][0]["reward"].as_f64().unwrap() - 1e-9);

    // The rounds are not overwritten by another run, but resumed.
    let again = run(&args("2", &[]));
    assert_eq!(again.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&again.stderr).contains("--resume"));
    let resumed = json(&run(&args("2", &["--resume"])));
    let rounds = resumed["rounds"].as_array().unwrap();
    assert_eq!(rounds.len(), 3, "{resumed}");
    assert_eq!(rounds[..2], first["rounds"].as_array().unwrap()[..]);
    let log = std::fs::read_to_string(out.join("rounds.jsonl")).unwrap();
    assert_eq!(log.lines().count(), 3);
    // A resume with other settings would mix two loops' rounds: refused, saying which.
    let other = run(&args("3", &["--resume", "--q-gap", "0.5"]));
    assert_eq!(other.status.code(), Some(2));
    let message = String::from_utf8_lossy(&other.stderr);
    assert!(
        message.contains("q_gap 1.0") && message.contains("q_gap 0.5"),
        "{message}"
    );
    assert_eq!(std::fs::read_to_string(out.join("rounds.jsonl")).unwrap(), log);

    let program = out.join("program.pirl");
    let evaluated = json(&pirl(
        &[
            "eval",
            "--policy",
            program.to_str().unwrap(),
            "--episodes",
            "3",
            "--json",
        ],
        "",
    ));
    assert!(evaluated["mean"].as_f64().unwrap() > 0.0, "{evaluated}");
    std::fs::remove_dir_all(&out).unwrap();
}

#[test]
fn a_start_program_of_another_environment_is_refused() {
    let out = scratch("propel", "mismatch");
    let refused = pirl(
        &[
            "propel",
            "--env",
            "MountainCarContinuous-v0",
            "--from",
            &example("cartpole.pirl"),
            "--out",
            out.to_str().unwrap(),
        ],
        "",
    );
    assert_eq!(refused.status.code(), Some(2));
    let message = String::from_utf8_lossy(&refused.stderr);
    assert!(message.contains("cartpole.pirl"), "{message}");
    assert!(!out.join("rounds.jsonl").exists());
    std::fs::remove_dir_all(&out).unwrap();
}
