//! An input set means only itself (docs/model.md §9.3): an importer that sets only the inputs
//! that changed, or one of them, gets what it would get by setting none, but for that input.
//! A hullDriven station moving under a pivot acceleration from the closed form
//! z̈ = a₀ + c·t, through the C ABI; the reference is a second instance that is given the
//! same inputs but not the one set (bit for bit, or the closed form where stated).
mod common;

use common::{vr, Fmu, OK};
use tracked_station::fmi::fmi2::ffi::*;

const A0: f64 = 0.4;
const C: f64 = 3.0;
const H: f64 = 0.01;

fn exact(t: f64) -> (f64, f64, f64) {
    (A0 * t * t / 2.0 + C * t * t * t / 6.0, A0 * t + C * t * t / 2.0, A0 + C * t)
}

/// Two stations in hullDriven (coupling.order as given) with the pivot's motion of the closed
/// form set at t = 0 and two 10 ms steps taken: the pivot is then about 2.2 mm up.
fn two_after_two_steps(order: i32) -> (Fmu, Fmu) {
    let make = || {
        let f = Fmu::started(&[], &[("coupling", 2), ("coupling.order", order)], Some(1e-8));
        let vrs = [vr("hull.zIn"), vr("hull.vIn"), vr("hull.aIn")];
        let (z, v, a) = exact(0.0);
        assert_eq!(unsafe { fmi2SetReal(f.c, vrs.as_ptr(), 3, [z, v, a].as_ptr()) }, OK);
        assert_eq!(f.step(0.0, H), OK, "{}", f.last_message());
        assert_eq!(f.step(H, H), OK, "{}", f.last_message());
        f
    };
    (make(), make())
}

const OUTPUTS: [&str; 6] = ["hull.z", "hull.v", "hull.force", "hull.force0", "arm.angle", "track.force"];

fn same_bits(a: &Fmu, b: &Fmu, what: &str) {
    for name in OUTPUTS {
        assert_eq!(a.real(name).to_bits(), b.real(name).to_bits(), "{what}: {name} = {} against {}", a.real(name), b.real(name));
    }
}

/// Setting road.dzIn alone (to its value: the road is the bump, so it is not even used) leaves
/// the pivot where the station's extrapolation has it; the pivot does not jump back to the
/// hull.zIn, hull.vIn of t = 0, and hull.force does not change.
#[test]
fn setting_one_road_input_does_not_reapply_the_pivot_inputs() {
    for order in [1, 2] {
        let (a, b) = two_after_two_steps(order);
        let force = a.real("hull.force");
        assert!(a.real("hull.z") > 5e-5, "the pivot moved: {}", a.real("hull.z"));
        assert_eq!(a.set_real("road.dzIn", 0.0), OK);
        assert_eq!(a.real("hull.force").to_bits(), force.to_bits(), "order {order}: hull.force {} -> {}", force, a.real("hull.force"));
        same_bits(&a, &b, &format!("order {order}, read"));
        for k in 2..5 {
            assert_eq!(a.step(k as f64 * H, H), OK);
            assert_eq!(b.step(k as f64 * H, H), OK);
        }
        same_bits(&a, &b, &format!("order {order}, three steps on"));
    }
}

/// Setting hull.aIn alone to the value it had: with coupling.order = 1 (held) nothing changes;
/// with 2 the line through its last two settings is the same line, so the pivot keeps to the
/// closed form of z̈ = a₀ (the value set at t = 0 and again, held on that line: slope 0) as
/// an instance that is not told anything.
#[test]
fn setting_the_pivot_acceleration_alone_keeps_the_pivot_where_it_is() {
    let (a, b) = two_after_two_steps(1);
    assert_eq!(a.set_real("hull.aIn", A0), OK);
    same_bits(&a, &b, "order 1, read");
    assert_eq!(a.step(2.0 * H, H), OK);
    assert_eq!(b.step(2.0 * H, H), OK);
    same_bits(&a, &b, "order 1, a step on");
    let (a, _) = two_after_two_steps(2);
    assert_eq!(a.set_real("hull.aIn", A0), OK);
    assert_eq!(a.step(2.0 * H, H), OK);
    let t = 3.0 * H;
    let z = A0 * t * t / 2.0;
    assert!((a.real("hull.z") - z).abs() < 1e-9, "{} against {z}", a.real("hull.z"));
}

/// Setting hull.zIn alone resets the position only: the velocity goes on from the station's
/// own pivot (closed form, z̈ = a₀ held with order 1: ż = a₀·t).
#[test]
fn setting_the_pivot_position_alone_resets_the_position_only() {
    let (a, _) = two_after_two_steps(1);
    let t = 2.0 * H;
    assert!((a.real("hull.v") - A0 * t).abs() < 1e-12);
    assert_eq!(a.set_real("hull.zIn", 0.005), OK);
    assert_eq!(a.real("hull.z"), 0.005);
    assert!((a.real("hull.v") - A0 * t).abs() < 1e-12, "hull.v = {}", a.real("hull.v"));
    assert_eq!(a.step(t, H), OK);
    let z = 0.005 + A0 * t * H + A0 * H * H / 2.0;
    assert!((a.real("hull.z") - z).abs() < 1e-12, "{} against {z}", a.real("hull.z"));
}
