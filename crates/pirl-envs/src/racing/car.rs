//! The car: TORCS's `simuv2` car model in the plane, its parameters read from TORCS's files for
//! the car (`car1-trb1`, the SCR championship's car, over its category `trb1`) with the SCR
//! server robot's setup over them.
//!
//! The drivetrain is TORCS's, step for step: an engine with its torque curve, engine braking and
//! rev limiter that turns freely in neutral or with the clutch out; a gearbox whose every change
//! opens the clutch for the `shift time` (the throttle held to a tenth meanwhile, and the engine
//! thrown onto the new gear's speed as the change is made); a differential feeding the rear
//! wheels, which spin up against their own inertia and the tyres' grip, and set the engine's
//! speed whenever the clutch is closed. Tyres give force by TORCS's magic formula on the
//! combined longitudinal and lateral slip, with its load sensitivity, and their forces and spin
//! are relaxed over two substeps as TORCS relaxes them: that is what makes the engine speed of a
//! car spinning its wheels in first gear jump by hundreds of rpm from one control step to the
//! next. Aerodynamics are TORCS's: body drag, the wings' drag and downforce, and ground effect
//! at the ride heights of the moment (as the car squats at speed, or rides the road's ripple),
//! falling away as it slides sideways. Each wheel grips, and resists rolling, as the surface
//! under it does: a wheel on the kerb or the grass as the kerb or the grass.
//!
//! Each wheel's load is its suspension's force (`suspension`: TORCS's springs, dampers and
//! anti-roll bars, and the body's heave, roll and pitch over the road's heights under the
//! wheels), so load moves between the wheels as the body rolls and pitches, grows in a dip and
//! falls away over a crest, and jumps on a rough surface. Gravity pulls down the slope and the
//! banking of the road under the four wheels, as TORCS takes them from the wheels' heights;
//! beyond the sides are TORCS's barriers, which the
//! body meets at its four corners: a corner's speed into a barrier is taken by the barrier's
//! friction and thrown back by its rebound, and the same impulse turns the car, with damage by
//! the speed of the impact. The state advances in TORCS's 2 ms substeps.

use super::params::{self, ParamsError, Section};
use super::suspension::{Body, BodyForces, Chassis, Suspension, WheelRide};
use super::track::Barrier;
use std::f64::consts::PI;
use std::path::Path;

/// Standard gravity.
pub(crate) const G: f64 = 9.80665;
/// Speeds (km/h) above which the automatic gearbox engages 2nd, 3rd, … gear.
const AUTOMATIC_UPSHIFTS: [f64; 5] = [50.0, 80.0, 110.0, 140.0, 170.0];
/// The share of a change per substep that TORCS's relaxation keeps (`RELAXATION2`, rate 50).
const RELAXATION: f64 = 0.5;
/// The throttle TORCS allows while the clutch is open for a gear change.
const SHIFT_THROTTLE: f64 = 0.1;
/// TORCS's scale from a corner's impulse on a barrier to the car's change of yaw rate
/// (`VELSCALE` in `SimCarCollideXYScene`), and the yaw rate a contact leaves at most
/// (`VELMAX`, rad/s).
const BARRIER_SPIN_SCALE: f64 = 10.0;
/// See [`BARRIER_SPIN_SCALE`].
const BARRIER_SPIN_MAX: f64 = 6.0;
/// TORCS's skid factor for a robot of its default skill level (semi-pro).
const SKID_FACTOR: f64 = 0.3;

/// A tyre's force law: TORCS's magic formula and load sensitivity, for one axle's wheels.
#[derive(Clone, Debug, PartialEq)]
pub struct Tyre {
    /// The magic formula's B, C and E.
    pub b: f64,
    /// See `b`.
    pub c: f64,
    /// See `b`.
    pub e: f64,
    /// Friction coefficient.
    pub mu: f64,
    /// Load sensitivity: the friction's factor is `load_factor.1` at no load, 1 at
    /// `operating_load` (N), and falls towards `load_factor.0` beyond it.
    pub load_factor: (f64, f64),
    /// The exponent's factor that makes the friction's factor 1 at the operating load
    /// (TORCS's `lfK`), from `load_factor`.
    load_exponent: f64,
    /// See `load_factor`.
    pub operating_load: f64,
    /// The force factor of the wheel's camber.
    pub camber: f64,
    /// Wheel radius (m).
    pub radius: f64,
    /// How far the axle's wheels stand either side of the car's centre line (m).
    pub half_track: f64,
    /// The wheel's spin inertia with half its axle's (kg·m²).
    pub inertia: f64,
    /// The brake's torque at full pressure (N·m).
    pub brake_torque: f64,
}

impl Tyre {
    /// The force (N) of a wheel carrying `load` on a surface of `friction` at slip `slip`.
    fn force(&self, slip: f64, load: f64, friction: f64) -> f64 {
        let s = slip.min(1.5);
        let bx = self.b * s;
        let shape =
            (self.c * (bx * (1.0 - self.e) + self.e * bx.atan()).atan()).sin() * (1.0 + s * SKID_FACTOR);
        let (low, high) = self.load_factor;
        let mu = self.mu * (low + (high - low) * (self.load_exponent * load / self.operating_load).exp());
        shape * load * mu * friction * self.camber
    }
}

/// The rear differential, as TORCS models it (`differential.cpp`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Differential {
    /// Both wheels turn together.
    Spool,
    /// Torque split evenly, the wheels free to turn apart.
    Free,
    /// A free differential that lets the wheels' speeds differ by at most `max_slip` of their
    /// sum (less as the torque grows), and locks beyond `lock` driving or `lock_braking`
    /// braking torque (N·m).
    LimitedSlip {
        /// See the variant.
        max_slip: f64,
        /// See the variant.
        lock: f64,
        /// See the variant.
        lock_braking: f64,
    },
}

