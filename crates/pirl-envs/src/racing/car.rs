//! The car: a planar single-track vehicle with slip-based tyres, its parameters read from a
//! TORCS car file (`car1-trb1`, the SCR championship's car).
//!
//! Two axles carry the load, shifted between them by braking and acceleration and added to
//! by downforce; each axle's tyres give a lateral force that grows with their slip angle up
//! to the friction limit (a simplified Pacejka curve) and share that limit with the
//! longitudinal force (a friction circle). The engine's torque curve drives the rear axle
//! through the gearbox and differential; brakes act on both axles in the car's proportion;
//! air drags as the square of speed. Friction is the track surface's (the main track's, or a
//! side's off it), and gravity pulls along slopes and across banking; beyond the sides are walls, which stop the car's motion into them and do
//! damage in proportion to the impact speed. The state advances in substeps finer than the
//! 50 Hz control step.

use super::params::{self, ParamsError, Section};
use std::path::Path;

/// Standard gravity.
const G: f64 = 9.80665;
/// Air density.
const AIR: f64 = 1.225;
/// Speeds (km/h) above which the automatic gearbox engages 2nd, 3rd, … gear.
const AUTOMATIC_UPSHIFTS: [f64; 5] = [50.0, 80.0, 110.0, 140.0, 170.0];

/// A car's parameters, in SI units.
#[derive(Clone, Debug, PartialEq)]
pub struct CarSpec {
    /// Mass with the driver and a full tank.
    pub mass: f64,
    /// Height of the centre of gravity.
    pub cg_height: f64,
    /// Distance from the centre of gravity to the front axle and to the rear axle.
    pub axles: [f64; 2],
    /// Drag coefficient times frontal area.
    pub drag_area: f64,
    /// Lift coefficients times frontal area, front and rear (downforce).
    pub downforce_area: [f64; 2],
    /// Engine torque (N·m) at engine speeds (rad/s), ascending.
    pub torque_curve: Vec<(f64, f64)>,
    /// Engine speed at the rev limiter and at idle (rad/s).
    pub limiter: f64,
    /// See `limiter`.
    pub idle: f64,
    /// The engine's highest speed (rad/s), where its braking is strongest.
    pub revs_max: f64,
    /// The engine's braking with the throttle closed, as a share of its torque at full
    /// speed (TORCS's `brake coefficient`, 0.33 when a car does not give it).
    pub engine_brake: f64,
    /// Gear ratios from first up, and reverse's (negative).
    pub gears: Vec<f64>,
    /// See `gears`.
    pub reverse: f64,
    /// The final drive ratio and the drivetrain's efficiency.
    pub final_drive: f64,
    /// See `final_drive`.
    pub efficiency: f64,
    /// Front and rear wheel radius.
    pub wheel_radius: [f64; 2],
    /// Tyre friction coefficient.
    pub mu: f64,
    /// The tyres' cornering stiffness per radian of slip, front and rear, relative to their
    /// load: wider tyres (the rear's 330 mm against the front's 255) build force sooner, which
    /// is what keeps the car stable at speed.
    pub cornering: [f64; 2],
    /// The largest steering angle (rad).
    pub steer_lock: f64,
    /// The front axle's share of braking.
    pub brake_front: f64,
    /// The largest braking force the brakes can apply, all wheels together (N).
    pub brake_force: f64,
    /// Fuel tank (litres).
    pub fuel: f64,
}

impl CarSpec {
    /// Reads a TORCS car file.
    pub fn load(path: &Path) -> Result<Self, ParamsError> {
        let top = params::read(path)?;
        Self::from_params(&top).map_err(|message| ParamsError::Value {
            path: path.display().to_string(),
            message,
        })
    }

