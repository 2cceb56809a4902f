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

/// 64-bit FNV-1a from a given offset basis.
fn fnv1a(bytes: &[u8], basis: u64) -> u64 {
    bytes.iter().fold(basis, |h, b| (h ^ *b as u64).wrapping_mul(0x100_0000_01b3))
}

/// A GUID, `{xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx}`, from a model description written
/// without one: two 64-bit FNV-1a hashes, so that it changes exactly when the document does.
pub fn guid_of(text: &str) -> String {
    let a = fnv1a(text.as_bytes(), 0xcbf2_9ce4_8422_2325);
    let b = fnv1a(text.as_bytes(), 0x6c62_272e_07bb_0142);
    let hex = format!("{a:016x}{b:016x}");
    format!("{{{}-{}-{}-{}-{}}}", &hex[0..8], &hex[8..12], &hex[12..16], &hex[16..20], &hex[20..32])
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
