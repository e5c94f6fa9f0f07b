//! The server against real sockets: silent clients, hostile packets, restarts, and sensors that
//! cross the wire exactly.

use pirl_core::Env;
use pirl_envs::racing::driver::ReferenceDriver;
use pirl_envs::racing::env::{Racing, RacingOptions};
use pirl_envs::racing::race_on;
use pirl_envs::racing::sensors::DEFAULT_TRACK_ANGLES;
use pirl_scr::client::Client;
use pirl_scr::codec::{encode_action, encode_init, encode_sensors, parse_server, ScrAction, ServerMessage};
use pirl_scr::server::{Served, Server, ServerOptions};
use std::net::UdpSocket;
use std::thread::JoinHandle;
use std::time::Duration;

fn cg_speedway(laps: usize) -> Racing {
    race_on(
        "g-track-1",
        RacingOptions {
            laps,
            ..RacingOptions::default()
        },
    )
    .unwrap()
}

/// A server on a free loopback port, serving in its own thread.
fn serve(options: ServerOptions) -> (String, JoinHandle<Served>) {
    let mut server = Server::bind("127.0.0.1:0", cg_speedway(1), options).unwrap();
    let address = server.local_addr().unwrap().to_string();
    let handle = std::thread::spawn(move || server.serve(&|| false, &mut |_| {}).unwrap());
    (address, handle)
}

fn never() -> bool {
    false
}

fn client(address: &str) -> Client {
    let mut client = Client::new(address, "SCR", DEFAULT_TRACK_ANGLES).unwrap();
    client.handshake(Duration::from_secs(10), &never).unwrap();
    client
}

#[test]
fn a_silent_client_gets_a_step_with_its_last_action_after_each_timeout() {
    let (address, server) = serve(ServerOptions {
        timeout: Duration::from_millis(5),
        max_steps: Some(20),
        ..ServerOptions::default()
    });
    let mut client = client(&address);
    let mut sensors = 0;
    loop {
        match client.next(&never).unwrap() {
            ServerMessage::Sensors(_) => sensors += 1,
            ServerMessage::Shutdown => break,
            other => panic!("{other:?}"),
        }
    }
    let served = server.join().unwrap();
    assert_eq!((served.steps, served.timeouts), (20, 20));
    assert_eq!(sensors, 21, "the first sensors, then one per step");
}

/// Sends on a connected socket, accepting that the server may have shut down since its last
/// message: after the last sensors it says `***shutdown***` and closes, and a send that
/// follows is refused (the port's ICMP answer to the previous datagram), however fast the
/// client was.
fn send_unless_gone(socket: &UdpSocket, bytes: &[u8]) {
    match socket.send(bytes) {
        Ok(_) => {}
        Err(e) if e.kind() == std::io::ErrorKind::ConnectionRefused => {}
        Err(e) => panic!("{e}"),
    }
}

