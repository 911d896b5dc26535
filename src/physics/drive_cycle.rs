//! Standard driving cycles as speed against time, linear between samples (so the modal cycles
//! are reproduced exactly), repeated back to back as the thesis does (three NEDCs).

use crate::numerics::table::Csv;
use serde::{Deserialize, Serialize};
use std::path::Path;
use std::sync::Arc;

/// The cycles shipped with the project (data/cycles, from the project's shared cycle data).
pub const CYCLES: &[(&str, &str)] = &[
    ("NEDC", "nedc.csv"),
    ("ECE15", "ece15.csv"),
    ("EUDC", "eudc.csv"),
    ("NYCC", "nycc.csv"),
    ("FTP75", "ftp75.csv"),
    ("JPN15", "jpn15.csv"),
    ("UDDS", "udds.csv"),
    ("HWFET", "hwfet.csv"),
    ("US06", "us06.csv"),
    ("WLTC3b", "wltc3b.csv"),
    ("JPN1015", "jpn1015.csv"),
];

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DriveCycle {
    /// Sample times, s, from 0, strictly increasing; speeds in m/s. Shared: cloning a model that
    /// holds a cycle must not copy it.
    pub time: Arc<[f64]>,
    pub speed: Arc<[f64]>,
    pub repetitions: u32,
}

impl DriveCycle {
    /// Reads a `time_s,speed_kmh` CSV: errors name the file, the line and the problem.
    pub fn read(path: &Path, repetitions: u32) -> Result<DriveCycle, String> {
        Self::from_csv(&Csv::read(path)?, repetitions)
    }

    /// The cycle in a table already read (what `read` checks, for any source of the text).
    pub fn from_csv(csv: &Csv, repetitions: u32) -> Result<DriveCycle, String> {
        if csv.header.len() != 2 {
            return Err(format!(
                "{}: expected 2 columns (time_s, speed_kmh), found {}",
                csv.path,
                csv.header.len()
            ));
        }
        csv.increasing(0)?;
        if csv.rows[0].1[0] != 0.0 {
            return Err(format!("{}, line {}: a cycle starts at t = 0", csv.path, csv.rows[0].0));
        }
        if let Some((line, r)) = csv.rows.iter().find(|(_, r)| r[1] < 0.0) {
            return Err(format!("{}, line {line}: speed {} km/h is negative", csv.path, r[1]));
        }
        if repetitions == 0 {
            return Err("a cycle is driven at least once".into());
        }
        let time: Vec<f64> = csv.column(0);
        let speed: Vec<f64> = csv.column(1).iter().map(|v| v / 3.6).collect();
        Ok(DriveCycle { time: time.into(), speed: speed.into(), repetitions })
    }

    /// Length of one pass, s.
    pub fn period(&self) -> f64 {
        *self.time.last().expect("a cycle has samples")
    }

    pub fn duration(&self) -> f64 {
        self.period() * self.repetitions as f64
    }

    /// t's time within its pass; exact within the first pass, where it is t itself (and the
    /// remainder, a libm call, is not needed).
    #[inline]
    fn within_pass(&self, t: f64) -> f64 {
        let period = self.period();
        if t < period {
            t
        } else {
            t % period
        }
    }

    /// The reference speed at time t, m/s: linear between samples, 0 after the last pass.
    pub fn speed_at(&self, t: f64) -> f64 {
        self.speed_near(t, &mut 1)
    }

    /// `speed_at` for a caller that moves forward in time: `hint` keeps the sample interval of
    /// the last call, so the next lookup usually costs a comparison instead of a search.
    pub fn speed_near(&self, t: f64, hint: &mut usize) -> f64 {
        if t >= self.duration() {
            return *self.speed.last().unwrap();
        }
        if t < 0.0 {
            return self.speed[0];
        }
        let tp = self.within_pass(t);
        let h = *hint;
        let within = |i: usize| matches!((self.time.get(i.wrapping_sub(1)), self.time.get(i)), (Some(&t0), Some(&t1)) if t0 <= tp && tp < t1);
        let i = if within(h) {
            h
        } else if within(h + 1) {
            // the next interval: once a sample (a second of a cycle) for a caller stepping forward
            h + 1
        } else {
            // a jump or a step back: a search; at least 1 because a NaN time finds no sample before it
            self.time.partition_point(|x| *x <= tp).max(1)
        };
        *hint = i;
        let (t0, t1) = (self.time[i - 1], self.time[i]);
        let (v0, v1) = (self.speed[i - 1], self.speed[i]);
        v0 + (v1 - v0) * (tp - t0) / (t1 - t0)
    }

