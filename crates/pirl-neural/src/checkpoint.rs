//! Checkpoints: named f32 tensors in a safetensors file beside a JSON manifest.
//!
//! Both files are written to temporary names and renamed into place, manifest last. The tensor
//! file's metadata holds a CRC-32 of the tensors and one of the manifest, so a flipped bit in
//! either file, or the halves of two checkpoints, are refused rather than loaded. Reading checks
//! every tensor's presence, type, length and finiteness, and says which is wrong. (Files from
//! before the checksums, without them, are read unchecked.)

use crate::mlp::{Mlp, OutputActivation};
use crate::normalize::Normalizer;
use crate::td3::Actor;
use crate::{Network, QNetwork};
use safetensors::tensor::{Dtype, TensorView};
use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use thiserror::Error;

/// Why a checkpoint could not be written or read.
#[derive(Debug, Error)]
pub enum CheckpointError {
    /// A file could not be read or written.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// What went wrong.
        source: std::io::Error,
    },
    /// The manifest is not valid JSON of the expected shape.
    #[error("{path}: {message}")]
    Manifest {
        /// The manifest file.
        path: PathBuf,
        /// What is wrong with it.
        message: String,
    },
    /// The tensor file is not valid safetensors, or lacks or misshapes a tensor.
    #[error("{path}: {message}")]
    Tensors {
        /// The tensor file.
        path: PathBuf,
        /// What is wrong with it.
        message: String,
    },
}

/// The tensor file's metadata keys of the checksums.
const TENSORS_CRC: &str = "pirl.crc32.tensors";
const MANIFEST_CRC: &str = "pirl.crc32.manifest";

/// Named one-dimensional f32 tensors.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Store {
    tensors: BTreeMap<String, Vec<f32>>,
    /// Where the tensors were read from, for error messages.
    source: PathBuf,
}

impl Store {
    /// Adds (or replaces) a tensor.
    pub fn put(&mut self, name: &str, values: &[f32]) {
        self.tensors.insert(name.to_string(), values.to_vec());
    }

    /// Removes and returns a tensor, checking its length when one is expected.
    pub fn take(&mut self, name: &str, len: Option<usize>) -> Result<Vec<f32>, CheckpointError> {
        let values = self
            .tensors
            .remove(name)
            .ok_or_else(|| self.error(format!("tensor `{name}` is missing")))?;
        match len {
            Some(len) if values.len() != len => Err(self.error(format!(
                "tensor `{name}` has {} values, {len} expected",
                values.len()
            ))),
            _ => Ok(values),
        }
    }

    fn error(&self, message: String) -> CheckpointError {
        CheckpointError::Tensors {
            path: self.source.clone(),
            message,
        }
    }

    /// Writes `dir/stem.safetensors` and `dir/stem.json`, atomically each.
    pub fn write(&self, dir: &Path, stem: &str, manifest: &impl Serialize) -> Result<(), CheckpointError> {
        let tensor_path = dir.join(format!("{stem}.safetensors"));
        let bytes: Vec<(String, Vec<u8>, usize)> = self
            .tensors
            .iter()
            .map(|(name, values)| {
                (
                    name.clone(),
                    values.iter().flat_map(|v| v.to_le_bytes()).collect(),
                    values.len(),
                )
            })
            .collect();
        let views = bytes
            .iter()
            .map(|(name, data, len)| {
                TensorView::new(Dtype::F32, vec![*len], data)
                    .map(|view| (name.clone(), view))
                    .map_err(|e| CheckpointError::Tensors {
                        path: tensor_path.clone(),
                        message: e.to_string(),
                    })
            })
            .collect::<Result<Vec<_>, _>>()?;
        let manifest_path = dir.join(format!("{stem}.json"));
        let text = serde_json::to_vec_pretty(manifest).map_err(|e| CheckpointError::Manifest {
            path: manifest_path.clone(),
            message: e.to_string(),
        })?;
        let checksums = std::collections::HashMap::from([
            (TENSORS_CRC.to_string(), self.checksum().to_string()),
            (MANIFEST_CRC.to_string(), crc32fast::hash(&text).to_string()),
        ]);
        let serialized = safetensors::serialize(views, Some(checksums))
            .map_err(|e| e.to_string())
            .and_then(with_ordered_header)
            .map_err(|message| CheckpointError::Tensors {
                path: tensor_path.clone(),
                message,
            })?;
        // The two files land together: a run ended between them would leave a checkpoint whose
        // halves disagree.
        let _whole = pirl_core::stop::hold();
        write_atomically(&tensor_path, &serialized)?;
        write_atomically(&manifest_path, &text)
    }

