//! Ctrl-C during long commands: each exits with 130 and leaves what resumes. The signal is sent
//! once the command is under way (a line of its log or a file of its output says so), and the
//! exit is awaited for a long time, so a loaded machine only makes the test slower.

mod common;

use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::sync::mpsc;
use std::time::{Duration, Instant};

fn scratch(name: &str) -> PathBuf {
    common::scratch("interrupts", name)
}

/// Starts `pirl args`, sends SIGINT once `ready` holds of the standard error so far, and
/// returns the exit code and the standard error.
fn interrupted(args: &[&str], ready: impl Fn(&str) -> bool) -> (Option<i32>, String) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_pirl"))
        .args(args)
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let (lines, seen) = mpsc::channel();
    let stderr = child.stderr.take().unwrap();
    let reader = std::thread::spawn(move || {
        for line in BufReader::new(stderr).lines().map_while(Result::ok) {
            let _ = lines.send(line);
        }
    });
    let mut log = String::new();
    let started = Instant::now();
    while !ready(&log) {
        assert!(
            started.elapsed() < Duration::from_secs(600),
            "pirl {args:?} never got under way: {log}"
        );
        if let Ok(line) = seen.recv_timeout(Duration::from_millis(50)) {
            log.push_str(&line);
            log.push('\n');
        }
        if let Some(status) = child.try_wait().unwrap() {
            panic!("pirl {args:?} ended ({status}) before it was interrupted: {log}");
        }
    }
    send_sigint(&child);
    let code = wait_long(&mut child, args);
    reader.join().unwrap();
    log.extend(seen.try_iter().map(|line| line + "\n"));
    (code, log)
}

fn send_sigint(child: &Child) {
    // SAFETY: `kill` sends a signal to our own child, which has not been reaped yet.
    let sent = unsafe { libc::kill(child.id() as libc::pid_t, libc::SIGINT) };
    assert_eq!(sent, 0);
}

