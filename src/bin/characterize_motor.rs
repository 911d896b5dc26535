//! Characterizes the two preset motors at thermal steady state and writes
//!   <out>/<motor>_torque.csv, _efficiency.csv        (the map-based model's maps; with
//!                                                     --write-defaults into data/motors/, where
//!                                                     the FMU's default maps live)
//!   <out>/<motor>_map.csv                            (envelope, efficiency and temperature maps)
//!   <out>/TMK0175-100_points.csv                     (transients at the thesis' points A, B, C)
//! Plot them with `powertrain plot-motor`.
//!
//!     cargo run --release --bin characterize_motor [-- --out out/motor] [--write-defaults]

use powertrain::models::motor::MotorType;
use powertrain::physics::pm_motor::{TMK0175_050, TMK0175_100};
use powertrain::tools::characterize::{characterize, transient, AMBIENT};
use powertrain::tools::packaging::repository_root;
use std::path::PathBuf;

const RPM: f64 = std::f64::consts::PI / 30.0;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let out = args
        .iter()
        .position(|a| a == "--out")
        .and_then(|i| args.get(i + 1))
        .map(PathBuf::from)
        .unwrap_or_else(|| repository_root().join("out").join("motor"));
    // The source tree is written only when asked: the main job must leave `git status` clean,
    // and a test fails when the committed defaults differ from a characterization.
    let maps = if args.iter().any(|a| a == "--write-defaults") {
        repository_root().join("data").join("motors")
    } else {
        out.clone()
    };
    std::fs::create_dir_all(&out).expect("create the output folder");
    std::fs::create_dir_all(&maps).expect("create the maps' folder");
    let write = |p: PathBuf, s: String| {
        std::fs::write(&p, s).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
        println!("wrote {}", p.display());
    };
    for (name, m) in [("TMK0175-050", TMK0175_050), ("TMK0175-100", TMK0175_100)] {
        let c = characterize(&m);
        write(maps.join(format!("{name}_torque.csv")), c.torque_csv());
        write(maps.join(format!("{name}_efficiency.csv")), c.efficiency_csv());
        write(out.join(format!("{name}_map.csv")), c.long_csv());
    }
    let points = [("A", 164.0, 500.0), ("B", 74.0, 2150.0), ("C", 80.0, 3700.0)];
    let runs: Vec<_> = points
        .iter()
        .map(|(_, t, rpm)| transient(MotorType::Tmk0175_100, *t, rpm * RPM, 900.0, 1.0))
        .collect();
    let mut csv = String::from("time_s");
    for (p, ..) in &points {
        csv.push_str(&format!(",temperature_{p}_K,efficiency_{p}"));
    }
    csv.push('\n');
    for k in 0..runs[0].len() {
        csv.push_str(&format!("{}", runs[0][k].0));
        for r in &runs {
            csv.push_str(&format!(",{:.6},{:.8}", r[k].1, r[k].2));
        }
        csv.push('\n');
    }
    write(out.join("TMK0175-100_points.csv"), csv);
    for ((p, t, rpm), r) in points.iter().zip(&runs) {
        let last = r.last().unwrap();
        println!(
            "point {p}: {t} N.m at {rpm} rpm from {:.0} degC: {:.1} degC, efficiency {:.1} % after 900 s",
            AMBIENT - 273.15,
            last.1 - 273.15,
            100.0 * last.2
        );
    }
}
