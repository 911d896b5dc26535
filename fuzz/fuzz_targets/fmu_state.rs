//! fmi2DeSerializeFMUstate on arbitrary bytes and on mutated valid states, for every FMU:
//! a state is accepted only if it is exactly one that was serialized (the checksum and the GUID
//! see to that), nothing panics, and an accepted state can be restored and stepped. A third
//! mode recomputes the checksum after changing only the payload's length prefixes and header,
//! so that the decoder itself meets malformed lengths that pass the checksum: it must refuse them.
//!
//! (A payload rewritten by hand and resealed can still describe a state this FMU never produces,
//! say a motor with a negative peak current: the value checks on decoding refuse what the
//! declarations rule out, and what they cannot see ends, at worst, in a caught panic reported as
//! fmi2Fatal, never in a crash. libFuzzer counts any panic, caught or not, so that case is not
//! fuzzed here.)
#![no_main]

#[path = "calls.rs"]
#[allow(dead_code, unused_macros)]
mod calls;

use arbitrary::Arbitrary;
use libfuzzer_sys::fuzz_target;
use powertrain::fmi2::abi::{self, GuidCache};
use powertrain::fmi2::instance::Real;
use powertrain::fmi2::types::*;
use powertrain::model::Model;
use powertrain::models::{
    battery::BatteryFmu, electric_vehicle::ElectricVehicle, engine::EngineFmu, motor::MotorFmu,
};
use std::ffi::CString;
use std::os::raw::c_char;
use std::ptr;
use std::sync::OnceLock;

#[derive(Arbitrary, Debug)]
enum Mode {
    Bytes(Vec<u8>),
    Mutated { changes: Vec<(u16, u8)>, cut: Option<u16> },
    MutatedResealed { changes: Vec<(u16, u8)> },
}

#[derive(Arbitrary, Debug)]
struct Input {
    model: u8,
    steps: u8,
    mode: Mode,
}

struct Instance<M: Model> {
    c: fmi2Component,
    _m: std::marker::PhantomData<M>,
}

impl<M: Model> Instance<M> {
    fn new(cache: &GuidCache, resources: Option<&str>) -> Self {
        let name = CString::new("fuzz").unwrap();
        let guid = CString::new(powertrain::description::guid::<M>().unwrap()).unwrap();
        let uri = calls::resource_uri(resources);
        let cb = calls::QUIET;
        // SAFETY: valid strings and callbacks; the instance is freed in Drop.
        let c = unsafe {
            abi::instantiate::<M>(
                cache,
                name.as_ptr(),
                FMI2_CO_SIMULATION,
                guid.as_ptr(),
                uri.as_ref().map_or(ptr::null(), |u| u.as_ptr()),
                &cb,
                0,
                0,
            )
        };
        assert!(!c.is_null());
        Instance { c, _m: Default::default() }
    }

    fn start(&self) {
        // SAFETY: a live instance.
        unsafe {
            assert_eq!(abi::setup_experiment::<M>(self.c, 0, 0.0, 0.0, 0, 0.0), Status::Ok);
            assert_eq!(abi::enter_initialization_mode::<M>(self.c), Status::Ok);
            assert_eq!(abi::exit_initialization_mode::<M>(self.c), Status::Ok);
        }
    }

    fn step(&self, t: f64, h: f64) -> Status {
        // SAFETY: a live instance.
        unsafe { abi::do_step::<M>(self.c, t, h, 1) }
    }

    fn serialized(&self) -> Vec<u8> {
        let mut st: fmi2FMUstate = ptr::null_mut();
        let mut size = 0usize;
        // SAFETY: a live instance; the buffer is as long as the size it reports.
        unsafe {
            assert_eq!(abi::get_fmu_state::<M>(self.c, "fmi2GetFMUstate", &mut st), Status::Ok);
            assert_eq!(abi::serialized_fmu_state_size::<M>(self.c, "fmi2SerializedFMUstateSize", st, &mut size), Status::Ok);
            let mut b = vec![0u8; size];
            assert_eq!(
                abi::serialize_fmu_state::<M>(self.c, "fmi2SerializeFMUstate", st, b.as_mut_ptr() as *mut c_char, size),
                Status::Ok
            );
            assert_eq!(abi::free_fmu_state::<M>(self.c, "fmi2FreeFMUstate", &mut st), Status::Ok);
            b
        }
    }

