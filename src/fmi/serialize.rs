//! The serialized FMU state.
//!
//! Layout (little endian): magic `TSFMUST\0` (8 bytes), format version (u32), total length
//! (u64), the GUID of the model description (38 bytes), the payload, and a 64-bit FNV-1a
//! checksum of everything before it. Parameters and inputs are written through the variable
//! table, so a new variable is serialized without touching this file. The station's
//! configuration is rebuilt from the parameters (a deterministic computation) and its
//! dynamic part (time, states, integrator) is written bit for bit.

use super::fmi2::model_description::guid;
use super::snapshot::Snapshot;
use super::state_machine::{Interface, State};
use super::variables::{Kind, VARIABLES};
use crate::physics::branch::{Branches, Clipped};
use crate::physics::continuous::{ContinuousState, NX};
use crate::physics::gas_spring::GasMemo;
use crate::physics::random_road::RandomRoad;
use crate::physics::ride::{PhiCache, RideState, RideTrack};
use crate::physics::station::Inputs;
use crate::physics::station::{Config, EndEvaluation, Station, NS};
use crate::physics::Params;
use crate::solver::{Dopri5, StepStats};

const MAGIC: &[u8; 8] = b"TSFMUST\0";
/// The serialized format's version (8: the interface, Model Exchange's states and branches,
/// road.rmsElevation and wheel.envelope).
pub const VERSION: u32 = 8;
const HEADER: usize = 8 + 4 + 8 + 38;

fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, b| (h ^ *b as u64).wrapping_mul(0x100_0000_01b3))
}

struct Out(Vec<u8>);

impl Out {
    fn u64(&mut self, v: u64) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    fn f64(&mut self, v: f64) {
        self.u64(v.to_bits());
    }
    fn i32(&mut self, v: i32) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    fn bool(&mut self, v: bool) {
        self.0.push(v as u8);
    }
    fn opt(&mut self, v: Option<f64>) {
        self.bool(v.is_some());
        self.f64(v.unwrap_or(0.0));
    }
}

struct In<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl In<'_> {
    fn take(&mut self, n: usize) -> Result<&[u8], String> {
        let end = self.at.checked_add(n).filter(|&e| e <= self.bytes.len()).ok_or("truncated payload")?;
        let s = &self.bytes[self.at..end];
        self.at = end;
        Ok(s)
    }
    fn u64(&mut self) -> Result<u64, String> {
        Ok(u64::from_le_bytes(self.take(8)?.try_into().expect("8 bytes")))
    }
    fn f64(&mut self) -> Result<f64, String> {
        Ok(f64::from_bits(self.u64()?))
    }
    fn i32(&mut self) -> Result<i32, String> {
        Ok(i32::from_le_bytes(self.take(4)?.try_into().expect("4 bytes")))
    }
    fn bool(&mut self) -> Result<bool, String> {
        match self.take(1)?[0] {
            0 => Ok(false),
            1 => Ok(true),
            b => Err(format!("invalid boolean byte {b}")),
        }
    }
    fn opt(&mut self) -> Result<Option<f64>, String> {
        let some = self.bool()?;
        let v = self.f64()?;
        Ok(some.then_some(v))
    }
}

const STATES: [State; 11] = [
    State::Instantiated,
    State::InitializationMode,
    State::StepComplete,
    State::StepInProgress,
    State::StepFailed,
    State::StepCanceled,
    State::Terminated,
    State::Error,
    State::Fatal,
    State::EventMode,
    State::ContinuousTimeMode,
];

/// Rewrite the length field and the checksum of a (possibly edited) serialized state, so
/// that a fuzzer's mutations reach the payload checks behind them. For testing tools.
pub fn reseal(bytes: &mut Vec<u8>) {
    if bytes.len() < HEADER {
        return;
    }
    let len = (bytes.len() + 8) as u64;
    bytes[12..20].copy_from_slice(&len.to_le_bytes());
    let sum = fnv1a(bytes);
    bytes.extend_from_slice(&sum.to_le_bytes());
}

