//! Every message round-trips through the codec (`tests/fuzz.rs` feeds it what does not).

use pirl_envs::racing::sensors::Readings;
use pirl_scr::codec::{
    encode_action, encode_init, encode_server, parse_client, parse_server, ActionFields, ClientMessage,
    ScrAction, ServerMessage, MAX_MESSAGE,
};
use proptest::prelude::*;

fn finite() -> BoxedStrategy<f64> {
    prop_oneof![
        -1e6..1e6,
        Just(0.0),
        Just(-0.0),
        Just(-1.0),
        any::<f64>().prop_filter("finite", |v| v.is_finite())
    ]
    .boxed()
}

/// Readings with every value drawn from `finite`.
fn readings() -> BoxedStrategy<Readings> {
    prop::collection::vec(finite(), 45)
        .prop_map(|v| {
            let mut r = Readings {
                angle: v[0],
                cur_lap_time: v[1],
                damage: v[2],
                dist_from_start: v[3],
                dist_raced: v[4],
                fuel: v[5],
                gear: v[6],
                last_lap_time: v[7],
                race_pos: v[8],
                rpm: v[9],
                speed: [v[10], v[11], v[12]],
                track_pos: v[13],
                z: v[14],
                ..Readings::default()
            };
            r.track.copy_from_slice(&v[15..34]);
            r.wheel_spin.copy_from_slice(&v[34..38]);
            r.focus.copy_from_slice(&v[38..43]);
            r
        })
        .boxed()
}

prop_compose! {
    fn action()(
        accel in 0.0..=1.0f64, brake in 0.0..=1.0f64, gear in -1..=6i32, steer in -1.0..=1.0f64,
        clutch in 0.0..=1.0f64, focus in prop::option::of(-90.0..=90.0f64), meta in any::<bool>(),
    ) -> ScrAction {
        ScrAction { accel, brake, gear, steer, clutch, focus, meta }
    }
}

proptest! {
    #![proptest_config(pirl_fuzz::budget(256, 1))]

    #[test]
    fn sensor_messages_round_trip_exactly_or_to_nine_digits(r in readings()) {
        let text = encode_server(&ServerMessage::Sensors(Box::new(r.clone())));
        prop_assert!(text.len() <= MAX_MESSAGE, "{} bytes", text.len());
        let Ok(ServerMessage::Sensors(back)) = parse_server(text.as_bytes()) else {
            panic!("{text}");
        };
        let pairs = [
            (back.angle, r.angle), (back.cur_lap_time, r.cur_lap_time), (back.rpm, r.rpm),
            (back.dist_from_start, r.dist_from_start), (back.track_pos, r.track_pos),
            (back.track[18], r.track[18]), (back.focus[4], r.focus[4]), (back.speed[2], r.speed[2]),
        ];
        for (got, sent) in pairs {
            prop_assert!((got - sent).abs() <= 5e-6 * sent.abs(), "{got} for {sent}");
        }
    }

    #[test]
    fn a_race_s_sensor_messages_round_trip_exactly(
        values in prop::collection::vec(-300.0..300.0f64, 6),
        track in prop::array::uniform19(0.0..200.0f64),
    ) {
        let mut r = Readings {
            angle: values[0] / 100.0,
            cur_lap_time: (values[1].abs() * 50.0).round() / 50.0,
            dist_from_start: values[2].abs() * 10.0,
            dist_raced: values[3] * 30.0,
            rpm: values[4].abs() * 30.0,
            speed: [values[5], values[5] / 10.0, 0.0],
            track,
            gear: 3.0,
            race_pos: 1.0,
            ..Readings::default()
        };
        r.focus = [-1.0; 5];
        let text = encode_server(&ServerMessage::Sensors(Box::new(r.clone())));
        prop_assert_eq!(parse_server(text.as_bytes()), Ok(ServerMessage::Sensors(Box::new(r))));
    }

    #[test]
    fn action_messages_round_trip_exactly(a in action()) {
        let text = encode_action(&a);
        let Ok(ClientMessage::Action(fields)) = parse_client(text.as_bytes(), "SCR") else {
            panic!("{text}");
        };
        let mut back = ScrAction { focus: None, ..ScrAction::default() };
        back.update(&fields);
        prop_assert_eq!(back, a);
    }

    #[test]
    fn handshakes_round_trip_exactly(angles in prop::array::uniform19(-180.0..=180.0f64), id in "SCR[a-z0-9]{0,8}") {
        let text = encode_init(&id, &angles);
        prop_assert_eq!(parse_client(text.as_bytes(), "SCR"), Ok(ClientMessage::Init { id, angles }));
    }
}

#[test]
fn control_messages_round_trip() {
    for message in [
        ServerMessage::Identified,
        ServerMessage::Shutdown,
        ServerMessage::Restart,
    ] {
        assert_eq!(parse_server(encode_server(&message).as_bytes()), Ok(message));
    }
}

#[test]
fn a_missing_sensor_is_named() {
    let text = encode_server(&ServerMessage::Sensors(Box::default())).replace("(trackPos 0)", "");
    assert_eq!(
        parse_server(text.as_bytes()).map_err(|e| e.to_string()),
        Err("the sensors lack trackPos".to_string())
    );
    let fields = ActionFields::default();
    assert_eq!(fields.accel, None);
}
