//! A race from the grid to its end, and what it gives: lap times, reward per step, distance,
//! where it crashed, how much it steered. `pirl race`, `pirl drive`, the SCR server, the
//! fidelity suite and the racing tables all report races as [`RaceReport`]s; a search judges
//! a program's races by a [`RaceScore`] (the average lap, or the reward per step).
//!
//! ```
//! use pirl_envs::racing::driver::ReferenceDriver;
//! use pirl_envs::racing::env::RacingOptions;
//! use pirl_envs::racing::{race, race_on};
//!
//! let options = RacingOptions { laps: 1, ..RacingOptions::default() };
//! let mut racing = race_on("g-track-1", options).unwrap();
//! let mut reference = ReferenceDriver::new(racing.track(), racing.car_spec());
//! let report = race::run(&mut racing, &mut reference, 0, 5.0, &mut |_| {});
//! assert!(report.distance > 10.0 && !report.crashed && report.avg_lap.is_none());
//! ```

use super::car::Controls;
use super::driver::ReferenceDriver;
use super::env::{Racing, CONTROL_HZ};
use super::sensors::Readings;
use pirl_core::{Action, Env, Episode, History, Objective, Policy, DEFAULT_WINDOW};
use serde::{Deserialize, Serialize};

/// Whoever chooses the controls of each step: the reference driver reads the SCR readings, a
/// program or a network the history of observations ([`PolicyDriver`]); any closure of both
/// is a driver too.
pub trait Driver {
    /// The controls after `readings` (SCR units), with `history` the observations so far.
    fn controls(&mut self, readings: &Readings, history: &History) -> Controls;

    /// How many observations `history` keeps.
    fn window(&self) -> usize {
        DEFAULT_WINDOW
    }
}

impl<F: FnMut(&Readings, &History) -> Controls> Driver for F {
    fn controls(&mut self, readings: &Readings, history: &History) -> Controls {
        self(readings, history)
    }
}

impl Driver for ReferenceDriver {
    fn controls(&mut self, readings: &Readings, _: &History) -> Controls {
        ReferenceDriver::controls(self, readings)
    }
}

/// A policy driving (a program, a trained network): its action `[steer, accel]` or
/// `[steer, accel, brake]` as the controls, with the automatic gearbox.
pub struct PolicyDriver<P>(pub P);

impl<P: Policy> Driver for PolicyDriver<P> {
    fn controls(&mut self, _: &Readings, history: &History) -> Controls {
        match self.0.act(history) {
            Action::Continuous(values) => Controls::from_action(&values).unwrap_or_default(),
            Action::Discrete(_) => Controls::default(),
        }
    }

    fn window(&self) -> usize {
        self.0.window().max(DEFAULT_WINDOW)
    }
}

/// What a race gives.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RaceReport {
    /// The track's name.
    pub track: String,
    /// Each completed lap's time (s).
    #[serde(serialize_with = "pirl_core::round_to::list::<3, _>")]
    pub laps: Vec<f64>,
    /// Their mean, if every lap was completed.
    #[serde(serialize_with = "pirl_core::round_to::option::<3, _>")]
    pub avg_lap: Option<f64>,
    /// Mean reward per step after the green light.
    #[serde(serialize_with = "pirl_core::round_to::one::<4, _>")]
    pub reward_per_step: f64,
    /// Metres raced.
    #[serde(serialize_with = "pirl_core::round_to::one::<2, _>")]
    pub distance: f64,
    /// Whether the race ended early, and where (metres from the start line).
    pub crashed: bool,
    /// See `crashed`.
    #[serde(serialize_with = "pirl_core::round_to::option::<2, _>")]
    pub crashed_at: Option<f64>,
    /// Population standard deviation of the steering command over the race.
    #[serde(serialize_with = "pirl_core::round_to::one::<4, _>")]
    pub steer_std: f64,
}

