//! The right-hand side and the step do not allocate: a counting global allocator watches
//! `Station::advance` over bumps, stops, lift-off and both models and solvers.

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};
use tracked_station::physics::station::{Inputs, Station};
use tracked_station::physics::Params;

struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn stepping_does_not_allocate() {
    // the counter sees allocations
    let before = ALLOCATIONS.load(Ordering::SeqCst);
    std::hint::black_box(vec![0u8; 64]);
    assert!(ALLOCATIONS.load(Ordering::SeqCst) > before);
    let cases = [
        Params::default(),
        Params { road_speed: 12.0, road_bump_height: 0.3, ..Params::default() },
        Params { model: 2, road_profile: 1, ..Params::default() },
        Params { coupling: 2, ..Params::default() },
        Params { solver_method: 2, ..Params::default() },
        Params { road_profile: 3, road_speed: 15.0, ..Params::default() },
    ];
    for p in cases {
        let mut s = Station::new(&p, Inputs::default(), 0.0, None).unwrap();
        s.advance(0.001).unwrap();
        let before = ALLOCATIONS.load(Ordering::SeqCst);
        for k in 2..=2000 {
            s.advance(k as f64 * 1e-3).unwrap();
            std::hint::black_box(s.outputs());
        }
        let after = ALLOCATIONS.load(Ordering::SeqCst);
        assert_eq!(after - before, 0, "{} allocations while stepping {p:?}", after - before);
    }
}
