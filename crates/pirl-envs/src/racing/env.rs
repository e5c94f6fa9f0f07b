//! `Racing-v0`: one car racing alone on a TORCS track, observed through the SCR sensors.
//!
//! The race starts as TORCS starts one: a countdown, in which the car is held on the grid (on
//! the centre line 5 m behind the start line, along the track's tangent) and only its engine
//! turns, revving with the throttle in neutral; then the green light. Control runs at 50 Hz on
//! TORCS's clock, physics in its substeps of 2 ms: TORCS calls a driver once at least 20 ms have
//! passed, a floating-point sum of 2 ms steps that sometimes falls short, so some control steps
//! last 22 ms, at the same steps in every race. An episode ends (terminated) when the car has
//! been off the track, or facing backwards, for too long, or has stopped making progress, or (as
//! TORCS takes a car out of the race) when a lap lasts longer than 84.5 s plus a tenth of a
//! second per metre of track; it is truncated when the car finishes its laps (or at the time
//! limit). Readings of chosen sensors can fail: with probability `p` each returns a null
//! reading at a step (0, or the last reading that got through: [`super::faults`]), as for the
//! paper's Table 3.

use super::car::{BarrierContact, CarSpec, CarState, Controls, Ground};
use super::faults::{Faults, SensorFaults};
use super::sensors::{
    bounds, channel_names, sensor, Readings, Units, DEFAULT_TRACK_ANGLES, PAPER_SENSORS, RANGE,
};
use super::track::{Location, SurfaceAt, Track};
use pirl_core::{Action, ActionSpace, BoxSpace, Env, EnvError, SplitMix64, Step};
use std::f64::consts::PI;
use std::sync::Arc;
use thiserror::Error;

/// Control steps per simulated second.
pub const CONTROL_HZ: f64 = 50.0;
/// TORCS's simulation step (s).
const SUBSTEP: f64 = 0.002;
/// TORCS's shortest time between two calls of a driver (s).
const CONTROL_PERIOD: f64 = 0.02;
/// The messages an SCR client answers on the grid before the green light, in TORCS.
pub const COUNTDOWN: usize = 49;
/// How far the grid is behind the start line (m): SCR's `distRaced`, which counts from the
/// grid as TORCS's does, reads this at the line.
pub const GRID_BEHIND_LINE: f64 = 5.0;
/// The substeps TORCS runs before the race with the brakes on, in which the car settles on its
/// suspension (one, then a second's worth).
const SETTLING_SUBSTEPS: usize = 501;

/// Why a racing environment could not be built.
#[derive(Debug, Error, PartialEq, Eq)]
pub enum RacingError {
    /// A sensor name that SCR does not have.
    #[error("unknown sensor `{0}`; the SCR sensors are {1}")]
    UnknownSensor(String, String),
    /// A fault probability outside [0, 1].
    #[error("a sensor fault probability must be in [0, 1], not {0}")]
    FaultProbability(String),
    /// A snapshot to restart from that no car can be in.
    #[error("cannot restart from this snapshot: {0}")]
    Snapshot(String),
    /// A grip factor that is not a positive number.
    #[error("the tyres' grip factor must be a positive number, not {0}")]
    Grip(String),
}

/// A car's motion at one moment in SCR's terms, as a recording of TORCS holds it: enough to
/// put our car in the recorded car's place ([`Racing::restart_at`]) and drive on from there.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Snapshot {
    /// Distance from the start line along the track (m), SCR's `distFromStart`.
    pub from_start: f64,
    /// Offset from the centre line, SCR's `trackPos`: 1 at the left edge, -1 at the right.
    pub track_pos: f64,
    /// The track's direction less the car's (rad), SCR's `angle`.
    pub angle: f64,
    /// Forward and leftward speed (km/h), SCR's `speedX` and `speedY`.
    pub speed: [f64; 2],
    /// Yaw rate (rad/s, anticlockwise).
    pub yaw_rate: f64,
    /// The steering command (-1 to 1) the front wheels are turned by.
    pub steer: f64,
    /// The engaged gear (-1 reverse, 0 neutral).
    pub gear: i32,
    /// Engine speed, SCR's `rpm` (ten times rad/s).
    pub rpm: f64,
    /// Wheel spin (rad/s), SCR's `wheelSpinVel`: front right, front left, rear right, rear
    /// left.
    pub wheel_spin: [f64; 4],
    /// Seconds since the green light on TORCS's clock, which decides which control steps
    /// from here last 22 ms.
    pub time: f64,
    /// Seconds since the gear last changed, if that was recently: a change holds the clutch
    /// open for the car's shift time.
    pub gear_changed: Option<f64>,
}