/// Races `racing` from the grid (faults drawn from `seed`) until it ends or `max_seconds`
/// after the green light, `driver` choosing each step's controls; `watch` sees the race after
/// every step.
pub fn run(
    racing: &mut Racing,
    driver: &mut dyn Driver,
    seed: u64,
    max_seconds: f64,
    watch: &mut dyn FnMut(&Racing),
) -> RaceReport {
    let mut observation = vec![0.0; racing.observation_space().dim()];
    racing.reset(Some(seed), &mut observation);
    let mut history = History::new(observation.len(), driver.window());
    history.reset(&observation);
    let mut tally = Tally::default();
    // The time cap counts the steps after the green light, as TORCS's does.
    let max_steps = (max_seconds * CONTROL_HZ) as usize + racing.countdown_steps();
    for _ in 0..max_steps {
        let controls = driver.controls(racing.readings(), &history);
        let Ok(step) = racing.step_controls(&controls, &mut observation) else {
            break;
        };
        if racing.record().steps > 0 {
            tally.step(controls.steer, step.reward);
        }
        history.push(&observation);
        watch(racing);
        if step.done() {
            break;
        }
    }
    let record = racing.record();
    tally.report(
        &racing.track().name,
        &record.laps,
        racing.options().laps,
        record.distance,
        record.crashed_at,
    )
}

/// A race's statistics as its steps go by, wherever they are driven (here, or through SCR).
#[derive(Clone, Debug, Default)]
pub struct Tally {
    reward: f64,
    steers: Vec<f64>,
}

impl Tally {
    /// One step, driven with `steer`, that earned `reward`.
    pub fn step(&mut self, steer: f64, reward: f64) {
        self.steers.push(steer);
        self.reward += reward;
    }

    /// The steps counted so far.
    pub fn steps(&self) -> usize {
        self.steers.len()
    }

    /// The report of a race on `track` that completed `laps` of the `wanted`, raced `distance`
    /// metres and crashed at `crashed_at`, if it did.
    pub fn report(
        &self,
        track: &str,
        laps: &[f64],
        wanted: usize,
        distance: f64,
        crashed_at: Option<f64>,
    ) -> RaceReport {
        let n = self.steers.len().max(1) as f64;
        let mean = self.steers.iter().sum::<f64>() / n;
        let variance = self.steers.iter().map(|s| (s - mean).powi(2)).sum::<f64>() / n;
        RaceReport {
            track: track.to_string(),
            laps: laps.to_vec(),
            avg_lap: (laps.len() >= wanted).then(|| laps.iter().sum::<f64>() / laps.len() as f64),
            reward_per_step: self.reward / n,
            distance,
            crashed: crashed_at.is_some(),
            crashed_at,
            steer_std: variance.sqrt(),
        }
    }
}

/// Under the racing objectives, a crash scores this plus a little for each metre's reward.
const CRASHED: f64 = -1e5;
/// Under the racing objectives, a race cut off by the step limit scores this plus a little for
/// each metre's reward: it has no lap time.
const UNFINISHED: f64 = -5e4;

/// A race's score if it was not finished (it crashed, or the step limit cut it off), from
/// which a longer drive scores more; `None` for a finished race.
fn unfinished_score(race: &Episode, max_steps: usize) -> Option<f64> {
    let drive = race.total_reward.max(0.0) * 1e-6;
    if race.terminated {
        Some(CRASHED + drive)
    } else if race.length >= max_steps {
        Some(UNFINISHED + drive)
    } else {
        None
    }
}

/// Whether a score is a finished race's: unfinished and crashed races score far below any a
/// finished race could.
fn finished(score: f64) -> bool {
    score > UNFINISHED / 2.0
}

/// How a score's race ended (0 a finish, 1 a race cut off by the step limit, 2 a crash), and
/// what decides between races that ended alike: the finished race's score, or the reward driven.
fn outcome(score: f64) -> (u8, f64) {
    if finished(score) {
        (0, score)
    } else if score > (UNFINISHED + CRASHED) / 2.0 {
        (1, (score - UNFINISHED) * 1e6)
    } else {
        (2, (score - CRASHED) * 1e6)
    }
}

/// What a racing objective scores a finished race by.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FinishedBy {
    /// Minus its average lap in seconds, the race being `laps` laps: the paper's tables' first
    /// column. Of two races within a second a lap of each other, the simpler program is
    /// preferred, as the paper prefers it.
    AverageLap {
        /// Laps in a race.
        laps: usize,
    },
    /// Its reward per step, the paper's reward column (`speedX · (cos θ − |sin θ| −
    /// |trackPos|)` in the racing environment): fast, and near the track's axis. Of two races
    /// within 1 of each other (about 1% of a good race's), the simpler program is preferred.
    RewardPerStep,
}

/// A search's objective for races from the grid, truncated at `max_steps` steps (the race's
/// own limit, `EnvFactory::max_steps`): a finished race scores as `by` says; a race still
/// running at the limit (a program that crawls) scores less than any finish, and a crash less
/// than that, a longer drive more than a shorter one either way. Of several races, the worst
/// counts: a program has finished only if it finished them all, and its score is its worst.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RaceScore {
    /// What a finished race is scored by.
    pub by: FinishedBy,
    /// The step limit races are truncated at (countdown included).
    pub max_steps: usize,
}

