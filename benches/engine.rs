//! The Engine FMU through its C API: one doStep at 10 ms and at 1 s, at part load.
//!     cargo bench --bench engine

#[path = "../tests/common/mod.rs"]
mod common;

use criterion::{black_box, criterion_group, criterion_main, Criterion};

fn bench(c: &mut Criterion) {
    let fmu = common::load("engine-fmu", "Engine", "Engine");
    let uri = format!("file://{}/data/engines", env!("CARGO_MANIFEST_DIR"));
    for h in [1e-2, 1.0] {
        let inst = fmu.instantiate_with("bench", &fmu.guid, Some(&uri), false).unwrap();
        inst.start();
        assert_eq!(inst.set("throttle", 0.45), common::OK);
        assert_eq!(inst.set("speed", 314.0), common::OK);
        let mut t = 0.0;
        c.bench_function(&format!("engine fmi2DoStep h={h} s"), |b| {
            b.iter(|| {
                let s = inst.step(t, h);
                t += h;
                black_box(s)
            })
        });
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
