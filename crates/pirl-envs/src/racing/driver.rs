//! The reference driver: a scripted controller that sees the track, not just the sensors. It
//! steers towards a point ahead on a racing line (pure pursuit), holds the speed of a profile
//! planned along that line (the fastest each bend's curvature allows with the tyres' grip, and
//! from which the car can still brake for every bend ahead with the grip the bend leaves), and
//! shifts by engine speed as TORCS's robots do. It calibrates and tests the simulator: its lap
//! times are compared with TORCS's own robots'.

use super::car::{CarSpec, Controls};
use super::env::CONTROL_HZ;
use super::line::RacingLine;
use super::sensors::Readings;
use super::track::Track;
use std::f64::consts::PI;

/// Gravity, for the cornering-speed rule.
const G: f64 = 9.80665;
/// Steering angle (rad) per rad/s of yaw rate the car has beyond what its bend needs.
const YAW_DAMPING: f64 = 0.1;
/// How far inside each edge the racing line stays (m): the car's half width and a little.
const LINE_MARGIN: f64 = 2.5;
/// The speed the profile never exceeds (m/s), beyond the car's top speed.
const TOP_SPEED: f64 = 100.0;

/// The reference driver: its settings, the line it follows and its speed along it.
///
/// It reads only what SCR's sensors tell (where the car is along and across the track, its
/// angle to it, speed, engine speed and gear) besides the track and the car's specification, so
/// it drives the same through the SCR protocol as in the simulator. It keeps the last step's
/// heading to know the yaw rate: use one driver per race.
#[derive(Clone, Debug, PartialEq)]
pub struct ReferenceDriver {
    /// Seconds of travel to the point it steers towards (at least 8 m ahead).
    pub lookahead: f64,
    track: Track,
    car: CarSpec,
    /// The line it steers along.
    line: RacingLine,
    /// The speed it aims for at each point of the line (m/s).
    profile: Vec<f64>,
    /// The car's heading at the last step (rad), once there was one.
    last_yaw: Option<f64>,
}

/// The share of the tyres' grip the driver plans with.
const GRIP: f64 = 0.9;
/// The deceleration it plans braking on the straight with (m/s²).
const BRAKING: f64 = 6.0;

impl ReferenceDriver {
    /// The driver for `car` on the racing line of `track`.
    pub fn new(track: &Track, car: &CarSpec) -> Self {
        let line = RacingLine::new(track, LINE_MARGIN);
        let profile = speed_profile(track, car, &line);
        Self {
            lookahead: 0.6,
            track: track.clone(),
            car: car.clone(),
            line,
            profile,
            last_yaw: None,
        }
    }

