//! The ElectricVehicle FMU through its C API: a whole NEDC and FTP-75, one doStep per second and
//! one doStep for the whole cycle (the comparison with FASTSim is `powertrain bench`).
//!     cargo bench --bench vehicle

#[path = "../tests/common/mod.rs"]
mod common;

use criterion::{black_box, criterion_group, criterion_main, Criterion};

fn bench(c: &mut Criterion) {
    let fmu = common::load("electric-vehicle-fmu", "ElectricVehicle", "ElectricVehicle");
    let uri = format!("file://{}/data/cycles", env!("CARGO_MANIFEST_DIR"));
    let mut group = c.benchmark_group("vehicle");
    group.sample_size(10);
    for (name, cycle, duration) in [("NEDC", 1, 1180.0), ("FTP75", 5, 1874.0)] {
        for (label, h) in [("doStep per second", 1.0), ("one doStep", duration)] {
            group.bench_function(format!("{name}, {label}"), |b| {
                b.iter(|| {
                    let i = fmu.instantiate_with("bench", &fmu.guid, Some(&uri), false).unwrap();
                    assert_eq!(i.setup(0.0), common::OK);
                    assert_eq!(i.enter(), common::OK);
                    assert_eq!(i.set_int("cycle", cycle), common::OK);
                    assert_eq!(i.exit(), common::OK);
                    let n = (duration / h) as usize;
                    for k in 0..n {
                        assert_eq!(i.step(k as f64 * h, h), common::OK);
                    }
                    black_box(i.get("consumption"))
                })
            });
        }
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