/// How rewards are computed.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Reward {
    /// `speedX cos(angle) - |speedX sin(angle)| - speedX |trackPos|` (km/h), the formula used
    /// with gym_torcs, the default the paper's racing experiment describes.
    #[default]
    Progress,
    /// gym_torcs's own first form: `speedX cos(angle)`, speed along the track only.
    AlongTrack,
    /// Metres gained along the track in the step.
    Distance,
}

impl Reward {
    /// The reward of a step that ended at `r` and gained `gained` metres along the track.
    pub fn value(self, r: &Readings, gained: f64) -> f64 {
        let speed = r.speed[0];
        match self {
            Reward::Progress => {
                speed * r.angle.cos() - (speed * r.angle.sin()).abs() - speed * r.track_pos.abs()
            }
            Reward::AlongTrack => speed * r.angle.cos(),
            Reward::Distance => gained,
        }
    }
}

/// `Racing-v0`'s options.
#[derive(Clone, Debug, PartialEq)]
pub struct RacingOptions {
    /// Laps to race.
    pub laps: usize,
    /// The SCR sensors making up the observation, in order.
    pub sensors: Vec<String>,
    /// Whether each episode starts at rest at a random place along the track (seeded), rather
    /// than on the grid: for training, so that every bend is met early on.
    pub random_start: bool,
    /// Whether the brake is an action (`[steer, accel, brake]`) or not (`[steer, accel]`, the
    /// paper's programs' outputs).
    pub brake: bool,
    /// The range finders' angles, degrees from the car's axis, negative to the left.
    pub track_angles: [f64; 19],
    /// How observations are scaled.
    pub units: Units,
    /// The reward.
    pub reward: Reward,
    /// Sensors whose readings fail, how often, and what a failed reading reads.
    pub faults: Faults,
    /// Terminate after this many steps in a row with the car off the track.
    pub off_track_steps: usize,
    /// Terminate after this many steps in a row facing backwards.
    pub backwards_steps: usize,
    /// Terminate when, after the first 100 steps, the car is slower than this (km/h) for this
    /// many steps in a row.
    pub stalled: (f64, usize),
    /// The control steps of the countdown before the green light, for a race from the grid
    /// (TORCS's: [`COUNTDOWN`]); the last of them reaches past the green light.
    pub countdown: usize,
    /// The tyres' grip, a factor on the car's friction coefficients (1: the car as it is): a
    /// driver that still finishes with a little more and a little less grip keeps a margin,
    /// where one that finishes only on the car as it is drives on the edge of what this
    /// simulator gets right.
    pub grip: f64,
}

impl Default for RacingOptions {
    fn default() -> Self {
        Self {
            laps: 3,
            sensors: PAPER_SENSORS.iter().map(|s| s.to_string()).collect(),
            brake: true,
            random_start: false,
            track_angles: DEFAULT_TRACK_ANGLES,
            units: Units::GymTorcs,
            reward: Reward::Progress,
            faults: Faults::default(),
            off_track_steps: 100,
            backwards_steps: 100,
            stalled: (5.0, 250),
            countdown: COUNTDOWN,
            grip: 1.0,
        }
    }
}

/// What a race has done so far.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RaceRecord {
    /// Completed laps' times (seconds).
    pub laps: Vec<f64>,
    /// Metres raced from the start line (from the start, off the grid), never below 0.
    pub distance: f64,
    /// Whether the episode ended before the race did, and where (metres from the start line).
    pub crashed_at: Option<f64>,
    /// Steps taken since the green light.
    pub steps: usize,
}

