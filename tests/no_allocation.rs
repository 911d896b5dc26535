//! Real-time hosts (hardware-in-the-loop rigs) need a bound, not an average: after
//! initialization, fmi2DoStep, fmi2GetReal and fmi2SetReal (and FMI 3.0's fmi3DoStep,
//! fmi3GetFloat64 and fmi3SetFloat64) must not touch the heap. This test
//! binary counts every allocation of its process with a counting global allocator and drives each
//! FMU's model through the layer's C functions in-process (a library loaded with dlopen would
//! allocate through the system allocator, out of this count's sight).

use powertrain::fmi2::abi::{self, GuidCache};
use powertrain::fmi2::instance::Real;
use powertrain::fmi2::types::*;
use powertrain::model::Model;
use powertrain::models::{
    battery::BatteryFmu, electric_chassis::ElectricChassis, electric_vehicle::ElectricVehicle,
    engine::EngineFmu, hybrid_chassis::HybridChassis, hybrid_vehicle::HybridVehicle, motor::MotorFmu,
};
use powertrain::variables::{BaseType, Causality};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::ffi::CString;
use std::ptr;

/// Counts the allocations of the current thread while `COUNTING` is set on it (the test harness's
/// own threads allocate as they please).
struct Counting;

thread_local! {
    static COUNTING: Cell<bool> = const { Cell::new(false) };
    static COUNT: Cell<usize> = const { Cell::new(0) };
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if COUNTING.with(|c| c.get()) {
            COUNT.with(|n| n.set(n.get() + 1));
        }
        // SAFETY: forwarded unchanged to the system allocator.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, p: *mut u8, layout: Layout) {
        // SAFETY: as allocated by `alloc`.
        unsafe { System.dealloc(p, layout) }
    }
    unsafe fn realloc(&self, p: *mut u8, layout: Layout, new: usize) -> *mut u8 {
        if COUNTING.with(|c| c.get()) {
            COUNT.with(|n| n.set(n.get() + 1));
        }
        // SAFETY: as allocated by `alloc`.
        unsafe { System.realloc(p, layout, new) }
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

/// The allocations `f` makes on this thread.
fn allocations(f: impl FnOnce()) -> usize {
    COUNT.with(|n| n.set(0));
    COUNTING.with(|c| c.set(true));
    f();
    COUNTING.with(|c| c.set(false));
    COUNT.with(|n| n.get())
}

/// Instantiates and initializes `M` (resources from `folder` of this repository), then steps it
/// with inputs set before each step and every Real read after it, counting allocations.
fn check<M: Model>(folder: Option<&str>, h: f64, inputs: &[(&str, f64)]) {
    // One per model: a static inside a generic function is shared by all its instances.
    let cache: &'static GuidCache = Box::leak(Box::new(GuidCache::new()));
    let name = CString::new("rt").unwrap();
    let guid = CString::new(powertrain::description::guid::<M>().unwrap()).unwrap();
    let uri = folder.map(|f| CString::new(format!("file://{}/{f}", env!("CARGO_MANIFEST_DIR"))).unwrap());
    let cb = fmi2CallbackFunctions {
        logger: None,
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: ptr::null_mut(),
    };
    let vr = |n: &str| {
        M::variables()
            .iter()
            .filter(|v| v.base_type() == BaseType::Real)
            .position(|v| v.name == n)
            .unwrap_or_else(|| panic!("no Real {n}")) as u32
    };
    let in_vrs: Vec<u32> = inputs.iter().map(|(n, _)| vr(n)).collect();
    let in_vals: Vec<f64> = inputs.iter().map(|(_, x)| *x).collect();
    let outs: Vec<u32> = M::variables()
        .iter()
        .filter(|v| v.base_type() == BaseType::Real)
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(k, _)| k as u32)
        .collect();
    let mut values = vec![0.0; outs.len()];
    // SAFETY: valid strings, callbacks and arrays of the lengths given; the instance is freed last.
    unsafe {
        let c = abi::instantiate::<M>(
            cache,
            name.as_ptr(),
            FMI2_CO_SIMULATION,
            guid.as_ptr(),
            uri.as_ref().map_or(ptr::null(), |u| u.as_ptr()),
            &cb,
            0,
            0,
        );
        assert!(!c.is_null());
        assert_eq!(abi::setup_experiment::<M>(c, 0, 0.0, 0.0, 0, 0.0), Status::Ok);
        assert_eq!(abi::enter_initialization_mode::<M>(c), Status::Ok);
        assert_eq!(abi::exit_initialization_mode::<M>(c), Status::Ok);
        let mut t = 0.0;
        let n = allocations(|| {
            for _ in 0..200 {
                assert_eq!(
                    abi::set_values::<M, Real>(c, in_vrs.as_ptr(), in_vrs.len(), in_vals.as_ptr()),
                    Status::Ok
                );
                assert_eq!(abi::do_step::<M>(c, t, h, 1), Status::Ok);
                t += h;
                let s = abi::get_values::<M, Real>(c, outs.as_ptr(), outs.len(), values.as_mut_ptr());
                assert_eq!(s, Status::Ok);
            }
        });
        assert_eq!(n, 0, "{}: {n} heap allocations in 200 steps with SetReal and GetReal", M::INFO.name);
        abi::free_instance::<M>(c, "fmi2FreeInstance");
    }
    check_fmi3::<M>(folder, h, inputs);
}

