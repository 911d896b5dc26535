//! Why the motor's two-state current loop keeps its hand-written closed forms rather than
//! nalgebra's general ones: e^{At} of the loop's 2x2 matrix and its equilibrium, as the analytic
//! motor needs them every internal step, by `numerics::linear2` and by nalgebra (Matrix2::exp,
//! a Pade approximant with scaling and squaring; an LU solve).
//!     cargo bench --bench numerics

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use nalgebra::{Matrix2, Vector2};
use powertrain::numerics::linear2;

fn bench(c: &mut Criterion) {
    // The TMK0175-100's loop at 100 Hz bandwidth: L = 8.6 mH, R = 0.26 ohm (illustrative).
    let (l, r, kp, ki) = (8.6e-3, 0.26, 5.4, 163.0);
    let a = [[-(kp + r) / l, ki / l], [-1.0, 0.0]];
    let b = [100.0, 20.0];
    let t = 1e-3;
    let na = Matrix2::new(a[0][0], a[0][1], a[1][0], a[1][1]);
    let nb = Vector2::new(b[0], b[1]);
    c.bench_function("linear2 expm (closed form)", |bch| {
        bch.iter(|| linear2::expm(black_box(&a), black_box(t)))
    });
    c.bench_function("nalgebra Matrix2::exp", |bch| bch.iter(|| (black_box(na) * black_box(t)).exp()));
    c.bench_function("linear2 equilibrium", |bch| {
        bch.iter(|| linear2::equilibrium(black_box(&a), black_box(&b)))
    });
    c.bench_function("nalgebra LU solve 2x2", |bch| bch.iter(|| black_box(na).lu().solve(&-black_box(nb))));
    // The two agree: the closed form is exact up to rounding.
    let (e, n) = (linear2::expm(&a, t), (na * t).exp());
    for i in 0..2 {
        for j in 0..2 {
            assert!((e[i][j] - n[(i, j)]).abs() < 1e-9 * (1.0 + e[i][j].abs()), "{e:?} vs {n}");
        }
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