/// The racing environment.
#[derive(Clone, Debug)]
pub struct Racing {
    track: Arc<Track>,
    car: Arc<CarSpec>,
    options: RacingOptions,
    faults: SensorFaults,
    observation_space: BoxSpace,
    action_space: ActionSpace,
    state: CarState,
    /// Where the car is on the track, kept up to date after every substep.
    location: Location,
    readings: Readings,
    record: RaceRecord,
    lap_start: f64,
    /// TORCS's clock since the green light (s), a sum of 2 ms steps, and when the driver was
    /// last called on it.
    clock: f64,
    last_call: f64,
    /// Countdown steps still to come.
    countdown_left: usize,
    /// When the focus range finders last answered (s of race time).
    focused_at: f64,
    /// The controls of the last step.
    controls: Controls,
    counters: [usize; 3],
    /// Metres from where the car started to the start line (the grid's [`GRID_BEHIND_LINE`];
    /// 0 from anywhere else, where a lap is a lap's length from the start).
    behind_line: f64,
    rng: SplitMix64,
    running: bool,
}

impl Racing {
    /// A race of `car` on `track`.
    pub fn new(track: Arc<Track>, car: Arc<CarSpec>, options: RacingOptions) -> Result<Self, RacingError> {
        let known = || {
            super::sensors::SCR_SENSORS
                .iter()
                .map(|(n, _)| *n)
                .collect::<Vec<_>>()
                .join(", ")
        };
        let mut names = Vec::new();
        for name in &options.sensors {
            let (canonical, _) =
                sensor(name).ok_or_else(|| RacingError::UnknownSensor(name.clone(), known()))?;
            names.push(canonical);
        }
        for name in &options.faults.sensors {
            sensor(name).ok_or_else(|| RacingError::UnknownSensor(name.clone(), known()))?;
        }
        if !(0.0..=1.0).contains(&options.faults.p) {
            return Err(RacingError::FaultProbability(options.faults.p.to_string()));
        }
        if !(options.grip.is_finite() && options.grip > 0.0) {
            return Err(RacingError::Grip(options.grip.to_string()));
        }
        let car = if options.grip == 1.0 {
            car
        } else {
            Arc::new(car.with_grip(options.grip))
        };
        let faults = SensorFaults::new(&options.faults, &names);
        let channels = channel_names(&names);
        let (mut low, mut high) = (Vec::new(), Vec::new());
        for name in &names {
            let (_, count) = sensor(name).expect("checked above");
            let (lo, hi) = bounds(name, options.units);
            low.extend(std::iter::repeat_n(lo, count));
            high.extend(std::iter::repeat_n(hi, count));
        }
        let observation_space =
            BoxSpace::new(channels, low, high).expect("SCR channel names are distinct identifiers");
        let actions = if options.brake { 3 } else { 2 };
        let action_space = ActionSpace::Continuous(
            BoxSpace::new(
                ["steer", "accel", "brake"][..actions].to_vec(),
                vec![-1.0, 0.0, 0.0][..actions].to_vec(),
                vec![1.0; actions],
            )
            .expect("distinct action names"),
        );
        let state = CarState::at_rest(&car, [0.0, 0.0], 0.0);
        let location = track.locate(state.position, 0);
        Ok(Self {
            track,
            car,
            options,
            faults,
            observation_space,
            action_space,
            state,
            location,
            readings: Readings::default(),
            record: RaceRecord::default(),
            lap_start: 0.0,
            clock: 0.0,
            last_call: 0.0,
            countdown_left: 0,
            focused_at: f64::NEG_INFINITY,
            controls: Controls::default(),
            counters: [0; 3],
            behind_line: 0.0,
            rng: SplitMix64::new(0),
            running: false,
        })
    }

