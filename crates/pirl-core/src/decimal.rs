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

#[cfg(test)]
mod tests {
    use super::trimmed_decimal;

    #[test]
    fn trailing_zeros_and_float_noise_go() {
        assert_eq!(trimmed_decimal(101.07999999999998, 10), "101.08");
        assert_eq!(trimmed_decimal(2.0, 3), "2");
        assert_eq!(trimmed_decimal(0.125, 3), "0.125");
        assert_eq!(trimmed_decimal(-0.0001, 3), "0");
        assert_eq!(trimmed_decimal(100.0, 0), "100");
    }
}
