//! Native benchmark: dlopen the FMU's shared library and drive it through the C ABI, as an
//! importer would. Reports medians over repetitions, the real-time factor, peak memory, and
//! many-instance throughput on one and two threads.
//!
//!     cargo run --release -p bench -- [path/to/TrackedStation.so] [--json out.json]

use libc::{c_char, c_int, c_uint, c_void, size_t};
use std::ffi::{CStr, CString};
use std::time::Instant;
use tracked_station::fmi::fmi2::model_description::guid;
use tracked_station::fmi::variables::vr_of;

type Component = *mut c_void;
#[repr(C)]
struct Callbacks {
    logger: *const c_void,
    allocate: *const c_void,
    free: *const c_void,
    step_finished: *const c_void,
    env: *mut c_void,
}

/// The FMI functions this harness calls, resolved with dlsym.
#[derive(Clone, Copy)]
struct Api {
    instantiate: unsafe extern "C" fn(*const c_char, c_int, *const c_char, *const c_char, *const Callbacks, c_int, c_int) -> Component,
    setup: unsafe extern "C" fn(Component, c_int, f64, f64, c_int, f64) -> c_int,
    enter: unsafe extern "C" fn(Component) -> c_int,
    exit: unsafe extern "C" fn(Component) -> c_int,
    set_integer: unsafe extern "C" fn(Component, *const c_uint, size_t, *const c_int) -> c_int,
    set_real: unsafe extern "C" fn(Component, *const c_uint, size_t, *const f64) -> c_int,
    get_real: unsafe extern "C" fn(Component, *const c_uint, size_t, *mut f64) -> c_int,
    do_step: unsafe extern "C" fn(Component, f64, f64, c_int) -> c_int,
    free: unsafe extern "C" fn(Component),
}
unsafe impl Send for Api {}
unsafe impl Sync for Api {}

#[allow(clippy::missing_transmute_annotations)] // each symbol becomes the type of its field
fn load(path: &str) -> Api {
    let p = CString::new(path).unwrap();
    let h = unsafe { libc::dlopen(p.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL) };
    if h.is_null() {
        panic!("dlopen {path}: {:?}", unsafe { CStr::from_ptr(libc::dlerror()) });
    }
    let sym = |n: &str| {
        let c = CString::new(n).unwrap();
        let s = unsafe { libc::dlsym(h, c.as_ptr()) };
        assert!(!s.is_null(), "{n} missing");
        s
    };
    unsafe {
        Api {
            instantiate: std::mem::transmute(sym("fmi2Instantiate")),
            setup: std::mem::transmute(sym("fmi2SetupExperiment")),
            enter: std::mem::transmute(sym("fmi2EnterInitializationMode")),
            exit: std::mem::transmute(sym("fmi2ExitInitializationMode")),
            set_integer: std::mem::transmute(sym("fmi2SetInteger")),
            set_real: std::mem::transmute(sym("fmi2SetReal")),
            get_real: std::mem::transmute(sym("fmi2GetReal")),
            do_step: std::mem::transmute(sym("fmi2DoStep")),
            free: std::mem::transmute(sym("fmi2FreeInstance")),
        }
    }
}

#[derive(Clone, Copy)]
struct Scenario {
    name: &'static str,
    random: bool,
}

struct Instance {
    api: Api,
    c: Component,
    _cb: Box<Callbacks>,
}
// SAFETY: each instance is stepped by one thread at a time (FMI allows moving instances).
unsafe impl Send for Instance {}
unsafe impl Sync for Instance {}

