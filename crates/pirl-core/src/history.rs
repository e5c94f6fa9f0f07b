/// The window length the paper uses: folds sum the last five readings of a sensor.
pub const DEFAULT_WINDOW: usize = 5;

/// The last `window` observations of every sensor, most recent last.
///
/// A history is what a policy reads. At the start of an episode it is filled by repeating the
/// first observation, so that `peek(h, -k)` and `fold(+, h)` are defined from the first step on,
/// as the paper's programs assume. Pushing an observation drops the oldest one; nothing is
/// allocated after construction.
#[derive(Clone, Debug, PartialEq)]
pub struct History {
    sensors: usize,
    window: usize,
    /// `window` rows of `sensors` readings, used as a ring: row `newest` is the latest.
    rows: Vec<f64>,
    newest: usize,
}

impl History {
    /// An empty history of `sensors` sensors over `window` steps (`window` is at least 1),
    /// filled with zeros until [`History::reset`] is called.
    pub fn new(sensors: usize, window: usize) -> Self {
        let window = window.max(1);
        Self {
            sensors,
            window,
            rows: vec![0.0; sensors * window],
            newest: 0,
        }
    }

    /// The number of sensors.
    pub fn sensors(&self) -> usize {
        self.sensors
    }

    /// The number of steps remembered.
    pub fn window(&self) -> usize {
        self.window
    }

    /// Starts an episode: every slot of the window holds `observation`.
    pub fn reset(&mut self, observation: &[f64]) {
        assert_eq!(
            observation.len(),
            self.sensors,
            "observation has the wrong length"
        );
        for row in self.rows.chunks_exact_mut(self.sensors.max(1)) {
            row.copy_from_slice(observation);
        }
        self.newest = 0;
    }

    /// Records the next observation, forgetting the oldest.
    pub fn push(&mut self, observation: &[f64]) {
        assert_eq!(
            observation.len(),
            self.sensors,
            "observation has the wrong length"
        );
        self.newest = (self.newest + 1) % self.window;
        let start = self.newest * self.sensors;
        self.rows[start..start + self.sensors].copy_from_slice(observation);
    }

    /// The reading of `sensor` `lag` steps ago: lag 0 is the latest, `window - 1` the oldest.
    ///
    /// # Panics
    /// If `sensor` or `lag` is out of range.
    pub fn get(&self, sensor: usize, lag: usize) -> f64 {
        self.row(lag)[sensor]
    }

    /// All sensors' readings `lag` steps ago.
    ///
    /// # Panics
    /// If `lag >= window`.
    pub fn row(&self, lag: usize) -> &[f64] {
        assert!(
            lag < self.window,
            "lag {lag} is beyond a window of {}",
            self.window
        );
        let row = (self.newest + self.window - lag) % self.window;
        &self.rows[row * self.sensors..(row + 1) * self.sensors]
    }

    /// The latest observation.
    pub fn latest(&self) -> &[f64] {
        self.row(0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reset_repeats_the_first_observation() {
        let mut h = History::new(2, 3);
        h.reset(&[1.0, 2.0]);
        for lag in 0..3 {
            assert_eq!(h.row(lag), &[1.0, 2.0]);
        }
    }

    #[test]
    fn push_keeps_the_most_recent_window() {
        let mut h = History::new(1, 3);
        h.reset(&[0.0]);
        for v in 1..=4 {
            h.push(&[f64::from(v)]);
        }
        assert_eq!(h.latest(), &[4.0]);
        assert_eq!(h.get(0, 1), 3.0);
        assert_eq!(h.get(0, 2), 2.0);
    }
}
