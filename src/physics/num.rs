//! Numbers in messages, printed compactly like C's `%g`: six significant digits, trailing
//! zeros dropped, in scientific notation when the decimal exponent is below −4 or at least
//! 6 (`1e300`, `1.1e7`, `0.35`, `38932.4`, `-2.5e-5`).

use std::fmt;

/// Display wrapper: `format!("{}", G(x))`.
#[derive(Clone, Copy, Debug)]
pub struct G(pub f64);

impl fmt::Display for G {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let x = self.0;
        if !x.is_finite() || x == 0.0 {
            return write!(f, "{x}");
        }
        // the exponent after rounding to six digits (999999.7 is 1e6)
        let sci = format!("{x:.5e}");
        let (mantissa, exponent) = sci.split_once('e').expect("scientific form");
        let exponent: i32 = exponent.parse().expect("exponent");
        let trim = |s: &str| if s.contains('.') { s.trim_end_matches('0').trim_end_matches('.').to_string() } else { s.to_string() };
        if (-4..6).contains(&exponent) {
            let decimals = (5 - exponent).max(0) as usize;
            f.write_str(&trim(&format!("{x:.decimals$}")))
        } else {
            write!(f, "{}e{exponent}", trim(mantissa))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::G;

    /// The cases of C's printf("%g").
    #[test]
    fn like_printf_g() {
        let cases = [
            (1e300, "1e300"),
            (5e-324, "4.94066e-324"),
            (110e5, "1.1e7"),
            (0.35, "0.35"),
            (-2.5e-5, "-2.5e-5"),
            (123456.0, "123456"),
            (999999.7, "1e6"),
            (38932.400499999996, "38932.4"),
            (1.5533430342749532, "1.55334"),
            (1e-4, "0.0001"),
            (f64::NAN, "NaN"),
            (f64::NEG_INFINITY, "-inf"),
            (0.0, "0"),
            (100.0, "100"),
        ];
        for (x, text) in cases {
            assert_eq!(G(x).to_string(), text, "{x:e}");
        }
    }
}
