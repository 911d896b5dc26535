//! Exact solution of a linear, time-invariant system of two states, x' = A x + b, over any
//! step: x(t) = x* + e^{At} (x0 - x*), with e^{At} in closed form for real, repeated and complex
//! eigenvalues. Used where a fast linear loop (a current controller around an RL circuit) must
//! be stepped with steps far longer than its time constants.

pub type M2 = [[f64; 2]; 2];
pub type V2 = [f64; 2];

pub fn mul(a: &M2, x: &V2) -> V2 {
    [a[0][0] * x[0] + a[0][1] * x[1], a[1][0] * x[0] + a[1][1] * x[1]]
}

/// e^{At}.
pub fn expm(a: &M2, t: f64) -> M2 {
    let tr = a[0][0] + a[1][1];
    let det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
    let s = 0.5 * tr; // mean of the eigenvalues
    let disc = s * s - det; // (half the eigenvalue difference)^2
                            // e^{At} = e^{st} [ c(t) I + g(t) (A - sI) ], with c, g from the eigenvalue difference.
                            // sinh(dt)/d and sin(wt)/w stay accurate for tiny d and w: only exact zero needs its own form.
    let d = disc.abs().sqrt();
    let (e, c, g) = if disc > 0.0 && d * t > 1.0 {
        // Far apart: e^{st} cosh(dt) as a sum of two decaying exponentials, which cannot overflow.
        let (e1, e2) = (((s + d) * t).exp(), ((s - d) * t).exp());
        (1.0, 0.5 * (e1 + e2), 0.5 * (e1 - e2) / d)
    } else if disc > 0.0 {
        ((s * t).exp(), (d * t).cosh(), (d * t).sinh() / d)
    } else if disc < 0.0 {
        ((s * t).exp(), (d * t).cos(), (d * t).sin() / d)
    } else {
        ((s * t).exp(), 1.0, t)
    };
    [[e * (c + g * (a[0][0] - s)), e * g * a[0][1]], [e * g * a[1][0], e * (c + g * (a[1][1] - s))]]
}

/// The equilibrium x* = -A^{-1} b, if A is invertible.
pub fn equilibrium(a: &M2, b: &V2) -> Option<V2> {
    let det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
    if det.abs() < 1e-300 {
        return None;
    }
    Some([(-a[1][1] * b[0] + a[0][1] * b[1]) / det, (a[1][0] * b[0] - a[0][0] * b[1]) / det])
}

/// The state at time t from x0, given the equilibrium.
pub fn state_at(a: &M2, x_eq: &V2, x0: &V2, t: f64) -> V2 {
    let d = mul(&expm(a, t), &[x0[0] - x_eq[0], x0[1] - x_eq[1]]);
    [x_eq[0] + d[0], x_eq[1] + d[1]]
}

/// 5-point Gauss-Legendre nodes and weights on [0, 1].
pub const GAUSS5: [(f64, f64); 5] = [
    (0.046_910_077_030_668, 0.118_463_442_528_095),
    (0.230_765_344_947_158, 0.239_314_335_249_683),
    (0.5, 0.284_444_444_444_444_4),
    (0.769_234_655_052_842, 0.239_314_335_249_683),
    (0.953_089_922_969_332, 0.118_463_442_528_095),
];

#[cfg(test)]
mod tests {
    use super::*;

    /// Reference: many tiny RK4 steps.
    fn rk4(a: &M2, b: &V2, x0: V2, t: f64) -> V2 {
        let n = 200_000;
        let h = t / n as f64;
        let f = |x: V2| {
            let ax = mul(a, &x);
            [ax[0] + b[0], ax[1] + b[1]]
        };
        let mut x = x0;
        for _ in 0..n {
            let k1 = f(x);
            let k2 = f([x[0] + 0.5 * h * k1[0], x[1] + 0.5 * h * k1[1]]);
            let k3 = f([x[0] + 0.5 * h * k2[0], x[1] + 0.5 * h * k2[1]]);
            let k4 = f([x[0] + h * k3[0], x[1] + h * k3[1]]);
            for i in 0..2 {
                x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            }
        }
        x
    }