    /// The controls for the step that follows `readings` (in SCR units).
    pub fn controls(&mut self, readings: &Readings) -> Controls {
        let (track, spec) = (&self.track, &self.car);
        let speed = (readings.speed[0] / 3.6).max(0.0);
        let here = readings.dist_from_start;
        let (k, along) = track.segment_at(here);
        let position = track.point(k, along, readings.track_pos * track.width / 2.0);
        let yaw = track.heading_at(k, along) - readings.angle;
        let yaw_rate = self.last_yaw.map_or(0.0, |last| wrap(yaw - last) * CONTROL_HZ);
        self.last_yaw = Some(yaw);

        // Steering: pure pursuit of the racing line.
        let ahead = (speed * self.lookahead).max(8.0);
        let (i, along) = track.segment_at(here + ahead);
        let target = track.point(i, along, self.line.offset_at(here + ahead));
        let to_target = (target[1] - position[1]).atan2(target[0] - position[0]);
        let alpha = wrap(to_target - yaw);
        let wheelbase = spec.axles[0] + spec.axles[1];
        let bend = 2.0 * alpha.sin() / ahead;
        // Steer for the bend, and against any yaw rate beyond what the bend needs: that catches
        // a slide before it becomes a spin.
        let steer_angle = (wheelbase * bend).atan() + YAW_DAMPING * (bend * speed - yaw_rate);
        let steer = (steer_angle / spec.steer_lock).clamp(-1.0, 1.0);

        // Speed: the profile a fraction of a second ahead, so braking starts in time.
        let allowed = self.profile[self.line.index_at(here + 0.2 * speed) % self.profile.len()];
        // Grip spent turning is not there for braking or driving: use only what is left.
        let cornering = (yaw_rate * speed).abs() / (spec.tyres[1].mu * G);
        let reserve = (1.0 - cornering * cornering).max(0.0).sqrt();
        // Traction control: no more throttle than the rear tyres can put down.
        let rear_grip = spec.tyres[1].mu
            * (spec.mass * G * spec.axles[0] / wheelbase + spec.downforce() / 2.0 * speed * speed);
        let gear = readings.gear as i32;
        // SCR reports ten times the engine speed in rad/s.
        let full = spec.full_drive(readings.rpm / 10.0, gear).max(1.0);
        let traction = (0.9 * rear_grip * reserve.max(0.3) / full).min(1.0);
        let (accel, brake) = if speed < allowed - 0.5 {
            (traction, 0.0)
        } else if speed > allowed + 0.5 {
            (0.0, ((speed - allowed) / 5.0).clamp(0.05, 1.0) * reserve.max(0.3))
        } else {
            (0.3, 0.0)
        };
        Controls {
            steer,
            accel,
            brake,
            gear: Some(self.gear(gear, speed)),
            clutch: 0.0,
            focus: None,
        }
    }

    /// The gear for the engine's speed: up near the rev limiter, down when the lower gear
    /// would still be well below it.
    fn gear(&self, engaged: i32, speed: f64) -> i32 {
        let spec = &self.car;
        let top = spec.gears.len() as i32;
        let gear = engaged.clamp(1, top);
        let wheel = speed / spec.tyres[1].radius;
        let engine_in = |g: i32| wheel * spec.ratio(g);
        if gear < top && engine_in(gear) > 0.96 * spec.limiter {
            gear + 1
        } else if gear > 1 && engine_in(gear - 1) < 0.65 * spec.limiter {
            gear - 1
        } else {
            gear
        }
    }
}

/// The speed at each point of `line`: no faster than its curvature allows with `GRIP` of the
/// tyres' grip (downforce adding grip with the square of speed), and no faster than the car
/// can brake from for what follows, with the grip the bend leaves for braking, gravity helping
/// uphill and hindering downhill.
fn speed_profile(track: &Track, car: &CarSpec, line: &RacingLine) -> Vec<f64> {
    let n = line.len();
    let grip = GRIP * car.tyres[1].mu * G;
    let lift = GRIP * car.tyres[1].mu * car.downforce() / car.mass;
    let cornering = |i: usize| {
        let bend = line.curvature(i).abs();
        if bend > lift {
            (grip / (bend - lift).max(0.1 * bend)).sqrt().min(TOP_SPEED)
        } else {
            TOP_SPEED
        }
    };
    let slope = |i: usize| {
        let (k, along) = track.segment_at(line.from_start(i));
        let segment = &track.segments[k];
        segment.profile.slope(along, segment.length, 0.0, track.width)
    };
    let mut profile: Vec<f64> = (0..n).map(cornering).collect();
    // Backwards from each point, twice round so the start line's bends reach the lap's end.
    for k in (0..2 * n).rev() {
        let (i, next) = (k % n, (k + 1) % n);
        let v = profile[next];
        let available = grip + lift * v * v;
        let used = (v * v * line.curvature(i).abs() / available).min(1.0);
        let braking = (BRAKING * (1.0 - used * used).sqrt() + G * slope(i)).max(1.0);
        profile[i] = profile[i].min((v * v + 2.0 * braking * line.step(i)).sqrt());
    }
    profile
}

fn wrap(angle: f64) -> f64 {
    (angle + PI).rem_euclid(std::f64::consts::TAU) - PI
}