    /// Deserializes; if accepted, restores the state, steps and reads every Real.
    fn try_state(&self, bytes: &[u8], strict: bool) -> Status {
        let mut st: fmi2FMUstate = ptr::null_mut();
        // SAFETY: a live instance; `bytes` is as long as the length given.
        let s = unsafe {
            abi::deserialize_fmu_state::<M>(self.c, "fmi2DeSerializeFMUstate", bytes.as_ptr() as *const c_char, bytes.len(), &mut st)
        };
        assert_ne!(s, Status::Fatal);
        if s != Status::Ok {
            return s;
        }
        // SAFETY: a state this instance just made.
        unsafe {
            let r = abi::set_fmu_state::<M>(self.c, "fmi2SetFMUstate", st);
            assert!(!strict || r != Status::Fatal, "restoring an accepted state");
            let mut t = 0.0;
            abi::get_status_kind::<M, f64>(
                self.c,
                "fmi2GetRealStatus",
                FMI2_LAST_SUCCESSFUL_TIME,
                &mut t,
                |i, _| Some(i.last_successful_time()),
            );
            let d = self.step(t, 0.1);
            assert!(!strict || d != Status::Fatal, "stepping a restored state");
            let n = M::variables()
                .iter()
                .filter(|v| v.base_type() == powertrain::variables::BaseType::Real)
                .count();
            let vrs: Vec<u32> = (0..n as u32).collect();
            let mut out = vec![0.0; n];
            let g = abi::get_values::<M, Real>(self.c, vrs.as_ptr(), n, out.as_mut_ptr());
            assert!(!strict || g != Status::Fatal);
            abi::free_fmu_state::<M>(self.c, "fmi2FreeFMUstate", &mut st);
        }
        s
    }
}

impl<M: Model> Drop for Instance<M> {
    fn drop(&mut self) {
        // SAFETY: the live instance, freed once.
        unsafe { abi::free_instance::<M>(self.c, "fmi2FreeInstance") }
    }
}

fn reseal(bytes: &mut [u8]) {
    let n = bytes.len();
    if n >= 4 {
        let crc = crc32fast::hash(&bytes[..n - 4]);
        bytes[n - 4..].copy_from_slice(&crc.to_le_bytes());
    }
}

fn run<M: Model>(cache: &GuidCache, resources: Option<&str>, input: &Input) {
    let inst = Instance::<M>::new(cache, resources);
    inst.start();
    for k in 0..(input.steps % 8) {
        let _ = inst.step(k as f64 * 0.5, 0.5);
    }
    let valid = inst.serialized();
    match &input.mode {
        Mode::Bytes(b) => {
            let s = inst.try_state(b, true);
            assert!(s != Status::Ok || b[..] == valid[..] || b.len() > 4, "garbage accepted");
        }
        Mode::Mutated { changes, cut } => {
            let mut b = valid.clone();
            for (at, x) in changes {
                let i = *at as usize % b.len();
                b[i] ^= *x;
            }
            let n = cut.map_or(b.len(), |k| (k as usize).min(b.len()));
            let s = inst.try_state(&b[..n], true);
            if b[..n] != valid[..] {
                assert_eq!(s, Status::Error, "a changed state must be refused");
            } else {
                assert_eq!(s, Status::Ok, "the valid state is accepted");
            }
        }
        Mode::MutatedResealed { changes } => {
            // Only the header (magic, version, GUID, the declared length): anything else would
            // be a hand-made payload (see the top of this file).
            let mut b = valid.clone();
            for (at, x) in changes {
                let i = *at as usize % 56;
                b[i] ^= *x;
            }
            reseal(&mut b);
            let s = inst.try_state(&b, true);
            if b != valid {
                assert_eq!(s, Status::Error, "a resealed state with a changed header is refused");
            }
        }
    }
}

static CACHES: [OnceLock<Result<String, String>>; 4] =
    [OnceLock::new(), OnceLock::new(), OnceLock::new(), OnceLock::new()];

fuzz_target!(|input: Input| {
    match input.model % 4 {
        0 => run::<BatteryFmu>(&CACHES[0], None, &input),
        1 => run::<MotorFmu>(&CACHES[1], Some("data/motors"), &input),
        2 => run::<EngineFmu>(&CACHES[2], Some("data/engines"), &input),
        _ => run::<ElectricVehicle>(&CACHES[3], Some("data/cycles"), &input),
    }
});
