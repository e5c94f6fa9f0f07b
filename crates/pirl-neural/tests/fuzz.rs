//! Fuzzing checkpoint loading: an oracle's two files with random byte edits, truncations and
//! splices, and manifests with random values in every field. Loading must give a clear error
//! or a network that acts, never a panic or an unbounded allocation; and any change to what
//! either file says is refused, since both carry checksums (the one change that loads is white
//! space for white space in the tensor file's JSON header, which loads the original oracle).
//!
//! The test command runs a fixed budget on a fixed seed (`pirl_fuzz::budget`). To fuzz
//! longer, on fresh inputs: `PROPTEST_CASES=100000 cargo test --release -p pirl-neural --test fuzz`.
//! A failing input is kept by proptest in `fuzz.proptest-regressions` and replayed first by
//! every later run.

use pirl_core::{History, Policy, SplitMix64};
use pirl_neural::{
    load_oracle, save_oracle, Mlp, Network, NeuralPolicy, Normalizer, OracleConfig, OracleManifest,
    OutputActivation, QNetwork,
};
use proptest::prelude::*;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::OnceLock;

/// A CartPole oracle's files, as `save_oracle` writes them: (manifest, tensors).
fn original() -> &'static (Vec<u8>, Vec<u8>) {
    static FILES: OnceLock<(Vec<u8>, Vec<u8>)> = OnceLock::new();
    FILES.get_or_init(|| {
        let dir = scratch();
        let network = Network::Q(QNetwork {
            net: Mlp::new(&[4, 8, 3], OutputActivation::Linear, &mut SplitMix64::new(7)),
            normalizer: Normalizer::identity(4),
        });
        save_oracle(
            &dir,
            &OracleConfig::default_for("CartPole-v0").unwrap(),
            0,
            10,
            &network,
        )
        .unwrap();
        let read = |name: &str| std::fs::read(dir.join(name)).unwrap();
        let files = (read("oracle.json"), read("oracle.safetensors"));
        std::fs::remove_dir_all(dir).unwrap();
        files
    })
}

/// A directory of its own for each case (cases run one after another, tests in parallel).
fn scratch() -> PathBuf {
    static NEXT: AtomicUsize = AtomicUsize::new(0);
    let n = NEXT.fetch_add(1, Ordering::Relaxed);
    let dir = std::env::temp_dir().join(format!("pirl-fuzz-checkpoint-{}-{n}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn edited(mut bytes: Vec<u8>, edits: &[(prop::sample::Index, u8, u8)]) -> Vec<u8> {
    for (at, byte, kind) in edits {
        let i = at.index(bytes.len() + 1);
        match kind % 4 {
            0 if i < bytes.len() => bytes[i] ^= byte.max(&1),
            1 if i < bytes.len() => {
                bytes.remove(i);
            }
            2 => bytes.truncate(i),
            _ => bytes.insert(i, *byte),
        }
    }
    bytes
}

/// What an oracle that loads says and does: its manifest and its actions on a few
/// observations (so loading one must not panic when it acts).
type Loaded = (OracleManifest, Vec<pirl_core::Action>);

fn load(dir: &Path) -> Option<Loaded> {
    let (manifest, network) = load_oracle(dir).ok()?;
    let mut policy = NeuralPolicy::new(network);
    let actions = [[0.1, -0.2, 0.03, 0.5], [-2.0, 1.0, 0.2, -0.7], [0.0; 4]]
        .iter()
        .map(|observation| {
            let mut history = History::new(4, 1);
            history.reset(observation);
            policy.act(&history)
        })
        .collect();
    Some((manifest, actions))
}

/// The oracle the unedited files hold.
fn loaded_original() -> &'static Loaded {
    static LOADED: OnceLock<Loaded> = OnceLock::new();
    LOADED.get_or_init(|| {
        let dir = scratch();
        std::fs::write(dir.join("oracle.json"), &original().0).unwrap();
        std::fs::write(dir.join("oracle.safetensors"), &original().1).unwrap();
        let loaded = load(&dir).unwrap();
        std::fs::remove_dir_all(dir).unwrap();
        loaded
    })
}

proptest! {
    #![proptest_config(pirl_fuzz::budget(2000, 1))]

    #[test]
    fn edited_files_are_refused(
        in_manifest in any::<bool>(),
        edits in prop::collection::vec((any::<prop::sample::Index>(), any::<u8>(), any::<u8>()), 1..4),
    ) {
        let (manifest, tensors) = original().clone();
        let (manifest2, tensors2) = if in_manifest {
            (edited(manifest.clone(), &edits), tensors.clone())
        } else {
            (manifest.clone(), edited(tensors.clone(), &edits))
        };
        let dir = scratch();
        std::fs::write(dir.join("oracle.json"), &manifest2).unwrap();
        std::fs::write(dir.join("oracle.safetensors"), &tensors2).unwrap();
        let loaded = load(&dir);
        std::fs::remove_dir_all(&dir).unwrap();
        // An edit is refused, unless it changed nothing that is read (the tensor file's header
        // is JSON, padded with spaces that may become other white space): what loads is then
        // the original oracle, to the bit.
        if let Some(loaded) = loaded {
            prop_assert_eq!(&loaded, loaded_original(), "a changed checkpoint was loaded");
        }
    }

    #[test]
    fn manifests_with_any_values_are_checked(
        field in prop::sample::select(vec!["sizes", "mean", "std", "low", "seed", "step", "version"]),
        value in prop_oneof![
            Just(serde_json::json!(0)),
            Just(serde_json::json!(-1)),
            Just(serde_json::json!(1e300)),
            Just(serde_json::json!(18446744073709551615u64)),
            Just(serde_json::json!([])),
            Just(serde_json::json!([0, 0])),
            Just(serde_json::json!([4, 2305843009213693955u64, 3])),
            Just(serde_json::json!([1e30, -1e30, 0.0, 5.0])),
            Just(serde_json::json!(null)),
            Just(serde_json::json!("x")),
        ],
    ) {
        // Written with valid checksums, as a careless writer would: the values themselves are checked.
        let mut manifest: serde_json::Value = serde_json::from_slice(&original().0).unwrap();
        let network = &mut manifest["network"];
        match field {
            "sizes" => network["sizes"] = value,
            "mean" | "std" => network["normalizer"][field] = value,
            "low" => network["low"] = value,
            _ => manifest[field] = value,
        }
        let dir = scratch();
        std::fs::write(dir.join("oracle.json"), &original().0).unwrap();
        std::fs::write(dir.join("oracle.safetensors"), &original().1).unwrap();
        let (_, store) = pirl_neural::Store::read::<serde_json::Value>(&dir, "oracle").unwrap();
        store.write(&dir, "oracle", &manifest).unwrap();
        let _ = load(&dir);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