    /// The CRC-32 of every tensor's name and values, in name order.
    fn checksum(&self) -> u32 {
        let mut hasher = crc32fast::Hasher::new();
        for (name, values) in &self.tensors {
            hasher.update(name.as_bytes());
            hasher.update(&(values.len() as u64).to_le_bytes());
            for v in values {
                hasher.update(&v.to_le_bytes());
            }
        }
        hasher.finalize()
    }

    /// Reads `dir/stem.json` as `M` and `dir/stem.safetensors`.
    pub fn read<M: DeserializeOwned>(dir: &Path, stem: &str) -> Result<(M, Store), CheckpointError> {
        let manifest_path = dir.join(format!("{stem}.json"));
        let text = std::fs::read(&manifest_path).map_err(|source| CheckpointError::Io {
            path: manifest_path.clone(),
            source,
        })?;
        let tensor_path = dir.join(format!("{stem}.safetensors"));
        let bytes = std::fs::read(&tensor_path).map_err(|source| CheckpointError::Io {
            path: tensor_path.clone(),
            source,
        })?;
        let bad = |message: String| CheckpointError::Tensors {
            path: tensor_path.clone(),
            message,
        };
        let (_, header) = safetensors::SafeTensors::read_metadata(&bytes)
            .map_err(|e| bad(format!("not a safetensors file: {e}")))?;
        // A file with metadata carries both checksums; one without any is from before them.
        let checksums = match header.metadata() {
            None => None,
            Some(metadata) => match (metadata.get(TENSORS_CRC), metadata.get(MANIFEST_CRC)) {
                (Some(tensors), Some(manifest)) => Some((tensors.clone(), manifest.clone())),
                _ => return Err(bad("the checksums are missing: the file is damaged".into())),
            },
        };
        if let Some((_, crc)) = &checksums {
            if *crc != crc32fast::hash(&text).to_string() {
                return Err(CheckpointError::Manifest {
                    path: manifest_path,
                    message: "does not match its tensor file's checksum: damaged, or from another checkpoint"
                        .into(),
                });
            }
        }
        let manifest = serde_json::from_slice(&text).map_err(|e| CheckpointError::Manifest {
            path: manifest_path.clone(),
            message: e.to_string(),
        })?;
        let file = safetensors::SafeTensors::deserialize(&bytes)
            .map_err(|e| bad(format!("not a safetensors file: {e}")))?;
        let mut store = Store {
            tensors: BTreeMap::new(),
            source: tensor_path.clone(),
        };
        for (name, view) in file.tensors() {
            if view.dtype() != Dtype::F32 {
                return Err(bad(format!("tensor `{name}` is {:?}, not F32", view.dtype())));
            }
            let values: Vec<f32> = view
                .data()
                .chunks_exact(4)
                .map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]]))
                .collect();
            if let Some(i) = values.iter().position(|v| !v.is_finite()) {
                return Err(bad(format!("tensor `{name}` holds {} at index {i}", values[i])));
            }
            store.tensors.insert(name, values);
        }
        if let Some((crc, _)) = &checksums {
            if *crc != store.checksum().to_string() {
                return Err(bad(
                    "the tensors do not match their checksum: the file is damaged".into(),
                ));
            }
        }
        Ok((manifest, store))
    }
}

/// A safetensors file's bytes with its header written again, its keys in order: the crate
/// takes the metadata as a `HashMap`, whose order differs from one run to the next, and the
/// same checkpoint should be the same bytes.
fn with_ordered_header(file: Vec<u8>) -> Result<Vec<u8>, String> {
    let length = file
        .get(..8)
        .map(|b| u64::from_le_bytes(b.try_into().expect("8 bytes")) as usize)
        .filter(|&n| n <= file.len() - 8)
        .ok_or("safetensors wrote no header")?;
    // `serde_json::Map` is ordered by key.
    let header: serde_json::Value =
        serde_json::from_slice(&file[8..8 + length]).map_err(|e| e.to_string())?;
    let mut text = serde_json::to_vec(&header).map_err(|e| e.to_string())?;
    // Padded with spaces, as safetensors pads it, so that the data stays aligned to 8 bytes.
    text.resize(text.len().next_multiple_of(8), b' ');
    let mut ordered = Vec::with_capacity(8 + text.len() + file.len() - 8 - length);
    ordered.extend_from_slice(&(text.len() as u64).to_le_bytes());
    ordered.extend_from_slice(&text);
    ordered.extend_from_slice(&file[8 + length..]);
    Ok(ordered)
}

