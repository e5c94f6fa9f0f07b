//! Verification from Python: a program's properties proved or refuted with a concrete history,
//! and the tightest bounds of its outputs and their changes, by symbolic execution into Z3, as
//! `pirl verify` does.

use crate::errors::pirl_error;
use crate::options::env_spec;
use crate::program::Program;
use crate::signals::run_watching_signals;
use pirl_core::{EnvFactory, DEFAULT_WINDOW};
use pirl_smt::{
    bounds as tightest_bounds, contradictory, prove, sensors_read, smoothness as tightest_changes, Extremum,
    Outcome, Property, Range, Subject, Verdict, VerifyError,
};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// What `verify` found.
#[pyclass(module = "pirl._pirl", frozen, get_all)]
pub struct Verification {
    /// Every goal was proved.
    proved: bool,
    /// The assumptions contradict each other, so every goal holds vacuously.
    contradictory: bool,
    /// The sensors the histories held, in channel order.
    sensors: Vec<String>,
    /// The program's window.
    window: usize,
    /// Per goal, a dict of `goal`, `line`, `result` (`proved`, `counterexample` or `unknown`),
    /// `seconds`, and for a counterexample its `readings` (per sensor, oldest first), the
    /// `outputs` and `next_outputs` there, and `replay_violates` (whether the interpreter's
    /// float64 run violates it too); for an unknown one, the solver's `reason`.
    goals: Vec<Py<PyDict>>,
    /// Per output, its tightest range: a dict of `quantity`, `low`, `high` (`None` where
    /// unbounded or unknown), `low_kind` and `high_kind` (`attained`, `approached`, `bound`,
    /// `unbounded` or `unknown`) and `seconds`.
    bounds: Vec<Py<PyDict>>,
    /// Per output, the tightest range of its change from one step to the next, likewise.
    smoothness: Vec<Py<PyDict>>,
}

#[pymethods]
impl Verification {
    fn __repr__(&self) -> String {
        format!(
            "Verification(proved={}, goals={}, sensors={:?}, window={})",
            if self.proved { "True" } else { "False" },
            self.goals.len(),
            self.sensors,
            self.window
        )
    }
}

fn goal_dict<'py>(py: Python<'py>, verdict: &Verdict) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("goal", &verdict.goal)?;
    d.set_item("line", verdict.pos.line)?;
    d.set_item("seconds", verdict.seconds)?;
    match &verdict.outcome {
        Outcome::Proved => d.set_item("result", "proved")?,
        Outcome::Unknown(reason) => {
            d.set_item("result", "unknown")?;
            d.set_item("reason", reason)?;
        }
        Outcome::Refuted(c) => {
            d.set_item("result", "counterexample")?;
            d.set_item("readings", &c.readings)?;
            d.set_item("outputs", &c.outputs)?;
            d.set_item("next_outputs", &c.next_outputs)?;
            d.set_item("replay_violates", c.replay_violates)?;
        }
    }
    Ok(d)
}

fn range_dict<'py>(py: Python<'py>, range: &Range) -> PyResult<Bound<'py, PyDict>> {
    let split = |e: Extremum| match e {
        Extremum::Attained(v) => (Some(v), "attained"),
        Extremum::Approached(v) => (Some(v), "approached"),
        Extremum::Bound(v) => (Some(v), "bound"),
        Extremum::Unbounded => (None, "unbounded"),
        Extremum::Unknown => (None, "unknown"),
    };
    let (low, low_kind) = split(range.low);
    let (high, high_kind) = split(range.high);
    let d = PyDict::new(py);
    d.set_item("quantity", &range.quantity)?;
    d.set_item("low", low)?;
    d.set_item("high", high)?;
    d.set_item("low_kind", low_kind)?;
    d.set_item("high_kind", high_kind)?;
    d.set_item("seconds", range.seconds)?;
    Ok(d)
}

/// Verifies `program` against `property` (a property file's text: `assume …` and `prove …`
/// lines), and computes the tightest bounds of its outputs (`bounds`) and of their change
/// between steps (`smoothness`) under the property's assumptions. The histories hold the
/// sensors the program and the property read, in the channel order of `env` (a pirl
/// environment's id, else the program's header's), or of `sensors` when given. Each solver
/// question may take `timeout` seconds; Ctrl-C stops it within seconds.
#[pyfunction]
#[pyo3(signature = (program, property=None, env=None, sensors=None, bounds=false, smoothness=false, timeout=10.0))]
#[allow(clippy::too_many_arguments)]
pub fn verify(
    py: Python<'_>,
    program: &Program,
    property: Option<&str>,
    env: Option<String>,
    sensors: Option<Vec<String>>,
    bounds: bool,
    smoothness: bool,
    timeout: f64,
) -> PyResult<Verification> {
    let program = program.inner();
    let property = match property {
        Some(text) => Property::parse(text).map_err(|e| pirl_error(format!("the property:{e}")))?,
        None => Property {
            assumptions: Vec::new(),
            goals: Vec::new(),
        },
    };
    if property.goals.is_empty() && !bounds && !smoothness {
        return Err(pirl_error(
            "nothing to do: give a property with `prove` goals, or bounds=True or smoothness=True",
        ));
    }
    if timeout.is_nan() || timeout <= 0.0 {
        return Err(pirl_error("timeout must be a positive number of seconds"));
    }
    let channels = match (sensors, env.or_else(|| program.header.env.clone())) {
        (Some(sensors), _) => Some(sensors),
        (None, Some(id)) => Some(env_spec(&id, None)?.make().observation_space().names().to_vec()),
        (None, None) => None,
    };
    let sensors = sensors_read(program, &property, channels.as_deref())
        .map_err(|e| pirl_error(format!("{e} with env= or sensors=")))?;
    let window = program.header.window.unwrap_or(DEFAULT_WINDOW);
    let timeout_ms = (timeout * 1000.0).min(f64::from(u32::MAX)) as u32;
    let (answers, signal) = run_watching_signals(py, || {
        let subject = Subject {
            program,
            sensors: &sensors,
            window,
        };
        let verdicts = prove(&subject, &property, timeout_ms)?;
        let ranges = if bounds {
            tightest_bounds(&subject, &property.assumptions, timeout_ms)?
        } else {
            Vec::new()
        };
        let changes = if smoothness {
            tightest_changes(&subject, &property.assumptions, timeout_ms)?
        } else {
            Vec::new()
        };
        let vacuous =
            !property.assumptions.is_empty() && contradictory(&subject, &property, timeout_ms)? == Some(true);
        Ok::<_, VerifyError>((verdicts, ranges, changes, vacuous))
    })?;
    let (verdicts, ranges, changes, vacuous) = match (answers, signal) {
        (Ok(answers), None) => answers,
        (_, Some(signal)) => return Err(signal),
        (Err(e @ VerifyError::Property(_)), None) => return Err(pirl_error(format!("the property:{e}"))),
        (Err(e), None) => return Err(pirl_error(e)),
    };
    Ok(Verification {
        proved: verdicts.iter().all(|v| v.outcome == Outcome::Proved),
        contradictory: vacuous,
        goals: verdicts
            .iter()
            .map(|v| goal_dict(py, v).map(Bound::unbind))
            .collect::<PyResult<_>>()?,
        bounds: ranges
            .iter()
            .map(|r| range_dict(py, r).map(Bound::unbind))
            .collect::<PyResult<_>>()?,
        smoothness: changes
            .iter()
            .map(|r| range_dict(py, r).map(Bound::unbind))
            .collect::<PyResult<_>>()?,
        sensors,
        window,
    })
}
