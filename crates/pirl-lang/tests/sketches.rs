//! Sketches: the format, its errors, and enumeration counts worked out by hand.

use pirl_lang::{Expr, Sketch, Style, TemplateError};
use std::collections::HashSet;

fn names(list: &[&str]) -> Vec<String> {
    list.iter().map(|s| s.to_string()).collect()
}

fn texts(sketch: &Sketch, sensors: &[&str], actions: usize) -> Vec<String> {
    sketch
        .templates(&names(sensors), actions)
        .unwrap()
        .iter()
        .map(|t| t.expr.to_text(Style::Paper))
        .collect()
}

const DECISIONS: &str = "
start E
max_size 12
E ::= @a | if B then E else E
B ::= ?w * peek($s, -1) > ?t
";

#[test]
fn decision_tree_counts_match_the_hand_count() {
    // Size 1: the 2 actions. B has 6 nodes, one per sensor, so `if B then a else a` has
    // 1 + 6 + 1 + 1 = 9 nodes: 2 sensors x 2 x 2 actions = 8. Nothing else fits in 12.
    let small = Sketch::parse(DECISIONS).unwrap();
    let all = texts(&small, &["x", "y"], 2);
    assert_eq!(all.len(), 10);
    assert_eq!(&all[..2], ["0", "1"]);
    assert_eq!(all[2], "if ?0 * peek(h_x, -1) > ?1 then 0 else 0");
    // At 17 nodes one branch is itself an `if` (8 ways) and the other an action (2), on
    // either side, under one of 2 conditions: 2 * 2 * 8 * 2 = 64 more.
    let deeper = small.clone().with_max_size(17);
    assert_eq!(texts(&deeper, &["x", "y"], 2).len(), 10 + 64);
    assert_eq!(texts(&deeper.with_max_ifs(1), &["x", "y"], 2).len(), 10);
}

#[test]
fn reordered_sums_are_one_template() {
    // T has 4 nodes (one per sensor: 2); T + T has 9 and, up to order, 3 (xx, xy, yy);
    // the 14-node sums of three are the 4 multisets xxx, xxy, xyy, yyy. Without the
    // deduplication there would be 2 + 4 + 16.
    let sketch = Sketch::parse("max_size 14\nE ::= L\nL ::= ?a * peek($s, -1) | L + L").unwrap();
    let all = texts(&sketch, &["x", "y"], 0);
    assert_eq!(all.len(), 2 + 3 + 4, "{all:#?}");
    assert_eq!(all.iter().collect::<HashSet<_>>().len(), all.len());
}

#[test]
fn with_distinct_terms_sums_scale_each_term_once() {
    // T has 4 nodes (one per sensor: 3); T + T has 9 and, up to order and without scaling a
    // term twice (`?0 * x + ?1 * x`), 3 (xy, xz, yz); the 14-node sums of three are the one
    // set xyz. Without `distinct_terms` there would be 3 + 6 + 10.
    let sketch =
        Sketch::parse("max_size 14\ndistinct_terms\nE ::= L\nL ::= ?a * peek($s, -1) | L + L").unwrap();
    let all = texts(&sketch, &["x", "y", "z"], 0);
    assert_eq!(all.len(), 3 + 3 + 1, "{all:#?}");
    assert_eq!(all.iter().collect::<HashSet<_>>().len(), all.len());
    for text in &all {
        for sensor in ["h_x", "h_y", "h_z"] {
            assert!(text.matches(sensor).count() <= 1, "{text} scales {sensor} twice");
        }
    }
    // A term scaled in two sums that are not one (an interval's two bounds) stays.
    let both = Sketch::parse(
        "max_size 20\ndistinct_terms\nE ::= if B then ?u else ?u\nB ::= ?b + ?w * peek($s, -1) > 0 | B and B",
    )
    .unwrap();
    let all = texts(&both, &["x"], 0);
    assert!(all.iter().any(|t| t.matches("h_x").count() == 2), "{all:#?}");
}

