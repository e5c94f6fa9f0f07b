//! Floats as Z3 rationals and back.

use z3::ast::Real;

/// `value` as a Z3 rational: the shortest decimal that reads back as the same float, which
/// is exact to well within half a unit in the last place.
pub(crate) fn real(value: f64) -> Real {
    assert!(value.is_finite(), "constants are finite");
    let text = format!("{:e}", value.abs());
    let (mantissa, exponent) = text.split_once('e').expect("`{:e}` writes an exponent");
    let exponent: i32 = exponent.parse().expect("an integer exponent");
    let (whole, fraction) = mantissa.split_once('.').unwrap_or((mantissa, ""));
    let digits = format!("{whole}{fraction}");
    let scale = exponent - fraction.len() as i32;
    let sign = if value < 0.0 { "-" } else { "" };
    let (numerator, denominator) = if scale >= 0 {
        (
            format!("{sign}{digits}{}", "0".repeat(scale as usize)),
            "1".to_string(),
        )
    } else {
        (
            format!("{sign}{digits}"),
            format!("1{}", "0".repeat((-scale) as usize)),
        )
    };
    Real::from_rational_str(&numerator, &denominator).expect("decimal digits form a numeral")
}

#[cfg(test)]
mod tests {
    use super::real;

    #[test]
    fn floats_become_the_rationals_they_print_as() {
        for v in [0.0, 1.0, -2.5, 0.1357, 49.98, 1e-7, -3.25e12, 0.44] {
            assert_eq!(real(v).approx_f64(), v, "{v}");
        }
    }
}