impl Differential {
    /// The differential a car file's `Rear Differential` section describes.
    fn from_section(section: Option<&Section>) -> Result<Self, String> {
        let number = |name: &str, default: f64| section.and_then(|s| s.number(name)).unwrap_or(default);
        match section.and_then(|s| s.string("type")).unwrap_or("SPOOL") {
            "SPOOL" => Ok(Self::Spool),
            "FREE" => Ok(Self::Free),
            "LIMITED SLIP" => {
                let lock = number("locking input torque", 3000.0);
                Ok(Self::LimitedSlip {
                    max_slip: number("max slip bias", 0.03),
                    lock,
                    lock_braking: number("locking brake input torque", lock * 0.33),
                })
            }
            other => Err(format!(
                "the rear differential `{other}` is not modelled (SPOOL, FREE and LIMITED SLIP are)"
            )),
        }
    }
}

/// A car's parameters, in SI units.
#[derive(Clone, Debug, PartialEq)]
pub struct CarSpec {
    /// Mass without fuel.
    pub mass: f64,
    /// Distance from the centre of gravity to the front axle and to the rear axle.
    pub axles: [f64; 2],
    /// Moment of inertia about the vertical axis (kg·m²).
    pub yaw_inertia: f64,
    /// The body's corners from the centre of gravity, forward and to the left (m): front
    /// right, front left, rear right, rear left, by its length and overall width, as TORCS
    /// places them for collisions.
    pub corners: [[f64; 2]; 4],
    /// Drag, body and wings, per squared speed (N per (m/s)²).
    pub drag: f64,
    /// The wings' downforce on the front and the rear axle per squared speed (N per (m/s)²).
    pub wing_lift: [f64; 2],
    /// The body's ground effect on the front and the rear axle per squared speed (TORCS's
    /// `front Clift`, `rear Clift`), before the factor of the car's ride heights
    /// (`ground_effect`).
    pub ground_lift: [f64; 2],
    /// The four wheels' ride heights in the setup, summed (m).
    pub setup_ride: f64,
    /// Engine torque (N·m) at engine speeds (rad/s), ascending.
    pub torque_curve: Vec<(f64, f64)>,
    /// Engine speed at the rev limiter and at idle (rad/s).
    pub limiter: f64,
    /// See `limiter`.
    pub idle: f64,
    /// The engine's highest speed (rad/s), where its braking is strongest.
    pub revs_max: f64,
    /// The engine's inertia (kg·m²).
    pub engine_inertia: f64,
    /// The engine's braking with the throttle closed, as a share of its torque at full
    /// speed (TORCS's `brake coefficient`, 0.33 when a car does not give it).
    pub engine_brake: f64,
    /// Fuel used per N·m·rad of engine work, in litres (TORCS's `fuel cons factor` × 10⁻⁷).
    pub fuel_use: f64,
    /// Gear ratios from first up, and reverse's (negative).
    pub gears: Vec<f64>,
    /// See `gears`.
    pub reverse: f64,
    /// Each gear's inertia and efficiency, reverse first, then neutral, then first up: what the
    /// driven wheels feel of the gearbox.
    pub gear_inertia: Vec<(f64, f64)>,
    /// How long a gear change keeps the clutch open (s).
    pub shift_time: f64,
    /// The final drive ratio.
    pub final_drive: f64,
    /// The rear differential.
    pub differential: Differential,
    /// Front and rear tyres.
    pub tyres: [Tyre; 2],
    /// The suspension and the body's roll and pitch.
    pub chassis: Chassis,
    /// The largest steering angle (rad).
    pub steer_lock: f64,
    /// The fastest the steering turns (rad/s).
    pub steer_speed: f64,
    /// Fuel at the start (litres, a kilogram each as TORCS counts it).
    pub fuel: f64,
}

impl CarSpec {
    /// Reads a TORCS car file.
    pub fn load(path: &Path) -> Result<Self, ParamsError> {
        Self::load_layers(&[path])
    }

    /// Reads a TORCS car from its parameter files, each read over the one before, as TORCS
    /// reads a car: its category's file (the defaults of the class), the car's own, and a
    /// robot's setup.
    pub fn load_layers(paths: &[&Path]) -> Result<Self, ParamsError> {
        let layers = paths
            .iter()
            .map(|path| params::read(path))
            .collect::<Result<Vec<_>, _>>()?;
        let shown = paths
            .iter()
            .map(|p| p.display().to_string())
            .collect::<Vec<_>>()
            .join(" + ");
        Self::from_layers(&layers, &shown)
    }

