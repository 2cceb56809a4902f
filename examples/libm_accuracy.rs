//! Samples of the model's elementary functions (`tracked_station::math`, the pure-Rust
//! libm) over the argument ranges the model uses, as hex bits, for `bench/libm_accuracy.py`
//! to compare with a 60-digit reference (docs/platforms.md):
//!
//!     cargo run --release --example libm_accuracy > out/libm_samples.txt

// the sampling itself uses the platform's exp and ln (clippy.toml)
#![allow(clippy::disallowed_methods)]

use tracked_station::math;

/// splitmix64 uniform in [0, 1)
fn uniform(state: &mut u64) -> f64 {
    *state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
}

fn main() {
    const N: usize = 20_000;
    let mut s = 20261215u64;
    let lin = |a: f64, b: f64, s: &mut u64| a + (b - a) * uniform(s);
    let log_uniform = |a: f64, b: f64, s: &mut u64| (a.ln() + (b.ln() - a.ln()) * uniform(s)).exp();
    // (label, range) per function, after where the model calls it
    let one: [(&str, &str, f64, f64, bool); 13] = [
        ("sin_cos", "arm, crank and bump angles", -4.0, 4.0, false),
        ("sin_cos", "sine road phase, 10 km at 1 m wavelength", 0.0, 6.3e4, false),
        ("sin_cos", "random road harmonics over 200 km", 0.0, 1.3e7, false),
        ("sin", "arm angle in the wheel height", -1.0, 1.5, false),
        ("exp", "gas pressure n·ln(Vc/V)", 0.0, 7.0, false),
        ("exp", "modal decay over a step", -60.0, 0.0, false),
        ("exp_m1", "gas potential (1 − n)·ln x", -5.0, 5.0, false),
        ("ln", "gas volume ratio Vc/V", 1.0, 200.0, true),
        ("ln", "gas volume ratio V/Vc", 0.005, 1.0, true),
        ("powf", "initial step size (0.01/d)^(1/5)", 1e-8, 1e12, true),
        ("exp2", "step-size control and exp's base", -40.0, 12.0, false),
        ("hypot", "filter gains and eigenvalues", 1e-3, 1e5, true),
        ("atan2", "strut mount direction", -1.0, 1.0, false),
    ];
    for (f, label, a, b, log) in one {
        for _ in 0..N {
            let x = if log { log_uniform(a, b, &mut s) } else { lin(a, b, &mut s) };
            match f {
                "sin_cos" => {
                    let (sn, cs) = math::sin_cos(x);
                    println!("sin\t{label}\t{:016x}\t-\t{:016x}", x.to_bits(), sn.to_bits());
                    println!("cos\t{label}\t{:016x}\t-\t{:016x}", x.to_bits(), cs.to_bits());
                }
                "sin" => println!("sin\t{label}\t{:016x}\t-\t{:016x}", x.to_bits(), math::sin(x).to_bits()),
                "exp" => println!("exp\t{label}\t{:016x}\t-\t{:016x}", x.to_bits(), math::exp(x).to_bits()),
                "exp_m1" => println!("expm1\t{label}\t{:016x}\t-\t{:016x}", x.to_bits(), math::exp_m1(x).to_bits()),
                "ln" => println!("log\t{label}\t{:016x}\t-\t{:016x}", x.to_bits(), math::ln(x).to_bits()),
                "powf" => println!("pow\t{label}\t{:016x}\t{:016x}\t{:016x}", x.to_bits(), 0.2f64.to_bits(), math::powf(x, 0.2).to_bits()),
                "exp2" => println!("exp2\t{label}\t{:016x}\t-\t{:016x}", x.to_bits(), math::exp2(x).to_bits()),
                "hypot" => {
                    let y = log_uniform(a, b, &mut s);
                    println!("hypot\t{label}\t{:016x}\t{:016x}\t{:016x}", x.to_bits(), y.to_bits(), math::hypot(x, y).to_bits())
                }
                "atan2" => {
                    let y = lin(a, b, &mut s);
                    println!("atan2\t{label}\t{:016x}\t{:016x}\t{:016x}", y.to_bits(), x.to_bits(), math::atan2(y, x).to_bits())
                }
                _ => unreachable!(),
            }
        }
    }
}
