//! Numbers in messages, printed compactly like C's `%g` but without losing digits: the
//! shortest decimal that reads back as the same `f64`, in scientific notation when its
//! decimal exponent is below −4 or at least 7 (`1e300`, `5e-324`, `1.1e7`, `0.35`).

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
        let exponent = x.abs().log10().floor();
        if (-4.0..7.0).contains(&exponent) {
            write!(f, "{x}")
        } else {
            write!(f, "{x:e}")
        }
    }
}

#[cfg(test)]
mod tests {
    use super::G;

    #[test]
    fn compact_and_exact() {
        let cases = [(1e300, "1e300"), (5e-324, "5e-324"), (110e5, "1.1e7"), (0.35, "0.35"), (-2.5e-5, "-2.5e-5"), (123456.0, "123456"), (f64::NAN, "NaN"), (f64::NEG_INFINITY, "-inf"), (0.0, "0")];
        for (x, text) in cases {
            assert_eq!(G(x).to_string(), text);
        }
        // every printed value reads back as itself
        for x in [0.1 + 0.2, 1.0 / 3.0, 6.02214076e23, -1e-7, 9.999999e6] {
            assert_eq!(G(x).to_string().parse::<f64>().unwrap(), x);
        }
    }
}
