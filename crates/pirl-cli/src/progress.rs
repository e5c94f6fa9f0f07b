//! What long runs show while they run, all on stderr: each stage as it starts (`stage k of
//! n`), a progress bar with the time left while an oracle trains or a search fits and
//! simulates, and a line per search iteration.

use indicatif::{ProgressBar, ProgressStyle};
use pirl_experiments::pipeline::{Observer, Place};
use pirl_ndps::{Iteration, Phase, Watcher, Work};
use pirl_neural::Progress;
use std::sync::Mutex;

/// Shows a run's progress on stderr.
#[derive(Default)]
pub struct Reporter {
    training: Option<ProgressBar>,
    /// The bar of a search's work within its current step.
    work: Option<ProgressBar>,
}

/// A bar drawn as `template` (indicatif hides it where stderr is not a terminal).
fn bar(template: &str) -> ProgressBar {
    let bar = ProgressBar::new(0);
    bar.set_style(
        ProgressStyle::with_template(template)
            .expect("valid template")
            .progress_chars("=> "),
    );
    bar
}

impl Reporter {
    /// Takes the last search's bar off the screen.
    fn clear_work(&mut self) {
        if let Some(bar) = self.work.take() {
            bar.finish_and_clear();
        }
    }
}

/// A run's last bar goes with its reporter, not left on the screen under the results.
impl Drop for Reporter {
    fn drop(&mut self) {
        self.clear_work();
    }
}

impl Observer for Reporter {
    fn stage_started(&mut self, stage: &str, place: Place) {
        self.clear_work();
        eprintln!("{place}: {stage}");
    }

    fn stage_reused(&mut self, stage: &str, place: Place) {
        self.clear_work();
        eprintln!("{place}: {stage} (reused from the earlier run)");
    }

    fn training(&mut self, env: &str, p: &Progress) {
        if !(p.step.is_multiple_of(250) || p.step == p.total) {
            return;
        }
        let bar = self.training.get_or_insert_with(|| {
            bar("{elapsed_precise} [{bar:30}] {pos}/{len} steps {per_sec}, {eta} left {msg}")
        });
        bar.set_length(p.total as u64);
        bar.set_position(p.step as u64);
        let show = |v: Option<f64>| v.map_or("-".to_string(), |v| format!("{v:.1}"));
        bar.set_message(format!(
            "{env} return {} | eval {}",
            show(p.recent_return),
            show(p.eval_return)
        ));
    }

    fn training_ended(&mut self) {
        if let Some(bar) = self.training.take() {
            bar.finish_and_clear();
        }
    }

    fn iteration(&mut self, stage: &str, step: &Iteration) {
        let line = if step.tuned {
            format!(
                "{stage} tuning: {} programs tried, distance {:.1}, reward {:.2}: {}",
                step.candidates, step.distance, step.reward, step.program
            )
        } else {
            format!(
                "{stage} iteration {}: {} histories, {} candidates, distance {:.1}, reward {:.2}: {}",
                step.iteration, step.histories, step.candidates, step.distance, step.reward, step.program
            )
        };
        match &self.work {
            Some(bar) => bar.suspend(|| eprintln!("{line}")),
            None => eprintln!("{line}"),
        }
    }

    fn round(&mut self, stage: &str, round: &pirl_propel::Round) {
        self.clear_work();
        eprintln!("{stage} {}", crate::propel::round_line(round));
    }

    fn watcher(&mut self, stage: &str) -> Option<Watcher<'static>> {
        let bar = self
            .work
            .get_or_insert_with(|| bar("  {msg} [{bar:30}] {pos}/{len}, {elapsed} so far, {eta} left"))
            .clone();
        let stage = stage.to_string();
        let current = Mutex::new(None::<(usize, Phase)>);
        Some(Box::new(move |work: &Work| {
            let mut current = current.lock().unwrap_or_else(|e| e.into_inner());
            if *current != Some((work.iteration, work.phase)) {
                *current = Some((work.iteration, work.phase));
                let step = match work.iteration {
                    0 => "initialisation".to_string(),
                    i => format!("iteration {i}"),
                };
                // The phase's name and length first, so that no frame shows the last phase's.
                bar.set_message(format!("{stage} {step}: {}", work.phase.name()));
                bar.set_length(work.total as u64);
                bar.reset();
                // The initialisation's fits can take minutes: say what they are even where
                // no bar is drawn.
                if work.iteration == 0 && work.phase == Phase::Fitting && bar.is_hidden() {
                    eprintln!("{stage} initialisation: fitting {} templates", work.total);
                }
            }
            bar.set_position(work.done as u64);
        }))
    }
}
