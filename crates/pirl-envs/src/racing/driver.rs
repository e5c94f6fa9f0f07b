//! The reference driver: a scripted controller that sees the track, not just the sensors. It
//! steers towards a point ahead on the centre line (pure pursuit), holds the fastest speed from
//! which it can still brake for every curve ahead, judging a curve's speed by its radius and
//! the tyres' grip, and shifts by engine speed as TORCS's robots do. It calibrates and tests the simulator: its lap times are compared with
//! TORCS's own robots'.

use super::car::Controls;
use super::env::Racing;
use super::track::Shape;

/// Gravity, for the cornering-speed rule.
const G: f64 = 9.80665;
/// The share of its straight-line deceleration the driver plans with inside a curve.
const CORNER_BRAKING: f64 = 0.6;

/// The reference driver's settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReferenceDriver {
    /// The share of the tyres' grip it uses in corners.
    pub grip: f64,
    /// The deceleration it plans braking with (m/s²).
    pub braking: f64,
    /// Seconds of travel to the point it steers towards (at least 8 m ahead).
    pub lookahead: f64,
}

impl Default for ReferenceDriver {
    fn default() -> Self {
        Self {
            grip: 0.85,
            braking: 6.0,
            lookahead: 0.6,
        }
    }
}

impl ReferenceDriver {
    /// The controls for the race's current state.
    pub fn controls(&self, race: &Racing) -> Controls {
        let track = race.track();
        let car = race.car();
        let readings = race.readings();
        let speed = car.speed().max(0.0);
        let here = readings.dist_from_start;

        // Steering: pure pursuit of the centre line.
        let ahead = (speed * self.lookahead).max(8.0);
        let (i, along) = track.segment_at(here + ahead);
        let target = track.point(i, along, 0.0);
        let to_target = (target[1] - car.position[1]).atan2(target[0] - car.position[0]);
        let alpha = wrap(to_target - car.yaw);
        let spec = race.car_spec();
        let wheelbase = spec.axles[0] + spec.axles[1];
        let steer_angle = (2.0 * wheelbase * alpha.sin() / ahead).atan();
        let steer = (steer_angle / spec.steer_lock).clamp(-1.0, 1.0);

        // Speed: the slowest of what each curve ahead allows from here.
        let grip = self.grip * spec.mu * G;
        let mut allowed = f64::INFINITY;
        let (mut k, _) = track.segment_at(here);
        // Braking while cornering spends grip the corner needs: plan it gentler there.
        let braking = match track.segments[k].shape {
            Shape::Arc { .. } => self.braking * CORNER_BRAKING,
            Shape::Straight => self.braking,
        };
        // Downhill, gravity takes some of it back; uphill it helps.
        let here_segment = &track.segments[k];
        let slope = (here_segment.z[1] - here_segment.z[0]) / here_segment.length;
        let braking = (braking + G * slope).max(2.0);
        let reach = speed * speed / (2.0 * braking) + 50.0;
        let mut distance = 0.0;
        while distance < reach {
            let segment = &track.segments[k];
            if let Shape::Arc { radius, .. } = segment.shape {
                // Downforce adds grip with the square of speed: v² = grip r / (1 - lift r).
                let lift = self.grip * spec.mu * spec.downforce() / spec.mass;
                let corner = (grip * radius / (1.0 - (lift * radius).min(0.9))).sqrt();
                allowed = allowed.min((corner * corner + 2.0 * braking * distance).sqrt());
            }
            let into = if distance == 0.0 {
                track.segment_at(here).1
            } else {
                0.0
            };
            distance += segment.length - into;
            k = (k + 1) % track.segments.len();
        }
        // Grip spent turning is not there for braking or driving: use only what is left.
        let cornering = (car.yaw_rate * speed).abs() / (spec.mu * G);
        let reserve = (1.0 - cornering * cornering).max(0.0).sqrt();
        // Traction control: no more throttle than the rear tyres can put down.
        let rear_grip =
            spec.mu * (spec.mass * G * spec.axles[0] / wheelbase + spec.downforce() / 2.0 * speed * speed);
        let full = car.full_drive(spec).max(1.0);
        let traction = (0.9 * rear_grip * reserve.max(0.3) / full).min(1.0);
        let (accel, brake) = if speed < allowed - 1.0 {
            (traction, 0.0)
        } else if speed > allowed + 1.0 {
            (0.0, ((speed - allowed) / 10.0).clamp(0.1, 0.8) * reserve.max(0.3))
        } else {
            (0.3, 0.0)
        };
        Controls {
            steer,
            accel,
            brake,
            gear: Some(self.gear(race)),
            clutch: 0.0,
        }
    }

    /// The gear for the engine's speed: up near the rev limiter, down when the lower gear
    /// would still be well below it.
    fn gear(&self, race: &Racing) -> i32 {
        let spec = race.car_spec();
        let car = race.car();
        let top = spec.gears.len() as i32;
        let gear = car.gear.clamp(1, top);
        let wheel = car.speed().max(0.0) / spec.wheel_radius[1];
        let engine_in = |g: i32| wheel * spec.gears[g as usize - 1] * spec.final_drive;
        if gear < top && engine_in(gear) > 0.96 * spec.limiter {
            gear + 1
        } else if gear > 1 && engine_in(gear - 1) < 0.65 * spec.limiter {
            gear - 1
        } else {
            gear
        }
    }
}

fn wrap(angle: f64) -> f64 {
    (angle + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI
}
