//! Cost of the C API of the Battery FMU (FMI 2.0 and FMI 3.0, the same library, in one run),
//! against its physics called directly.
//!     cargo bench --bench c_api

#[path = "../tests/common/mod.rs"]
mod common;

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use powertrain::model::{Model, Silent};
use powertrain::models::battery::BatteryFmu;

/// Ten Real outputs: the Battery's cross-check case's.
const TEN: &[&str] = <BatteryFmu as Model>::CASES[0].outputs;

/// An instance with logging off, as importers run by default.
fn quiet(fmu: &'static common::Fmu, name: &str) -> common::Instance {
    fmu.instantiate_with(name, &fmu.guid, None, false).unwrap()
}

fn bench(c: &mut Criterion) {
    let fmu = common::load("battery-fmu", "Battery", "Battery");
    // A small current: the battery must not run empty during millions of iterations.
    for h in [1e-3, 1.0] {
        let inst = quiet(fmu, "bench");
        inst.start();
        assert_eq!(inst.set("current", 1e-3), common::OK);
        let mut t = 0.0;
        c.bench_function(&format!("battery fmi2DoStep h={h} s"), |b| {
            b.iter(|| {
                let s = inst.step(t, h);
                t += h;
                black_box(s)
            })
        });
    }
    {
        let mut m = BatteryFmu::default();
        m.initialize(&Silent).unwrap();
        let mut t = 0.0;
        c.bench_function("battery physics step+outputs h=1 s (no C API)", |b| {
            // The same constant current as the C API's bench above, so that the difference is the
            // layer's cost (the Tremblay model's charge and discharge branches cost differently).
            m.current = 1e-3;
            b.iter(|| {
                m.step(t, 1.0, &Silent).unwrap();
                m.update_outputs();
                t += 1.0;
            })
        });
    }
    let inst = quiet(fmu, "bench-values");
    inst.start();
    let vrs: Vec<u32> = TEN.iter().map(|n| fmu.vr(n)).collect();
    let mut out = [0.0f64; 10];
    c.bench_function("battery fmi2GetReal 10 variables", |b| {
        b.iter(|| unsafe { (fmu.api.GetReal)(inst.c, vrs.as_ptr(), 10, out.as_mut_ptr()) })
    });
    let inputs: Vec<u32> =
        (0..10).map(|k| fmu.vr(if k % 2 == 0 { "current" } else { "ambientTemperature" })).collect();
    let values: Vec<f64> = (0..10).map(|k| if k % 2 == 0 { 1e-3 } else { 298.15 }).collect();
    c.bench_function("battery fmi2SetReal 10 values", |b| {
        b.iter(|| unsafe { (fmu.api.SetReal)(inst.c, inputs.as_ptr(), 10, values.as_ptr()) })
    });
    // The same through the FMI 3.0 functions of the same library, in the same run.
    let fmu3 = common::fmi3::load3("battery-fmu", "Battery", "Battery");
    for h in [1e-3, 1.0] {
        let inst = fmu3.instantiate_quiet("bench3");
        inst.start();
        assert_eq!(common::Host::set(&inst, "current", 1e-3), common::OK);
        let mut t = 0.0;
        c.bench_function(&format!("battery fmi3DoStep h={h} s"), |b| {
            b.iter(|| {
                let s = inst.do_step(t, h);
                t += h;
                black_box(s)
            })
        });
    }
    let inst3 = fmu3.instantiate_quiet("bench3-values");
    inst3.start();
    let vrs3: Vec<u32> = TEN.iter().map(|n| fmu3.vr(n)).collect();
    c.bench_function("battery fmi3GetFloat64 10 variables", |b| {
        b.iter(|| unsafe { (fmu3.api.GetFloat64)(inst3.c, vrs3.as_ptr(), 10, out.as_mut_ptr(), 10) })
    });
    let inputs3: Vec<u32> =
        (0..10).map(|k| fmu3.vr(if k % 2 == 0 { "current" } else { "ambientTemperature" })).collect();
    c.bench_function("battery fmi3SetFloat64 10 values", |b| {
        b.iter(|| unsafe { (fmu3.api.SetFloat64)(inst3.c, inputs3.as_ptr(), 10, values.as_ptr(), 10) })
    });
    c.bench_function("battery fmi2Instantiate+init+free", |b| {
        b.iter(|| {
            let i = quiet(fmu, "cycle");
            i.start();
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