    /// The car that parsed parameter files describe, each read over the ones before as TORCS
    /// reads them (`shown` names them in messages).
    pub fn from_layers(layers: &[Section], shown: &str) -> Result<Self, ParamsError> {
        let (first, rest) = layers.split_first().ok_or_else(|| ParamsError::Value {
            path: String::new(),
            message: "no car file given".into(),
        })?;
        let mut top = first.clone();
        for layer in rest {
            top.overlay(layer);
        }
        Self::from_params(&top).map_err(|message| ParamsError::Value {
            path: shown.to_string(),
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
        let or = |path: &str, name: &str, default: f64| number(path, name).unwrap_or(default);
        let front = number("Front Axle", "xpos")?;
        let rear = number("Rear Axle", "xpos")?;
        let wheelbase = front - rear;
        let front_share = number("Car", "front-rear weight repartition")?;
        let mass = number("Car", "mass")?;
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
        let gear = |name: &str| gears_section.section(name).and_then(|g| g.number("ratio"));
        let gears: Vec<f64> = (1..).map_while(|k: usize| gear(&k.to_string())).collect();
        if gears.is_empty() {
            return Err("the car has no forward gears".into());
        }
        let reverse = gear("r").unwrap_or(-3.0);
        let final_drive = number("Rear Differential", "ratio")?;
        let differential = Differential::from_section(top.section("Rear Differential"))?;
        // What the driven wheels feel of each gear: its own inertia through the overall ratio
        // (TORCS leaves the engine's out) and its efficiency; neutral has neither.
        let inertia_of = |name: &str, ratio: f64| {
            let section = gears_section.section(name);
            let inertia = section.and_then(|g| g.number("inertia")).unwrap_or(0.0);
            let efficiency = section
                .and_then(|g| g.number("efficiency"))
                .unwrap_or(1.0)
                .clamp(0.0, 1.0);
            (inertia * (ratio * final_drive).powi(2), efficiency)
        };
        let mut gear_inertia = vec![inertia_of("r", reverse), (0.0, 1.0)];
        gear_inertia.extend(
            gears
                .iter()
                .enumerate()
                .map(|(k, &r)| inertia_of(&(k + 1).to_string(), r)),
        );

        let weight = [mass * G * front_share / 2.0, mass * G * (1.0 - front_share) / 2.0];
        let tyre = |axle: usize| -> Result<Tyre, String> {
            let (wheel, brake, axle_section) = [
                ("Front Right Wheel", "Front Right Brake", "Front Axle"),
                ("Rear Right Wheel", "Rear Right Brake", "Rear Axle"),
            ][axle];
            let rim = number(wheel, "rim diameter")?;
            let width = number(wheel, "tire width")?;
            let ratio = number(wheel, "tire height-width ratio")?;
            let r_factor = or(wheel, "dynamic friction", 0.8).clamp(0.1, 1.0);
            let c = 2.0 - r_factor.asin() * 2.0 / PI;
            let pressure = or("Brake System", "max pressure", 1e6);
            let share = or("Brake System", "front-rear brake repartition", 0.5);
            let brake_coeff = or(brake, "disk diameter", 0.2)
                * 0.5
                * or(brake, "piston area", 0.002)
                * or(brake, "mu", 0.3);
            let load_factor = (
                or(wheel, "load factor min", 0.8).min(0.8),
                or(wheel, "load factor max", 1.6).max(1.6),
            );
            Ok(Tyre {
                b: or(wheel, "stiffness", 30.0) / c,
                c,
                e: or(wheel, "elasticity factor", 0.7).min(1.0),
                mu: or(wheel, "mu", 1.0),
                load_factor,
                load_exponent: ((1.0 - load_factor.0) / (load_factor.1 - load_factor.0)).ln(),
                operating_load: or(wheel, "operating load", weight[axle] * 1.2),
                camber: 1.0 + 0.05 * (-or(wheel, "camber", 0.0) * 18.0).sin(),
                radius: rim / 2.0 + width * ratio,
                half_track: or(wheel, "ypos", -0.8).abs(),
                inertia: or(wheel, "inertia", 1.5) + or(axle_section, "inertia", 0.15) / 2.0,
                brake_torque: brake_coeff * pressure * if axle == 0 { share } else { 1.0 - share },
            })
        };
        let tyres = [tyre(0)?, tyre(1)?];
        let (length, width) = (or("Car", "body length", 4.7), or("Car", "body width", 1.9));
        let height = or("Car", "body height", 1.2);
        let chassis = Chassis {
            suspension: [
                Suspension::from_params(top, "Front Right Wheel", "Front Right Suspension", weight[0]),
                Suspension::from_params(top, "Rear Right Wheel", "Rear Right Suspension", weight[1]),
            ],
            anti_roll: [
                or("Front Anti-Roll Bar", "spring", 0.0),
                or("Rear Anti-Roll Bar", "spring", 0.0),
            ],
            roll_centre: [
                or("Front Axle", "roll center height", 0.15),
                or("Rear Axle", "roll center height", 0.15),
            ],
            cg_height: number("Car", "GC height")?,
            inertia: [
                mass * (width * width + height * height) / 12.0,
                mass * (length * length + height * height) / 12.0,
            ],
        };

        // TORCS's aerodynamics: body drag, ground effect (its factor of the ride heights is the
        // moment's, in `substep`), and the wings, whose downforce the axles share by lever.
        let ride: f64 = [
            "Front Right Wheel",
            "Front Left Wheel",
            "Rear Right Wheel",
            "Rear Left Wheel",
        ]
        .iter()
        .map(|w| or(w, "ride height", 0.2))
        .sum();
        let cg_x = front * front_share + rear * (1.0 - front_share);
        let mut drag = 0.645 * or("Aerodynamics", "Cx", 0.4) * or("Aerodynamics", "front area", 2.5);
        let ground_lift = [
            or("Aerodynamics", "front Clift", 0.0),
            or("Aerodynamics", "rear Clift", 0.0),
        ];
        let mut wing_lift = [0.0; 2];
        for wing in ["Front Wing", "Rear Wing"] {
            let kx = 1.23 * or(wing, "area", 0.0);
            let angle = or(wing, "angle", 0.0).sin();
            drag += kx * angle;
            let down = 4.0 * kx * angle;
            let to_front = (or(wing, "xpos", cg_x) - rear) / wheelbase;
            wing_lift[0] += down * to_front;
            wing_lift[1] += down * (1.0 - to_front);
        }
        let k = or("Car", "mass repartition coefficient", 1.0);
        Ok(Self {
            mass,
            // The front axle carries `front_share` of the weight: the centre of gravity sits
            // that fraction of the wheelbase from the rear axle.
            axles: [wheelbase * (1.0 - front_share), wheelbase * front_share],
            yaw_inertia: mass * (width * width + k * k * length * length) / 12.0,
            corners: {
                let half_width = or("Car", "overall width", width) / 2.0;
                let (ahead, behind) = (length / 2.0 - cg_x, -length / 2.0 - cg_x);
                [
                    [ahead, -half_width],
                    [ahead, half_width],
                    [behind, -half_width],
                    [behind, half_width],
                ]
            },
            drag,
            wing_lift,
            ground_lift,
            setup_ride: ride,
            torque_curve,
            limiter: number("Engine", "revs limiter")?,
            idle: number("Engine", "tickover")?,
            revs_max: number("Engine", "revs maxi")?,
            engine_inertia: or("Engine", "inertia", 0.2423),
            engine_brake: or("Engine", "brake coefficient", 0.33),
            fuel_use: or("Engine", "fuel cons factor", 0.0622) * 1e-7,
            gears,
            reverse,
            gear_inertia,
            shift_time: or("Gearbox", "shift time", 0.2),
            final_drive,
            differential,
            tyres,
            chassis,
            steer_lock: number("Steer", "steer lock")?,
            steer_speed: or("Steer", "max steer speed", 1.0),
            fuel: or("Car", "initial fuel", 80.0).min(or("Car", "fuel tank", 80.0)),
        })
    }

    /// Downforce per squared speed, both axles (N per (m/s)²).
    pub fn downforce(&self) -> f64 {
        let ground = ground_effect(self.setup_ride);
        self.wing_lift[0] + self.wing_lift[1] + (self.ground_lift[0] + self.ground_lift[1]) * ground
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
        (self.torque(engine) * self.ratio(gear) / self.tyres[1].radius).abs()
    }

    /// The automatic gearbox's gear at `kmh`: gym_torcs's schedule by speed (2nd from 50 km/h,
    /// then every 30 km/h up to 6th at 170), the one the paper's agents drove with.
    pub fn automatic_gear(&self, kmh: f64) -> i32 {
        let by_speed = 1 + AUTOMATIC_UPSHIFTS.iter().filter(|&&at| kmh > at).count() as i32;
        by_speed.min(self.gears.len() as i32)
    }

    /// Engine torque at engine speed `omega` (rad/s) at full throttle, interpolated in the curve.
    pub fn torque(&self, omega: f64) -> f64 {
        let curve = &self.torque_curve;
        let i = curve
            .partition_point(|(w, _)| *w <= omega)
            .clamp(1, curve.len() - 1);
        let ((w0, t0), (w1, t1)) = (curve[i - 1], curve[i]);
        t0 + (omega - w0) * (t1 - t0) / (w1 - w0)
    }

    /// The engine's torque at `omega` with throttle `accel`: engine braking grows with its
    /// speed, and the rev limiter cuts it (TORCS's `SimEngineUpdateTq`).
    fn engine_torque(&self, omega: f64, accel: f64) -> f64 {
        let braking = self.engine_brake * (omega - self.idle) / (self.revs_max - self.idle);
        self.torque(omega) * (accel * (1.0 + braking) - braking)
    }

    /// Where wheel `k` (front right, front left, rear right, rear left) stands from the centre
    /// of gravity: forward, and to the left.
    pub fn wheel_position(&self, k: usize) -> [f64; 2] {
        let half_track = self.tyres[k / 2].half_track;
        [
            if k < 2 { self.axles[0] } else { -self.axles[1] },
            if k.is_multiple_of(2) {
                -half_track
            } else {
                half_track
            },
        ]
    }

    /// The car with its tyres' friction coefficients multiplied by `factor`.
    pub fn with_grip(&self, factor: f64) -> Self {
        let mut car = self.clone();
        for tyre in &mut car.tyres {
            tyre.mu *= factor;
        }
        car
    }

    /// What the driven wheels feel of `gear`: its inertia and efficiency.
    fn gear_feel(&self, gear: i32) -> (f64, f64) {
        let index = (gear + 1).clamp(0, self.gear_inertia.len() as i32 - 1) as usize;
        self.gear_inertia[index]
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
    /// The steering angle (rad), which follows the command at the steering's speed.
    pub steer: f64,
    /// Engaged gear (-1 reverse, 0 neutral).
    pub gear: i32,
    /// Engine speed (rad/s).
    pub engine: f64,
    /// Seconds the clutch stays open for the last gear change, while it is opening (TORCS's
    /// `CLUTCH_RELEASING`); `None` once it is closed. Single precision, as TORCS counts it:
    /// there the 0.15 s of the car's shift time lasts 76 substeps of 2 ms, not 75, and that
    /// substep decides at which message a change asked for during the last one is made.
    pub shifting: Option<f32>,
    /// Wheel spin velocities, front right, front left, rear right, rear left (rad/s).
    pub wheel_spin: [f64; 4],
    /// Accumulated damage points.
    pub damage: f64,
    /// Fuel left (litres).
    pub fuel: f64,
    /// The body's height over the road, roll and pitch.
    pub body: Body,
    /// Each wheel's suspension.
    rides: [WheelRide; 4],
    /// Each wheel's spin before relaxation and its tyre's longitudinal and lateral force in the
    /// last substep, which TORCS's relaxation averages with the next.
    relaxed: [Relaxed; 4],
}

/// What TORCS's relaxation of one wheel carries from one substep to the next.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Relaxed {
    spin: f64,
    longitudinal: f64,
    lateral: f64,
}

/// Relaxes `value` towards the last substep's, as TORCS's `RELAXATION2`, and keeps it for the
/// next.
fn relax(value: f64, last: &mut f64) -> f64 {
    let relaxed = *last + RELAXATION * (value - *last);
    *last = value;
    relaxed
}

/// What the car stands on and is bounded by at its position.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ground {
    /// Friction of the surface under each wheel, front right, front left, rear right, rear
    /// left: a wheel on the kerb or the grass grips as that surface does.
    pub friction: [f64; 4],
    /// Rolling resistance of the surface under each wheel, as a fraction of its load.
    pub rolling: [f64; 4],
    /// Each corner of the body (front right, front left, rear right, rear left) that is
    /// beyond the barrier, with the barrier.
    pub contacts: [Option<BarrierContact>; 4],
    /// The road's height under each wheel (its ripple included), front right, front left, rear
    /// right, rear left (m): the suspension rides on it, and gravity pulls the car down its
    /// slope and banking.
    pub road: [f64; 4],
}

/// A corner of the car's body beyond a barrier, as TORCS's `SimCarCollideXYScene` finds it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BarrierContact {
    /// The barrier's normal (unit, world frame, pointing into the track).
    pub normal: [f64; 2],
    /// How far beyond the barrier the corner is (m).
    pub depth: f64,
    /// What the barrier does to a car that hits it.
    pub barrier: Barrier,
}

