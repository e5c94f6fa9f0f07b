//! The exit-code policy, command by command: 0 for success, 2 for input the user can fix
//! (saying what and, where it has one, where), 1 for a failure that is not the input's, and 130
//! for an interrupt (`tests/interrupts.rs`). No input ends in a panic's 101 or a signal.

mod common;

use common::{example, pirl};

fn scratch(name: &str) -> std::path::PathBuf {
    common::scratch("exit-codes", name)
}

/// Runs `pirl args` and checks its exit code and that its standard error says `says`.
fn expect(args: &[&str], stdin: &str, code: i32, says: &str) {
    let output = pirl(args, stdin);
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(code), "pirl {args:?}: {stderr}");
    assert!(
        stderr.contains(says),
        "pirl {args:?} should say {says:?}: {stderr}"
    );
    assert!(!stderr.contains("panicked"), "pirl {args:?}: {stderr}");
}

#[test]
fn programs_and_their_files() {
    let dir = scratch("programs");
    let file = |name: &str, bytes: &[u8]| {
        let path = dir.join(name);
        std::fs::write(&path, bytes).unwrap();
        path.display().to_string()
    };
    let not_utf8 = file("latin1.pirl", b"hd(h0)\n\xe9 > 0");
    let twice = file(
        "twice.pirl",
        b"#! env=Racing-v0\nsteer = 0.1\naccel = 1\nSTEER = -0.5\n",
    );
    let huge_param = file("param.pirl", b"if hd(h0) > ?18446744073709551615 then 1 else 0\n");
    let directory = dir.display().to_string();
    expect(
        &["show", "/nonexistent/p.pirl"],
        "",
        2,
        "/nonexistent/p.pirl: cannot read it",
    );
    expect(&["show", &directory], "", 2, "cannot read it");
    expect(
        &["show", &not_utf8],
        "",
        2,
        "latin1.pirl:2:1: the text is not UTF-8",
    );
    expect(&["show", "-"], "hd(h0) +", 2, "<stdin>:1:");
    expect(
        &["verify", &twice, "--bounds"],
        "",
        2,
        "twice.pirl:4:1: output `STEER` is defined twice",
    );
    expect(
        &["race", "--driver", &twice],
        "",
        2,
        "output `STEER` is defined twice",
    );
    expect(
        &["eval", "--policy", &huge_param, "--env", "CartPole-v1"],
        "",
        2,
        "param.pirl:1:13: parameter index",
    );
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn arguments_out_of_their_range() {
    let cartpole = example("cartpole.pirl");
    let cases: [&[&str]; 17] = [
        &["eval", "--policy", &cartpole, "--episodes", "0"],
        &["eval", "--policy", &cartpole, "--episodes", "1000000000000"],
        &["eval", "--policy", &cartpole, "--max-steps", "0"],
        &["race", "--max-seconds", "NaN"],
        &["race", "--laps", "0"],
        &["race", "--block", "rpm", "--block-p", "2"],
        &["race", "--grip", "0"],
        &["reproduce", "racing", "--grip-margin", "1"],
        &["reproduce", "racing", "--tune-grip-margin", "NaN"],
        &[
            "search",
            "--oracle",
            "unused",
            "--out",
            "unused",
            "--grip-margin=-0.1",
        ],
        &[
            "drive",
            "--scr",
            "127.0.0.1:9",
            "--policy",
            "reference",
            "--timeout",
            "inf",
        ],
        &["bench", "--seconds", "inf"],
        &[
            "propel",
            "--env",
            "CartPole-v0",
            "--from",
            &cartpole,
            "--out",
            "unused",
            "--q-gap=-1",
        ],
        &["bench", "--histories", "0"],
        &["reproduce", "table6", "--episodes", "0"],
        &["verify", &cartpole, "--bounds", "--timeout=-1"],
        &[
            "train-oracle",
            "--env",
            "CartPole-v1",
            "--out",
            "unused",
            "--steps",
            "0",
        ],
    ];
    for args in cases {
        expect(args, "", 2, "invalid value");
    }
}

#[test]
fn names_the_user_got_wrong() {
    let cartpole = example("cartpole.pirl");
    expect(
        &["eval", "--policy", &cartpole, "--env", "Nope-v0"],
        "",
        2,
        "unknown environment `Nope-v0`",
    );
    expect(&["race", "--track", "nowhere"], "", 2, "no track `nowhere`");
    expect(
        &["render", "--track", "nowhere", "--out", "unused.svg"],
        "",
        2,
        "no track `nowhere`",
    );
    expect(
        &["fidelity", "--only", "no-such-recording"],
        "",
        2,
        "no recording",
    );
    let dir = scratch("names");
    let out = dir.join("run").display().to_string();
    expect(
        &["train-oracle", "--env", "CartPole-v1", "--out", &out, "--resume"],
        "",
        2,
        "--resume needs the directory of a checkpointed run",
    );
    let oracle = dir.join("oracle");
    std::fs::create_dir_all(&oracle).unwrap();
    std::fs::write(oracle.join("oracle.json"), "{\"format\": ").unwrap();
    let search = dir.join("search").display().to_string();
    expect(
        &["search", "--oracle", oracle.to_str().unwrap(), "--out", &search],
        "",
        2,
        "oracle.safetensors: No such file",
    );
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn properties_the_user_got_wrong_and_goals_that_fail() {
    let dir = scratch("properties");
    let program = dir.join("one.pirl");
    std::fs::write(&program, "#! env=Pendulum-v1\ntorque = 1\n").unwrap();
    let program = program.display().to_string();
    let property = |name: &str, text: &str| {
        let path = dir.join(name);
        std::fs::write(&path, text).unwrap();
        path.display().to_string()
    };
    let huge = property("huge.prop", "prove torque < 1e400\n");
    let deep = property(
        "deep.prop",
        &format!("prove {}torque{} < 1\n", "(".repeat(10_000), ")".repeat(10_000)),
    );
    let false_goal = property("false.prop", "prove torque < 0\n");
    expect(
        &["verify", &program, "--property", &huge],
        "",
        2,
        "huge.prop:1:16: `1e400` is too large",
    );
    expect(&["verify", &program, "--property", &deep], "", 2, "deep.prop:1:");
    let refuted = pirl(&["verify", &program, "--property", &false_goal], "");
    assert_eq!(
        refuted.status.code(),
        Some(1),
        "an unproved goal is a failure, not bad input"
    );
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn failures_of_the_system_say_their_cause_once() {
    let busy = std::net::UdpSocket::bind("127.0.0.1:0").unwrap();
    let port = busy.local_addr().unwrap().port().to_string();
    let output = pirl(&["scr-server", "--port", &port], "");
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(1), "{stderr}");
    assert_eq!(stderr.matches("Address already in use").count(), 1, "{stderr}");
    let output = pirl(&["render", "--driver", "none", "--out", "/proc/no/such.svg"], "");
    assert_eq!(
        output.status.code(),
        Some(1),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
}

#[test]
fn a_second_run_into_an_output_directory_in_use_is_refused() {
    let dir = scratch("locked");
    let held = pirl_core::lock_dir(&dir).unwrap();
    let out = dir.display().to_string();
    expect(
        &[
            "train-oracle",
            "--env",
            "CartPole-v1",
            "--out",
            &out,
            "--steps",
            "100",
        ],
        "",
        2,
        "another run is writing into",
    );
    drop(held);
    std::fs::remove_dir_all(&dir).unwrap();
}
