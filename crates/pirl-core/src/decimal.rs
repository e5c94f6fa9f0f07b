//! Numbers as people read them: to a fixed number of decimals, trailing zeros dropped, so that
//! `101.08` prints as `101.08` and not `101.07999999999998`, and `2.000` as `2`.

/// `v` with at most `places` decimals, trailing zeros (and a bare point) dropped; `-0` is `0`.
pub fn trimmed_decimal(v: f64, places: usize) -> String {
    let text = format!("{v:.places$}");
    let text = if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.')
    } else {
        &text
    };
    if text == "-0" {
        "0".into()
    } else {
        text.into()
    }
}

/// `v` rounded to `places` decimals, for reports whose numbers are printed by the shortest
/// text that reads back the same float: `rounded(271.06000000000006, 3)` prints as `271.06`.
/// Non-finite values pass through.
pub fn rounded(v: f64, places: usize) -> f64 {
    if !v.is_finite() {
        return v;
    }
    trimmed_decimal(v, places).parse().unwrap_or(v)
}

/// Serialisers for reports' numbers, rounded to `P` decimals as [`rounded`] rounds them: for
/// fields marked `#[serde(serialize_with = "pirl_core::round_to::one::<3, _>")]`.
pub mod round_to {
    use super::rounded;
    use serde::Serializer;

    /// One number.
    pub fn one<const P: usize, S: Serializer>(v: &f64, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_f64(rounded(*v, P))
    }

    /// A number or none.
    pub fn option<const P: usize, S: Serializer>(v: &Option<f64>, s: S) -> Result<S::Ok, S::Error> {
        match v {
            Some(v) => s.serialize_some(&rounded(*v, P)),
            None => s.serialize_none(),
        }
    }

    /// A list of numbers.
    pub fn list<const P: usize, S: Serializer>(v: &[f64], s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq(v.iter().map(|&v| rounded(v, P)))
    }

    /// A list of triples of numbers.
    pub fn triples<const P: usize, S: Serializer>(v: &[(f64, f64, f64)], s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq(
            v.iter()
                .map(|&(a, b, c)| (rounded(a, P), rounded(b, P), rounded(c, P))),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::{rounded, trimmed_decimal};

    #[test]
    fn trailing_zeros_and_float_noise_go() {
        assert_eq!(trimmed_decimal(101.07999999999998, 10), "101.08");
        assert_eq!(trimmed_decimal(2.0, 3), "2");
        assert_eq!(trimmed_decimal(0.125, 3), "0.125");
        assert_eq!(trimmed_decimal(-0.0001, 3), "0");
        assert_eq!(trimmed_decimal(100.0, 0), "100");
    }

    #[test]
    fn rounded_values_print_short() {
        assert_eq!(rounded(271.06000000000006, 3).to_string(), "271.06");
        assert_eq!(rounded(1.7688000000000001, 4).to_string(), "1.7688");
        assert_eq!(rounded(-0.00001, 2).to_string(), "0");
        assert!(rounded(f64::NAN, 2).is_nan());
    }
}