fn wait_long(child: &mut Child, args: &[&str]) -> Option<i32> {
    let signalled = Instant::now();
    loop {
        if let Some(status) = child.try_wait().unwrap() {
            return status.code();
        }
        if signalled.elapsed() > Duration::from_secs(120) {
            child.kill().unwrap();
            panic!("pirl {args:?} ignored SIGINT");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

/// No file of `dir` is left half-written.
fn no_partial_files(dir: &Path) {
    for entry in walk(dir) {
        assert!(
            !entry.to_string_lossy().ends_with(".partial"),
            "{}",
            entry.display()
        );
    }
}

fn walk(dir: &Path) -> Vec<PathBuf> {
    let mut files = Vec::new();
    for entry in std::fs::read_dir(dir).unwrap().map(Result::unwrap) {
        let path = entry.path();
        if path.is_dir() {
            files.extend(walk(&path));
        } else {
            files.push(path);
        }
    }
    files
}

/// A CartPole oracle trained on a tiny budget into `dir/oracle`.
fn oracle(dir: &Path) -> String {
    let oracle = dir.join("oracle");
    common::tiny_cartpole_oracle(&oracle);
    oracle.display().to_string()
}

#[test]
fn a_search_stops_on_sigint_with_either_fitter() {
    let dir = scratch("search");
    let oracle = oracle(&dir);
    let sketch = dir.join("small.sketch");
    std::fs::write(
        &sketch,
        "max_size 15\nmax_ifs 2\nE ::= @a | if B then E else E\nB ::= ?b + ?w * peek($s, -1) > 0\n",
    )
    .unwrap();
    for fitter in ["smt", "bayes"] {
        let out = dir.join(fitter).display().to_string();
        let args = [
            "search",
            "--oracle",
            &oracle,
            "--fitter",
            fitter,
            "--iterations",
            "1000000",
            "--sketch",
            sketch.to_str().unwrap(),
            "--out",
            &out,
        ];
        let (code, log) = interrupted(&args, |log| log.contains("iteration 0:"));
        assert_eq!(code, Some(130), "{fitter}: {log}");
        no_partial_files(&dir);
        assert!(Path::new(&out).join("search.jsonl").exists());
        // Interrupted after initialisation, the search still writes its best program so far.
        let best = std::fs::read_to_string(Path::new(&out).join("program.pirl")).unwrap();
        assert!(best.contains("env=CartPole-v0"), "{best}");
        assert!(log.contains("the best program so far is in"), "{log}");
    }
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn training_stops_on_sigint_and_resumes() {
    let dir = scratch("train");
    let out = dir.join("run");
    let state = out.join("train-state.json");
    let out_text = out.display().to_string();
    let args = [
        "train-oracle",
        "--env",
        "CartPole-v0",
        "--steps",
        "100000000",
        "--checkpoint-every",
        "200",
        "--out",
        &out_text,
    ];
    let (code, log) = interrupted(&args, |_| state.exists());
    assert_eq!(code, Some(130), "{log}");
    no_partial_files(&dir);
    let saved: serde_json::Value = serde_json::from_slice(&std::fs::read(&state).unwrap()).unwrap();
    let step = saved["state"]["step"].as_u64().unwrap();
    let more = (step + 300).to_string();
    let resumed = common::pirl(
        &[
            "train-oracle",
            "--env",
            "CartPole-v0",
            "--out",
            &out_text,
            "--resume",
            "--steps",
            &more,
        ],
        "",
    );
    assert!(
        resumed.status.success(),
        "{}",
        String::from_utf8_lossy(&resumed.stderr)
    );
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn lift_and_project_stops_on_sigint_and_resumes() {
    let dir = scratch("propel");
    let out = dir.join("run");
    let out_text = out.display().to_string();
    let start = dir.join("bang.pirl");
    std::fs::write(&start, "if hd(h_velocity) > 0 then 1.0 else -1.0\n").unwrap();
    let start = start.display().to_string();
    let run = |rounds: &str, lift: &str, resume: bool| {
        let mut args = vec![
            "propel",
            "--env",
            "MountainCarContinuous-v0",
            "--from",
            &start,
            "--smoke",
            "--out",
            &out_text,
        ];
        args.extend(["--rounds", rounds, "--lift-steps", lift]);
        if resume {
            args.push("--resume");
        }
        args.into_iter().map(str::to_string).collect::<Vec<_>>()
    };
    // SIGINT in the first lift, a long one: the start's round stands.
    let long = run("3", "100000000", false);
    let long: Vec<&str> = long.iter().map(String::as_str).collect();
    let (code, log) = interrupted(&long, |log| log.contains("round 0:"));
    assert_eq!(code, Some(130), "{log}");
    assert!(log.contains("--resume"), "{log}");
    no_partial_files(&dir);
    let rounds = std::fs::read_to_string(out.join("rounds.jsonl")).unwrap();
    assert_eq!(rounds.lines().count(), 1, "{rounds}");
    let resumed = run("1", "0", true);
    let resumed = common::pirl(&resumed.iter().map(String::as_str).collect::<Vec<_>>(), "");
    assert!(
        resumed.status.success(),
        "{}",
        String::from_utf8_lossy(&resumed.stderr)
    );
    let rounds = std::fs::read_to_string(out.join("rounds.jsonl")).unwrap();
    assert_eq!(rounds.lines().count(), 2, "{rounds}");
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn a_reproduction_stops_on_sigint_in_a_bayesian_search_after_an_smt_one() {
    let dir = scratch("table6");
    let out = dir.join("out");
    let out_text = out.display().to_string();
    let bayes_started = out.join("search/Acrobot-v1-bayes/search.jsonl");
    let args = ["reproduce", "table6", "--quick", "--out", &out_text];
    let (code, log) = interrupted(&args, |_| bayes_started.exists());
    assert_eq!(code, Some(130), "{log}");
    assert!(!log.contains("Segmentation"), "{log}");
    no_partial_files(&dir);
    // The stages that finished are kept for the next run to reuse, with their keys; the one
    // interrupted has none, so the next run does it again.
    assert!(out.join("search/Acrobot-v1-smt/stage.json").exists(), "{log}");
    assert!(!out.join("search/Acrobot-v1-bayes/stage.json").exists(), "{log}");
    std::fs::remove_dir_all(dir).unwrap();
}