impl RaceScore {
    /// Races of `laps` laps scored by their average lap.
    pub fn lap_time(laps: usize, max_steps: usize) -> Self {
        Self {
            by: FinishedBy::AverageLap { laps },
            max_steps,
        }
    }

    /// Races scored by their reward per step.
    pub fn reward_per_step(max_steps: usize) -> Self {
        Self {
            by: FinishedBy::RewardPerStep,
            max_steps,
        }
    }

    /// The average lap (s) a score stands for, if the race was finished and is scored by its
    /// lap.
    pub fn average_lap(&self, score: f64) -> Option<f64> {
        match self.by {
            FinishedBy::AverageLap { .. } if finished(score) => Some(-score),
            _ => None,
        }
    }

    /// One race's score.
    fn race_score(&self, race: &Episode) -> f64 {
        unfinished_score(race, self.max_steps).unwrap_or_else(|| match self.by {
            FinishedBy::AverageLap { laps } => -(race.length as f64) / CONTROL_HZ / laps.max(1) as f64,
            // A finished race's reward per step lies far above the unfinished scores, and below
            // them only if its car drove backwards all the way: then it is scored as cut off.
            FinishedBy::RewardPerStep => {
                let per_step = race.total_reward / race.length.max(1) as f64;
                if finished(per_step) {
                    per_step
                } else {
                    UNFINISHED
                }
            }
        })
    }
}

impl Objective for RaceScore {
    /// The worst race's score (a crash's with no races).
    fn score(&self, episodes: &[Episode]) -> f64 {
        episodes
            .iter()
            .map(|race| self.race_score(race))
            .reduce(f64::min)
            .unwrap_or(CRASHED)
    }

    fn close(&self, a: f64, b: f64) -> bool {
        finished(a) && finished(b) && (a - b).abs() < 1.0
    }

    /// Races that ended alike, with finished scores (or rewards driven, for the others, which
    /// the tables report by distance) within `margin` of each other.
    fn agrees(&self, a: f64, b: f64, margin: f64) -> bool {
        let ((end_a, a), (end_b, b)) = (outcome(a), outcome(b));
        end_a == end_b && (a - b).abs() <= margin * b.abs().max(1e-9)
    }

    /// The races finished first, then the worst race: of two programs that each finish some
    /// of their races, the one that finishes more ranks higher, and among those that finish
    /// as many, the one whose worst race is better. By the worst race alone, a program
    /// that laps the car as simulated but leaves the track with less grip would rank with
    /// one that laps nowhere, and by the mean, the finished races' laps would outweigh how
    /// far the others got.
    fn rank_across(&self, scores: &[f64]) -> f64 {
        let finishes = scores.iter().filter(|s| finished(**s)).count();
        let worst = scores.iter().copied().reduce(f64::min).unwrap_or(CRASHED);
        // Each finish is worth more than any score is.
        finishes as f64 * 10.0 * CRASHED.abs() + worst
    }