    /// Starts a race with the car at `snapshot`, moving, past the countdown: as a random start
    /// does, the race's distance and time count from there. The body settles on its
    /// suspension where it stands first, as on the grid. An error for a snapshot that is not
    /// finite, beyond what a car does (1,000 km/h, 2,000 rad/s of wheel spin, 100 rad/s of
    /// yaw, 100,000 rpm), or in a gear the car does not have; the race is left as it was then.
    pub fn restart_at(&mut self, snapshot: &Snapshot, observation: &mut [f64]) -> Result<(), RacingError> {
        let numbers = [
            snapshot.from_start,
            snapshot.track_pos,
            snapshot.angle,
            snapshot.speed[0],
            snapshot.speed[1],
            snapshot.yaw_rate,
            snapshot.steer,
            snapshot.rpm,
            snapshot.time,
            snapshot.gear_changed.unwrap_or(0.0),
        ];
        if numbers.iter().chain(&snapshot.wheel_spin).any(|v| !v.is_finite()) {
            return Err(RacingError::Snapshot(format!(
                "a value is not finite: {snapshot:?}"
            )));
        }
        let beyond = snapshot.speed.iter().any(|v| v.abs() > 1000.0)
            || snapshot.wheel_spin.iter().any(|w| w.abs() > 2000.0)
            || snapshot.yaw_rate.abs() > 100.0
            || !(0.0..=100_000.0).contains(&snapshot.rpm);
        if beyond {
            return Err(RacingError::Snapshot(format!(
                "a value is beyond what a car does: {snapshot:?}"
            )));
        }
        // A day of racing: the clock below is counted out from the green light.
        if !(0.0..=86_400.0).contains(&snapshot.time) {
            return Err(RacingError::Snapshot(format!(
                "the time {} s is not within a day after the green light",
                snapshot.time
            )));
        }
        if !(-1..=self.car.gears.len() as i32).contains(&snapshot.gear) {
            return Err(RacingError::Snapshot(format!(
                "gear {} (the car has reverse and {} forward gears)",
                snapshot.gear,
                self.car.gears.len()
            )));
        }
        self.running = false;
        let (i, along) = self
            .track
            .segment_at(snapshot.from_start.rem_euclid(self.track.length));
        let position = self
            .track
            .point(i, along, snapshot.track_pos * self.track.width / 2.0);
        let yaw = self.track.heading_at(i, along) - snapshot.angle;
        self.state = CarState::at_rest(&self.car, position, yaw);
        self.location = self.track.locate(position, i);
        self.state
            .settle(&self.car, &self.ground().road, SETTLING_SUBSTEPS, SUBSTEP);
        // What is left of the shift time, counted down substep by substep as TORCS counts it
        // (in single precision: see `CarState::shifting`).
        let shifting = snapshot
            .gear_changed
            .filter(|since| *since < self.car.shift_time)
            .and_then(|since| {
                let substeps = (since.max(0.0) / SUBSTEP).round() as usize;
                let left = (0..substeps).fold(self.car.shift_time as f32, |left, _| left - SUBSTEP as f32);
                (left > 0.0).then_some(left)
            });
        self.state.set_motion(
            [snapshot.speed[0] / 3.6, snapshot.speed[1] / 3.6],
            snapshot.yaw_rate,
            snapshot.steer.clamp(-1.0, 1.0) * self.car.steer_lock,
            (snapshot.gear, shifting),
            snapshot.rpm / 10.0,
            snapshot.wheel_spin,
        );
        self.ride_along();
        self.record = RaceRecord::default();
        // TORCS's clock, 2 ms at a time from the green light, calling the driver as it does.
        self.clock = 0.0;
        self.last_call = 0.0;
        while self.time() < snapshot.time - SUBSTEP / 2.0 {
            self.clock += SUBSTEP;
            while self.clock - self.last_call < CONTROL_PERIOD {
                self.clock += SUBSTEP;
            }
            self.last_call = self.clock;
        }
        self.countdown_left = 0;
        self.lap_start = self.time();
        self.counters = [0; 3];
        self.readings = Readings::default();
        self.faults.reset();
        self.focused_at = f64::NEG_INFINITY;
        self.controls = Controls {
            gear: Some(snapshot.gear),
            steer: snapshot.steer,
            ..Controls::default()
        };
        self.sense(None);
        self.behind_line = 0.0;
        self.readings.dist_raced = 0.0;
        self.readings.cur_lap_time = 0.0;
        self.running = true;
        self.observe(observation);
        Ok(())
    }