impl Ground {
    /// Level ground of one `friction` and rolling resistance under every wheel, no barrier
    /// near.
    pub fn level(friction: f64, rolling: f64) -> Self {
        Self {
            friction: [friction; 4],
            rolling: [rolling; 4],
            contacts: [None; 4],
            road: [0.0; 4],
        }
    }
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
    /// A car at rest at `position` facing `yaw`, in neutral with the engine idling, standing
    /// at its ride height on level ground at height 0.
    pub fn at_rest(spec: &CarSpec, position: [f64; 2], yaw: f64) -> Self {
        let wheels = std::array::from_fn(|k| spec.wheel_position(k));
        let (body, rides) = spec.chassis.standing_on(&[0.0; 4], &wheels);
        Self {
            position,
            yaw,
            velocity: [0.0, 0.0],
            yaw_rate: 0.0,
            steer: 0.0,
            gear: 0,
            engine: spec.idle,
            shifting: None,
            wheel_spin: [0.0; 4],
            damage: 0.0,
            fuel: spec.fuel,
            body,
            rides,
            relaxed: [Relaxed::default(); 4],
        }
    }

    /// Stands the body on `road` (the road's height under each wheel) and lets it settle on
    /// its suspension for `substeps` substeps of `dt`, the car held where it stands, as TORCS
    /// does before a race with the brakes on.
    pub fn settle(&mut self, spec: &CarSpec, road: &[f64; 4], substeps: usize, dt: f64) {
        let forces = BodyForces {
            wheels: std::array::from_fn(|k| spec.wheel_position(k)),
            tyres: [[0.0; 2]; 4],
            downforce: [0.0; 2],
            mass: spec.mass + self.fuel,
        };
        (self.body, self.rides) = spec.chassis.standing_on(road, &forces.wheels);
        for _ in 0..substeps {
            let loads = spec
                .chassis
                .loads(&self.body, &mut self.rides, &forces.wheels, road, dt);
            spec.chassis
                .move_body(&mut self.body, &self.rides, &loads, &forces, dt);
        }
    }

