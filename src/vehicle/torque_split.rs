//! Torque split between two motors on one shaft (thesis section 2.4) and the friction brakes:
//! a decision of the electric car's, so it lives with the car (`TorqueSplit` is its FMI
//! enumeration and its only strategy type).

use crate::vehicle::electric_car::TorqueSplit;
use crate::vehicle::machine::Limits;

/// The motors' torques and the friction-brake torque (<= 0) for a total request. Braking goes to
/// the motors first; only what they cannot deliver goes to the friction brakes.
pub fn split(request: f64, limits: [Limits; 2], strategy: TorqueSplit) -> ([f64; 2], f64) {
    let clamp = |t: f64, l: Limits| t.clamp(l.brake.min(0.0), l.drive.max(0.0));
    let torques = match strategy {
        TorqueSplit::Em1First => {
            let t1 = clamp(request, limits[0]);
            [t1, clamp(request - t1, limits[1])]
        }
        TorqueSplit::Proportional => {
            let pick = |l: Limits| {
                if request >= 0.0 {
                    l.drive.max(0.0)
                } else {
                    l.brake.min(0.0)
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

    const L: [Limits; 2] = [Limits::new(80.0, -80.0), Limits::new(164.0, -164.0)];

    #[test]
    fn em1_first_saturates_em1_then_uses_em2() {
        assert_eq!(split(50.0, L, TorqueSplit::Em1First), ([50.0, 0.0], 0.0));
        assert_eq!(split(120.0, L, TorqueSplit::Em1First), ([80.0, 40.0], 0.0));
        assert_eq!(split(-300.0, L, TorqueSplit::Em1First), ([-80.0, -164.0], -56.0));
    }

    #[test]
    fn proportional_split_follows_the_maximum_torques() {
        let ([a, b], f) = split(122.0, L, TorqueSplit::Proportional);
        assert!(
            (a - 122.0 * 80.0 / 244.0).abs() < 1e-12 && (b - 122.0 * 164.0 / 244.0).abs() < 1e-12 && f == 0.0
        );
        // driving shares by the driving limits, braking by the braking ones (80 : 120, 40 : 160)
        let asym = [Limits::new(80.0, -40.0), Limits::new(120.0, -160.0)];
        assert_eq!(split(100.0, asym, TorqueSplit::Proportional), ([40.0, 60.0], 0.0));
        assert_eq!(split(-100.0, asym, TorqueSplit::Proportional), ([-20.0, -80.0], 0.0));
        let ([a, b], f) = split(-400.0, L, TorqueSplit::Proportional);
        assert!((a + 80.0).abs() < 1e-12 && (b + 164.0).abs() < 1e-12 && (f + 156.0).abs() < 1e-12);
    }

    #[test]
    fn a_single_motor_and_derated_motors() {
        let one = [Limits::new(164.0, -164.0), Limits::new(0.0, 0.0)];
        assert_eq!(split(200.0, one, TorqueSplit::Proportional), ([164.0, 0.0], 0.0));
        assert_eq!(split(-10.0, one, TorqueSplit::Em1First), ([-10.0, 0.0], 0.0));
        // Above the back-EMF limit a motor can only brake: its "max" is negative.
        let hot = [Limits::new(-2.0, -80.0), Limits::new(164.0, -164.0)];
        let ([a, b], _) = split(50.0, hot, TorqueSplit::Em1First);
        assert_eq!((a, b), (0.0, 50.0));
    }
}
