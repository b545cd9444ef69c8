//! Number formatting that fits a fixed column width without losing more precision than needed.

/// Text of `v` in at most `width` columns, or `None` if it cannot fit (or is not finite).
///
/// The shortest exact (round-trip) decimal or exponent form is used when it fits (decimal
/// preferred); otherwise the fitting decimal or `d.ddde-x` form with the smallest rounding
/// error. The text always holds a `.` or an `e`, so a reader never mistakes a real for an
/// integer. `-0.0` is written as `0.0`.
pub fn format_real(v: f64, width: usize) -> Option<String> {
    if !v.is_finite() {
        return None;
    }
    let v = if v == 0.0 { 0.0 } else { v };
    let mut dec = format!("{v}");
    if !dec.contains(['.', 'e', 'E']) {
        dec.push_str(".0");
    }
    if dec.len() <= width {
        return Some(dec);
    }
    let exp = format!("{v:e}");
    if exp.len() <= width {
        return Some(exp);
    }
    let mut best: Option<(f64, String)> = None;
    let mut consider = |s: String| {
        if s.len() > width {
            return;
        }
        let Ok(back) = s.parse::<f64>() else { return };
        let err = (back - v).abs();
        // keep at least one significant digit: never round a value to zero or double it
        if err > 0.5 * v.abs() {
            return;
        }
        if best.as_ref().is_none_or(|(e, _)| err < *e) {
            best = Some((err, s));
        }
    };
    // Decimal with as many fraction digits as fit (rounding may add a digit: step down).
    let int_len = format!("{:.0}", v.trunc()).len();
    if int_len < width {
        let mut d = width - int_len - 1;
        loop {
            let s = if d == 0 {
                format!("{v:.0}.")
            } else {
                format!("{v:.d$}")
            };
            if s.len() <= width || d == 0 {
                consider(s);
                break;
            }
            d -= 1;
        }
    }
    // Exponent form with as many mantissa digits as fit.
    for p in (0..=17usize).rev() {
        let s = format!("{v:.p$e}");
        if s.len() <= width {
            consider(s);
            break;
        }
    }
    best.map(|(_, s)| s)
}

/// Text of the integer `v` in at most `width` columns, or `None` if it has more digits.
pub fn format_int(v: i64, width: usize) -> Option<String> {
    let s = v.to_string();
    (s.len() <= width).then_some(s)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_values_are_written_exactly() {
        assert_eq!(format_real(2.34e-7, 10).unwrap(), "2.34e-7");
        assert_eq!(format_real(0.15, 10).unwrap(), "0.15");
        assert_eq!(format_real(1e20, 10).unwrap(), "1e20");
        assert_eq!(format_real(400.0, 10).unwrap(), "400.0");
        assert_eq!(format_real(-0.0, 10).unwrap(), "0.0");
        assert_eq!(format_real(1234567.0, 8).unwrap(), "1234567.");
    }

    #[test]
    fn rounded_values_fit_and_keep_the_digits_that_fit() {
        for &(v, w) in &[
            (std::f64::consts::PI, 10),
            (-123.456_789_012_345_67, 16),
            (6.02214076e23, 10),
            (-1.0e-300 / 3.0, 10),
            (98765432.123, 8),
        ] {
            let s = format_real(v, w).unwrap();
            assert!(s.len() <= w, "{s} wider than {w}");
            let back: f64 = s.parse().unwrap();
            // one unit in the last written place is the worst loss allowed
            let digits = s.trim_start_matches('-').split('e').next().unwrap();
            let sig = digits.chars().filter(char::is_ascii_digit).count() as i32;
            assert!(((back - v) / v).abs() <= 10f64.powi(1 - sig), "{v} -> {s}");
        }
        assert!(format_real(f64::NAN, 10).is_none());
        assert!(format_real(-1.0e-300, 4).is_none());
    }

    #[test]
    fn integers_never_overflow_silently() {
        assert_eq!(format_int(99_999_999, 8).unwrap(), "99999999");
        assert!(format_int(100_000_000, 8).is_none());
        assert!(format_int(-1_000_000_000, 10).is_none());
    }
}
