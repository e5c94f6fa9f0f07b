//! A loop's rounds in a directory, written after every round, to read back and resume from:
//!
//! - `propel.json`: what the loop is (the environment, its seed, and a key of whatever else
//!   shapes its rounds), so that a directory is resumed only by the loop that wrote it;
//! - `rounds.jsonl`: the round log, one [`Round`] per line, the start's first;
//! - `program.pirl`: the best program, and `program-rounded.pirl`, the same with its constants
//!   rounded;
//! - `q.{json,safetensors}`: for discrete actions, the last round's Q-network.
//!
//! Each file is written whole through a temporary one, so an interrupted write leaves the
//! last round's files.

use crate::propel::{PropelState, Round};
use pirl_core::write_atomically;
use pirl_lang::{parse_program, Style};
use pirl_neural::{CheckpointError, Network, NetworkMeta, Store};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use thiserror::Error;

/// The round log's file.
pub const ROUNDS_FILE: &str = "rounds.jsonl";
/// The best program's file.
pub const PROGRAM_FILE: &str = "program.pirl";
/// The best program's file, its constants rounded.
pub const ROUNDED_FILE: &str = "program-rounded.pirl";
/// The loop's description.
pub const MANIFEST_FILE: &str = "propel.json";
/// The stem of the Q-network's files.
pub const Q_FILE: &str = "q";

/// Why a saved loop could not be written or read.
#[derive(Debug, Error)]
pub enum StoreError {
    /// A file could not be read or written.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// What went wrong.
        source: std::io::Error,
    },
    /// A file does not hold what it should.
    #[error("{path}: {message}")]
    Malformed {
        /// The file.
        path: PathBuf,
        /// What is wrong with it.
        message: String,
    },
    /// The directory holds another loop's rounds.
    #[error("{path} holds the rounds of a loop on {found}, not of this one on {expected}")]
    Another {
        /// The manifest.
        path: PathBuf,
        /// What it describes.
        found: String,
        /// What this run is.
        expected: String,
    },
    /// The Q-network's files could not be written or read.
    #[error(transparent)]
    Checkpoint(#[from] CheckpointError),
}

/// What a loop is, as `propel.json` says.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LoopIdentity {
    /// Always `pirl-propel`.
    pub format: String,
    /// The environment, as its id and options name it.
    pub env: String,
    /// The loop's seed.
    pub seed: u64,
    /// Whatever else tells this loop from another in the same directory: a table's stage key
    /// (its start, budget and projection), or `pirl propel`'s start and settings; none if
    /// nothing else does.
    #[serde(default, skip_serializing_if = "serde_json::Value::is_null")]
    pub key: serde_json::Value,
}

impl LoopIdentity {
    /// The identity of a loop on `env` from `seed`.
    pub fn new(env: impl Into<String>, seed: u64) -> Self {
        Self {
            format: "pirl-propel".into(),
            env: env.into(),
            seed,
            key: serde_json::Value::Null,
        }
    }

    /// The same loop told apart from others by `key` too.
    pub fn with_key(self, key: serde_json::Value) -> Self {
        Self { key, ..self }
    }

    /// The loop as an error names it beside `other`: its environment and seed, and the fields
    /// of its key in which it differs from `other`'s (a plain value as it is, a nested one by
    /// its name alone).
    fn text_beside(&self, other: &LoopIdentity) -> String {
        let mut text = format!("{} from seed {}", self.env, self.seed);
        let names: std::collections::BTreeSet<&String> = [&self.key, &other.key]
            .into_iter()
            .filter_map(serde_json::Value::as_object)
            .flat_map(|fields| fields.keys())
            .filter(|name| key_field(&self.key, name) != key_field(&other.key, name))
            .collect();
        let mut differing: Vec<String> = names
            .into_iter()
            .map(|name| match key_field(&self.key, name) {
                Some(serde_json::Value::Object(_) | serde_json::Value::Array(_)) => format!("another {name}"),
                Some(value) => format!("{name} {value}"),
                None => format!("no {name}"),
            })
            .collect();
        if differing.is_empty() && self.key != other.key {
            differing.push("another key".into());
        }
        if !differing.is_empty() {
            text.push_str(" with ");
            text.push_str(&differing.join(", "));
        }
        text
    }
}

/// A key's field `name`, if the key is an object with one.
fn key_field<'k>(key: &'k serde_json::Value, name: &str) -> Option<&'k serde_json::Value> {
    key.as_object().and_then(|fields| fields.get(name))
}

/// The Q-network's manifest.
#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct QManifest {
    network: NetworkMeta,
}

fn io(path: &Path) -> impl FnOnce(std::io::Error) -> StoreError + '_ {
    move |source| StoreError::Io {
        path: path.to_path_buf(),
        source,
    }
}