    fn describe(&self, score: f64) -> String {
        match (finished(score), self.by) {
            (false, _) => "the race was not finished".to_string(),
            (true, FinishedBy::AverageLap { .. }) => format!("average lap {:.2} s", -score),
            (true, FinishedBy::RewardPerStep) => format!("reward per step {score:.2}"),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn race(length: usize, terminated: bool, total_reward: f64) -> Episode {
        Episode {
            total_reward,
            length,
            terminated,
        }
    }

    #[test]
    fn across_environments_more_finishes_rank_higher_then_the_worst_race() {
        let objective = RaceScore::lap_time(3, 30_000);
        let score = |length, terminated, reward| objective.score(&[race(length, terminated, reward)]);
        let (fast, slow) = (score(8_000, false, 1e5), score(9_000, false, 1e5));
        let (near, far) = (score(500, true, 1e3), score(3_000, true, 1e4));
        let cut_off = score(30_000, false, 1e4);
        let rank = |scores: &[f64]| objective.rank_across(scores);
        // Two finishes and a crash rank above one finish, however fast, and far crashes.
        assert!(rank(&[slow, slow, near]) > rank(&[fast, far, far]));
        assert!(rank(&[fast, far, far]) > rank(&[far, far, far]));
        // As many finishes: the worst race decides, a longer crash above a shorter one.
        assert!(rank(&[slow, slow, far]) > rank(&[fast, fast, near]));
        assert!(rank(&[fast, slow, slow]) < rank(&[slow, slow, slow].map(|s| s + 0.5)));
        assert!(rank(&[slow, cut_off]) > rank(&[fast, far]));
        // One race each: its score, shifted.
        assert!((rank(&[fast]) - rank(&[slow]) - (fast - slow)).abs() < 1e-6);
    }

    #[test]
    fn rounding_may_not_change_how_a_race_ends_nor_much_of_its_result() {
        let objective = RaceScore::lap_time(3, 30_000);
        let score = |length, terminated, reward| objective.score(&[race(length, terminated, reward)]);
        let lap = |steps| score(steps, false, 1e5);
        assert!(objective.agrees(lap(8_000), lap(8_050), 0.01));
        assert!(
            !objective.agrees(lap(8_000), lap(8_100), 0.01),
            "a lap 1.25% slower"
        );
        let crash = |reward| score(1_000, true, reward);
        assert!(objective.agrees(crash(10_050.0), crash(10_000.0), 0.01));
        assert!(
            !objective.agrees(crash(11_000.0), crash(10_000.0), 0.01),
            "10% farther"
        );
        assert!(!objective.agrees(crash(1e5), lap(29_000), 0.01));
        assert!(!objective.agrees(score(30_000, false, 1e5), crash(1e5), 0.01));
    }

    #[test]
    fn of_several_races_the_worst_counts() {
        let objective = RaceScore::lap_time(3, 30_000);
        let fast = race(8_000, false, 1e5);
        let slow = race(9_000, false, 1e5);
        let crash = race(1_000, true, 1e4);
        let score = |races: &[Episode]| objective.score(races);
        assert_eq!(score(&[fast, slow]), score(&[slow]));
        assert_eq!(objective.average_lap(score(&[fast, slow])), Some(60.0));
        assert_eq!(score(&[fast, crash]), score(&[crash]));
        assert_eq!(objective.average_lap(score(&[])), None);
    }

    #[test]
    fn a_race_cut_off_by_the_step_limit_has_no_lap_time() {
        let objective = RaceScore::lap_time(3, 30_000);
        let score = |length, terminated, reward| objective.score(&[race(length, terminated, reward)]);
        let finished_slowly = score(29_999, false, 1e5);
        let cut_off = score(30_000, false, 5e5);
        let cut_off_sooner = score(30_000, false, 4e5);
        let crashed_far = score(20_000, true, 9e5);
        assert!((finished_slowly + 29_999.0 / CONTROL_HZ / 3.0).abs() < 1e-9);
        assert_eq!(objective.average_lap(finished_slowly), Some(-finished_slowly));
        assert_eq!(objective.average_lap(cut_off), None);
        assert_eq!(objective.average_lap(crashed_far), None);
        assert!(finished_slowly > cut_off && cut_off > cut_off_sooner && cut_off_sooner > crashed_far);
        assert!(objective.close(-60.0, -60.5) && !objective.close(-60.0, -61.5));
        assert!(
            !objective.close(cut_off, cut_off_sooner),
            "only finished races tie"
        );
    }

    #[test]
    fn by_reward_per_step_any_finish_beats_any_race_not_finished() {
        let objective = RaceScore::reward_per_step(30_000);
        let score = |length, terminated, reward| objective.score(&[race(length, terminated, reward)]);
        let centred = score(9_000, false, 9_000.0 * 110.0);
        let wide = score(8_000, false, 8_000.0 * 60.0);
        let slow = score(20_000, false, 20_000.0 * 5.0);
        let backwards = score(20_000, false, -1e9);
        let cut_off = score(30_000, false, 1e7);
        let crashed = score(5_000, true, 5_000.0 * 130.0);
        assert_eq!(objective.average_lap(centred), None, "no lap in a reward");
        assert!(centred > wide && wide > slow && slow > backwards);
        assert!(backwards > crashed && cut_off > crashed);
        assert_eq!(objective.describe(backwards), "the race was not finished");
        assert_eq!(
            objective.score(&[race(9_000, false, 9e5), race(5_000, true, 6.5e5)]),
            crashed
        );
        assert!(
            objective.close(110.0, 109.5)
                && !objective.close(110.0, 108.0)
                && !objective.close(cut_off, cut_off)
        );
        assert!(objective.agrees(110.0, 109.0, 0.01) && !objective.agrees(110.0, 105.0, 0.01));
        assert_eq!(objective.describe(centred), "reward per step 110.00");
    }
}