pub fn encode(s: &Snapshot) -> Vec<u8> {
    let mut o = Out(Vec::with_capacity(2048));
    o.0.extend_from_slice(MAGIC);
    o.0.extend_from_slice(&VERSION.to_le_bytes());
    o.u64(0); // length, patched below
    o.0.extend_from_slice(guid().as_bytes());
    o.bool(s.interface == Interface::ModelExchange);
    o.i32(STATES.iter().position(|x| *x == s.state).expect("known state") as i32);
    for v in VARIABLES {
        match v.kind {
            Kind::RealParameter { get, .. } => o.f64(get(&s.params)),
            Kind::IntegerParameter { get, .. } | Kind::EnumParameter { get, .. } => o.i32(get(&s.params)),
            Kind::BooleanParameter { get, .. } => o.bool(get(&s.params)),
            Kind::RealInput { get, .. } => o.f64(get(&s.inputs)),
            _ => {}
        }
    }
    o.opt(s.inputs.road.derivative);
    o.f64(s.inputs.road.since);
    o.bool(s.inputs_changed);
    o.f64(s.start_time);
    o.opt(s.stop_time);
    o.opt(s.tolerance);
    o.f64(s.last_successful_time);
    o.bool(s.station.is_some());
    if let Some(st) = &s.station {
        for v in VARIABLES {
            if let Kind::RealInput { get, .. } = v.kind {
                o.f64(get(&st.inputs));
            }
        }
        o.opt(st.inputs.road.derivative);
        o.f64(st.inputs.road.since);
        o.f64(st.start_time);
        o.f64(st.time);
        o.f64(st.t_int);
        st.y.iter().for_each(|x| o.f64(*x));
        let d = &st.solver;
        o.f64(d.rtol);
        d.atol.iter().for_each(|x| o.f64(*x));
        o.f64(d.h_max);
        o.f64(d.h);
        o.f64(d.log2_err_prev);
        d.k1.iter().for_each(|x| o.f64(*x));
        o.bool(d.fsal);
        o.u64(d.stats.accepted);
        o.u64(d.stats.rejected);
        o.u64(d.stats.evaluations);
        o.bool(d.dense_enabled);
        d.dense.iter().flatten().for_each(|x| o.f64(*x));
        o.f64(d.t_old);
        o.f64(d.h_last);
        o.opt(st.fixed_step);
        o.u64(st.evaluations);
        let rd = &st.ride;
        for x in [&rd.start, &rd.end] {
            x.modes.iter().for_each(|m| {
                o.f64(m.re);
                o.f64(m.im)
            });
            [x.aw2, x.aw4, x.ap2, x.a].iter().chain(x.rates.iter()).for_each(|v| o.f64(*v));
        }
        [rd.t_start, rd.t_end, rd.h].iter().chain(rd.input.iter()).for_each(|v| o.f64(*v));
        o.bool(st.random.is_some());
        o.f64(st.audit0);
        o.f64(st.dissipated);
    }
    o.bool(s.continuous.is_some());
    if let Some(c) = &s.continuous {
        o.f64(c.t);
        c.x.iter().for_each(|v| o.f64(*v));
        let b = &c.branches;
        for k in [b.contact, b.bump_stop, b.rebound_stop] {
            o.bool(k.engaged);
            o.bool(k.pushing);
        }
        o.bool(b.damper_bump);
        o.u64(c.events);
    }
    let len = (o.0.len() + 8) as u64;
    o.0[12..20].copy_from_slice(&len.to_le_bytes());
    let sum = fnv1a(&o.0);
    o.u64(sum);
    o.0
}

