//! Small helpers for human-readable output.

/// `(x, z)` with three decimals.
pub fn point(p: [f64; 2]) -> String {
    format!("({:.3}, {:.3})", p[0], p[1])
}

/// `[x, z, θ°]` with three decimals.
pub fn config(q: [f64; 3]) -> String {
    format!("[{:.3}, {:.3}, {:.3}°]", q[0], q[1], q[2])
}

/// A length or other measure with at most three decimals, trailing zeros
/// dropped (`17.321`, `40`), in exponent form when very large or small: a
/// derived value (the default ledge width, the longest face) is not printed
/// to sixteen digits.
pub fn short(v: f64) -> String {
    if v != 0.0 && v.is_finite() && !(1e-3..1e7).contains(&v.abs()) {
        return format!("{v:.3e}");
    }
    let s = format!("{v:.3}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" {
        "0".to_string()
    } else {
        s.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn short_numbers_drop_their_dust() {
        assert_eq!(short(17.32050605676693), "17.321");
        assert_eq!(short(40.0), "40");
        assert_eq!(short(0.5), "0.5");
        assert_eq!(short(-0.0001), "-1.000e-4");
        assert_eq!(short(0.0), "0");
        assert_eq!(short(2.5e7), "2.500e7");
    }
}