fn write_atomically(path: &Path, bytes: &[u8]) -> Result<(), CheckpointError> {
    pirl_core::write_atomically(path, bytes).map_err(|source| CheckpointError::Io {
        path: path.to_path_buf(),
        source,
    })
}

/// An agent's part of a manifest, read back as `T`.
pub(crate) fn agent_meta<T: DeserializeOwned>(meta: serde_json::Value) -> Result<T, CheckpointError> {
    serde_json::from_value(meta).map_err(|e| CheckpointError::Manifest {
        path: "the agent's state".into(),
        message: e.to_string(),
    })
}

/// How a network is described in a manifest; its parameters go in the tensor file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum NetworkMeta {
    /// A dueling Q-network.
    Q {
        /// Layer sizes, input first.
        sizes: Vec<usize>,
        /// The observation normaliser.
        normalizer: Normalizer,
    },
    /// A deterministic actor.
    Actor {
        /// Layer sizes, input first.
        sizes: Vec<usize>,
        /// The observation normaliser.
        normalizer: Normalizer,
        /// Action lower bounds.
        low: Vec<f64>,
        /// Action upper bounds.
        high: Vec<f64>,
    },
}

impl Network {
    /// Puts the parameters under `name` and returns the description for the manifest.
    pub fn save(&self, store: &mut Store, name: &str) -> NetworkMeta {
        match self {
            Network::Q(q) => {
                store.put(name, &q.net.params);
                NetworkMeta::Q {
                    sizes: q.net.sizes().to_vec(),
                    normalizer: q.normalizer.clone(),
                }
            }
            Network::Actor(actor) => {
                store.put(name, &actor.net.params);
                NetworkMeta::Actor {
                    sizes: actor.net.sizes().to_vec(),
                    normalizer: actor.normalizer.clone(),
                    low: actor.low.clone(),
                    high: actor.high.clone(),
                }
            }
        }
    }

    /// The network `meta` describes, with the parameters under `name`.
    pub fn load(meta: &NetworkMeta, store: &mut Store, name: &str) -> Result<Self, CheckpointError> {
        let (sizes, output) = match meta {
            NetworkMeta::Q { sizes, .. } => (sizes, OutputActivation::Linear),
            NetworkMeta::Actor { sizes, .. } => (sizes, OutputActivation::Tanh),
        };
        if sizes.len() < 2 || sizes.contains(&0) {
            return Err(store.error(format!("network `{name}` has layer sizes {sizes:?}")));
        }
        // Checked, so that no sizes can wrap around to the length of the tensor at hand.
        let count = sizes
            .windows(2)
            .try_fold(0usize, |sum, w| {
                w[0].checked_mul(w[1])?.checked_add(w[1])?.checked_add(sum)
            })
            .ok_or_else(|| store.error(format!("network `{name}`'s layer sizes {sizes:?} are too large")))?;
        let params = store.take(name, Some(count))?;
        let net = Mlp::from_params(sizes, output, params).expect("length checked");
        let check = |normalizer: &Normalizer| {
            if normalizer.mean.len() != sizes[0] || normalizer.std.len() != sizes[0] {
                Err(store.error(format!(
                    "network `{name}`'s normaliser does not have {} channels",
                    sizes[0]
                )))
            } else if let Some(i) = (0..sizes[0]).find(|&i| {
                !(normalizer.mean[i].is_finite() && normalizer.std[i].is_finite() && normalizer.std[i] > 0.0)
            }) {
                Err(store.error(format!(
                    "network `{name}`'s normaliser has mean {} and std {} in channel {i}: a finite mean and a positive, finite std are needed",
                    normalizer.mean[i], normalizer.std[i]
                )))
            } else {
                Ok(normalizer.clone())
            }
        };
        Ok(match meta {
            NetworkMeta::Q { normalizer, .. } => Network::Q(QNetwork {
                normalizer: check(normalizer)?,
                net,
            }),
            NetworkMeta::Actor {
                normalizer,
                low,
                high,
                ..
            } => {
                if low.len() != net.outputs() || high.len() != net.outputs() {
                    return Err(store.error(format!(
                        "network `{name}`'s action bounds do not have {} outputs",
                        net.outputs()
                    )));
                }
                if let Some(i) =
                    (0..low.len()).find(|&i| !(low[i].is_finite() && high[i].is_finite() && low[i] < high[i]))
                {
                    return Err(store.error(format!(
                        "network `{name}`'s action bounds [{}, {}] for output {i} are not a finite range",
                        low[i], high[i]
                    )));
                }
                Network::Actor(Actor {
                    normalizer: check(normalizer)?,
                    net,
                    low: low.clone(),
                    high: high.clone(),
                })
            }
        })
    }
}