impl Instance {
    fn new(api: Api, s: Scenario, offset: f64) -> Instance {
        let cb = Box::new(Callbacks { logger: std::ptr::null(), allocate: std::ptr::null(), free: std::ptr::null(), step_finished: std::ptr::null(), env: std::ptr::null_mut() });
        let name = CString::new("bench").unwrap();
        let g = CString::new(guid()).unwrap();
        let c = unsafe { (api.instantiate)(name.as_ptr(), 1, g.as_ptr(), std::ptr::null(), &*cb, 0, 0) };
        assert!(!c.is_null());
        unsafe {
            assert_eq!((api.setup)(c, 1, 1e-6, 0.0, 0, 0.0), 0);
            if s.random {
                let vrs = [vr_of("road.profile").unwrap(), vr_of("road.isoClass").unwrap()];
                assert_eq!((api.set_integer)(c, vrs.as_ptr(), 2, [3, 4].as_ptr()), 0);
                let r = [vr_of("road.speed").unwrap(), vr_of("road.offset").unwrap()];
                assert_eq!((api.set_real)(c, r.as_ptr(), 2, [10.0, offset].as_ptr()), 0);
            } else {
                let r = [vr_of("road.offset").unwrap()];
                assert_eq!((api.set_real)(c, r.as_ptr(), 1, [offset].as_ptr()), 0);
            }
            assert_eq!((api.enter)(c), 0);
            assert_eq!((api.exit)(c), 0);
        }
        Instance { api, c, _cb: cb }
    }
    fn step(&self, t: f64, h: f64) {
        assert_eq!(unsafe { (self.api.do_step)(self.c, t, h, 1) }, 0);
    }
    fn hull_z(&self) -> f64 {
        let vr = vr_of("hull.z").unwrap();
        let mut v = 0.0;
        unsafe { (self.api.get_real)(self.c, &vr, 1, &mut v) };
        v
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        unsafe { (self.api.free)(self.c) }
    }
}

const H: f64 = 1e-3;
const STEPS: usize = 10_000; // 10 s

/// ns per doStep over 10 s of simulated time, one instance.
fn single(api: Api, s: Scenario) -> f64 {
    let inst = Instance::new(api, s, 0.0);
    let t0 = Instant::now();
    for k in 0..STEPS {
        inst.step(k as f64 * H, H);
    }
    let ns = t0.elapsed().as_nanos() as f64 / STEPS as f64;
    std::hint::black_box(inst.hull_z());
    ns
}

/// Wall time (s) to step `n` stations 10 s on `threads` threads.
fn many(api: Api, s: Scenario, n: usize, threads: usize) -> f64 {
    let instances: Vec<Instance> = (0..n).map(|k| Instance::new(api, s, -0.6 * k as f64)).collect();
    let mut groups: Vec<Vec<Instance>> = (0..threads).map(|_| vec![]).collect();
    for (k, i) in instances.into_iter().enumerate() {
        groups[k % threads].push(i);
    }
    let t0 = Instant::now();
    std::thread::scope(|scope| {
        for g in &groups {
            scope.spawn(move || {
                for k in 0..STEPS {
                    for i in g {
                        i.step(k as f64 * H, H);
                    }
                }
            });
        }
    });
    t0.elapsed().as_secs_f64()
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(|a, b| a.partial_cmp(b).unwrap());
    v[v.len() / 2]
}

fn peak_rss_kib() -> u64 {
    let s = std::fs::read_to_string("/proc/self/status").unwrap();
    s.lines().find(|l| l.starts_with("VmHWM:")).and_then(|l| l.split_whitespace().nth(1)).and_then(|x| x.parse().ok()).unwrap_or(0)
}

