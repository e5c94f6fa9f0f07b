//! A loop's rounds in a directory, written after every round, to read back and resume from:
//!
//! - `propel.json`: what the loop is (the environment and its seed), so that a directory is
//!   resumed only by the run that wrote it;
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
    /// Whatever else tells this loop from another in the same directory (a table's stage
    /// key: its start, budget and projection); none for `pirl propel`'s loops.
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

    fn text(&self) -> String {
        format!("{} from seed {}", self.env, self.seed)
    }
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
            found: found.text(),
            expected: identity.text(),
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
