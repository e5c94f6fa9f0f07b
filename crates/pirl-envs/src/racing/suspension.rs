//! TORCS's suspension and the body's heave, roll and pitch: `simuv2`'s `susp.cpp`, the anti-roll
//! bars of `axle.cpp`, the vertical half of `wheel.cpp` and of `car.cpp`, in their order.
//!
//! This is where the road's ripple reaches the tyres. TORCS adds to each surface's height a ripple
//! of its `roughness` (`Ripple` in `track`), 5 mm at a 1 m wavelength on CG Speedway's asphalt;
//! at speed the dampers turn that into loads that change by kilonewtons from one substep to the
//! next, and a wheel the road falls away from faster than its spring can push it down leaves the
//! road (TORCS 1.3.7 still gives it grip: the flag its ride sets for that is cleared before the
//! tyre reads it). The tyres' grip follows their loads, the driven wheels'
//! spin follows their grip, and the engine's speed follows the wheels: on a rough surface the
//! engine speed a driver reads jumps from step to step, as it does in TORCS.
//!
//! Heights are the track's, as TORCS's are: the body moves up and down in the world, and the
//! road's height under each wheel (its profile, a kerb, the ripple) rises and falls under it as
//! the car drives on, so a dip presses the car onto its springs and a crest lifts it off them.

use super::params::Section;

/// One direction of a damper: TORCS's slow and fast rates, either side of a threshold speed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Damper {
    /// Rate below the threshold (N per m/s).
    pub slow: f64,
    /// Rate above it (N per m/s).
    pub fast: f64,
    /// The speed where the fast rate takes over (m/s).
    pub threshold: f64,
}

impl Damper {
    /// The damper's force at `speed` (its size; the caller gives the sign), with TORCS's cap on
    /// the speed of 10 m/s.
    fn force(&self, speed: f64) -> f64 {
        let speed = speed.abs().min(10.0);
        if speed < self.threshold {
            self.slow * speed
        } else {
            self.fast * speed + (self.slow - self.fast) * self.threshold
        }
    }
}

/// One wheel's suspension, as TORCS's `tSuspension` with its wheel.
#[derive(Clone, Debug, PartialEq)]
pub struct Suspension {
    /// Spring rate at the damper (N/m).
    pub rate: f64,
    /// The longest the damper extends (TORCS's `suspension course`, m).
    pub course: f64,
    /// The damper's travel per unit of the wheel's (TORCS's `bellcrank`).
    pub bellcrank: f64,
    /// The wheel's shortest travel, where the packers stop it (m).
    pub packers: f64,
    /// The damper when compressing.
    pub bump: Damper,
    /// The damper when extending.
    pub rebound: Damper,
    /// The wheel's travel at the static load (the setup's ride height, m).
    pub ride_height: f64,
    /// The wheel's share of the car's weight without fuel, which the spring carries at the ride
    /// height (N).
    pub static_load: f64,
    /// The wheel's mass (kg).
    pub wheel_mass: f64,
}

impl Suspension {
    /// The suspension of the wheel in `wheel` (such as `Front Right Wheel`) hung from `spring`
    /// (such as `Front Right Suspension`), carrying `static_load`, with TORCS's defaults.
    pub fn from_params(top: &Section, wheel: &str, spring: &str, static_load: f64) -> Self {
        let or = |path: &str, name: &str, default: f64| {
            top.at(path).and_then(|s| s.number(name)).unwrap_or(default)
        };
        let damper = |slow: &str, fast: &str, threshold: &str| {
            let slow = or(spring, slow, 0.0);
            Damper {
                slow,
                fast: or(spring, fast, slow),
                threshold: or(spring, threshold, 0.5),
            }
        };
        Self {
            rate: or(spring, "spring", 175_000.0),
            course: or(spring, "suspension course", 0.5),
            bellcrank: or(spring, "bellcrank", 1.0),
            packers: or(spring, "packers", 0.0),
            bump: damper("slow bump", "fast bump", "fast bump threshold"),
            rebound: damper("slow rebound", "fast rebound", "fast rebound threshold"),
            ride_height: or(wheel, "ride height", 0.2),
            static_load,
            wheel_mass: or(wheel, "mass", 20.0),
        }
    }

    /// The force the suspension pushes the wheel down and the body up with, at the damper's
    /// extension `x` compressing at speed `v` (TORCS's `SimSuspUpdate`): the spring, which only
    /// pushes, and the damper, which can at most cancel it; both through the bellcrank.
    fn force(&self, x: f64, v: f64) -> f64 {
        let spring = (self.static_load / self.bellcrank
            - self.rate * (x - self.bellcrank * self.ride_height))
            .max(0.0);
        let damper = if v < 0.0 {
            -self.rebound.force(v)
        } else {
            self.bump.force(v)
        };
        (spring + damper).max(0.0) * self.bellcrank
    }
}

