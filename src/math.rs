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

/// eˣ
#[inline]
pub fn exp(x: f64) -> f64 {
    libm::exp(x)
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
