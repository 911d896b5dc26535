//! A DC source with an internal resistance (a battery pack as E - R i, or one reflected into a
//! motor's mono-phase equivalent) feeding a load whose draw depends on the voltage it gets (an
//! inverter at its voltage limit draws more the higher the voltage). The voltage they settle to
//! is solved, not lagged: held from one step to the next it makes a stiff pair (the load's
//! sensitivity times the source's resistance well above one) chatter.

/// The terminal voltage v of the source (open-circuit `e`, resistance `r`) at which the power it
/// gives, v (e - v) / r, is what the load draws at that voltage, `draw(v)` (W, negative:
/// returned). The source's side falls and, for a draw that does not fall as the voltage rises,
/// the load's side rises with v above e / 2, so there is one balance there, found by bisection
/// to 1e-12 of e. None when the load asks more than the source's best, e^2 / 4r, or returns
/// more than a voltage of 1e16 e would take back.
pub fn balance(e: f64, r: f64, draw: impl Fn(f64) -> f64) -> Option<f64> {
    let excess = |v: f64| v * (e - v) / r - draw(v);
    let (mut lo, mut hi) = (0.5 * e, e);
    if !(excess(lo) >= 0.0) {
        return None;
    }
    // returned power raises the terminal voltage above e: the bracket moves up, its step
    // doubling each time, until it holds the balance; 60 steps reach 1e16 e, beyond is none
    let mut widen = 0;
    while excess(hi) > 0.0 {
        if widen == 60 {
            return None;
        }
        lo = hi;
        hi = e + 2.0 * (hi - e) + 0.01 * e;
        widen += 1;
    }
    while hi - lo > 1e-12 * e {
        let mid = 0.5 * (lo + hi);
        // a balance far above e (a huge returned power) can lie where neighbouring floats are
        // further apart than the tolerance: the interval stops shrinking there
        if mid <= lo || mid >= hi {
            break;
        }
        if excess(mid) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(0.5 * (lo + hi))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_constant_draw_settles_on_the_upper_root_and_a_returned_one_above_e() {
        let (e, r) = (400.0, 0.5);
        // v (e - v) / r = p: v = (e + sqrt(e^2 - 4 r p)) / 2
        for p in [0.0, 10e3, 79e3, -30e3] {
            let v = balance(e, r, |_| p).unwrap();
            let exact = 0.5 * (e + (e * e - 4.0 * r * p).sqrt());
            assert!((v - exact).abs() < 1e-9 * e, "{p} W: {v} against {exact}");
        }
        assert_eq!(balance(e, r, |_| 81e3), None, "beyond e^2 / 4r = 80 kW");
        // a resistive load g v^2 settles at e / (1 + r g)
        let g = 0.8;
        let v = balance(e, r, |v| g * v * v).unwrap();
        assert!((v - e / (1.0 + r * g)).abs() < 1e-9 * e);
    }

    #[test]
    fn a_balance_costs_the_loads_evaluations_of_its_bisection_and_no_more() {
        // each evaluation is a motor model's solve: with no draw the balance is e itself, where
        // the source gives nothing, so the bracket [e/2, e] holds it as it is (2 evaluations)
        // and halving 0.5 e down to 1e-12 e takes ceil(log2(5e11)) = 39 more
        let calls = std::cell::Cell::new(0);
        let v = balance(400.0, 0.5, |_| {
            calls.set(calls.get() + 1);
            0.0
        })
        .unwrap();
        assert!((v - 400.0).abs() < 1e-9);
        assert_eq!(calls.get(), 2 + 39);
        // 30 kW returned: the bracket steps up from [e/2, e] by 4, 8, 16, 32 V to [428, 460]
        // (4 more evaluations, the balance 434.5 V inside) and 0.08 e takes 37 halvings
        calls.set(0);
        let v = balance(400.0, 0.5, |_| {
            calls.set(calls.get() + 1);
            -30e3
        })
        .unwrap();
        assert!((v - 0.5 * (400.0 + 220e3_f64.sqrt())).abs() < 1e-9 * 400.0, "{v}");
        assert_eq!(calls.get(), 2 + 4 + 37);
    }

    #[test]
    fn a_balance_beyond_60_steps_of_the_bracket_is_none() {
        // 60 steps take the bracket to e (1 + 0.01 (2^60 - 1)) = 4.6e18 V for e = 400 V; the
        // balance of 1e37 W returned is 2.2e18 V, that of 1e38 W 7.1e18 V
        let (e, r) = (400.0, 0.5);
        let v = balance(e, r, |_| -1e37).unwrap();
        assert!((v / (0.5 * (e + (e * e + 2e37_f64).sqrt())) - 1.0).abs() < 1e-12);
        assert_eq!(balance(e, r, |_| -1e38), None);
    }

    #[test]
    fn a_huge_returned_power_settles_where_the_floats_are_coarser_than_the_tolerance() {
        // the balance near sqrt(r |p|) = 7e7 V, where one float step (1.5e-8) is wider than
        // 1e-12 e = 4e-10: the bisection ends on neighbouring floats instead of running on
        // (several powers: the midpoint of two neighbours rounds to the even one, either end)
        let (e, r) = (400.0, 0.5);
        for p in [-1e16, -2e16, -3e16, -5e16, -7e16, -1.1e17] {
            let v = balance(e, r, |_| p).unwrap();
            let exact = 0.5 * (e + (e * e - 4.0 * r * p).sqrt());
            assert!((v - exact).abs() <= 4.0 * f64::EPSILON * exact, "{p} W: {v} against {exact}");
        }
    }
}