/// The same through the FMI 3.0 functions: fmi3SetFloat64, fmi3DoStep, fmi3GetFloat64.
fn check_fmi3<M: Model>(folder: Option<&str>, h: f64, inputs: &[(&str, f64)]) {
    use powertrain::fmi3::{abi as a3, kinds::Float64, state};
    let cache: &'static GuidCache = Box::leak(Box::new(GuidCache::new()));
    let name = CString::new("rt3").unwrap();
    let token = CString::new(powertrain::description::guid::<M>().unwrap()).unwrap();
    let path = folder.map(|f| CString::new(format!("{}/{f}/", env!("CARGO_MANIFEST_DIR"))).unwrap());
    // FMI 3.0 value references: the declaration's place, from 1.
    let vr = |n: &str| {
        M::variables().iter().position(|v| v.name == n).unwrap_or_else(|| panic!("no {n}")) as u32 + 1
    };
    let in_vrs: Vec<u32> = inputs.iter().map(|(n, _)| vr(n)).collect();
    let in_vals: Vec<f64> = inputs.iter().map(|(_, x)| *x).collect();
    let outs: Vec<u32> = M::variables()
        .iter()
        .enumerate()
        .filter(|(_, v)| v.base_type() == BaseType::Real && v.causality == Causality::Output)
        .map(|(k, _)| k as u32 + 1)
        .collect();
    let mut values = vec![0.0; outs.len()];
    let (mut event, mut terminate, mut early, mut last) = (0u8, 0u8, 0u8, 0.0);
    // SAFETY: valid strings and arrays of the lengths given; the instance is freed last.
    unsafe {
        let c = a3::instantiate_co_simulation::<M>(
            cache,
            name.as_ptr(),
            token.as_ptr(),
            path.as_ref().map_or(ptr::null(), |p| p.as_ptr()),
            0,
            0,
            0,
            0,
            ptr::null(),
            0,
            ptr::null_mut(),
            None,
            None,
        );
        assert!(!c.is_null());
        assert_eq!(a3::enter_initialization_mode::<M>(c, 0, 0.0, 0.0, 0, 0.0), Status::Ok);
        assert_eq!(
            a3::transition::<M>(c, "fmi3ExitInitializationMode", state::EXIT_INITIALIZATION_MODE, |i| {
                i.exit_initialization_mode()
            }),
            Status::Ok
        );
        let mut t = 0.0;
        let n = allocations(|| {
            for _ in 0..200 {
                let (vrs, n) = (in_vrs.as_ptr(), in_vrs.len());
                assert_eq!(a3::set_values::<M, Float64>(c, vrs, n, in_vals.as_ptr(), n), Status::Ok);
                let s = a3::do_step::<M>(c, t, h, 1, &mut event, &mut terminate, &mut early, &mut last);
                assert_eq!(s, Status::Ok);
                t += h;
                let s = a3::get_values::<M, Float64>(
                    c,
                    outs.as_ptr(),
                    outs.len(),
                    values.as_mut_ptr(),
                    outs.len(),
                );
                assert_eq!(s, Status::Ok);
            }
        });
        assert_eq!(n, 0, "{}: {n} heap allocations in 200 FMI 3.0 steps with Set/GetFloat64", M::INFO.name);
        abi::free_instance::<M>(c, "fmi3FreeInstance");
    }
}

#[test]
fn battery_steps_without_allocating() {
    check::<BatteryFmu>(None, 1.0, &[("current", 40.0), ("ambientTemperature", 298.15)]);
}

#[test]
fn motor_steps_without_allocating() {
    check::<MotorFmu>(
        Some("data/motors"),
        1e-3,
        &[("torqueReference", 120.0), ("speed", 300.0), ("dcVoltage", 850.0)],
    );
}

#[test]
fn engine_steps_without_allocating() {
    check::<EngineFmu>(Some("data/engines"), 0.01, &[("throttle", 0.4), ("speed", 300.0)]);
}

#[test]
fn electric_vehicle_steps_without_allocating() {
    check::<ElectricVehicle>(Some("data/cycles"), 1e-3, &[("grade", 0.02), ("ambientTemperature", 293.15)]);
}

#[test]
fn electric_chassis_steps_without_allocating() {
    check::<ElectricChassis>(
        Some("data/cycles"),
        1e-3,
        &[("EM1.torque", 40.0), ("EM1.electricPower", 8000.0)],
    );
}

#[test]
fn hybrid_chassis_steps_without_allocating() {
    powertrain::tools::packaging::spec("HybridChassis").and_then(|s| s.resource_dir()).unwrap();
    check::<HybridChassis>(
        Some("target/resources/HybridChassis"),
        1e-3,
        &[("engine.torque", 40.0), ("EM.electricPower", 2000.0)],
    );
}

#[test]
fn hybrid_vehicle_steps_without_allocating() {
    // Its resources (cycles and engine maps) gathered in one folder, as in the FMU.
    powertrain::tools::packaging::spec("HybridVehicle").and_then(|s| s.resource_dir()).unwrap();
    check::<HybridVehicle>(
        Some("target/resources/HybridVehicle"),
        1e-3,
        &[("grade", 0.02), ("ambientTemperature", 293.15)],
    );
}

/// The count itself works: a test that allocates is seen.
#[test]
fn the_counter_sees_an_allocation() {
    assert!(allocations(|| drop(std::hint::black_box(vec![1u8; 64]))) >= 1);
}
