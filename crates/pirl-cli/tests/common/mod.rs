//! Running the `pirl` binary from tests.

// Each test binary includes this module and uses only part of it.
#![allow(dead_code)]

use std::io::Write;
use std::path::PathBuf;
use std::process::{Command, Output, Stdio};

/// Runs `pirl` with `args`, feeding `stdin`, with extra environment variables.
pub fn pirl_with(args: &[&str], stdin: &str, vars: &[(&str, &str)]) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_pirl"))
        .args(args)
        .envs(vars.iter().copied())
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    child.stdin.take().unwrap().write_all(stdin.as_bytes()).unwrap();
    child.wait_with_output().unwrap()
}

/// The JSON a successful command printed on stdout (its stderr in the message if it failed).
pub fn json(out: &Output) -> serde_json::Value {
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    serde_json::from_slice(&out.stdout)
        .unwrap_or_else(|e| panic!("{e}: {}", String::from_utf8_lossy(&out.stdout)))
}

/// Runs `pirl` with `args`, feeding `stdin`.
pub fn pirl(args: &[&str], stdin: &str) -> Output {
    pirl_with(args, stdin, &[])
}

/// The path of a shipped example program.
pub fn example(name: &str) -> String {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples/policies")
        .join(name)
        .display()
        .to_string()
}

/// An empty scratch directory for test `test`'s case `name`, unique to this test process.
pub fn scratch(test: &str, name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("pirl-{test}-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Trains a CartPole-v0 oracle on a tiny budget into `out`, as a search's tests need one.
pub fn tiny_cartpole_oracle(out: &std::path::Path) {
    tiny_oracle("CartPole-v0", 3_000, out);
}

/// Trains an oracle for `env` with the shipped configuration cut to `steps` steps, into `out`.
pub fn tiny_oracle(env: &str, steps: usize, out: &std::path::Path) {
    let (steps, out) = (steps.to_string(), out.to_str().unwrap());
    let trained = pirl(
        &["train-oracle", "--env", env, "--steps", &steps, "--out", out],
        "",
    );
    assert!(
        trained.status.success(),
        "{}",
        String::from_utf8_lossy(&trained.stderr)
    );
}