    /// The car moving: `velocity` (m/s, forward and to the left) and `yaw_rate` (rad/s), the
    /// front wheels turned to `steer` (rad), in `gear` with the clutch open for the given
    /// seconds more if it is changing, the engine at `engine` (rad/s), the wheels spinning at
    /// `wheel_spin` (rad/s), as they were in the last substep too.
    pub(crate) fn set_motion(
        &mut self,
        velocity: [f64; 2],
        yaw_rate: f64,
        steer: f64,
        (gear, shifting): (i32, Option<f32>),
        engine: f64,
        wheel_spin: [f64; 4],
    ) {
        self.velocity = velocity;
        self.yaw_rate = yaw_rate;
        self.steer = steer;
        self.gear = gear;
        self.engine = engine;
        self.shifting = shifting;
        self.wheel_spin = wheel_spin;
        for (relaxed, spin) in self.relaxed.iter_mut().zip(wheel_spin) {
            relaxed.spin = spin;
        }
    }

    /// Forward speed (m/s).
    pub fn speed(&self) -> f64 {
        self.velocity[0]
    }

    /// Advances only the engine by `dt` seconds, in neutral, as TORCS does on the grid before
    /// the start: the car is held, the engine revs with the throttle.
    pub fn rev(&mut self, spec: &CarSpec, accel: f64, dt: f64) {
        self.gear = 0;
        self.shifting = None;
        let torque = self.engine_torque(spec, accel, dt);
        self.engine += torque / spec.engine_inertia * dt;
    }

    /// The engine's torque this substep, the rev limiter holding its speed.
    fn engine_torque(&mut self, spec: &CarSpec, accel: f64, dt: f64) -> f64 {
        if self.fuel <= 0.0 {
            self.engine = 0.0;
            return 0.0;
        }
        if self.engine > spec.limiter {
            self.engine = spec.limiter;
            return 0.0;
        }
        let torque = spec.engine_torque(self.engine, accel);
        self.fuel = (self.fuel - torque.abs() * self.engine * spec.fuel_use * dt).max(0.0);
        torque
    }