/// Work against precision: the default bump, 4 s at 1 ms steps (WP_GRID_MS), reading hull.z every step,
/// at each tolerance; writes `fmu_<tol>.csv` (time, hull.z) and the median CPU seconds.
fn work_precision(api: Api, dir: &str, reps: usize) {
    std::fs::create_dir_all(dir).unwrap();
    let mut lines = vec![];
    // WP_GRID_MS: the output (communication) interval, 1 ms unless given
    let grid = std::env::var("WP_GRID_MS").ok().and_then(|s| s.parse::<f64>().ok()).unwrap_or(1.0) * 1e-3;
    let points = (4.0 / grid).round() as usize;
    let all = vec![1e-3, 3e-4, 1e-4, 3e-5, 1e-5, 3e-6, 1e-6, 3e-7, 1e-7, 3e-8, 1e-8, 3e-9, 1e-9, 1e-10, 1e-12];
    // WP_TOLS=3e-4,1e-6: only these (for profiling one run)
    let tols: Vec<f64> = std::env::var("WP_TOLS").map(|s| s.split(',').filter_map(|x| x.parse().ok()).collect()).unwrap_or(all);
    for tol in tols {
        let run = |record: bool| {
            let cb = Callbacks { logger: std::ptr::null(), allocate: std::ptr::null(), free: std::ptr::null(), step_finished: std::ptr::null(), env: std::ptr::null_mut() };
            let name = CString::new("wp").unwrap();
            let g = CString::new(guid()).unwrap();
            let vr = vr_of("hull.z").unwrap();
            let mut rows = Vec::with_capacity(if record { points + 1 } else { 0 });
            let t0 = cpu_seconds();
            let c = unsafe { (api.instantiate)(name.as_ptr(), 1, g.as_ptr(), std::ptr::null(), &cb, 0, 0) };
            unsafe {
                (api.setup)(c, 1, tol, 0.0, 0, 0.0);
                (api.enter)(c);
                (api.exit)(c);
                let mut z = 0.0;
                for k in 0..points {
                    (api.do_step)(c, k as f64 * grid, grid, 1);
                    (api.get_real)(c, &vr, 1, &mut z);
                    if record {
                        rows.push(((k + 1) as f64 * grid, z));
                    }
                }
                (api.free)(c);
            }
            (cpu_seconds() - t0, rows)
        };
        // WP_TIMES_ONLY: timings alone (the script interleaves them with its peers' runs)
        if std::env::var_os("WP_TIMES_ONLY").is_none() {
            let (_, rows) = run(true);
            let csv: String = rows.iter().map(|(t, z)| format!("{t:.3},{z:.17e}\n")).collect();
            std::fs::write(format!("{dir}/fmu_{tol:e}.csv"), format!("time,hull.z\n{csv}")).unwrap();
        }
        let cpu = median((0..reps).map(|_| run(false).0).collect());
        lines.push(format!("{{\"tolerance\":{tol:e},\"cpu_s\":{cpu:.6e}}}"));
        if std::env::var_os("WP_TIMES_ONLY").is_none() {
            println!("tolerance {tol:e}: {:.3} ms CPU (median of {reps})", cpu * 1e3);
        }
    }
    std::fs::write(format!("{dir}/fmu_times.json"), format!("[{}]\n", lines.join(","))).unwrap();
}