pub fn decode(bytes: &[u8]) -> Result<Snapshot, String> {
    if bytes.len() < HEADER + 8 {
        return Err(format!("{} bytes is too short for a TrackedStation FMU state", bytes.len()));
    }
    if &bytes[0..8] != MAGIC {
        return Err("not a TrackedStation FMU state (bad magic)".into());
    }
    let version = u32::from_le_bytes(bytes[8..12].try_into().expect("4 bytes"));
    if version != VERSION {
        return Err(format!("format version {version}, this FMU reads version {VERSION}"));
    }
    let len = u64::from_le_bytes(bytes[12..20].try_into().expect("8 bytes"));
    if len != bytes.len() as u64 {
        return Err(format!("length field says {len} bytes, {} given", bytes.len()));
    }
    let (body, sum) = bytes.split_at(bytes.len() - 8);
    if fnv1a(body) != u64::from_le_bytes(sum.try_into().expect("8 bytes")) {
        return Err("checksum mismatch (corrupted bytes)".into());
    }
    if &bytes[20..HEADER] != guid().as_bytes() {
        return Err("the state was saved by an FMU with another model description (GUID differs)".into());
    }
    let mut r = In { bytes: body, at: HEADER };
    let interface = if r.bool()? { Interface::ModelExchange } else { Interface::CoSimulation };
    let state = *STATES.get(r.i32()? as usize).ok_or("invalid FMI state")?;
    let mut params = Params::default();
    let mut inputs = Inputs::default();
    for v in VARIABLES {
        match v.kind {
            Kind::RealParameter { set, .. } => set(&mut params, r.f64()?),
            Kind::IntegerParameter { set, .. } | Kind::EnumParameter { set, .. } => set(&mut params, r.i32()?),
            Kind::BooleanParameter { set, .. } => set(&mut params, r.bool()?),
            Kind::RealInput { set, .. } => set(&mut inputs, r.f64()?),
            _ => {}
        }
    }
    inputs.road.derivative = r.opt()?;
    inputs.road.since = r.f64()?;
    let inputs_changed = r.bool()?;
    let start_time = r.f64()?;
    let stop_time = r.opt()?;
    let tolerance = r.opt()?;
    let last_successful_time = r.f64()?;
    let station = if r.bool()? {
        let config = Config::new(&params).map_err(|e| format!("its parameters are refused: {e}"))?;
        let mut st_inputs = Inputs::default();
        for v in VARIABLES {
            if let Kind::RealInput { set, .. } = v.kind {
                set(&mut st_inputs, r.f64()?);
            }
        }
        st_inputs.road.derivative = r.opt()?;
        st_inputs.road.since = r.f64()?;
        let st_start = r.f64()?;
        let time = r.f64()?;
        let t_int = r.f64()?;
        let mut y = [0.0; NS];
        for x in y.iter_mut() {
            *x = r.f64()?;
        }
        let rtol = r.f64()?;
        let mut atol = [0.0; NS];
        for x in atol.iter_mut() {
            *x = r.f64()?;
        }
        let h_max = r.f64()?;
        let mut solver = Dopri5::new(rtol, atol, h_max);
        solver.h = r.f64()?;
        solver.log2_err_prev = r.f64()?;
        for x in solver.k1.iter_mut() {
            *x = r.f64()?;
        }
        solver.fsal = r.bool()?;
        solver.stats = StepStats { accepted: r.u64()?, rejected: r.u64()?, evaluations: r.u64()? };
        solver.dense_enabled = r.bool()?;
        for row in solver.dense.iter_mut() {
            for x in row.iter_mut() {
                *x = r.f64()?;
            }
        }
        solver.t_old = r.f64()?;
        solver.h_last = r.f64()?;
        let fixed_step = r.opt()?;
        let evaluations = r.u64()?;
        let mut ride_states = [RideState::REST; 2];
        for x in ride_states.iter_mut() {
            for m in x.modes.iter_mut() {
                *m = nalgebra::Complex::new(r.f64()?, r.f64()?);
            }
            x.aw2 = r.f64()?;
            x.aw4 = r.f64()?;
            x.ap2 = r.f64()?;
            x.a = r.f64()?;
            for v in x.rates.iter_mut() {
                *v = r.f64()?;
            }
        }
        let mut ride = RideTrack::at_rest(0.0, RideState::REST);
        (ride.start, ride.end) = (ride_states[0], ride_states[1]);
        ride.t_start = r.f64()?;
        ride.t_end = r.f64()?;
        ride.h = r.f64()?;
        for v in ride.input.iter_mut() {
            *v = r.f64()?;
        }
        let has_random = r.bool()?;
        if has_random != (config.modes.road == crate::physics::RoadProfile::Random) {
            return Err("random-road table inconsistent with road.profile".into());
        }
        // the table is a pure function of class and seed: rebuilt, not stored
        let random = has_random.then(|| Box::new(RandomRoad::for_params(&params)));
        let audit0 = r.f64()?;
        let dissipated = r.f64()?;
        let station = Station {
            config,
            inputs: st_inputs,
            start_time: st_start,
            time,
            t_int,
            y,
            solver,
            fixed_step,
            evaluations,
            random,
            ride,
            ride_phis: PhiCache::EMPTY,
            gas_memo: GasMemo::default(),
            end_eval: EndEvaluation::none(),
            audit0,
            dissipated,
        };
        station.check_consistent(tolerance)?;
        Some(station)
    } else {
        None
    };
    let continuous = if r.bool()? {
        let t = r.f64()?;
        let mut x = [0.0; NX];
        for v in x.iter_mut() {
            *v = r.f64()?;
        }
        let mut clipped = [Clipped::default(); 3];
        for k in clipped.iter_mut() {
            *k = Clipped { engaged: r.bool()?, pushing: r.bool()? };
        }
        let branches = Branches { contact: clipped[0], bump_stop: clipped[1], rebound_stop: clipped[2], damper_bump: r.bool()? };
        Some(ContinuousState { t, x, branches, events: r.u64()? })
    } else {
        None
    };
    if r.at != body.len() {
        return Err(format!("{} unexpected bytes after the payload", body.len() - r.at));
    }
    Ok(Snapshot { interface, state, params, inputs, inputs_changed, start_time, stop_time, tolerance, station, continuous, last_successful_time })
}
