//! What long runs show while they run: each stage as it starts, a progress bar while an
//! oracle trains, a line per search iteration, all on stderr.

use indicatif::{ProgressBar, ProgressStyle};
use pirl_experiments::pipeline::Observer;
use pirl_ndps::Iteration;
use pirl_neural::Progress;

/// Shows a run's progress on stderr.
#[derive(Default)]
pub struct Reporter {
    bar: Option<ProgressBar>,
}

impl Observer for Reporter {
    fn stage_started(&mut self, stage: &str) {
        eprintln!("{stage}");
    }

    fn training(&mut self, env: &str, p: &Progress) {
        if !(p.step.is_multiple_of(250) || p.step == p.total) {
            return;
        }
        let bar = self.bar.get_or_insert_with(|| {
            let bar = ProgressBar::new(0);
            bar.set_style(
                ProgressStyle::with_template(
                    "{elapsed_precise} [{bar:30}] {pos}/{len} steps {per_sec} {msg}",
                )
                .expect("valid template")
                .progress_chars("=> "),
            );
            bar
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
        if let Some(bar) = self.bar.take() {
            bar.finish_and_clear();
        }
    }

    fn iteration(&mut self, stage: &str, step: &Iteration) {
        eprintln!(
            "{stage} iteration {}: {} histories, {} candidates, distance {:.1}, reward {:.2}: {}",
            step.iteration, step.histories, step.candidates, step.distance, step.reward, step.program
        );
    }
}