#[test]
fn pid_programs_evaluate_as_the_hand_computed_pid_formula_over_a_window_of_five() {
    // The sketch's conditions also read Track_9 and SpeedX; its controllers do not.
    let sensors = names(&["TrackPos", "RPM", "Track_9", "SpeedX"]);
    let templates = Sketch::pid().with_max_size(21).templates(&sensors, 0).unwrap();
    assert_eq!(templates.len(), 2, "one controller per sensor it acts on");
    let (kp, target, ki, kd) = (0.7, 0.25, -0.03, 2.5);
    // TrackPos, RPM, Track_9, SpeedX, oldest first; the window holds five steps.
    let steps = [
        [0.1, 0.5, 0.9, 0.3],
        [-0.2, 0.52, 0.8, 0.31],
        [0.05, 0.6, 0.7, 0.32],
        [0.3, 0.58, 0.6, 0.33],
        [-0.15, 0.61, 0.5, 0.34],
        [0.4, 0.7, 0.4, 0.35],
    ];
    let mut history = pirl_core::History::new(4, 5);
    history.reset(&steps[0]);
    for step in &steps[1..] {
        history.push(step);
    }
    let window = &steps[1..];
    for (channel, template) in templates.iter().enumerate() {
        let program = template.expr.instantiate(&[kp, target, ki, kd]);
        let got = program
            .eval(&pirl_lang::Scope {
                history: &history,
                sensor_names: &sensors,
                params: &[],
            })
            .unwrap();
        let h = |back: usize| window[window.len() - back][channel];
        let integral: f64 = window.iter().map(|s| target - s[channel]).sum();
        let by_hand = kp * (target - h(1)) + ki * integral + kd * (h(2) - h(1));
        assert!(
            (got - by_hand).abs() < 1e-12,
            "{}: {got} against {by_hand}",
            sensors[channel]
        );
    }
}

#[test]
fn the_pid_sketch_starts_with_plain_pid_controllers() {
    let pid = Sketch::pid();
    let templates = pid
        .clone()
        .with_max_size(21)
        .templates(&names(&["TrackPos", "RPM", "Track_9", "SpeedX"]), 0)
        .unwrap();
    assert_eq!(templates.len(), 2);
    assert_eq!(
        templates[0].params, 4,
        "the target is one parameter shared by P and I"
    );
    assert_eq!(
        templates[0].expr.to_text(Style::Paper),
        "?0 * peek((?1 - h_TrackPos), -1) + ?2 * fold(+, (?1 - h_TrackPos)) + ?3 * (peek(h_TrackPos, -2) - peek(h_TrackPos, -1))"
    );

    let all = pid
        .templates(&names(&["TrackPos", "RPM", "Track_9", "SpeedX", "angle"]), 0)
        .unwrap();
    let sizes: Vec<usize> = all.iter().map(|t| t.expr.size()).collect();
    assert!(sizes.windows(2).all(|w| w[0] <= w[1]), "smallest first");
    assert!(all
        .iter()
        .all(|t| t.expr.size() <= pid.max_size() && t.expr.if_depth() <= pid.max_ifs()));
    assert!(all.iter().any(|t| t.expr.if_depth() == 1));
    let distinct: HashSet<String> = all.iter().map(|t| t.expr.to_text(Style::Paper)).collect();
    assert_eq!(distinct.len(), all.len());
    for template in &all {
        assert_eq!(template.expr.param_count(), template.params);
    }
}

#[test]
fn the_classic_sketch_covers_the_appendix_shapes() {
    let classic = Sketch::classic();
    let all = classic.templates(&names(&["x", "v", "a", "w"]), 2).unwrap();
    // The CartPole program's shape: fold of one sensor against the latest of another. Sums
    // are built left to right over T's choices (latest readings first), so this is the order
    // kept of the two.
    let cartpole = "if ?0 + ?1 * peek(h_w, -1) + ?2 * fold(+, h_x) > 0.0 then 0 else 1";
    assert!(all.iter().any(|t| t.expr.to_text(Style::Paper) == cartpole));
    // Sizes by hand: `if ?b + ?w * T > 0 then a else a` has 11 nodes; 8 choices of T and 4 of
    // the two actions make 32, plus the 2 constant policies.
    assert_eq!(all.iter().filter(|t| t.expr.size() <= 11).count(), 2 + 32);
    assert!(all.iter().all(|t| t.expr.is_action_tree()));
    assert!(all.iter().all(|t| !matches!(t.expr, Expr::Const(_))));
}