    /// Points the 19 range finders at `angles` (degrees from the car's axis, positive to the
    /// right), from the next reading on, as an SCR client's handshake does.
    pub fn set_track_angles(&mut self, angles: [f64; 19]) {
        self.options.track_angles = angles;
    }

    /// The controls of the last step, as the car took them (the automatic gear resolved).
    pub fn controls(&self) -> &Controls {
        &self.controls
    }

    /// The track.
    pub fn track(&self) -> &Track {
        &self.track
    }

    /// The race's options.
    pub fn options(&self) -> &RacingOptions {
        &self.options
    }

    /// The race's sensor faults, fresh, for observations laid out as this race's are but read
    /// elsewhere (from a real TORCS): drawn from `SplitMix64::new(seed)` they fail the readings
    /// this race, from the grid, fails from `seed`, step for step.
    pub fn sensor_faults(&self) -> SensorFaults {
        let mut faults = self.faults.clone();
        faults.reset();
        faults
    }

    /// The car's parameters.
    pub fn car_spec(&self) -> &CarSpec {
        &self.car
    }

    /// The car's state.
    pub fn car(&self) -> &CarState {
        &self.state
    }

    /// Every SCR reading at the current step.
    pub fn readings(&self) -> &Readings {
        &self.readings
    }

    /// The race so far.
    pub fn record(&self) -> &RaceRecord {
        &self.record
    }

    /// The control steps of an episode before the one in which the green light comes: the
    /// countdown's, for a race from the grid. A step limit of so many race steps needs these
    /// added.
    pub fn countdown_steps(&self) -> usize {
        self.countdown().saturating_sub(1)
    }

    /// The race time of the readings (s from the green light): taken at the substep before the
    /// driver is called.
    fn time(&self) -> f64 {
        self.clock - SUBSTEP
    }

    /// The countdown's steps in an episode: none from a random place.
    fn countdown(&self) -> usize {
        if self.options.random_start {
            0
        } else {
            self.options.countdown
        }
    }

    /// Advances one control step with full controls (gear and clutch included), as the SCR
    /// protocol drives the car.
    pub fn step_controls(&mut self, controls: &Controls, observation: &mut [f64]) -> Result<Step, EnvError> {
        if !self.running {
            return Err(EnvError::NeedsReset("Racing-v0".into()));
        }
        // The automatic gearbox shifts by the speed the driver saw, once a step, as gym_torcs's
        // client does: a driver across the SCR protocol can then reproduce it exactly.
        let mut controls = Controls {
            gear: Some(
                controls
                    .gear
                    .unwrap_or_else(|| self.car.automatic_gear(self.readings.speed[0])),
            ),
            ..*controls
        };
        if self.countdown_left > 0 {
            self.countdown_left -= 1;
            let substeps = (CONTROL_PERIOD / SUBSTEP).round() as usize;
            for _ in 0..substeps {
                self.state.rev(&self.car, controls.accel, SUBSTEP);
            }
            if self.countdown_left > 0 {
                self.controls = Controls {
                    gear: Some(0),
                    ..controls
                };
                self.readings.cur_lap_time += CONTROL_PERIOD;
                self.readings.rpm = self.state.engine * 10.0;
                self.observe(observation);
                return Ok(Step {
                    reward: 0.0,
                    terminated: false,
                    truncated: false,
                });
            }
            // The green light: TORCS held the gear in neutral on the grid, and it stays there
            // until the driver next answers.
            controls.gear = Some(0);
        }
        self.controls = controls;
        let before = self.readings.dist_raced;
        loop {
            let ground = self.ground();
            self.state.substep(&self.car, &mut controls, &ground, SUBSTEP);
            self.location = self.track.locate(self.state.position, self.location.segment);
            self.clock += SUBSTEP;
            if self.clock - self.last_call >= CONTROL_PERIOD {
                self.last_call = self.clock;
                break;
            }
        }
        self.record.steps += 1;
        let previous_from_start = self.readings.dist_from_start;
        self.sense(controls.focus);
        let length = self.track.length;
        // Progress along the track, through the start line in either direction.
        let mut gained = self.readings.dist_from_start - previous_from_start;
        if gained < -length / 2.0 {
            gained += length;
        } else if gained > length / 2.0 {
            gained -= length;
        }
        self.readings.dist_raced = before + gained;
        let from_line = self.readings.dist_raced - self.behind_line;
        self.record.distance = from_line.max(0.0);
        let laps_done = self.record.laps.len();
        if from_line >= (laps_done + 1) as f64 * length {
            self.record.laps.push(self.time() - self.lap_start);
            self.readings.last_lap_time = self.time() - self.lap_start;
            self.lap_start = self.time();
        }
        self.readings.cur_lap_time = self.time() - self.lap_start;
        let reward = self.options.reward.value(&self.readings, gained);
        let terminated = self.check_termination();
        let finished = self.record.laps.len() >= self.options.laps;
        if terminated {
            self.record.crashed_at = Some(self.readings.dist_from_start);
        }
        self.running = !(terminated || finished);
        self.observe(observation);
        Ok(Step {
            reward,
            terminated,
            truncated: finished && !terminated,
        })
    }