/// Where a wheel's travel has stopped, if it has (TORCS's `SIM_SUSP_COMP` and `SIM_SUSP_EXT`).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
enum Stop {
    /// Within its travel.
    #[default]
    Free,
    /// On its packers: the body meets the road through them.
    Packers,
    /// At full extension.
    Extended,
}

/// One wheel's vertical state.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct WheelRide {
    /// The damper's extension (the wheel's travel times the bellcrank, m).
    x: f64,
    /// The damper's speed of compression (m/s).
    v: f64,
    /// The wheel's speed up towards the body (TORCS's `rel_vel`, m/s).
    rel_vel: f64,
    /// Height of the wheel's mount above the road (TORCS's `rideHeight`, m).
    ride_height: f64,
    /// Where its travel has stopped.
    stop: Stop,
}

/// What a wheel's suspension does this substep.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct WheelLoad {
    /// The force on the body (N, up).
    pub body: f64,
    /// The load on the tyre (N): the force on the body where it pushes up, which TORCS 1.3.7
    /// applies even to a wheel its ride finds off the road (the flag it sets for that is cleared
    /// before the tyre reads it).
    pub tyre: f64,
}

impl WheelRide {
    /// The wheel at its ride height, carrying its static load.
    pub fn at_rest(suspension: &Suspension) -> Self {
        Self {
            x: suspension.ride_height * suspension.bellcrank,
            ride_height: suspension.ride_height,
            ..Self::default()
        }
    }

    /// The wheel's travel from its mount at height `mount` over the road at height `road`
    /// (TORCS's `SimWheelUpdateRide` and `SimSuspCheckIn`): it follows its own speed, the road
    /// stopping it from below and the packers from above.
    fn ride(&mut self, suspension: &Suspension, mount: f64, road: f64, dt: f64) {
        let mut travel = self.x / suspension.bellcrank - self.rel_vel * dt;
        let reach = mount - road;
        self.ride_height = reach;
        if reach < travel {
            travel = reach;
            self.rel_vel = 0.0;
        } else if travel < suspension.packers {
            travel = suspension.packers;
            self.rel_vel = 0.0;
        }
        let before = self.x;
        self.stop = Stop::Free;
        if travel < suspension.packers {
            travel = suspension.packers;
            self.stop = Stop::Packers;
        }
        self.x = travel * suspension.bellcrank;
        if self.x > suspension.course {
            self.x = suspension.course;
            self.stop = Stop::Extended;
        }
        self.v = (before - self.x) / dt;
    }

    /// The wheel's force on the body and its tyre's load, with the anti-roll bar's force
    /// `bar` (TORCS's vertical part of `SimWheelUpdateForce`); the wheel's own speed follows.
    fn load(&mut self, suspension: &Suspension, bar: f64, dt: f64) -> WheelLoad {
        let mass = suspension.wheel_mass;
        let body = if self.stop == Stop::Extended && self.rel_vel <= 0.0 {
            let force = self.rel_vel / dt * mass;
            self.rel_vel = 0.0;
            force
        } else {
            let force = bar + suspension.force(self.x, self.v);
            self.rel_vel -= dt * force / mass;
            force
        };
        WheelLoad {
            body,
            tyre: body.max(0.0),
        }
    }
}

/// The body's vertical motion in the track's frame, as TORCS moves it: its height, roll and
/// pitch, over a road whose heights (`Chassis::loads`) rise and fall under it.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Body {
    /// Height of the centre of gravity (m, the track's heights' frame).
    pub height: f64,
    /// Its speed up (m/s).
    pub heave: f64,
    /// Roll (rad, positive when the left side is up).
    pub roll: f64,
    /// Roll rate (rad/s).
    pub roll_rate: f64,
    /// Pitch (rad, positive nose down).
    pub pitch: f64,
    /// Pitch rate (rad/s).
    pub pitch_rate: f64,
}

/// The share of the body's speed into the road that the road throws back when the body meets
/// it on its packers: TORCS's default `rebound`, which no road surface of the shipped tracks
/// sets.
const ROAD_REBOUND: f64 = 0.5;

/// TORCS's limit on roll and pitch (60°).
const MOST_TILT: f64 = 1.04;

/// The car's vertical parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct Chassis {
    /// Front and rear wheels' suspension (the right's; the left is its mirror).
    pub suspension: [Suspension; 2],
    /// Front and rear anti-roll bars' rates (N/m).
    pub anti_roll: [f64; 2],
    /// Front and rear roll-centre heights (m): TORCS's lever for the tyres' lateral forces in
    /// roll.
    pub roll_centre: [f64; 2],
    /// Height of the centre of gravity over the wheels' mounts (TORCS's `GC height`, m).
    pub cg_height: f64,
    /// Roll and pitch inertia (kg·m²), TORCS's box of the body's size and mass.
    pub inertia: [f64; 2],
}