#[test]
fn sketch_errors_say_where_and_what() {
    let cases = [
        (
            "E ::= C\nC ::= ?a * peek($h, -1)\nstrat E",
            "3:1",
            "unknown directive `strat`",
        ),
        (
            "E ::= if B then E else E | @a\nB ::= B + 1.0",
            "2:7",
            "expected a condition",
        ),
        (
            "E ::= if B then E else E | @a\nB ::= hd(B) > 0",
            "2:10",
            "stands for a condition elsewhere but a sequence here",
        ),
        ("E ::= ?a * F", "1:12", "`F` has no rules"),
        ("E ::= ?a\nF ::= ?b", "2:1", "rule `F` is never used"),
        ("E ::= ?0 * hd($h)", "1:7", "holes by name"),
        (
            "E ::= @a + 1.0",
            "1:7",
            "an action can only stand where the program's result is",
        ),
        ("start X\nE ::= ?a", "1:1", "the start symbol `X` has no rules"),
        ("max_size big", "1:10", "`max_size` takes a whole number"),
        ("", "1:1", "the sketch has no rules"),
    ];
    for (text, at, message) in cases {
        let error = Sketch::parse(text).expect_err(text);
        assert_eq!(error.pos.to_string(), at, "{text}: {error}");
        assert!(error.message.contains(message), "{text}: {error}");
    }
}

#[test]
fn enumeration_errors_name_the_culprit() {
    let sketch = Sketch::parse("sensors $h = TrackPos, Fuel\nE ::= ?a * hd($h)").unwrap();
    let error = sketch.templates(&names(&["TrackPos", "RPM"]), 0).unwrap_err();
    assert!(
        matches!(&error, TemplateError::UnknownSensor { sensor, .. } if sensor == "h_Fuel"),
        "{error}"
    );
    let sketch = Sketch::parse("actions @a = 0, 3\nE ::= @a").unwrap();
    assert!(matches!(
        sketch.templates(&[], 2),
        Err(TemplateError::ActionOutOfRange { action: 3, .. })
    ));
    let cycle = Sketch::parse("E ::= F | ?a\nF ::= E").unwrap();
    assert!(matches!(
        cycle.templates(&[], 0),
        Err(TemplateError::UnitCycle(_))
    ));
    // Found by fuzzing: each rule is well-sorted, but `E + E` can derive an action inside a sum.
    let mixed = Sketch::parse("max_size 11\nE ::= ?c | E + E | if B then @a else E\nB ::= E > 0").unwrap();
    let error = mixed.templates(&names(&["x"]), 2).unwrap_err();
    assert!(
        matches!(&error, TemplateError::IllSorted(_))
            && error.to_string().contains("an action can only stand"),
        "{error}"
    );
}

#[test]
fn the_unrestricted_sketch_reaches_every_sensor_within_its_bounds() {
    let sensors: Vec<String> = (0..29).map(|i| format!("s{i}")).collect();
    let sketch = Sketch::unrestricted();
    let all = sketch.templates(&sensors, 0).unwrap();
    assert!(all.len() > 10_000, "{} templates", all.len());
    assert!(all
        .iter()
        .all(|t| t.expr.size() <= sketch.max_size() && t.expr.if_depth() <= sketch.max_ifs()));
    let texts: Vec<String> = all.iter().map(|t| t.expr.to_text(Style::Paper)).collect();
    for sensor in &sensors {
        let read = format!("h_{sensor})");
        assert!(texts.iter().any(|t| t.contains(&read)), "nothing reads {sensor}");
    }
}