    /// The car a parsed car file describes.
    pub fn from_params(top: &Section) -> Result<Self, String> {
        let number = |path: &str, name: &str| -> Result<f64, String> {
            top.at(path)
                .and_then(|s| s.number(name))
                .ok_or_else(|| format!("the car has no `{path}/{name}`"))
        };
        let wheel = |side: &str| -> Result<f64, String> {
            let rim = number(side, "rim diameter")?;
            let width = number(side, "tire width")?;
            let ratio = number(side, "tire height-width ratio")?;
            Ok(rim / 2.0 + width * ratio)
        };
        let front = number("Front Axle", "xpos")?;
        let rear = number("Rear Axle", "xpos")?;
        let wheelbase = front - rear;
        let front_share = number("Car", "front-rear weight repartition")?;
        let mut torque_curve: Vec<(f64, f64)> = top
            .at("Engine/data points")
            .map(|points| {
                points
                    .sections
                    .iter()
                    .filter_map(|p| Some((p.number("rpm")?, p.number("Tq")?)))
                    .collect()
            })
            .unwrap_or_default();
        torque_curve.sort_by(|a, b| a.0.total_cmp(&b.0));
        if torque_curve.len() < 2 {
            return Err("the car's `Engine/data points` need at least two points".into());
        }
        let gears_section = top.at("Gearbox/gears").ok_or("the car has no `Gearbox/gears`")?;
        let mut gears = Vec::new();
        for k in 1.. {
            match gears_section
                .section(&k.to_string())
                .and_then(|g| g.number("ratio"))
            {
                Some(ratio) => gears.push(ratio),
                None => break,
            }
        }
        if gears.is_empty() {
            return Err("the car has no forward gears".into());
        }
        let mu = number("Rear Right Wheel", "mu")?;
        // A 255 mm tyre reaches its peak force at about 0.16 rad of slip.
        let stiffness = |side: &str| -> Result<f64, String> { Ok(8.0 * number(side, "tire width")? / 0.255) };
        let mass = number("Car", "mass")?;
        Ok(Self {
            mass,
            cg_height: number("Car", "GC height")?,
            // The front axle carries `front_share` of the weight: the centre of gravity sits
            // that fraction of the wheelbase from the rear axle.
            axles: [wheelbase * (1.0 - front_share), wheelbase * front_share],
            drag_area: number("Aerodynamics", "Cx")? * number("Aerodynamics", "front area")?,
            downforce_area: [
                number("Aerodynamics", "front Clift")? * number("Aerodynamics", "front area")? * 0.5,
                number("Aerodynamics", "rear Clift")? * number("Aerodynamics", "front area")? * 0.5,
            ],
            torque_curve,
            limiter: number("Engine", "revs limiter")?,
            idle: number("Engine", "tickover")?,
            revs_max: number("Engine", "revs maxi")?,
            engine_brake: number("Engine", "brake coefficient").unwrap_or(0.33),
            gears,
            reverse: gears_section
                .section("r")
                .and_then(|g| g.number("ratio"))
                .unwrap_or(-3.0),
            final_drive: number("Rear Differential", "ratio")?,
            efficiency: number("Rear Differential", "efficiency").unwrap_or(0.95),
            wheel_radius: [wheel("Front Right Wheel")?, wheel("Rear Right Wheel")?],
            mu,
            cornering: [stiffness("Front Right Wheel")?, stiffness("Rear Right Wheel")?],
            steer_lock: number("Steer", "steer lock")?,
            brake_front: number("Brake System", "front-rear brake repartition")?,
            // The brakes can lock the wheels of a loaded car: their limit is the tyres'.
            brake_force: mu * mass * G,
            fuel: number("Car", "initial fuel").unwrap_or(94.0),
        })
    }

    /// Downforce per squared speed, both axles (N per (m/s)²).
    pub fn downforce(&self) -> f64 {
        AIR * (self.downforce_area[0] + self.downforce_area[1])
    }

    /// The overall ratio from engine to rear wheels in `gear` (0 in neutral).
    pub fn ratio(&self, gear: i32) -> f64 {
        match gear {
            0 => 0.0,
            g if g < 0 => self.reverse * self.final_drive,
            g => self.gears[(g as usize - 1).min(self.gears.len() - 1)] * self.final_drive,
        }
    }