    fn check_termination(&mut self) -> bool {
        let r = &self.readings;
        let off = r.track_pos.abs() > 1.0;
        let backwards = r.angle.cos() < 0.0;
        let slow = self.record.steps > 100 && r.speed[0] < self.options.stalled.0;
        for (counter, condition) in self.counters.iter_mut().zip([off, backwards, slow]) {
            *counter = if condition { *counter + 1 } else { 0 };
        }
        // TORCS takes a car out of the race whose lap lasts longer than this.
        let eliminated = r.cur_lap_time > 84.5 + self.track.length / 10.0;
        self.counters[0] >= self.options.off_track_steps
            || self.counters[1] >= self.options.backwards_steps
            || self.counters[2] >= self.options.stalled.1
            || eliminated
    }

    /// The surface under each wheel and the road's height there, and the barriers the body's
    /// corners are into.
    fn ground(&self) -> Ground {
        let under = self.under_wheels();
        Ground {
            friction: under.map(|u| u.surface.friction),
            rolling: under.map(|u| u.surface.rolling),
            contacts: self.barrier_contacts(),
            road: under.map(|u| u.height),
        }
    }

    /// What is under each wheel: the wheel's place on the track, found from the car's segment
    /// as TORCS finds it, and the surface there with the road's height. (A wheel within none of
    /// the segments near is taken where the car's segment runs on beyond its end.)
    fn under_wheels(&self) -> [SurfaceAt; 4] {
        let location = self.location;
        let (s, c) = self.state.yaw.sin_cos();
        let [px, py] = self.state.position;
        let (ys, yc) = (self.state.yaw - location.heading).sin_cos();
        let along = self.track.along_segment(&location);
        std::array::from_fn(|k| {
            let [x, y] = self.car.wheel_position(k);
            let wheel = [px + x * c - y * s, py + x * s + y * c];
            match self.track.locate_beside(wheel, location.segment) {
                Some(at) => self
                    .track
                    .surface_at(at.segment, self.track.along_segment(&at), at.to_middle),
                None => self.track.surface_at(
                    location.segment,
                    along + x * yc - y * ys,
                    location.to_middle + x * ys + y * yc,
                ),
            }
        })
    }