    /// The gearbox: a change of gear opens the clutch for the shift time, during which the
    /// throttle is held to a tenth (TORCS's `SimGearboxUpdate`). TORCS holds it in the driver's
    /// command itself, so it stays held until the driver next answers, past the clutch's
    /// closing: so is `controls.accel` here. Returns the clutch's transfer (0 open, 1 closed).
    fn gearbox(&mut self, spec: &CarSpec, controls: &mut Controls, dt: f64) -> f64 {
        let mut transfer = 1.0 - controls.clutch;
        let top = spec.gears.len() as i32;
        let wanted = controls
            .gear
            .unwrap_or_else(|| spec.automatic_gear(self.velocity[0] * 3.6));
        // TORCS's `timeToRelease -= SimDeltaTime`, both `tdble`.
        let substep = dt as f32;
        match self.shifting {
            Some(left) if left - substep > 0.0 => {
                self.shifting = Some(left - substep);
                if transfer > 0.99 {
                    transfer = 0.0;
                    controls.accel = controls.accel.min(SHIFT_THROTTLE);
                }
            }
            Some(_) => self.shifting = None,
            None if wanted != self.gear && (-1..=top).contains(&wanted) => {
                self.gear = wanted;
                self.shifting = Some(if wanted != 0 { spec.shift_time as f32 } else { 0.0 });
            }
            None => {}
        }
        transfer
    }

    /// Advances the car by `dt` seconds under `controls` on `ground`, in TORCS's order:
    /// gearbox, engine torque, tyre forces, the drivetrain's spin, the body. The driver's
    /// `controls` last until it next answers; a gear change may hold their throttle down.
    pub fn substep(&mut self, spec: &CarSpec, controls: &mut Controls, ground: &Ground, dt: f64) {
        let transfer = self.gearbox(spec, controls, dt);
        let engine_torque = self.engine_torque(spec, controls.accel, dt);
        let [vx, vy] = self.velocity;
        let [a, b] = spec.axles;
        let wheelbase = a + b;
        let mass = spec.mass + self.fuel;

        // The ground effect of the ride heights the last substep left, as TORCS's aerodynamics
        // come before the wheels' rides; it falls away as the car slides sideways.
        let speed = vx.hypot(vy);
        let facing = if speed > 1.0 { (vx / speed).max(0.0) } else { 1.0 };
        let pressed = ground_effect(spec.chassis.ride_heights(&self.rides)) * facing;
        // Loads: each wheel's suspension over the road's ripple under it, carrying the body.
        let wheels: [[f64; 2]; 4] = std::array::from_fn(|k| spec.wheel_position(k));
        let loads = spec
            .chassis
            .loads(&self.body, &mut self.rides, &wheels, &ground.road, dt);
        // The steering follows the command at its speed; the wheel inside the bend turns by
        // the steering angle, the one outside less, on the circle round the same centre
        // (TORCS's `SimSteerUpdate`, whose track width is the right wheels' offset less the
        // left ones', a negative number: its `wheelbase - tan · track` is our `+`).
        let wanted = controls.steer * spec.steer_lock;
        let most = spec.steer_speed * dt;
        self.steer += (wanted - self.steer).clamp(-most, most);
        let delta = self.steer;
        let track = spec.tyres[0].half_track + spec.tyres[1].half_track;
        let outer = (wheelbase * delta.tan().abs()).atan2(wheelbase + delta.tan().abs() * track);
        let steers = if delta > 0.0 {
            [outer, delta]
        } else {
            [delta, -outer]
        };
        // Front right, front left, rear right, rear left, as TORCS numbers them.
        let mut force = [[0.0; 2]; 4];
        for (k, wheel_force) in force.iter_mut().enumerate() {
            let axle = k / 2;
            let tyre = &spec.tyres[axle];
            let [x, y] = wheels[k];
            let load = loads[k].tyre;
            let steer = if axle == 0 { steers[k] } else { 0.0 };
            let velocity = [vx - self.yaw_rate * y, vy + self.yaw_rate * x];
            let [ft, fn_] = tyre_force(
                tyre,
                self.wheel_spin[k],
                velocity,
                steer,
                load,
                ground.friction[k],
            );
            let relaxed = &mut self.relaxed[k];
            *wheel_force = [
                relax(ft, &mut relaxed.longitudinal),
                relax(fn_, &mut relaxed.lateral),
            ];
        }

        // The wheels' spin: the rear through the differential, against the tyres and the
        // brakes, setting the engine's speed when the clutch is closed; the front freely.
        let mut spin = self.wheel_spin;
        let rear = &spec.tyres[1];
        let (gear_inertia, efficiency) = spec.gear_feel(self.gear);
        let drive = Drive {
            torque: engine_torque * spec.ratio(self.gear) * (transfer * 3.0).min(1.0),
            inertia: gear_inertia / 2.0 + rear.inertia / efficiency,
            wheel_torque: [force[2][0] * rear.radius, force[3][0] * rear.radius],
            brake: controls.brake * rear.brake_torque,
        };
        let [right, left] = drive.spin(spec.differential, [spin[2], spin[3]], dt, |mean| {
            self.couple_engine(spec, mean, engine_torque, transfer, dt)
        });
        (spin[2], spin[3]) = (right, left);
        let front = &spec.tyres[0];
        for k in 0..2 {
            spin[k] -= dt * force[k][0] * front.radius / front.inertia;
            spin[k] += braked(spin[k], dt * controls.brake * front.brake_torque / front.inertia);
        }
        for (k, spin) in spin.iter().enumerate() {
            self.wheel_spin[k] = relax(*spin, &mut self.relaxed[k].spin);
        }

        // The body: the wheels' forces in the car's frame, drag, gravity, rolling resistance.
        let (mut fx, mut fy, mut torque) = (-spec.drag * vx * vx.abs(), 0.0, 0.0);
        let mut tyres = [[0.0; 2]; 4];
        for (k, [ft, fn_]) in force.iter().enumerate() {
            let (s, c) = if k < 2 { steers[k].sin_cos() } else { (0.0, 1.0) };
            let (wx, wy) = (ft * c - fn_ * s, ft * s + fn_ * c);
            tyres[k] = [wx, wy];
            let [x, y] = wheels[k];
            fx += wx;
            fy += wy;
            torque += -wx * y + wy * x;
        }
        // Gravity down the road under the wheels, in the car's frame, as TORCS takes the
        // road's slope and banking from the heights under the four wheels.
        let [fr, fl, rr, rl] = ground.road;
        let pull = [
            G * (rr + rl - fr - fl) / (2.0 * wheelbase),
            G * (fr + rr - fl - rl) / (2.0 * track),
        ];
        // Rolling resistance opposes the motion and never reverses it.
        let resisting: f64 = loads.iter().zip(ground.rolling).map(|(l, r)| l.tyre * r).sum();
        let slowing = (resisting / mass * dt).min(speed);
        let (rx, ry) = if speed > 1e-9 {
            (slowing * vx / speed, slowing * vy / speed)
        } else {
            (0.0, 0.0)
        };
        let mut new_vx = vx + (fx / mass + pull[0] + self.yaw_rate * vy) * dt - rx;
        // Brakes, the engine and the tyres stop the car; without drive they do not reverse it.
        if controls.accel == 0.0 && vx != 0.0 && new_vx.signum() != vx.signum() {
            new_vx = 0.0;
        }
        let new_vy = vy + (fy / mass + pull[1] - self.yaw_rate * vx) * dt - ry;
        self.yaw_rate = (self.yaw_rate + torque / spec.yaw_inertia * dt).clamp(-9.0, 9.0);
        // At walking pace the tyres do not slide: the car follows its steering. (Only when it
        // moves slowly every way: a car sliding sideways, spun round past a standstill along
        // its own axis, slides on, as TORCS's does.)
        let walking = vx.hypot(vy) < 1.0;
        if walking {
            self.yaw_rate = vx * delta.tan() / wheelbase;
        }
        let forces = BodyForces {
            wheels,
            tyres,
            downforce: std::array::from_fn(|axle| {
                (spec.wing_lift[axle] + spec.ground_lift[axle] * pressed) * vx * vx
            }),
            mass,
        };
        spec.chassis
            .move_body(&mut self.body, &self.rides, &loads, &forces, dt);
        // Rolling without sliding, the rear axle moves along the car and the centre of gravity,
        // ahead of it, sideways with the turn.
        let rolling = vx * delta.tan() * b / wheelbase;
        self.velocity = [new_vx, if walking { rolling } else { new_vy }];
        self.yaw += self.yaw_rate * dt;
        let (s, c) = self.yaw.sin_cos();
        let [vx, vy] = self.velocity;
        self.position[0] += (vx * c - vy * s) * dt;
        self.position[1] += (vx * s + vy * c) * dt;

        self.hit_barriers(spec, &ground.contacts);
    }

