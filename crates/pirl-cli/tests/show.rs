//! `pirl show` end to end: canonical text, JSON, and errors with exit code 2.

mod common;

use common::{example, pirl};

#[test]
fn shows_an_example_in_both_styles() {
    let paper = pirl(&["show", &example("cartpole.pirl")], "");
    assert!(paper.status.success());
    assert_eq!(
        String::from_utf8(paper.stdout).unwrap(),
        "#! env=CartPole-v0 window=5\nif fold(+, h0) - peek(h3, -1) > 0.0 then 0 else 1\n"
    );
    let appendix = pirl(&["show", "--style", "appendix", &example("cartpole.pirl")], "");
    assert!(String::from_utf8(appendix.stdout)
        .unwrap()
        .contains("- hd(h3) > 0.0"));
}

#[test]
fn reads_standard_input_and_prints_json() {
    let out = pirl(&["show", "--json", "-"], "steer = 0.5 * (0.0 - hd(h_TrackPos))\n");
    assert!(out.status.success());
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(json["outputs"][0]["name"], "steer");
}

#[test]
fn a_bad_program_is_reported_with_file_line_and_column() {
    let dir = std::env::temp_dir().join(format!("pirl-show-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("bad.pirl");
    std::fs::write(&file, "# a comment\nif hd(h0) > 0 then 1\n").unwrap();
    let out = pirl(&["show", file.to_str().unwrap()], "");
    assert_eq!(out.status.code(), Some(2));
    let stderr = String::from_utf8(out.stderr).unwrap();
    assert_eq!(
        stderr,
        format!(
            "{}:3:1: expected `else`, found the end of the text\n",
            file.display()
        )
    );
    assert!(out.stdout.is_empty());

    let stdin = pirl(&["show", "-"], "hd(h0) +");
    assert_eq!(stdin.status.code(), Some(2));
    assert!(String::from_utf8(stdin.stderr)
        .unwrap()
        .starts_with("<stdin>:1:9: "));
    std::fs::remove_dir_all(dir).unwrap();
}