/// Writes `state` into `dir` as the loop `identity` (the directory must exist).
pub fn save(dir: &Path, identity: &LoopIdentity, state: &PropelState) -> Result<(), StoreError> {
    let manifest = dir.join(MANIFEST_FILE);
    let json = serde_json::to_string_pretty(identity).expect("plain data serialises");
    write_atomically(&manifest, json.as_bytes()).map_err(io(&manifest))?;
    if let Some(q) = &state.q {
        let mut store = Store::default();
        let network = Network::Q(q.clone()).save(&mut store, "q");
        store.write(dir, Q_FILE, &QManifest { network })?;
    }
    for (file, program) in [(PROGRAM_FILE, &state.best), (ROUNDED_FILE, &state.rounded)] {
        let path = dir.join(file);
        write_atomically(&path, program.to_text(Style::Paper).as_bytes()).map_err(io(&path))?;
    }
    // The log last: a round counts once its log line is in.
    let mut log = String::new();
    for round in &state.rounds {
        log.push_str(&serde_json::to_string(round).expect("plain data serialises"));
        log.push('\n');
    }
    let rounds = dir.join(ROUNDS_FILE);
    write_atomically(&rounds, log.as_bytes()).map_err(io(&rounds))
}

/// The loop saved in `dir`, if there is one, after checking that it is `identity`'s.
pub fn load(dir: &Path, identity: &LoopIdentity) -> Result<Option<PropelState>, StoreError> {
    let rounds_path = dir.join(ROUNDS_FILE);
    if !rounds_path.exists() {
        return Ok(None);
    }
    let manifest_path = dir.join(MANIFEST_FILE);
    let text = std::fs::read_to_string(&manifest_path).map_err(io(&manifest_path))?;
    let found: LoopIdentity = serde_json::from_str(&text).map_err(|e| StoreError::Malformed {
        path: manifest_path.clone(),
        message: e.to_string(),
    })?;
    if &found != identity {
        return Err(StoreError::Another {
            path: manifest_path,
            found: found.text_beside(identity),
            expected: identity.text_beside(&found),
        });
    }
    let log = std::fs::read_to_string(&rounds_path).map_err(io(&rounds_path))?;
    let rounds = log
        .lines()
        .enumerate()
        .map(|(i, line)| {
            serde_json::from_str::<Round>(line).map_err(|e| StoreError::Malformed {
                path: rounds_path.clone(),
                message: format!("line {}: {e}", i + 1),
            })
        })
        .collect::<Result<Vec<_>, _>>()?;
    if rounds.is_empty() {
        return Ok(None);
    }
    let read_program = |file: &str| {
        let path = dir.join(file);
        let text = std::fs::read_to_string(&path).map_err(io(&path))?;
        parse_program(&text).map_err(|e| StoreError::Malformed {
            path: path.clone(),
            message: e.to_string(),
        })
    };
    let (best, rounded) = (read_program(PROGRAM_FILE)?, read_program(ROUNDED_FILE)?);
    let q = if dir.join(format!("{Q_FILE}.json")).exists() {
        let (manifest, mut store): (QManifest, Store) = Store::read(dir, Q_FILE)?;
        match Network::load(&manifest.network, &mut store, "q")? {
            Network::Q(q) => Some(q),
            Network::Actor(_) => {
                return Err(StoreError::Malformed {
                    path: dir.join(format!("{Q_FILE}.json")),
                    message: "holds an actor, not a Q-network".into(),
                })
            }
        }
    } else {
        None
    };
    Ok(Some(PropelState {
        rounds,
        best,
        rounded,
        q,
    }))
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn another_loop_is_named_by_the_settings_it_differs_in() {
        let saved = LoopIdentity::new("CartPole-v0", 0).with_key(json!({
            "start": "if x > 0 then 1 else 0",
            "q_gap": 1.0,
            "projection": {"episodes": 500},
        }));
        let this = LoopIdentity::new("CartPole-v0", 0).with_key(json!({
            "start": "if x > 0 then 1 else 0",
            "q_gap": 0.5,
            "projection": {"episodes": 5},
            "smoke": true,
        }));
        assert_eq!(
            saved.text_beside(&this),
            "CartPole-v0 from seed 0 with another projection, q_gap 1.0, no smoke"
        );
        assert_eq!(
            this.text_beside(&saved),
            "CartPole-v0 from seed 0 with another projection, q_gap 0.5, smoke true"
        );
        let unkeyed = LoopIdentity::new("CartPole-v0", 1);
        assert_eq!(
            unkeyed.text_beside(&LoopIdentity::new("CartPole-v0", 2)),
            "CartPole-v0 from seed 1"
        );
        assert_eq!(
            LoopIdentity::new("CartPole-v0", 1)
                .with_key(json!(3))
                .text_beside(&unkeyed),
            "CartPole-v0 from seed 1 with another key"
        );
    }
}