#[test]
fn hostile_packets_are_counted_and_never_take_over() {
    let (address, server) = serve(ServerOptions {
        timeout: Duration::from_secs(5),
        max_steps: Some(30),
        ..ServerOptions::default()
    });
    let hostile = UdpSocket::bind("127.0.0.1:0").unwrap();
    // Before any handshake: junk, an oversized packet and an action out of turn.
    hostile.send_to(&[0xff, 0x00, 0x28], &address).unwrap();
    hostile.send_to(&[b'('; 4000], &address).unwrap();
    hostile.send_to(b"(accel 1)", &address).unwrap();
    std::thread::sleep(Duration::from_millis(100));
    // The client is a bare socket here, so that it can stutter.
    let client = UdpSocket::bind("127.0.0.1:0").unwrap();
    client.connect(&address).unwrap();
    client.set_read_timeout(Some(Duration::from_secs(10))).unwrap();
    client
        .send(encode_init("SCR", &DEFAULT_TRACK_ANGLES).as_bytes())
        .unwrap();
    let steer_left = ScrAction {
        steer: 1.0,
        accel: 1.0,
        ..ScrAction::default()
    };
    let straight = ScrAction {
        accel: 1.0,
        ..ScrAction::default()
    };
    let mut buffer = [0; 2000];
    let mut last = None;
    loop {
        let len = match client.recv(&mut buffer) {
            Ok(len) => len,
            // Our last action reached a server that had already shut down.
            Err(e) if e.kind() == std::io::ErrorKind::ConnectionRefused => continue,
            Err(e) => panic!("{e}"),
        };
        match parse_server(&buffer[..len]).unwrap() {
            ServerMessage::Identified => {}
            ServerMessage::Sensors(readings) => {
                // Another address shakes hands and steers: it must change nothing.
                hostile
                    .send_to(encode_init("SCR", &DEFAULT_TRACK_ANGLES).as_bytes(), &address)
                    .unwrap();
                hostile
                    .send_to(encode_action(&steer_left).as_bytes(), &address)
                    .unwrap();
                // The client stutters: a malformed packet is skipped, not taken as an answer.
                send_unless_gone(&client, b"(steer 1");
                std::thread::sleep(Duration::from_millis(2));
                send_unless_gone(&client, encode_action(&straight).as_bytes());
                last = Some(readings);
            }
            ServerMessage::Shutdown => break,
            other => panic!("{other:?}"),
        }
    }
    let served = server.join().unwrap();
    assert_eq!(served.steps, 30);
    assert_eq!(served.timeouts, 0);
    assert_eq!(served.ignored.oversized, 1);
    assert_eq!(served.ignored.unexpected, 1);
    assert!(served.ignored.malformed >= 31, "{:?}", served.ignored);
    assert!(served.ignored.foreign >= 60, "{:?}", served.ignored);

    // The same 30 actions straight on, driven directly.
    let mut race = cg_speedway(1);
    let mut observation = vec![0.0; race.observation_space().dim()];
    race.reset(Some(0), &mut observation);
    let controls = pirl_envs::racing::car::Controls {
        accel: 1.0,
        gear: Some(1),
        ..Default::default()
    };
    for _ in 0..30 {
        race.step_controls(&controls, &mut observation).unwrap();
    }
    assert_eq!(last.unwrap().as_ref(), race.readings(), "only the client drove");
}

#[test]
fn meta_restarts_the_race_after_a_new_handshake() {
    let (address, server) = serve(ServerOptions {
        timeout: Duration::from_secs(5),
        max_steps: Some(5),
        ..ServerOptions::default()
    });
    let mut client = client(&address);
    let go = ScrAction {
        accel: 1.0,
        ..ScrAction::default()
    };
    let restart = ScrAction { meta: true, ..go };
    let mut sensors = 0;
    let mut restarted = false;
    loop {
        match client.next(&never).unwrap() {
            ServerMessage::Sensors(_) => {
                sensors += 1;
                client.send(if sensors == 3 { &restart } else { &go }).unwrap();
            }
            ServerMessage::Restart => {
                restarted = true;
                client.handshake(Duration::from_secs(10), &never).unwrap();
            }
            ServerMessage::Shutdown => break,
            other => panic!("{other:?}"),
        }
    }
    let served = server.join().unwrap();
    assert!(restarted);
    assert_eq!((served.restarts, served.steps), (1, 5));
    // Two steps, the restart, then the first sensors again and five steps.
    assert_eq!(sensors, 3 + 6);
}

#[test]
fn a_race_s_sensors_cross_the_wire_exactly() {
    let mut race = cg_speedway(1);
    let mut observation = vec![0.0; race.observation_space().dim()];
    race.reset(Some(0), &mut observation);
    let mut driver = ReferenceDriver::new(race.track(), race.car_spec());
    loop {
        let text = encode_sensors(race.readings());
        assert_eq!(
            parse_server(text.as_bytes()),
            Ok(ServerMessage::Sensors(Box::new(race.readings().clone()))),
            "{text}"
        );
        let controls = driver.controls(race.readings());
        if race.step_controls(&controls, &mut observation).unwrap().done() {
            break;
        }
    }
    assert_eq!(race.record().laps.len(), 1);
}

#[test]
fn a_client_without_a_server_gives_up_with_a_clear_error() {
    let port = UdpSocket::bind("127.0.0.1:0").unwrap().local_addr().unwrap();
    let mut client = Client::new(&port.to_string(), "SCR", DEFAULT_TRACK_ANGLES).unwrap();
    let error = client.handshake(Duration::from_millis(300), &never).unwrap_err();
    assert_eq!(
        error.to_string(),
        format!("no SCR server answered at {port} within 0.3 s")
    );
}
