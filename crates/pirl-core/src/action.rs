use serde::{Deserialize, Serialize};

/// What a policy returns and an environment accepts.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Action {
    /// The index of one of a discrete space's actions.
    Discrete(usize),
    /// One value per output of a continuous space, in the space's order.
    Continuous(Vec<f64>),
}
