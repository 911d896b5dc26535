//! Torque split between two motors on one shaft (thesis section 2.4) and the friction brakes.

use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Strategy {
    /// Strategy 1: saturate EM1 first, then use EM2.
    Em1First,
    /// Strategy 2: each motor in proportion to its maximum torque now.
    Proportional,
}

/// What each motor can give now: (largest driving torque, largest braking torque (negative)).
pub type Limits = (f64, f64);

/// The motors' torques and the friction-brake torque (<= 0) for a total request. Braking goes to
/// the motors first; only what they cannot deliver goes to the friction brakes.
pub fn split(request: f64, limits: [Limits; 2], strategy: Strategy) -> ([f64; 2], f64) {
    let clamp = |t: f64, (hi, lo): Limits| t.clamp(lo.min(0.0), hi.max(0.0));
    let torques = match strategy {
        Strategy::Em1First => {
            let t1 = clamp(request, limits[0]);
            [t1, clamp(request - t1, limits[1])]
        }
        Strategy::Proportional => {
            let pick = |l: Limits| {
                if request >= 0.0 {
                    l.0.max(0.0)
                } else {
                    l.1.min(0.0)
                }
            };
            let total = pick(limits[0]) + pick(limits[1]);
            if total == 0.0 {
                [0.0, 0.0]
            } else {
                [
                    clamp(request * pick(limits[0]) / total, limits[0]),
                    clamp(request * pick(limits[1]) / total, limits[1]),
                ]
            }
        }
    };
    let friction = if request < 0.0 { (request - torques[0] - torques[1]).min(0.0) } else { 0.0 };
    (torques, friction)
}

#[cfg(test)]
mod tests {
    use super::*;

    const L: [Limits; 2] = [(80.0, -80.0), (164.0, -164.0)];

    #[test]
    fn em1_first_saturates_em1_then_uses_em2() {
        assert_eq!(split(50.0, L, Strategy::Em1First), ([50.0, 0.0], 0.0));
        assert_eq!(split(120.0, L, Strategy::Em1First), ([80.0, 40.0], 0.0));
        assert_eq!(split(-300.0, L, Strategy::Em1First), ([-80.0, -164.0], -56.0));
    }

    #[test]
    fn proportional_split_follows_the_maximum_torques() {
        let ([a, b], f) = split(122.0, L, Strategy::Proportional);
        assert!(
            (a - 122.0 * 80.0 / 244.0).abs() < 1e-12 && (b - 122.0 * 164.0 / 244.0).abs() < 1e-12 && f == 0.0
        );
        // driving shares by the driving limits, braking by the braking ones (80 : 120, 40 : 160)
        let asym = [(80.0, -40.0), (120.0, -160.0)];
        assert_eq!(split(100.0, asym, Strategy::Proportional), ([40.0, 60.0], 0.0));
        assert_eq!(split(-100.0, asym, Strategy::Proportional), ([-20.0, -80.0], 0.0));
        let ([a, b], f) = split(-400.0, L, Strategy::Proportional);
        assert!((a + 80.0).abs() < 1e-12 && (b + 164.0).abs() < 1e-12 && (f + 156.0).abs() < 1e-12);
    }

    #[test]
    fn a_single_motor_and_derated_motors() {
        let one = [(164.0, -164.0), (0.0, 0.0)];
        assert_eq!(split(200.0, one, Strategy::Proportional), ([164.0, 0.0], 0.0));
        assert_eq!(split(-10.0, one, Strategy::Em1First), ([-10.0, 0.0], 0.0));
        // Above the back-EMF limit a motor can only brake: its "max" is negative.
        let hot = [(-2.0, -80.0), (164.0, -164.0)];
        let ([a, b], _) = split(50.0, hot, Strategy::Em1First);
        assert_eq!((a, b), (0.0, 50.0));
    }
}
