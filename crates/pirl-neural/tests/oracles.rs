//! Oracles end to end on tiny budgets: learning, determinism, checkpoints and resuming.

use pirl_core::{rollout, EnvFactory, History, Policy, ReturnStats, SplitMix64};
use pirl_neural::{
    load_oracle, resume_oracle, save_oracle, train_oracle, Network, NeuralPolicy, OracleConfig, Progress,
    RunOptions, TrainedOracle, TrainingOutcome,
};
use std::path::{Path, PathBuf};

fn scratch_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("pirl-oracles-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

/// A default configuration with a small budget, no early stop, and a few evaluations.
fn tiny(env: &str, steps: usize) -> OracleConfig {
    let mut config = OracleConfig::default_for(env).unwrap();
    config.set_total_steps(steps);
    config.eval.every = steps / 4;
    config.eval.episodes = 5;
    config.eval.stop_at = None;
    config
}

fn train(config: &OracleConfig, seed: u64, dir: &Path, stop_after: Option<usize>) -> TrainingOutcome {
    let mut progress = |p: &Progress| stop_after.is_none_or(|limit| p.step < limit);
    let options = RunOptions {
        dir,
        checkpoint_every: 1_000_000,
        final_episodes: 20,
        progress: &mut progress,
    };
    train_oracle(config, seed, options).unwrap()
}

fn trained(outcome: TrainingOutcome) -> TrainedOracle {
    match outcome {
        TrainingOutcome::Trained(t) => *t,
        TrainingOutcome::Interrupted { step } => panic!("interrupted at {step}"),
    }
}

fn params(network: &Network) -> &[f32] {
    match network {
        Network::Q(q) => &q.net.params,
        Network::Actor(a) => &a.net.params,
    }
}

#[derive(Clone)]
struct Uniform(u64);

impl Policy for Uniform {
    fn window(&self) -> usize {
        1
    }
    fn act(&mut self, _: &History) -> pirl_core::Action {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        pirl_core::Action::Discrete((self.0 >> 33) as usize % 2)
    }
}

#[test]
fn dqn_on_a_tiny_budget_beats_a_random_policy() {
    let config = tiny("CartPole-v0", 4_000);
    let dir = scratch_dir("dqn");
    let result = trained(train(&config, 0, &dir, None));
    let spec = pirl_neural::env_spec(&config).unwrap();
    let random = ReturnStats::of(&rollout(|| spec.make(), &Uniform(1), 50, 7).unwrap()).unwrap();
    assert!(
        result.evaluation.mean > 2.0 * random.mean,
        "{} vs random {}",
        result.evaluation.mean,
        random.mean
    );
    for file in ["oracle.json", "oracle.safetensors"] {
        assert!(dir.join(file).exists(), "{file} written");
    }
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn td3_on_a_tiny_budget_beats_a_random_policy() {
    let config = tiny("Pendulum-v1", 8_000);
    let dir = scratch_dir("td3");
    let result = trained(train(&config, 0, &dir, None));
    // Uniform random torques average about -1,200 on Pendulum.
    assert!(result.evaluation.mean > -900.0, "{}", result.evaluation.mean);
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn the_same_seed_gives_the_same_weights() {
    for env in ["CartPole-v0", "Pendulum-v1"] {
        let config = tiny(env, 1_500);
        let (a, b) = (scratch_dir("same-a"), scratch_dir("same-b"));
        let first = trained(train(&config, 3, &a, None));
        let second = trained(train(&config, 3, &b, None));
        assert_eq!(params(&first.network), params(&second.network), "{env}");
        assert_eq!(first.returns, second.returns);
        let other = trained(train(&config, 4, &b, None));
        assert_ne!(
            params(&first.network),
            params(&other.network),
            "{env}: seeds matter"
        );
        for dir in [a, b] {
            std::fs::remove_dir_all(dir).unwrap();
        }
    }
}

#[test]
fn a_resumed_run_is_the_run_that_was_not_interrupted() {
    for env in ["CartPole-v0", "Pendulum-v1"] {
        let config = tiny(env, 2_000);
        let (whole, parts) = (scratch_dir("whole"), scratch_dir("parts"));
        let uninterrupted = trained(train(&config, 5, &whole, None));
        let TrainingOutcome::Interrupted { step } = train(&config, 5, &parts, Some(900)) else {
            panic!("{env}: the run should stop when asked")
        };
        assert!(
            (900..2_000).contains(&step),
            "{env}: stopped at an episode end after the request, at {step}"
        );
        let mut go_on = |_: &Progress| true;
        let options = RunOptions {
            dir: &parts,
            checkpoint_every: 1_000_000,
            final_episodes: 20,
            progress: &mut go_on,
        };
        let resumed = trained(resume_oracle(options, None).unwrap());
        assert_eq!(params(&resumed.network), params(&uninterrupted.network), "{env}");
        assert_eq!(resumed.curve, uninterrupted.curve, "{env}");
        assert_eq!(resumed.returns, uninterrupted.returns, "{env}");
        for dir in [whole, parts] {
            std::fs::remove_dir_all(dir).unwrap();
        }
    }
}

#[test]
fn a_checkpoint_round_trip_acts_identically() {
    for env in ["CartPole-v0", "Pendulum-v1"] {
        let config = tiny(env, 1_200);
        let dir = scratch_dir("round-trip");
        let result = trained(train(&config, 1, &dir, None));
        let (manifest, loaded) = load_oracle(&dir).unwrap();
        assert_eq!(manifest.config, config);
        assert_eq!(loaded, result.network);
        let (mut original, mut reloaded) = (NeuralPolicy::new(result.network), NeuralPolicy::new(loaded));
        let spec = pirl_neural::env_spec(&config).unwrap();
        let dim = spec.make().observation_space().dim();
        let mut rng = SplitMix64::new(9);
        for _ in 0..200 {
            let obs: Vec<f64> = (0..dim).map(|_| rng.next_f64() * 4.0 - 2.0).collect();
            let mut history = History::new(dim, 1);
            history.reset(&obs);
            assert_eq!(original.act(&history), reloaded.act(&history));
        }
        std::fs::remove_dir_all(dir).unwrap();
    }
}

#[test]
fn damaged_or_mismatched_checkpoints_are_clear_errors() {
    let config = tiny("CartPole-v0", 1_200);
    let dir = scratch_dir("damaged");
    let result = trained(train(&config, 2, &dir, None));
    let tensors = dir.join("oracle.safetensors");
    let bytes = std::fs::read(&tensors).unwrap();
    std::fs::write(&tensors, &bytes[..bytes.len() / 2]).unwrap();
    let error = load_oracle(&dir).unwrap_err().to_string();
    assert!(
        error.contains("oracle.safetensors") && error.contains("not a safetensors file"),
        "{error}"
    );

    // A network saved under another environment's name does not fit it.
    let mut acrobot = config.clone();
    acrobot.env = "Acrobot-v1".into();
    save_oracle(&dir, &acrobot, 2, 1_200, &result.network).unwrap();
    let error = load_oracle(&dir).unwrap_err().to_string();
    assert!(error.contains("does not fit Acrobot-v1"), "{error}");

    std::fs::write(dir.join("oracle.json"), "{\"format\": \"pirl-oracle\"").unwrap();
    let error = load_oracle(&dir).unwrap_err().to_string();
    assert!(error.contains("oracle.json"), "{error}");
    std::fs::remove_dir_all(&dir).unwrap();
    assert!(load_oracle(&dir)
        .unwrap_err()
        .to_string()
        .contains("No such file"));
}

/// Rewrites the oracle in `dir` with `edit` applied to its manifest, checksums made anew, as a
/// careless or hostile writer would.
fn rewritten(dir: &Path, edit: impl FnOnce(&mut serde_json::Value)) {
    let (mut manifest, store) = pirl_neural::Store::read::<serde_json::Value>(dir, "oracle").unwrap();
    edit(&mut manifest);
    store.write(dir, "oracle", &manifest).unwrap();
}

#[test]
fn hostile_checkpoints_are_refused_not_loaded() {
    let config = tiny("CartPole-v0", 1_200);
    let dir = scratch_dir("hostile");
    let result = trained(train(&config, 3, &dir, None));
    let original = std::fs::read(dir.join("oracle.json")).unwrap();
    let refused = |dir: &Path, wanted: &str| {
        let error = load_oracle(dir).unwrap_err().to_string();
        assert!(error.contains(wanted), "{error}");
    };

    // Layer sizes whose parameter count, 8 × 2305843009213694536 + 3, wraps around to the
    // real one (4675).
    assert_eq!(params(&result.network).len(), 4675, "CartPole's default network");
    rewritten(&dir, |m| {
        m["network"]["sizes"] = serde_json::json!([4, 2305843009213694536u64, 3])
    });
    refused(&dir, "are too large");

    // A normaliser that divides by zero, or flips a channel.
    for std in [0.0, -1.0] {
        save_oracle(&dir, &config, 3, 1_200, &result.network).unwrap();
        rewritten(&dir, |m| {
            m["network"]["normalizer"]["std"][0] = serde_json::json!(std)
        });
        refused(&dir, "a finite mean and a positive, finite std are needed");
    }

    // A NaN weight.
    save_oracle(&dir, &config, 3, 1_200, &result.network).unwrap();
    let (manifest, mut store) = pirl_neural::Store::read::<serde_json::Value>(&dir, "oracle").unwrap();
    let mut weights = store.take("params", None).unwrap();
    weights[7] = f32::NAN;
    store.put("params", &weights);
    store.write(&dir, "oracle", &manifest).unwrap();
    refused(&dir, "tensor `params` holds NaN at index 7");

    // One flipped bit anywhere in either file.
    save_oracle(&dir, &config, 3, 1_200, &result.network).unwrap();
    let tensors = std::fs::read(dir.join("oracle.safetensors")).unwrap();
    let mut flipped = tensors.clone();
    *flipped.last_mut().unwrap() ^= 0x10;
    std::fs::write(dir.join("oracle.safetensors"), &flipped).unwrap();
    refused(&dir, "the tensors do not match their checksum");
    std::fs::write(dir.join("oracle.safetensors"), &tensors).unwrap();
    let manifest = std::fs::read(dir.join("oracle.json")).unwrap();
    let digit = manifest.iter().rposition(u8::is_ascii_digit).unwrap();
    let mut flipped = manifest.clone();
    flipped[digit] = if flipped[digit] == b'1' { b'2' } else { b'1' };
    std::fs::write(dir.join("oracle.json"), &flipped).unwrap();
    refused(&dir, "does not match its tensor file's checksum");

    // The manifest of one checkpoint beside the tensors of another.
    save_oracle(&dir, &config, 4, 1_200, &result.network).unwrap();
    std::fs::write(dir.join("oracle.json"), &original).unwrap();
    refused(&dir, "does not match its tensor file's checksum");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_same_checkpoint_is_written_as_the_same_bytes() {
    let mut store = pirl_neural::Store::default();
    store.put("q", &[0.5, -1.25, 3.0]);
    store.put("target", &[2.0; 5]);
    let manifest = serde_json::json!({"kind": "test", "steps": 7});
    // The safetensors crate takes the checksums as a `HashMap`, which each write orders anew.
    let written: Vec<(Vec<u8>, Vec<u8>)> = (0..8)
        .map(|k| {
            let dir = scratch_dir(&format!("same-bytes-{k}"));
            std::fs::create_dir_all(&dir).unwrap();
            store.write(&dir, "oracle", &manifest).unwrap();
            let files = (
                std::fs::read(dir.join("oracle.safetensors")).unwrap(),
                std::fs::read(dir.join("oracle.json")).unwrap(),
            );
            let (read_manifest, mut read) =
                pirl_neural::Store::read::<serde_json::Value>(&dir, "oracle").unwrap();
            assert_eq!(read_manifest, manifest);
            assert_eq!(read.take("q", Some(3)).unwrap(), [0.5, -1.25, 3.0]);
            std::fs::remove_dir_all(dir).unwrap();
            files
        })
        .collect();
    assert!(
        written.windows(2).all(|w| w[0] == w[1]),
        "every write gives the same bytes"
    );
    let header_length = u64::from_le_bytes(written[0].0[..8].try_into().unwrap());
    assert_eq!(header_length % 8, 0, "the tensors start aligned to 8 bytes");
}
