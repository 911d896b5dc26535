//! The Motor FMU through its C API: one doStep at 1 ms and at 10 ms, and a whole synthetic
//! 1200 s profile (torque steps and a speed sweep) at 10 ms communication steps.
//!     cargo bench --bench motor

#[path = "../tests/common/mod.rs"]
mod common;

use criterion::{black_box, criterion_group, criterion_main, Criterion};

fn quiet(fmu: &'static common::Fmu) -> common::Instance {
    let i = fmu.instantiate_with("bench", &fmu.guid, None, false).unwrap();
    i.start();
    i
}

fn bench(c: &mut Criterion) {
    let fmu = common::load("motor-fmu", "Motor", "Motor");
    for h in [1e-3, 1e-2] {
        let inst = quiet(fmu);
        assert_eq!(inst.set("torqueReference", 60.0), common::OK);
        assert_eq!(inst.set("speed", 250.0), common::OK);
        let mut t = 0.0;
        c.bench_function(&format!("motor fmi2DoStep h={h} s (internal step 1 ms)"), |b| {
            b.iter(|| {
                let s = inst.step(t, h);
                t += h;
                black_box(s)
            })
        });
    }
    let (tq, w) = (fmu.vr("torqueReference"), fmu.vr("speed"));
    let mut group = c.benchmark_group("motor profile");
    group.sample_size(10);
    group.bench_function("1200 s synthetic profile, h = 10 ms", |b| {
        b.iter(|| {
            let inst = quiet(fmu);
            let h = 0.01;
            for k in 0..120_000 {
                let t = k as f64 * h;
                let vals = [
                    [120.0, 40.0, -80.0, 0.0][(t / 9.0) as usize % 4],
                    20.0 + 380.0 * (0.5 - 0.5 * (t / 60.0).cos()),
                ];
                unsafe { (fmu.api.SetReal)(inst.c, [tq, w].as_ptr(), 2, vals.as_ptr()) };
                assert_eq!(inst.step(t, h), common::OK);
            }
            black_box(inst.get("energyElectric"))
        })
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
