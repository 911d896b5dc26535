//! Every table a user can hand an FMU, as text: a drive cycle (cycleFile), a motor's torque
//! curves and efficiency map (map.torqueFile, map.efficiencyFile), an engine's BSFC and
//! wide-open-throttle tables (map.bsfcFile, map.torqueFile). The readers must refuse what is
//! malformed with a message naming the file and never panic; what they accept must evaluate to
//! finite numbers everywhere, far outside the table too.
#![no_main]

use libfuzzer_sys::fuzz_target;
use powertrain::numerics::table::Csv;
use powertrain::physics::combustion::EngineMaps;
use powertrain::physics::drive_cycle::DriveCycle;
use powertrain::physics::motor_map::MotorMap;

const PROBES: [f64; 9] = [-1e9, -1.0, 0.0, 0.3, 1.0, 57.0, 420.0, 1e4, 1e12];

fuzz_target!(|data: &[u8]| {
    let Some((&which, rest)) = data.split_first() else { return };
    let text = String::from_utf8_lossy(rest);
    // Two tables in one input are split at the first '|'.
    let (a, b) = text.split_once('|').unwrap_or((&text, ""));
    let parse = |t: &str, name: &str| Csv::parse(t, name);
    match which % 3 {
        0 => {
            let Ok(csv) = parse(a, "cycle.csv") else { return };
            match DriveCycle::from_csv(&csv, 1 + (which as u32 >> 2) % 3) {
                Ok(c) => {
                    for t in PROBES {
                        assert!(c.speed_at(t).is_finite(), "speed at {t}");
                    }
                    assert!(c.distance().is_finite());
                }
                Err(e) => assert!(e.contains("cycle.csv") || e.contains("at least once"), "{e}"),
            }
        }
        1 => {
            let (Ok(t), Ok(e)) = (parse(a, "torque.csv"), parse(b, "efficiency.csv")) else { return };
            match MotorMap::from_csv(&t, &e) {
                Ok(m) => {
                    for w in PROBES {
                        let (hi, lo) = m.limits(w);
                        assert!(hi.is_finite() && lo.is_finite(), "limits at {w}");
                        for torque in PROBES {
                            assert!(m.losses(torque, w).is_finite(), "losses at {torque}, {w}");
                        }
                    }
                }
                Err(e) => assert!(e.contains(".csv"), "{e}"),
            }
        }
        _ => {
            let (Ok(bsfc), Ok(wot)) = (parse(a, "bsfc.csv"), parse(b, "wot.csv")) else { return };
            match EngineMaps::from_csv(&bsfc, &wot, 1e-3, 4) {
                Ok(m) => {
                    for w in PROBES {
                        assert!(m.wot.eval(w).is_finite(), "wot at {w}");
                    }
                    assert!(m.best_bsfc().is_finite());
                }
                Err(e) => assert!(e.contains(".csv"), "{e}"),
            }
        }
    }
});