    /// The engine's speed from the driven wheels' mean spin `mean` when the clutch transfers
    /// (TORCS's `SimEngineUpdateRpm`): a blend of the wheels' speed through the gears and the
    /// engine's own, by the clutch's transfer to the fourth power. Returns the wheels' spin the
    /// rev limit allows, if it had to hold them.
    fn couple_engine(
        &mut self,
        spec: &CarSpec,
        mean: f64,
        torque: f64,
        transfer: f64,
        dt: f64,
    ) -> Option<f64> {
        let free = self.engine + torque / spec.engine_inertia * dt;
        if transfer <= 0.01 || self.gear == 0 {
            self.engine = free;
            return None;
        }
        let ratio = spec.ratio(self.gear);
        let t4 = transfer.powi(4);
        self.engine = mean * ratio * t4 + free * (1.0 - t4);
        if self.engine < spec.idle {
            self.engine = spec.idle;
        } else if self.engine > spec.revs_max {
            self.engine = spec.revs_max;
            return Some(spec.revs_max / ratio);
        }
        None
    }

    /// Each corner of the body beyond a barrier puts the car back out of it and meets it as
    /// TORCS's `SimCarCollideXYScene` does, at every substep of contact: of the corner's
    /// speed along the barrier's normal (the car's speed and its turning, taken once before
    /// any corner acts), the barrier's friction share is taken from the car's speed, the same
    /// impulse at the corner turns the car (TORCS's scale of a tenth, its yaw rate within
    /// ±6 rad/s), and a corner moving into the barrier is thrown back by its rebound. Damage
    /// follows the speed of the impact.
    fn hit_barriers(&mut self, spec: &CarSpec, contacts: &[Option<BarrierContact>; 4]) {
        if contacts.iter().all(Option::is_none) {
            return;
        }
        let (s, c) = self.yaw.sin_cos();
        let [vx, vy] = self.velocity;
        let mut world = [vx * c - vy * s, vx * s + vy * c];
        let corners = spec.corners.map(|[x, y]| [x * c - y * s, x * s + y * c]);
        let corner_velocity =
            corners.map(|[x, y]| [world[0] - self.yaw_rate * y, world[1] + self.yaw_rate * x]);
        for (k, contact) in contacts.iter().enumerate() {
            let Some(BarrierContact {
                normal: n,
                depth,
                barrier,
            }) = *contact
            else {
                continue;
            };
            self.position[0] += n[0] * depth;
            self.position[1] += n[1] * depth;
            let into = n[0] * corner_velocity[k][0] + n[1] * corner_velocity[k][1];
            let taken = into * barrier.friction;
            world[0] -= n[0] * taken;
            world[1] -= n[1] * taken;
            let lever = n[0] * corners[k][0] + n[1] * corners[k][1];
            self.yaw_rate = (self.yaw_rate - lever * taken / BARRIER_SPIN_SCALE)
                .clamp(-BARRIER_SPIN_MAX, BARRIER_SPIN_MAX);
            if into < 0.0 {
                self.damage += into * into * 10.0;
                let thrown = into * barrier.rebound;
                world[0] -= n[0] * thrown;
                world[1] -= n[1] * thrown;
            }
        }
        self.velocity = [world[0] * c + world[1] * s, -world[0] * s + world[1] * c];
    }
}

