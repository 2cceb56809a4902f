//! The outputs' declared dependencies are kept (docs/variables.md, the model description's
//! `ModelStructure`): an output declared independent of an input reads the same bits whatever
//! that input is, including values of absurd size and non-finite ones, and reading it then
//! succeeds. Checked for every Real output and input, in both couplings and both models,
//! through the C ABI; the reference is the same instance's read before the input was set.
mod common;

use common::{Fmu, OK};
use tracked_station::fmi::fmi2::ffi::*;
use tracked_station::fmi::variables::{Kind, VARIABLES};

fn read(f: &Fmu, vr: u32) -> (i32, f64) {
    let mut x = f64::NAN;
    let status = unsafe { fmi2GetReal(f.c, &vr, 1, &mut x) };
    (status, x)
}

#[test]
fn an_output_declared_independent_of_an_input_does_not_depend_on_it() {
    let real = |k: &Kind| matches!(k, Kind::RealOutput(_));
    let outputs: Vec<(u32, &tracked_station::fmi::variables::Variable)> = VARIABLES.iter().enumerate().filter(|(_, v)| real(&v.kind)).map(|(i, v)| (i as u32, v)).collect();
    let inputs: Vec<(u32, &str)> = VARIABLES.iter().enumerate().filter(|(_, v)| matches!(v.kind, Kind::RealInput { .. })).map(|(i, v)| (i as u32, v.name)).collect();
    assert!(outputs.len() > 20 && inputs.len() == 5);
    let mut checked = 0;
    for (coupling, model) in [(1, 1), (2, 1), (1, 2), (2, 2)] {
        for &(input, input_name) in &inputs {
            for value in [100.0, -3.7, 1e300, f64::INFINITY, f64::NAN] {
                let f = Fmu::started(&[], &[("coupling", coupling), ("model", model)], None);
                assert_eq!(f.step(0.0, 0.01), OK);
                assert_eq!(f.step(0.01, 0.01), OK);
                let before: Vec<(i32, f64)> = outputs.iter().map(|&(vr, _)| read(&f, vr)).collect();
                assert_eq!(unsafe { fmi2SetReal(f.c, &input, 1, &value) }, OK);
                for (&(vr, v), &(status0, x0)) in outputs.iter().zip(&before) {
                    if v.depends_on.contains(&input_name) || status0 != OK {
                        continue;
                    }
                    let (status, x) = read(&f, vr);
                    let what = format!("coupling {coupling}, model {model}: {} after {input_name} = {value}", v.name);
                    assert_eq!(status, OK, "{what}: status {status}, {}", f.last_message());
                    assert_eq!(x.to_bits(), x0.to_bits(), "{what}: {x} against {x0}");
                    checked += 1;
                }
            }
        }
    }
    assert!(checked > 1000, "{checked}");
}