    #[test]
    fn matches_numerical_integration_in_all_three_cases() {
        let cases: [M2; 4] = [
            [[-500.0, 5e4], [-1.0, 0.0]],  // real distinct (d = 112 1/s: both forms below)
            [[-500.0, 7e4], [-1.0, 0.0]],  // complex, fast
            [[-40.0, -400.0], [1.0, 0.0]], // repeated: (s+20)^2
            [[-2.0, 50.0], [-3.0, -1.0]],  // complex
        ];
        for a in cases {
            let b = [3.0, -1.0];
            let xe = equilibrium(&a, &b).unwrap();
            let x0 = [10.0, 0.02];
            for t in [0.005, 0.05] {
                let exact = state_at(&a, &xe, &x0, t);
                let long = state_at(&a, &xe, &x0, 100.0);
                assert!(
                    (long[0] - xe[0]).abs() < 1e-9 && (long[1] - xe[1]).abs() < 1e-9,
                    "{a:?}: settles, no overflow"
                );
                let num = rk4(&a, &b, x0, t);
                for i in 0..2 {
                    assert!(
                        (exact[i] - num[i]).abs() < 1e-8 * num[i].abs().max(1.0),
                        "{a:?}: {exact:?} vs {num:?}"
                    );
                }
            }
        }
    }

    /// Asserts e^{At} is `want`, each entry within `tol`.
    fn expm_is(a: M2, t: f64, want: M2, tol: f64) {
        let got = expm(&a, t);
        for i in 0..2 {
            for j in 0..2 {
                assert!((got[i][j] - want[i][j]).abs() <= tol, "{a:?} at {t}: {got:?} vs {want:?}");
            }
        }
    }

    #[test]
    fn the_exponential_has_its_closed_forms_in_each_case() {
        let close = |a: M2, t: f64, want: M2| expm_is(a, t, want, 1e-14);
        for t in [0.0, 0.3, 2.0] {
            let e = f64::exp;
            // distinct real eigenvalues -1 and -3 (d t = 0.3 and 2: both forms), coupled by 5
            // (the e^{-t} - e^{-3t} term, halved by the eigenvalue difference)
            close([[-1.0, 5.0], [0.0, -3.0]], t, [[e(-t), 2.5 * (e(-t) - e(-3.0 * t))], [0.0, e(-3.0 * t)]]);
            // a repeated eigenvalue: e^{-t} (I + t N)
            close([[-1.0, 1.0], [0.0, -1.0]], t, [[e(-t), t * e(-t)], [0.0, e(-t)]]);
            // imaginary ones, damped: e^{-t/2} times a rotation
            let (c, s) = (t.cos(), t.sin());
            close(
                [[-0.5, 1.0], [-1.0, -0.5]],
                t,
                [[e(-t / 2.0) * c, e(-t / 2.0) * s], [-e(-t / 2.0) * s, e(-t / 2.0) * c]],
            );
        }
    }

    #[test]
    fn each_real_form_is_used_where_the_other_would_fail() {
        // Eigenvalues -1 -+ 1e-6 over 2 s: d t = 2e-6, where the difference of two exponentials
        // would lose ten digits to cancellation (sinh(d t) / d keeps them); eigenvalues -1 and
        // -17 over 100 s: d t = 800, where e^{st} cosh(d t) is 0 times infinity (the two
        // decaying exponentials are not).
        let delta = 1e-6;
        let got = expm(&[[-1.0 + delta, 1.0], [0.0, -1.0 - delta]], 2.0);
        let coupled = (-2.0_f64).exp() * (2.0 * delta).sinh() / delta;
        assert!((got[0][1] - coupled).abs() < 1e-13 * coupled, "{got:?} against {coupled}");
        let e100 = (-100.0_f64).exp();
        expm_is([[-1.0, 1.0], [0.0, -17.0]], 100.0, [[e100, e100 / 16.0], [0.0, 0.0]], 1e-15 * e100);
    }

    #[test]
    fn a_singular_system_has_no_equilibrium() {
        assert_eq!(equilibrium(&[[1.0, 2.0], [2.0, 4.0]], &[1.0, 1.0]), None);
        assert_eq!(equilibrium(&[[-2.0, 0.0], [0.0, -4.0]], &[2.0, 8.0]), Some([1.0, 2.0]));
        assert_eq!(equilibrium(&[[0.0, 1.0], [-2.0, 0.0]], &[3.0, -4.0]), Some([-2.0, -3.0]));
        assert_eq!(state_at(&[[-2.0, 0.0], [0.0, -4.0]], &[1.0, 2.0], &[1.0, 2.0], 5.0), [1.0, 2.0]);
    }

    #[test]
    fn gauss_weights_integrate_polynomials_exactly() {
        let w: f64 = GAUSS5.iter().map(|g| g.1).sum();
        assert!((w - 1.0).abs() < 1e-14);
        let x8: f64 = GAUSS5.iter().map(|g| g.1 * g.0.powi(8)).sum();
        assert!((x8 - 1.0 / 9.0).abs() < 1e-13);
    }
}