    /// The force full throttle puts on the rear tyres at engine speed `engine` (rad/s) in `gear`.
    pub fn full_drive(&self, engine: f64, gear: i32) -> f64 {
        (self.torque(engine) * self.ratio(gear) * self.efficiency / self.wheel_radius[1]).abs()
    }

    /// The automatic gearbox's gear at `kmh`: gym_torcs's schedule by speed (2nd from 50 km/h,
    /// then every 30 km/h up to 6th at 170), the one the paper's agents drove with.
    pub fn automatic_gear(&self, kmh: f64) -> i32 {
        let by_speed = 1 + AUTOMATIC_UPSHIFTS.iter().filter(|&&at| kmh > at).count() as i32;
        by_speed.min(self.gears.len() as i32)
    }

    /// Engine torque at engine speed `omega` (rad/s), interpolated in the curve.
    pub fn torque(&self, omega: f64) -> f64 {
        let curve = &self.torque_curve;
        let i = curve
            .partition_point(|(w, _)| *w < omega)
            .clamp(1, curve.len() - 1);
        let ((w0, t0), (w1, t1)) = (curve[i - 1], curve[i]);
        let u = ((omega - w0) / (w1 - w0)).clamp(0.0, 1.0);
        t0 + u * (t1 - t0)
    }
}

/// The driver's commands for one step, already clipped to their ranges.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Controls {
    /// Steering, -1 (full right) to 1 (full left).
    pub steer: f64,
    /// Throttle, 0 to 1.
    pub accel: f64,
    /// Brake, 0 to 1.
    pub brake: f64,
    /// The gear asked for (-1 reverse, 0 neutral, 1…), or `None` for the automatic gearbox.
    pub gear: Option<i32>,
    /// Clutch, 0 (engaged) to 1 (released).
    pub clutch: f64,
    /// The direction the focus range finders should look in, in degrees from the car's axis
    /// (positive to the right, as SCR's range-finder angles), or `None` for no focus reading.
    pub focus: Option<f64>,
}

/// The car's motion.
#[derive(Clone, Debug, PartialEq)]
pub struct CarState {
    /// Position of the centre of gravity.
    pub position: [f64; 2],
    /// Heading (rad).
    pub yaw: f64,
    /// Velocity in the car's frame: forward and to the left (m/s).
    pub velocity: [f64; 2],
    /// Yaw rate (rad/s).
    pub yaw_rate: f64,
    /// Engaged gear (-1 reverse, 0 neutral).
    pub gear: i32,
    /// Engine speed (rad/s).
    pub engine: f64,
    /// Wheel spin velocities, front right, front left, rear right, rear left (rad/s).
    pub wheel_spin: [f64; 4],
    /// Accumulated damage points.
    pub damage: f64,
    /// Fuel left (litres).
    pub fuel: f64,
    /// Longitudinal force per unit mass from the tyres and the air in the last substep, for
    /// load transfer.
    pub accel_x: f64,
}

/// What the car stands on and is bounded by at its position.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ground {
    /// Friction of the surface under the car.
    pub friction: f64,
    /// Extra rolling resistance of the surface (0 on asphalt), as a fraction of weight.
    pub rolling: f64,
    /// If the car is into a wall: the wall's inward normal (unit, world frame) and how deep.
    pub wall: Option<([f64; 2], f64)>,
    /// The pull of gravity along the surface (slope and banking), world frame (m/s²).
    pub gravity: [f64; 2],
}

impl Controls {
    /// Controls from an action vector `[steer, accel]` or `[steer, accel, brake]`, clipped to
    /// their ranges, with the automatic gearbox; `None` for another length or a non-finite
    /// value.
    pub fn from_action(values: &[f64]) -> Option<Self> {
        if !(2..=3).contains(&values.len()) || values.iter().any(|v| !v.is_finite()) {
            return None;
        }
        Some(Self {
            steer: values[0].clamp(-1.0, 1.0),
            accel: values[1].clamp(0.0, 1.0),
            brake: values.get(2).copied().unwrap_or(0.0).clamp(0.0, 1.0),
            gear: None,
            clutch: 0.0,
            focus: None,
        })
    }
}