fn cpu_seconds() -> f64 {
    let mut ts = libc::timespec { tv_sec: 0, tv_nsec: 0 };
    unsafe { libc::clock_gettime(libc::CLOCK_PROCESS_CPUTIME_ID, &mut ts) };
    ts.tv_sec as f64 + ts.tv_nsec as f64 * 1e-9
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let path = args.iter().skip(1).find(|a| a.ends_with(".so")).cloned().unwrap_or_else(|| concat!(env!("CARGO_MANIFEST_DIR"), "/../target/release/libtracked_station.so").into());
    let json = args.iter().position(|a| a == "--json").map(|i| args[i + 1].clone());
    let reps: usize = std::env::var("BENCH_REPS").ok().and_then(|s| s.parse().ok()).unwrap_or(11);
    let api = load(&path);
    if args.iter().any(|a| a == "--interface-floor") {
        // fmi2DoStep steps that need no integration step (dense mode, tiny h) + fmi2GetReal
        let inst = Instance::new(api, Scenario { name: "bump", random: false }, 0.0);
        let vr = vr_of("hull.z").unwrap();
        let mut z = 0.0;
        let n: usize = std::env::var("FLOOR_N").ok().and_then(|s| s.parse().ok()).unwrap_or(1_000_000);
        let h = 1e-9;
        inst.step(0.0, 0.01);
        let t0 = Instant::now();
        for k in 0..n {
            unsafe {
                (api.do_step)(inst.c, 0.01 + k as f64 * h, h, 1);
                (api.get_real)(inst.c, &vr, 1, &mut z);
            }
        }
        println!("interface floor: {:.1} ns per doStep + getReal(hull.z) without an integration step", t0.elapsed().as_nanos() as f64 / n as f64);
        return;
    }
    if args.iter().any(|a| a == "--lifecycle") {
        // fmi2Instantiate … fmi2ExitInitializationMode + fmi2FreeInstance, no step
        let n: usize = std::env::var("LIFE_N").ok().and_then(|s| s.parse().ok()).unwrap_or(2000);
        let name = CString::new("life").unwrap();
        let g = CString::new(guid()).unwrap();
        let cb = Callbacks { logger: std::ptr::null(), allocate: std::ptr::null(), free: std::ptr::null(), step_finished: std::ptr::null(), env: std::ptr::null_mut() };
        let t0 = Instant::now();
        for _ in 0..n {
            unsafe {
                let c = (api.instantiate)(name.as_ptr(), 1, g.as_ptr(), std::ptr::null(), &cb, 0, 0);
                (api.setup)(c, 1, 1e-6, 0.0, 0, 0.0);
                (api.enter)(c);
                (api.exit)(c);
                (api.free)(c);
            }
        }
        println!("lifecycle: {:.1} µs per instantiate + initialise + free", t0.elapsed().as_secs_f64() * 1e6 / n as f64);
        return;
    }
    if let Some(i) = args.iter().position(|a| a == "--work-precision") {
        work_precision(api, &args[i + 1], reps);
        return;
    }
    let rss0 = peak_rss_kib();
    let mut out = vec![];
    // the peer: a trivial C FMU's doStep through the same kind of pointer, in the same run
    let trivial_ns = args.iter().position(|a| a == "--trivial").map(|i| {
        let p = CString::new(args[i + 1].as_str()).unwrap();
        let h = unsafe { libc::dlopen(p.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL) };
        assert!(!h.is_null(), "dlopen trivial FMU");
        let sym = |n: &str| unsafe { libc::dlsym(h, CString::new(n).unwrap().as_ptr()) };
        let inst: unsafe extern "C" fn(*const c_char, c_int, *const c_char, *const c_char, *const Callbacks, c_int, c_int) -> Component =
            unsafe { std::mem::transmute(sym("fmi2Instantiate")) };
        let step: unsafe extern "C" fn(Component, f64, f64, c_int) -> c_int = unsafe { std::mem::transmute(sym("fmi2DoStep")) };
        let c = unsafe { inst(c"t".as_ptr(), 1, c"g".as_ptr(), std::ptr::null(), std::ptr::null(), 0, 0) };
        median(
            (0..reps)
                .map(|_| {
                    let t0 = Instant::now();
                    for k in 0..STEPS * 10 {
                        unsafe { step(c, k as f64 * H, H, 1) };
                    }
                    t0.elapsed().as_nanos() as f64 / (STEPS * 10) as f64
                })
                .collect(),
        )
    });
    if let Some(ns) = trivial_ns {
        println!("trivial C FMU: {ns:.1} ns per doStep (native loop, same run)");
    }
    for s in [Scenario { name: "bump", random: false }, Scenario { name: "randomD10", random: true }] {
        single(api, s); // warm-up
        let per_step = median((0..reps).map(|_| single(api, s)).collect());
        let t1 = median((0..reps.min(5)).map(|_| many(api, s, 14, 1)).collect());
        let t2 = median((0..reps.min(5)).map(|_| many(api, s, 14, 2)).collect());
        let sim = STEPS as f64 * H;
        println!(
            "{:10} {:7.0} ns/doStep  {:8.0}x real time | 14 stations: 1 thread {:6.0}x, 2 threads {:6.0}x real time (set)",
            s.name,
            per_step,
            H * 1e9 / per_step,
            sim / t1,
            sim / t2
        );
        out.push(format!(
            "{{\"scenario\":\"{}\",\"ns_per_step\":{per_step:.1},\"realtime\":{:.1},\"stations14_1thread_realtime\":{:.1},\"stations14_2threads_realtime\":{:.1}}}",
            s.name,
            H * 1e9 / per_step,
            sim / t1,
            sim / t2
        ));
    }
    let peak = peak_rss_kib();
    println!("peak resident memory {:.1} MiB ({:.1} MiB before the runs; 14 + 14 instances at most alive)", peak as f64 / 1024.0, rss0 as f64 / 1024.0);
    if let Some(j) = json {
        let trivial = trivial_ns.map_or("null".to_string(), |v| format!("{v:.2}"));
        std::fs::write(j, format!("{{\"runs\":[{}],\"peak_rss_kib\":{peak},\"reps\":{reps},\"trivial_ns_per_step\":{trivial}}}\n", out.join(","))).unwrap();
    }
}