/// TORCS's factor on the body's lift coefficients for the four wheels' ride heights summed
/// (`SimAeroUpdate`): the lower the car, the more it is pressed down.
fn ground_effect(ride: f64) -> f64 {
    2.0 * (-3.0 * (1.5 * ride).powi(4)).exp()
}

/// A wheel's tyre force `[longitudinal, lateral]` in the wheel's frame (TORCS's
/// `SimWheelUpdateForce`): the magic formula on the combined slip of the wheel's spin against
/// the ground and its slip angle. `velocity` is the wheel's over the ground in the car's frame.
fn tyre_force(tyre: &Tyre, spin: f64, velocity: [f64; 2], steer: f64, load: f64, friction: f64) -> [f64; 2] {
    let [wx, wy] = velocity;
    let (sin, cos) = steer.sin_cos();
    let along = wx * cos + wy * sin;
    let rolling = spin * tyre.radius;
    let (sx, sy) = if wx.hypot(wy) < 1e-6 {
        (rolling, 0.0)
    } else {
        let angle = wy.atan2(wx) - steer;
        ((along - rolling) / along.abs().max(1e-6), angle.sin())
    };
    let slip = sx.hypot(sy);
    if slip <= 1e-6 {
        return [0.0, 0.0];
    }
    let force = tyre.force(slip, load, friction);
    [-force * sx / slip, -force * sy / slip]
}

/// What drives the rear wheels in a substep.
struct Drive {
    /// Torque into the differential (N·m).
    torque: f64,
    /// Each wheel's inertia with what it feels of the gearbox.
    inertia: f64,
    /// The tyres' torque against each wheel.
    wheel_torque: [f64; 2],
    /// Each wheel's brake torque.
    brake: f64,
}

impl Drive {
    /// The rear wheels' spin after a substep through `differential` (TORCS's
    /// `SimDifferentialUpdate`); `engine` couples the engine to the wheels' mean spin and
    /// returns the spin the rev limit allows, if it holds them.
    fn spin(
        &self,
        differential: Differential,
        spin: [f64; 2],
        dt: f64,
        engine: impl FnOnce(f64) -> Option<f64>,
    ) -> [f64; 2] {
        let [in0, in1] = self.wheel_torque;
        let split = match differential {
            Differential::Spool => None,
            Differential::LimitedSlip {
                lock, lock_braking, ..
            } if self.torque > lock || self.torque < -lock_braking => None,
            _ => Some(()),
        };
        if split.is_none() {
            let inertia = 2.0 * self.inertia;
            let mut both = spin[0] + dt * (self.torque - in0 - in1) / inertia;
            both += braked(both, dt * 2.0 * self.brake / inertia);
            if let Some(held) = engine(both) {
                both = held;
            }
            return [both, both];
        }
        let [mut s0, mut s1] = spin;
        let common = s0.abs() + s1.abs();
        let spider = in1 - in0;
        let (d0, d1) = if common == 0.0 {
            (self.torque / 2.0, self.torque / 2.0)
        } else {
            let mut bias = 0.0;
            let mut sign = 1.0;
            if let Differential::LimitedSlip {
                max_slip,
                lock,
                lock_braking,
            } = differential
            {
                let locking = if self.torque >= 0.0 { lock } else { -lock_braking };
                sign = if self.torque >= 0.0 { 1.0 } else { -1.0 };
                let ratio = (s0 - s1).abs() / common;
                let allowed = max_slip - self.torque * max_slip / locking;
                if ratio > allowed {
                    let delta = (ratio - allowed) * common / 2.0;
                    if s0 > s1 {
                        (s0, s1, bias) = (s0 - delta, s1 + delta, -(ratio - allowed));
                    } else {
                        (s0, s1, bias) = (s0 + delta, s1 - delta, ratio - allowed);
                    }
                }
            }
            (
                (self.torque * (1.0 + bias * sign) + spider) / 2.0,
                (self.torque * (1.0 - bias * sign) - spider) / 2.0,
            )
        };
        s0 += dt * (d0 - in0) / self.inertia;
        s1 += dt * (d1 - in1) / self.inertia;
        s0 += braked(s0, dt * self.brake / self.inertia);
        s1 += braked(s1, dt * self.brake / self.inertia);
        let mean = (s0 + s1) / 2.0;
        if let Some(held) = engine(mean) {
            if mean != 0.0 {
                (s0, s1) = (s0 * held / mean, s1 * held / mean);
            }
        }
        [s0, s1]
    }
}

/// The change a brake of `step` (rad/s this substep) makes to a wheel spinning at `spin`:
/// against the spin, and never past a standstill.
fn braked(spin: f64, step: f64) -> f64 {
    let change = -spin.signum() * step;
    if spin == 0.0 || change.abs() > spin.abs() {
        -spin
    } else {
        change
    }
}