impl CarState {
    /// A car at rest at `position` facing `yaw`, in first gear.
    pub fn at_rest(spec: &CarSpec, position: [f64; 2], yaw: f64) -> Self {
        Self {
            position,
            yaw,
            velocity: [0.0, 0.0],
            yaw_rate: 0.0,
            gear: 1,
            engine: spec.idle,
            wheel_spin: [0.0; 4],
            damage: 0.0,
            fuel: spec.fuel,
            accel_x: 0.0,
        }
    }

    /// Forward speed (m/s).
    pub fn speed(&self) -> f64 {
        self.velocity[0]
    }

    /// Advances the car by `dt` seconds under `controls` on `ground`.
    pub fn substep(&mut self, spec: &CarSpec, controls: &Controls, ground: &Ground, dt: f64) {
        let [vx, vy] = self.velocity;
        let [a, b] = spec.axles;
        let wheelbase = a + b;
        let speed2 = vx * vx + vy * vy;
        let mu = spec.mu * ground.friction;

        // Loads: weight by axle, shifted by the last acceleration, plus downforce.
        let transfer = spec.mass * self.accel_x * spec.cg_height / wheelbase;
        let load = [
            (spec.mass * G * b / wheelbase - transfer + AIR * spec.downforce_area[0] * speed2).max(0.0),
            (spec.mass * G * a / wheelbase + transfer + AIR * spec.downforce_area[1] * speed2).max(0.0),
        ];

        self.shift(spec, controls);
        let ratio = spec.ratio(self.gear);
        let wheel_omega = vx / spec.wheel_radius[1];
        // The clutch slips below idle, so a standing car still gets the engine's torque.
        let coupled = (wheel_omega * ratio).abs();
        self.engine = coupled.max(spec.idle).min(spec.limiter * 1.02);
        let throttle = if self.engine >= spec.limiter {
            0.0
        } else {
            controls.accel
        };
        let engaged = 1.0 - controls.clutch;
        // A closed throttle brakes with the engine, harder the faster it turns, as TORCS's does.
        let engine_braking =
            spec.engine_brake * ((self.engine - spec.idle) / (spec.revs_max - spec.idle)).clamp(0.0, 1.0);
        let drive = if ratio == 0.0 {
            0.0
        } else {
            (throttle * (1.0 + engine_braking) - engine_braking)
                * engaged
                * spec.torque(self.engine)
                * ratio
                * spec.efficiency
                / spec.wheel_radius[1]
        };

        // Brakes oppose the wheels' rolling.
        let rolling_sign = if vx.abs() > 0.1 { vx.signum() } else { 0.0 };
        let brake_total = controls.brake * spec.brake_force;
        let brake = [
            -rolling_sign * brake_total * spec.brake_front,
            -rolling_sign * brake_total * (1.0 - spec.brake_front),
        ];

        // Lateral forces from slip angles; the longitudinal ones share each axle's limit.
        let delta = controls.steer * spec.steer_lock;
        let forward = vx.abs().max(1.0);
        let slip = [
            (vy + a * self.yaw_rate).atan2(forward) - delta,
            (vy - b * self.yaw_rate).atan2(forward),
        ];
        let mut lateral = [0.0; 2];
        let mut longitudinal = [brake[0], brake[1] + drive];
        for axle in 0..2 {
            let limit = mu * load[axle];
            lateral[axle] = -limit * (1.5 * (spec.cornering[axle] * slip[axle]).atan()).sin();
            let total = lateral[axle].hypot(longitudinal[axle]);
            if total > limit && total > 0.0 {
                let scale = limit / total;
                lateral[axle] *= scale;
                longitudinal[axle] *= scale;
            }
        }
        // At a standstill brakes and surface resistance hold the car; they never push it.
        let resist = (ground.rolling + 0.015) * spec.mass * G * rolling_sign;
        let drag = 0.5 * AIR * spec.drag_area * vx * vx.abs();

        let (sd, cd) = delta.sin_cos();
        let fx = longitudinal[0] * cd - lateral[0] * sd + longitudinal[1] - drag - resist;
        let fy = longitudinal[0] * sd + lateral[0] * cd + lateral[1];
        let torque = a * (longitudinal[0] * sd + lateral[0] * cd) - b * lateral[1];
        let inertia = spec.mass * a * b;

        let (sy, cy) = self.yaw.sin_cos();
        let pull = [
            ground.gravity[0] * cy + ground.gravity[1] * sy,
            -ground.gravity[0] * sy + ground.gravity[1] * cy,
        ];
        let ax = fx / spec.mass + pull[0];
        let mut new_vx = vx + (ax + self.yaw_rate * vy) * dt;
        // Brakes, the engine and rolling resistance stop the car; they do not reverse it.
        if drive <= 0.0 && vx != 0.0 && new_vx.signum() != vx.signum() {
            new_vx = 0.0;
        }
        let new_vy = vy + (fy / spec.mass + pull[1] - self.yaw_rate * vx) * dt;
        self.yaw_rate += torque / inertia * dt;
        // At walking pace the tyres do not slide: the car follows its steering.
        if vx.abs() < 1.0 {
            self.yaw_rate = vx * delta.tan() / wheelbase;
        }
        // Load shifts with what the tyres and the air push the car by, not with gravity's pull,
        // which acts on every part of the car alike.
        self.accel_x = fx / spec.mass;
        self.velocity = [new_vx, if vx.abs() < 1.0 { 0.0 } else { new_vy }];
        self.yaw += self.yaw_rate * dt;
        let (s, c) = self.yaw.sin_cos();
        let [vx, vy] = self.velocity;
        self.position[0] += (vx * c - vy * s) * dt;
        self.position[1] += (vx * s + vy * c) * dt;

        if let Some((normal, depth)) = ground.wall {
            self.hit_wall(normal, depth);
        }
        let front = vx / spec.wheel_radius[0];
        let rear = if drive > 0.0 && longitudinal[1].abs() < (brake[1] + drive).abs() {
            // Wheelspin: the driven wheels turn faster than the ground goes by.
            front * 1.1 + 1.0
        } else {
            vx / spec.wheel_radius[1]
        };
        self.wheel_spin = [front, front, rear, rear];
        self.fuel = (self.fuel - throttle * self.engine * 2.5e-7 * dt * 1000.0).max(0.0);
    }