    /// When the reference, at rest at t, next moves: the end of the run of samples at 0 that
    /// holds t (within its pass; a pass's end ends it, and after the last pass it never moves).
    /// None when the reference moves at t.
    pub fn at_rest_until(&self, t: f64, hint: &mut usize) -> Option<f64> {
        if self.speed_near(t, hint) > 0.0 {
            return None;
        }
        if t >= self.duration() {
            return Some(f64::INFINITY);
        }
        // t's interval [time[i - 1], time[i]) is at rest: speed[i - 1] = 0, and speed[i] = 0
        // unless t is time[i - 1] itself, where the run ends.
        let start = t - self.within_pass(t);
        let mut k = *hint - 1;
        while k + 1 < self.speed.len() && self.speed[k + 1] <= 0.0 {
            k += 1;
        }
        Some(start + self.time[k])
    }

    /// Distance of the whole cycle, m (the integral of the piecewise-linear speed, exact).
    pub fn distance(&self) -> f64 {
        let one: f64 = self
            .time
            .windows(2)
            .zip(self.speed.windows(2))
            .map(|(t, v)| 0.5 * (v[0] + v[1]) * (t[1] - t[0]))
            .sum();
        one * self.repetitions as f64
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_support::repository_root;

    #[test]
    fn shipped_cycles_have_the_published_figures() {
        // From data/cycles/README.md (recomputed there by stats.py): duration s, distance km, max km/h.
        let expected = [
            ("nedc.csv", 1180.0, 11.013, 120.0),
            ("ece15.csv", 195.0, 1.015, 50.0),
            ("nycc.csv", 598.0, 1.898, 44.6),
        ];
        for (file, duration, km, vmax) in expected {
            let c = DriveCycle::read(&repository_root().join("data/cycles").join(file), 1).unwrap();
            assert_eq!(c.duration(), duration);
            assert!((c.distance() / 1000.0 - km).abs() < 5e-4, "{file}: {}", c.distance());
            let top = c.speed.iter().cloned().fold(0.0, f64::max) * 3.6;
            assert!((top - vmax).abs() < 0.05, "{file}: {top}");
        }
        // every shipped cycle reads, with the duration its README gives
        let durations = [1180.0, 195.0, 400.0, 598.0, 1874.0, 231.0, 1369.0, 765.0, 600.0, 1800.0, 660.0];
        let read =
            |file: &str| DriveCycle::read(&repository_root().join("data/cycles").join(file), 1).unwrap();
        for ((_, file), d) in CYCLES.iter().zip(durations) {
            assert_eq!(read(file).duration(), d, "{file}");
        }
        // and the compositions it states: NEDC = 4 x ECE-15 + EUDC, FTP-75 = UDDS + its first 505 s
        let (nedc, ece, eudc) = (read("nedc.csv"), read("ece15.csv"), read("eudc.csv"));
        for k in 0..4 {
            assert_eq!(nedc.speed[195 * k..195 * (k + 1)], ece.speed[..195], "ECE-15 number {}", k + 1);
        }
        assert_eq!(nedc.speed[780..], eudc.speed[..]);
        let (ftp, udds) = (read("ftp75.csv"), read("udds.csv"));
        assert_eq!(ftp.speed[..1370], udds.speed[..]);
        assert_eq!(ftp.speed[1369..], udds.speed[..506]);
    }

    #[test]
    fn the_rest_ends_where_the_reference_leaves_zero() {
        // the ECE-15: at rest to 11 s, then moving; 195 s a pass
        let c = DriveCycle::read(&repository_root().join("data/cycles/ece15.csv"), 2).unwrap();
        let until = |t: f64| c.at_rest_until(t, &mut 1);
        assert_eq!(until(0.0), Some(11.0));
        assert_eq!(until(10.99), Some(11.0));
        assert_eq!(until(11.0), Some(11.0), "at the corner the run ends at once");
        assert_eq!(until(11.5), None);
        // the second stop: from the first sample at 0 after the first motion to the last before the next
        let moving = c.speed.iter().position(|&v| v > 0.0).unwrap();
        let stop = moving + c.speed[moving..].iter().position(|&v| v == 0.0).unwrap();
        let go = stop + c.speed[stop..].iter().position(|&v| v > 0.0).unwrap() - 1;
        let (stop, go) = (c.time[stop], c.time[go]);
        assert!(go > stop, "{stop} {go}");
        assert_eq!(until(stop + 0.5), Some(go), "from {stop} s");
        // the last samples of a pass are at rest: the run ends with the pass, then the next one's
        let last_go = c.time[c.speed.iter().rposition(|&v| v > 0.0).unwrap() + 1];
        assert_eq!(until(last_go + 0.1), Some(195.0));
        assert_eq!(until(195.0 + 1.0), Some(195.0 + 11.0));
        assert_eq!(until(400.0), Some(f64::INFINITY), "after the last pass");
        // a probe against the definition: every 0.1 s, the reference is at rest up to the answer
        for k in 0..3900 {
            let t = k as f64 * 0.1;
            if let Some(end) = until(t) {
                let end = end.min(390.0);
                let mut s = t;
                while s < end {
                    assert_eq!(c.speed_at(s), 0.0, "{t}: at rest to {end}, not at {s}");
                    s += 0.01;
                }
                assert!(end >= 390.0 || c.speed_at(end + 0.01) > 0.0 || end % 195.0 == 0.0, "{t}: {end}");
            }
        }
    }

    #[test]
    fn interpolation_and_repetition() {
        let c = DriveCycle::read(&repository_root().join("data/cycles/ece15.csv"), 3).unwrap();
        assert_eq!(c.duration(), 585.0);
        let t = 20.5; // within the first acceleration
        assert!((c.speed_at(t) - c.speed_at(t + 195.0)).abs() < 1e-12);
        assert!((c.speed_at(t + 390.0) - c.speed_at(t)).abs() < 1e-12);
        let (a, b) = (c.speed_at(20.0), c.speed_at(21.0));
        assert!((c.speed_at(20.5) - 0.5 * (a + b)).abs() < 1e-12);
        let once = DriveCycle::read(&repository_root().join("data/cycles/ece15.csv"), 1).unwrap();
        assert!((c.distance() - 3.0 * once.distance()).abs() < 1e-9);
    }

    #[test]
    fn the_hinted_lookup_is_the_plain_interpolation_whatever_the_hint() {
        // a slope change at every sample and a pass that ends away from its start: a wrong
        // interval, pass or end shows
        let (time, speed) = ([0.0, 1.0, 3.0, 4.0, 7.0], [2.0, 5.0, 1.0, 4.0, 3.0]);
        let c = DriveCycle { time: time.into(), speed: speed.into(), repetitions: 2 };
        let plain = |t: f64| {
            let tp = t % 7.0;
            let k = (1..time.len()).find(|&k| tp < time[k]).unwrap();
            speed[k - 1] + (speed[k] - speed[k - 1]) * (tp - time[k - 1]) / (time[k] - time[k - 1])
        };
        // forward with the hint carried, as the reference speed does; then every stale hint
        let (mut carried, mut checked) = (0, 0);
        for j in 0..1400 {
            let t = 0.01 * j as f64;
            assert!((c.speed_near(t, &mut carried) - plain(t)).abs() < 1e-12, "forward at {t}");
            for stale in [0, 1, 2, 3, 4, 5, 10_000] {
                let got = c.speed_near(t, &mut { stale });
                assert!((got - plain(t)).abs() < 1e-12, "{t} s with hint {stale}: {got}");
                checked += 1;
            }
        }
        assert_eq!(checked, 7 * 1400);
        // before the start the first speed, from the end on the last, the second pass restarts
        assert_eq!((c.speed_at(-1.0), c.speed_at(14.0), c.speed_at(14.5)), (2.0, 3.0, 3.0));
        assert_eq!((c.speed_at(7.0), c.speed_at(0.0)), (2.0, 2.0));
        // trapezoids: 3.5 + 6 + 2.5 + 10.5 m a pass, exact in binary
        assert_eq!(c.distance(), 2.0 * 22.5);
    }

    #[test]
    fn malformed_cycles_name_the_line() {
        let dir = crate::test_support::ScratchDir::new("cycles");
        for (text, want) in [
            ("time_s,speed_kmh\n0,0\n1,-3\n", "line 3"),
            ("time_s,speed_kmh\n0,0\n0,3\n", "line 3"),
            ("time_s,speed_kmh\n1,0\n", "line 2"),
        ] {
            let f = dir.file("c.csv", text);
            let e = DriveCycle::read(&f, 1).unwrap_err();
            assert!(e.contains("c.csv") && e.contains(want), "{e}");
        }
    }
}
