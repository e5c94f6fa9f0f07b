//! Argument checks shared by the commands, as clap value parsers: a bad value is refused
//! before the command runs, with the argument's name and exit code 2, like any other usage
//! error. Counts are bounded where a larger one would run for days without a word.

use std::ops::RangeInclusive;

/// Episodes a command will run: beyond a million, a run takes days.
pub fn episodes(text: &str) -> Result<usize, String> {
    whole_in(text, 1..=1_000_000)
}

/// Programs a tuning scores, each over its episodes: none at all is a choice too; beyond a
/// million, a run takes days.
pub fn evaluations(text: &str) -> Result<usize, String> {
    whole_in(text, 0..=1_000_000)
}

/// Laps of a race.
pub fn laps(text: &str) -> Result<usize, String> {
    whole_in(text, 1..=1_000)
}

/// Steps, histories or iterations: at least one.
pub fn count(text: &str) -> Result<usize, String> {
    whole_in(text, 1..=1_000_000_000)
}

/// A duration in seconds: positive, finite, and within a year.
pub fn seconds(text: &str) -> Result<f64, String> {
    let value = number(text)?;
    if value > 0.0 && value <= 365.0 * 86_400.0 {
        Ok(value)
    } else {
        Err(format!(
            "`{text}` is not a positive number of seconds within a year"
        ))
    }
}

/// A positive, finite number.
pub fn positive(text: &str) -> Result<f64, String> {
    let value = number(text)?;
    if value > 0.0 {
        Ok(value)
    } else {
        Err(format!("`{text}` is not a positive number"))
    }
}

/// A finite number, 0 or more.
pub fn non_negative(text: &str) -> Result<f64, String> {
    let value = number(text)?;
    if value >= 0.0 {
        Ok(value)
    } else {
        Err(format!("`{text}` is not a number of 0 or more"))
    }
}

/// A probability, from 0 to 1.
pub fn probability(text: &str) -> Result<f64, String> {
    let value = number(text)?;
    if (0.0..=1.0).contains(&value) {
        Ok(value)
    } else {
        Err(format!("`{text}` is not a probability from 0 to 1"))
    }
}

/// A fraction from 0 up to (not including) 1.
pub fn fraction(text: &str) -> Result<f64, String> {
    let value = number(text)?;
    if (0.0..1.0).contains(&value) {
        Ok(value)
    } else {
        Err(format!("`{text}` is not a fraction from 0 up to 1"))
    }
}

fn number(text: &str) -> Result<f64, String> {
    match text.trim().parse::<f64>() {
        Ok(value) if value.is_finite() => Ok(value),
        _ => Err(format!("`{text}` is not a finite number")),
    }
}

fn whole_in(text: &str, range: RangeInclusive<usize>) -> Result<usize, String> {
    match text.trim().parse::<usize>() {
        Ok(value) if range.contains(&value) => Ok(value),
        _ => Err(format!(
            "`{text}` is not a whole number from {} to {}",
            range.start(),
            range.end()
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_past_what_can_run_are_refused() {
        assert_eq!(episodes("100"), Ok(100));
        for bad in ["0", "1000000000000", "-1", "x", ""] {
            assert!(episodes(bad).is_err(), "{bad}");
        }
        assert_eq!(seconds("0.5"), Ok(0.5));
        for bad in ["inf", "NaN", "0", "-1", "1e300"] {
            assert!(seconds(bad).is_err(), "{bad}");
        }
        assert!(probability("1.5").is_err() && probability("nan").is_err());
        assert!(positive("inf").is_err() && positive("0").is_err());
        assert_eq!(laps("3"), Ok(3));
    }
}