    /// The motion into the wall is lost, the car is put back out of it, and damage follows the
    /// speed of the impact.
    fn hit_wall(&mut self, normal: [f64; 2], depth: f64) {
        let (s, c) = self.yaw.sin_cos();
        let [vx, vy] = self.velocity;
        let world = [vx * c - vy * s, vx * s + vy * c];
        let into = -(world[0] * normal[0] + world[1] * normal[1]);
        if into > 0.0 {
            // Half the remaining speed goes in the scrape along the wall.
            let kept = [
                (world[0] + into * normal[0]) * 0.5,
                (world[1] + into * normal[1]) * 0.5,
            ];
            self.velocity = [kept[0] * c + kept[1] * s, -kept[0] * s + kept[1] * c];
            self.yaw_rate *= 0.5;
            self.damage += into * into * 10.0;
        }
        self.position[0] += normal[0] * depth;
        self.position[1] += normal[1] * depth;
    }

    /// The driver's gear, or the automatic gearbox's (`CarSpec::automatic_gear`).
    fn shift(&mut self, spec: &CarSpec, controls: &Controls) {
        let top = spec.gears.len() as i32;
        self.gear = match controls.gear {
            Some(gear) => gear.clamp(-1, top),
            None => spec.automatic_gear(self.velocity[0] * 3.6),
        };
    }
}