    /// Sets the body rising or falling, pitching and rolling as the road under the wheels does
    /// under the car moving at its velocity (the road's own heights, without the ripple its
    /// springs take up), as it would be after driving there: a car put in motion over a hill
    /// follows the road rather than flying off it or into it.
    fn ride_along(&mut self) {
        let wheels: [[f64; 2]; 4] = std::array::from_fn(|k| self.car.wheel_position(k));
        let road = |race: &Self| {
            let (body, _) = race
                .car
                .chassis
                .standing_on(&race.under_wheels().map(|u| u.height - u.ripple), &wheels);
            body
        };
        let now = road(self);
        let (position, yaw, location) = (self.state.position, self.state.yaw, self.location);
        let (s, c) = yaw.sin_cos();
        let [vx, vy] = self.state.velocity;
        self.state.position = [
            position[0] + (vx * c - vy * s) * SUBSTEP,
            position[1] + (vx * s + vy * c) * SUBSTEP,
        ];
        self.state.yaw += self.state.yaw_rate * SUBSTEP;
        self.location = self.track.locate(self.state.position, location.segment);
        let next = road(self);
        (self.state.position, self.state.yaw, self.location) = (position, yaw, location);
        let body = &mut self.state.body;
        body.heave = (next.height - now.height) / SUBSTEP;
        body.pitch_rate = (next.pitch - now.pitch) / SUBSTEP;
        body.roll_rate = (next.roll - now.roll) / SUBSTEP;
    }

    /// The body's corners beyond a barrier, each located on the track as TORCS locates them:
    /// beyond the verge of the segment it is beside, against that segment's barrier (whose
    /// normal is its span's: `Track::barrier_normal`).
    fn barrier_contacts(&self) -> [Option<BarrierContact>; 4] {
        let location = self.location;
        let half = self.track.width / 2.0;
        // No corner reaches further from the centre of gravity than this.
        let reach = self
            .car
            .corners
            .iter()
            .map(|[x, y]| x.hypot(*y))
            .fold(0.0, f64::max);
        let n = self.track.segments.len();
        let side = usize::from(location.to_middle < 0.0);
        // The verge's narrowest over the segments a corner is looked for in (`locate_near`).
        let narrowest = [0, 1, n.saturating_sub(1), 2, n.saturating_sub(2)]
            .iter()
            .flat_map(|offset| self.track.segments[(location.segment + offset) % n].sides[side])
            .fold(f64::INFINITY, f64::min);
        if location.to_middle.abs() + reach < half + narrowest {
            return [None; 4];
        }
        let (s, c) = self.state.yaw.sin_cos();
        self.car.corners.map(|[x, y]| {
            let corner = [
                self.state.position[0] + x * c - y * s,
                self.state.position[1] + x * s + y * c,
            ];
            let at = self.track.locate_near(corner, location.segment)?;
            let segment = &self.track.segments[at.segment];
            let side = usize::from(at.to_middle < 0.0);
            let along = self.track.along_segment(&at);
            let depth = at.to_middle.abs() - half - segment.side_width(side, along);
            (depth > 0.0).then(|| BarrierContact {
                normal: self.track.barrier_normal(at.segment, side, along),
                depth,
                barrier: segment.barriers[side],
            })
        })
    }

    /// Updates every reading from the car's state; the focus range finders look towards `focus`
    /// (degrees from the car's axis) when asked, as SCR's do: at most once a second of race
    /// time, within ±90° and on the track, and read -1 otherwise.
    fn sense(&mut self, focus: Option<f64>) {
        let now = self.time();
        let location = self.location;
        let half = self.track.width / 2.0;
        let mut angle = location.heading - self.state.yaw;
        angle = (angle + PI).rem_euclid(2.0 * PI) - PI;
        let r = &mut self.readings;
        r.angle = angle;
        r.dist_from_start = location.from_start;
        r.track_pos = location.to_middle / half;
        r.damage = self.state.damage;
        r.fuel = self.state.fuel;
        r.gear = f64::from(self.state.gear);
        r.race_pos = 1.0;
        // SCR's `rpm` is ten times the engine's speed in rad/s.
        r.rpm = self.state.engine * 10.0;
        r.speed = [
            self.state.velocity[0] * 3.6,
            self.state.velocity[1] * 3.6,
            self.state.body.heave * 3.6,
        ];
        r.wheel_spin = self.state.wheel_spin;
        // Over the road under the centre of gravity, its ripple included, as TORCS measures it.
        let along = self.track.along_segment(&location);
        r.z = self.state.body.height
            - self
                .track
                .surface_at(location.segment, along, location.to_middle)
                .height;
        r.focus = [-1.0; 5];
        if r.track_pos.abs() > 1.0 {
            r.track = [-1.0; 19];
            return;
        }
        let yaw = self.state.yaw;
        let absolute: Vec<f64> = self
            .options
            .track_angles
            .iter()
            .map(|a| yaw - a.to_radians())
            .collect();
        self.track
            .edge_distances(self.state.position, &absolute, RANGE, &mut r.track);
        if let Some(focus) = focus.filter(|f| f.abs() <= 90.0) {
            if now - self.focused_at >= 1.0 - 1e-9 {
                self.focused_at = now;
                let absolute: Vec<f64> = (-2..=2)
                    .map(|k| yaw - (focus + f64::from(k)).to_radians())
                    .collect();
                self.track
                    .edge_distances(self.state.position, &absolute, RANGE, &mut r.focus);
            }
        }
    }

