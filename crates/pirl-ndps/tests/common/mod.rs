//! What the search's tests share.

use pirl_neural::{train_oracle, NeuralPolicy, OracleConfig, Progress, RunOptions, TrainingOutcome};

/// A CartPole oracle trained for `steps` steps from seed 0 (CartPole's default configuration
/// solves it within a few thousand), its files written to a scratch directory named `tag`.
pub fn cartpole_oracle(steps: usize, tag: &str) -> NeuralPolicy {
    let mut config = OracleConfig::default_for("CartPole-v0").unwrap();
    config.set_total_steps(steps);
    let dir = std::env::temp_dir().join(format!("pirl-ndps-{tag}-{}", std::process::id()));
    let mut go_on = |_: &Progress| true;
    let options = RunOptions {
        dir: &dir,
        checkpoint_every: usize::MAX,
        final_episodes: 5,
        progress: &mut go_on,
    };
    let TrainingOutcome::Trained(trained) = train_oracle(&config, 0, options).unwrap() else {
        panic!("not interrupted")
    };
    std::fs::remove_dir_all(&dir).unwrap();
    NeuralPolicy::new(trained.network)
}