/// What pushes the body this substep, beyond its weight.
pub struct BodyForces {
    /// Each wheel's position from the centre of gravity, forward and to the left (m).
    pub wheels: [[f64; 2]; 4],
    /// Each tyre's force in the car's frame, forward and to the left (N).
    pub tyres: [[f64; 2]; 4],
    /// Downforce on the front and rear axle (N).
    pub downforce: [f64; 2],
    /// The car's mass with its fuel (kg).
    pub mass: f64,
}

impl Chassis {
    /// The body standing at its ride height over the plane through `road` (the road's height
    /// under each wheel, the wheels at `wheels` from the centre of gravity, forward and to the
    /// left), pitched and rolled with it, the wheels carrying their static loads.
    pub fn standing_on(&self, road: &[f64; 4], wheels: &[[f64; 2]; 4]) -> (Body, [WheelRide; 4]) {
        let [fr, fl, rr, rl] = *road;
        let [[x_fr, y_fr], [x_fl, y_fl], [x_rr, y_rr], [x_rl, y_rl]] = *wheels;
        // Positive pitch is nose down, positive roll the left side up.
        let sin_pitch = (rr + rl - fr - fl) / (x_fr + x_fl - x_rr - x_rl);
        let sin_roll = (fl + rl - fr - rr) / (y_fl + y_rl - y_fr - y_rr);
        let under = (0..4)
            .map(|k| road[k] + wheels[k][0] * sin_pitch - wheels[k][1] * sin_roll)
            .sum::<f64>()
            / 4.0;
        let body = Body {
            height: under + self.cg_height + self.suspension[0].ride_height,
            pitch: sin_pitch.asin(),
            roll: sin_roll.asin(),
            ..Body::default()
        };
        let rides = std::array::from_fn(|k| WheelRide::at_rest(&self.suspension[k / 2]));
        (body, rides)
    }

    /// The wheels' loads this substep: each wheel's travel over `road` (its height under each
    /// wheel), then the anti-roll bars, then the springs and dampers.
    pub fn loads(
        &self,
        body: &Body,
        rides: &mut [WheelRide; 4],
        wheels: &[[f64; 2]; 4],
        road: &[f64; 4],
        dt: f64,
    ) -> [WheelLoad; 4] {
        let (sin_pitch, sin_roll) = (body.pitch.sin(), body.roll.sin());
        for k in 0..4 {
            let [x, y] = wheels[k];
            let mount = body.height - self.cg_height - x * sin_pitch + y * sin_roll;
            rides[k].ride(&self.suspension[k / 2], mount, road[k], dt);
        }
        let bars: [f64; 2] =
            std::array::from_fn(|axle| self.anti_roll[axle] * (rides[2 * axle + 1].x - rides[2 * axle].x));
        std::array::from_fn(|k| {
            let bar = if k % 2 == 0 { bars[k / 2] } else { -bars[k / 2] };
            rides[k].load(&self.suspension[k / 2], bar, dt)
        })
    }

    /// The four wheels' ride heights summed (m): how high the car stands over the road, which
    /// its ground effect depends on.
    pub fn ride_heights(&self, rides: &[WheelRide; 4]) -> f64 {
        rides.iter().map(|r| r.ride_height).sum()
    }

    /// Moves the body by what its wheels and the air push it with (TORCS's `SimCarUpdateForces`
    /// and `SimCarUpdateSpeed` for heave, roll and pitch), then lifts it off any wheel on its
    /// packers (`SimCarCollideZ`).
    pub fn move_body(
        &self,
        body: &mut Body,
        rides: &[WheelRide; 4],
        loads: &[WheelLoad; 4],
        forces: &BodyForces,
        dt: f64,
    ) {
        let mut up = -forces.mass * super::car::G - forces.downforce[0] - forces.downforce[1];
        let (mut roll, mut pitch) = (0.0, 0.0);
        for k in 0..4 {
            let [x, y] = forces.wheels[k];
            let [fx, fy] = forces.tyres[k];
            let fz = loads[k].body;
            up += fz;
            roll += fz * y + fy * self.roll_centre[k / 2];
            pitch -= fz * x + fx * (self.cg_height + rides[k].ride_height);
        }
        for (axle, down) in forces.downforce.iter().enumerate() {
            pitch += down * forces.wheels[2 * axle][0];
        }
        body.heave += up / forces.mass * dt;
        body.roll_rate += roll / self.inertia[0] * dt;
        body.pitch_rate += pitch / self.inertia[1] * dt;
        body.height += body.heave * dt;
        body.roll = (body.roll + body.roll_rate * dt).clamp(-MOST_TILT, MOST_TILT);
        body.pitch = (body.pitch + body.pitch_rate * dt).clamp(-MOST_TILT, MOST_TILT);
        for (k, ride) in rides.iter().enumerate() {
            if ride.stop == Stop::Packers {
                body.height += self.suspension[k / 2].packers - ride.ride_height;
                let into = body.heave * ROAD_REBOUND;
                if into < 0.0 {
                    body.heave -= into;
                }
            }
        }
    }
}