    /// Writes the chosen sensors into `observation`, then fails some of them.
    fn observe(&mut self, observation: &mut [f64]) {
        let mut at = 0;
        for name in &self.options.sensors {
            let values = self
                .readings
                .channels(name, self.options.units)
                .expect("sensors are checked at construction");
            for v in values {
                observation[at] = v;
                at += 1;
            }
        }
        self.faults.apply(&mut self.rng, observation);
    }
}

impl Env for Racing {
    fn id(&self) -> &str {
        "Racing-v0"
    }

    fn observation_space(&self) -> &BoxSpace {
        &self.observation_space
    }

    fn action_space(&self) -> &ActionSpace {
        &self.action_space
    }

    fn reset(&mut self, seed: Option<u64>, observation: &mut [f64]) {
        if let Some(seed) = seed {
            self.rng = SplitMix64::new(seed);
        }
        let (start, heading, hint) = if self.options.random_start {
            // Anywhere along the centre line, drawn from the seed apart from the faults' draws.
            let mut draw = SplitMix64::new(self.rng.next_u64());
            let (i, along) = self.track.segment_at(draw.next_f64() * self.track.length);
            (
                self.track.point(i, along, 0.0),
                self.track.heading_at(i, along),
                i,
            )
        } else {
            // A standing start on the centre line 5 m behind the start line, along the track's
            // tangent there, as TORCS's grid places a car.
            let (i, along) = self.track.segment_at(self.track.length - GRID_BEHIND_LINE);
            (
                self.track.point(i, along, 0.0),
                self.track.heading_at(i, along),
                i,
            )
        };
        self.state = CarState::at_rest(&self.car, start, heading);
        self.location = self.track.locate(start, hint);
        self.state
            .settle(&self.car, &self.ground().road, SETTLING_SUBSTEPS, SUBSTEP);
        self.record = RaceRecord::default();
        self.clock = 0.0;
        self.last_call = 0.0;
        self.countdown_left = self.countdown();
        self.lap_start = 0.0;
        self.counters = [0; 3];
        self.readings = Readings::default();
        self.faults.reset();
        self.focused_at = f64::NEG_INFINITY;
        self.sense(None);
        // The grid is behind the line: the first crossing starts lap one, not ends it. From
        // anywhere else, a lap is a lap's length from where the car stood.
        self.behind_line = if self.options.random_start {
            0.0
        } else {
            GRID_BEHIND_LINE
        };
        self.readings.dist_raced = 0.0;
        self.lap_start = 0.0;
        self.readings.cur_lap_time = -SUBSTEP - CONTROL_PERIOD * self.countdown_left as f64;
        self.running = true;
        self.observe(observation);
    }

    fn step(&mut self, action: &Action, observation: &mut [f64]) -> Result<Step, EnvError> {
        let controls = match action {
            Action::Continuous(values) => Controls::from_action(values),
            Action::Discrete(_) => None,
        };
        let Some(controls) = controls else {
            return Err(EnvError::InvalidAction {
                env: "Racing-v0".into(),
                action: action.clone(),
            });
        };
        self.step_controls(&controls, observation)
    }
}
