//! Checkpoints: named f32 tensors in a safetensors file beside a JSON manifest.
//!
//! Both files are written to temporary names and renamed into place, manifest last, so a
//! checkpoint is either the old one or the new one, never half of each. Reading checks every
//! tensor's presence, type and length, and says which is wrong.

use crate::mlp::{Mlp, Output};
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
        let serialized = safetensors::serialize(views, None).map_err(|e| CheckpointError::Tensors {
            path: tensor_path.clone(),
            message: e.to_string(),
        })?;
        write_atomically(&tensor_path, &serialized)?;
        let manifest_path = dir.join(format!("{stem}.json"));
        let text = serde_json::to_vec_pretty(manifest).map_err(|e| CheckpointError::Manifest {
            path: manifest_path.clone(),
            message: e.to_string(),
        })?;
        write_atomically(&manifest_path, &text)
    }

    /// Reads `dir/stem.json` as `M` and `dir/stem.safetensors`.
    pub fn read<M: DeserializeOwned>(dir: &Path, stem: &str) -> Result<(M, Store), CheckpointError> {
        let manifest_path = dir.join(format!("{stem}.json"));
        let text = std::fs::read(&manifest_path).map_err(|source| CheckpointError::Io {
            path: manifest_path.clone(),
            source,
        })?;
        let manifest = serde_json::from_slice(&text).map_err(|e| CheckpointError::Manifest {
            path: manifest_path.clone(),
            message: e.to_string(),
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
            let values = view
                .data()
                .chunks_exact(4)
                .map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]]))
                .collect();
            store.tensors.insert(name, values);
        }
        Ok((manifest, store))
    }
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
            NetworkMeta::Q { sizes, .. } => (sizes, Output::Linear),
            NetworkMeta::Actor { sizes, .. } => (sizes, Output::Tanh),
        };
        if sizes.len() < 2 || sizes.contains(&0) {
            return Err(store.error(format!("network `{name}` has layer sizes {sizes:?}")));
        }
        let count = sizes.windows(2).map(|w| w[0] * w[1] + w[1]).sum();
        let params = store.take(name, Some(count))?;
        let net = Mlp::from_params(sizes, output, params).expect("length checked");
        let check = |normalizer: &Normalizer| {
            if normalizer.mean.len() != sizes[0] || normalizer.std.len() != sizes[0] {
                Err(store.error(format!(
                    "network `{name}`'s normaliser does not have {} channels",
                    sizes[0]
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
