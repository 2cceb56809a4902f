//! Elementary functions for the model, from the pure-Rust `libm` crate.
//!
//! `f64::sin`, `exp`, `powf` and the like call the platform's C maths library at run time:
//! glibc on Linux, msvcrt on Windows, which differ in the last bits. With these functions
//! the FMU computes the same bits for the same inputs on every platform (docs/platforms.md).
//! Everything else the model uses (`+ − × ÷`, `sqrt`, `abs`, `floor`, `powi`) is either
//! correctly rounded by IEEE 754 or computed by Rust's own code, so it is identical already.
//!
//! `clippy.toml` forbids the platform versions in the crate, tests excepted.

/// sin x
#[inline]
pub fn sin(x: f64) -> f64 {
    libm::sin(x)
}

/// cos x
#[inline]
pub fn cos(x: f64) -> f64 {
    libm::cos(x)
}

/// (sin x, cos x), from one argument reduction.
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    libm::sincos(x)
}

/// eˣ, as 2^(x·log₂e) with the product carried in double-double: libm's table-driven
/// exp2 is some twice as fast as its exp, whose algorithm divides, and the product's
/// rounding error (up to |x|/2 ulps if it were dropped) goes back in as a first-order
/// correction, so the result stays within about 1 ulp (docs/platforms.md).
#[inline]
pub fn exp(x: f64) -> f64 {
    // log₂e = LOG2E_HI + LOG2E_LO; SPLIT = 2²⁷ + 1 splits a double into two halves whose
    // products are exact (Dekker): x·log₂e = p + e, e carrying what p rounded away
    const LOG2E_HI: f64 = std::f64::consts::LOG2_E;
    const LOG2E_LO: f64 = 2.0355273740931033e-17;
    const SPLIT: f64 = 134_217_729.0;
    let p = x * LOG2E_HI;
    let r = libm::exp2(p);
    if !(r.is_finite() && r > 0.0) {
        // overflow, underflow to 0, infinities and NaN: nothing to correct
        return r;
    }
    let c = SPLIT * x;
    let xh = c - (c - x);
    let xl = x - xh;
    let c = SPLIT * LOG2E_HI;
    let lh = c - (c - LOG2E_HI);
    let ll = LOG2E_HI - lh;
    let e = ((xh * lh - p) + xh * ll + xl * lh) + xl * ll + x * LOG2E_LO;
    r + r * (e * std::f64::consts::LN_2)
}

/// 2ˣ
#[inline]
pub fn exp2(x: f64) -> f64 {
    libm::exp2(x)
}

/// eˣ − 1, accurate near x = 0.
#[inline]
pub fn exp_m1(x: f64) -> f64 {
    libm::expm1(x)
}

/// Natural logarithm.
#[inline]
pub fn ln(x: f64) -> f64 {
    libm::log(x)
}

/// xʸ
#[inline]
pub fn powf(x: f64, y: f64) -> f64 {
    libm::pow(x, y)
}

/// √(x² + y²) without overflow or underflow on the way.
#[inline]
pub fn hypot(x: f64, y: f64) -> f64 {
    libm::hypot(x, y)
}

/// The angle of (x, y), in (−π, π].
#[inline]
pub fn atan2(y: f64, x: f64) -> f64 {
    libm::atan2(y, x)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Distance in units in the last place between two finite doubles of one sign.
    fn ulps(a: f64, b: f64) -> u64 {
        (a.to_bits() as i64 - b.to_bits() as i64).unsigned_abs()
    }

    /// Each function against the platform's, over the ranges the model uses and beyond. The
    /// reference is accurate on glibc (within 0.52 ulp, bench/libm_accuracy.py), so the bound
    /// there is 2 ulps; other C libraries are not held to that (msvcrt's pow, under Wine, is
    /// more than 2 ulps off), and the bound there is 64 ulps, which still catches the error
    /// of up to |x|/2 ulps that dropping exp's correction would leave.
    #[test]
    fn every_function_agrees_with_the_platforms() {
        let tight = cfg!(all(target_os = "linux", target_env = "gnu"));
        let (two, one) = if tight { (2, 1) } else { (64, 64) };
        let mut seed = 0x2545_f491_4f6c_dd1du64;
        let mut uniform = |lo: f64, hi: f64| {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            lo + (hi - lo) * ((seed >> 11) as f64 / (1u64 << 53) as f64)
        };
        for _ in 0..20_000 {
            let x = uniform(-6.5, 6.5);
            assert!(ulps(sin(x), x.sin()) <= two || (sin(x) - x.sin()).abs() < 1e-300, "sin {x}");
            assert!(ulps(cos(x), x.cos()) <= two || (cos(x) - x.cos()).abs() < 1e-300, "cos {x}");
            let (s, c) = sin_cos(x);
            assert_eq!((s, c), (sin(x), cos(x)), "sin_cos {x}");
            // large arguments: without the double-double correction the error grows as |x|/2 ulps
            let e = uniform(-700.0, 700.0);
            assert!(ulps(exp(e), e.exp()) <= two, "exp {e}: {} against {}", exp(e), e.exp());
            let small = uniform(-1.0, 1.0);
            assert!(ulps(exp(small), small.exp()) <= one, "exp {small}");
            assert!(ulps(exp2(e / 2.0), (e / 2.0).exp2()) <= one, "exp2 {e}");
            assert!((exp_m1(small) - small.exp_m1()).abs() <= one as f64 * 2.0 * f64::EPSILON * small.exp_m1().abs(), "exp_m1 {small}");
            let p = uniform(1e-3, 1e3);
            assert!(ulps(ln(p), p.ln()) <= one, "ln {p}");
            assert!(ulps(powf(p, 1.4), p.powf(1.4)) <= two, "powf {p}");
            let y = uniform(-5.0, 5.0);
            assert!(ulps(hypot(x, y), x.hypot(y)) <= one, "hypot {x} {y}");
            assert!((atan2(y, x) - y.atan2(x)).abs() <= two as f64 * 2.0 * f64::EPSILON, "atan2 {y} {x}");
        }
        assert_eq!(exp(0.0), 1.0);
        assert_eq!(exp(1000.0), f64::INFINITY);
        assert_eq!(exp(-1000.0), 0.0);
        assert!(exp(f64::NAN).is_nan());
        assert_eq!(exp(f64::NEG_INFINITY), 0.0);
    }
}
