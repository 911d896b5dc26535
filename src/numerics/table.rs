//! Lookup tables with linear and bilinear interpolation, clamped at the edges (no
//! extrapolation), and their CSV files, whose errors name the file, the line and the problem.

use serde::{Deserialize, Serialize};
use std::path::Path;

/// y(x), linear between points, constant beyond the ends.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Table1 {
    pub x: Axis,
    pub y: Vec<f64>,
}

/// z(x, y) on a rectangular grid: `z[i][j]` at (x[i], y[j]).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Table2 {
    pub x: Axis,
    pub y: Axis,
    pub z: Vec<Vec<f64>>,
}

/// A table's axis: its points, strictly increasing, and (n - 1) / (last - first), where `locate`
/// starts its walk, kept so that a lookup multiplies instead of dividing. Serialized as its
/// points alone; the factor follows from them.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(from = "Vec<f64>", into = "Vec<f64>")]
pub struct Axis {
    points: Vec<f64>,
    per_unit: f64,
}

impl From<Vec<f64>> for Axis {
    fn from(points: Vec<f64>) -> Axis {
        let n = points.len();
        let per_unit = if n > 1 { (n - 1) as f64 / (points[n - 1] - points[0]) } else { 0.0 };
        Axis { points, per_unit }
    }
}

impl From<Axis> for Vec<f64> {
    fn from(a: Axis) -> Vec<f64> {
        a.points
    }
}

impl std::ops::Deref for Axis {
    type Target = [f64];
    fn deref(&self) -> &[f64] {
        &self.points
    }
}

/// The interval of a sorted axis that holds v, and the weight of its upper end, clamped.
///
/// The interval is guessed as if the axis were evenly spaced (the maps' axes nearly are), then
/// walked to the last point at or below v: the same interval a binary search gives, found in one
/// or two comparisons instead of log2(n) unpredictable branches (a fifth of the hybrid's
/// table time went into searching).
#[inline]
fn locate(axis: &Axis, v: f64) -> (usize, f64) {
    let n = axis.len();
    if n == 1 || v <= axis[0] {
        return (0, 0.0);
    }
    if v >= axis[n - 1] {
        return (n - 2, 1.0);
    }
    // axis[0] < v < axis[n - 1]: the guess is within 0..=n-2, and the walks stop inside.
    let mut i = guess(axis, v);
    while axis[i] > v {
        i -= 1;
    }
    while axis[i + 1] <= v {
        i += 1;
    }
    (i, (v - axis[i]) / (axis[i + 1] - axis[i]))
}

/// Where `locate` starts: the interval v would be in on an evenly spaced axis from the same
/// ends (`axis[0] < v < axis[n - 1]`, n >= 2). Only a start: the walks correct a guess that
/// rounding puts one interval off.
#[inline]
fn guess(axis: &Axis, v: f64) -> usize {
    (((v - axis[0]) * axis.per_unit) as usize).min(axis.len() - 2)
}

impl Table1 {
    pub fn new(x: Vec<f64>, y: Vec<f64>) -> Result<Self, String> {
        check_axis(&x, "x")?;
        if y.len() != x.len() || y.iter().any(|v| !v.is_finite()) {
            return Err("y must have one finite value per x".into());
        }
        Ok(Table1 { x: x.into(), y })
    }
    pub fn eval(&self, v: f64) -> f64 {
        if self.x.len() == 1 {
            return self.y[0];
        }
        let (i, w) = locate(&self.x, v);
        self.y[i] + w * (self.y[i + 1] - self.y[i])
    }
}

/// A table's last lookup, kept by its user (a model's instance; the table itself is shared
/// between instances and threads): a controller asks the same point several times a step, and
/// the same point again costs a comparison (`numerics::Last`).
#[derive(Clone, Debug, Default)]
pub struct LastLookup(super::Last);

impl LastLookup {
    /// `table.eval(v)`; `table` must be the one the earlier lookups read (`forget` when it changes).
    #[inline]
    pub fn eval(&self, table: &Table1, v: f64) -> f64 {
        self.0.get(v, |v| table.eval(v))
    }

    pub fn forget(&self) {
        self.0.forget();
    }
}

impl Table2 {
    pub fn new(x: Vec<f64>, y: Vec<f64>, z: Vec<Vec<f64>>) -> Result<Self, String> {
        check_axis(&x, "x")?;
        check_axis(&y, "y")?;
        if z.len() != x.len() || z.iter().any(|r| r.len() != y.len()) {
            return Err(format!("the grid must be {} x {}", x.len(), y.len()));
        }
        Ok(Table2 { x: x.into(), y: y.into(), z })
    }
    #[inline]
    pub fn eval(&self, u: f64, v: f64) -> f64 {
        self.at_x(u).eval(v)
    }

    /// The table at u, as a function of its second argument: for many lookups at one u (a search
    /// along y at a fixed speed), the first axis located once.
    #[inline]
    pub fn at_x(&self, u: f64) -> Table2At<'_> {
        let (i, wi) = if self.x.len() == 1 { (0, 0.0) } else { locate(&self.x, u) };
        Table2At { t: self, i, i1: (i + 1).min(self.x.len() - 1), wi }
    }
}

/// `Table2::at_x`: the table along y at one x.
pub struct Table2At<'a> {
    t: &'a Table2,
    i: usize,
    i1: usize,
    wi: f64,
}

impl Table2At<'_> {
    /// The value at (u, v): bilinear between the grid's points, clamped beyond its edges.
    #[inline]
    pub fn eval(&self, v: f64) -> f64 {
        let t = self.t;
        let (j, wj) = if t.y.len() == 1 { (0, 0.0) } else { locate(&t.y, v) };
        let j1 = (j + 1).min(t.y.len() - 1);
        let (a, b) = (&t.z[self.i], &t.z[self.i1]);
        let lo = a[j] + wj * (a[j1] - a[j]);
        let hi = b[j] + wj * (b[j1] - b[j]);
        lo + self.wi * (hi - lo)
    }
    /// The grid's y values in order, each with the table's value there, without a search: the
    /// two rows are taken once, so a scan along y reads two values a node.
    #[inline]
    pub fn nodes(&self) -> impl Iterator<Item = (f64, f64)> + '_ {
        let (a, b, wi) = (&self.t.z[self.i], &self.t.z[self.i1], self.wi);
        self.t.y.iter().zip(a.iter().zip(b)).map(move |(&y, (&lo, &hi))| (y, lo + wi * (hi - lo)))
    }
}

/// v(x, y, z) on a rectangular grid, trilinear between its points, clamped beyond the edges:
/// `v[(i * y.len() + j) * z.len() + k]` at (x[i], y[j], z[k]).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Table3 {
    pub x: Axis,
    pub y: Axis,
    pub z: Axis,
    pub v: Vec<f64>,
}

impl Table3 {
    pub fn new(x: Vec<f64>, y: Vec<f64>, z: Vec<f64>, v: Vec<f64>) -> Result<Self, String> {
        check_axis(&x, "x")?;
        check_axis(&y, "y")?;
        check_axis(&z, "z")?;
        if v.len() != x.len() * y.len() * z.len() || v.iter().any(|a| !a.is_finite()) {
            return Err(format!("the grid must hold {} x {} x {} finite values", x.len(), y.len(), z.len()));
        }
        Ok(Table3 { x: x.into(), y: y.into(), z: z.into(), v })
    }

    pub fn eval(&self, a: f64, b: f64, c: f64) -> f64 {
        let at = |axis: &Axis, u: f64| {
            let (i, w) = if axis.len() == 1 { (0, 0.0) } else { locate(axis, u) };
            (i, (i + 1).min(axis.len() - 1), w)
        };
        let ((i0, i1, wi), (j0, j1, wj), (k0, k1, wk)) = (at(&self.x, a), at(&self.y, b), at(&self.z, c));
        let (ny, nz) = (self.y.len(), self.z.len());
        let g = |i: usize, j: usize, k: usize| self.v[(i * ny + j) * nz + k];
        let line = |i: usize, j: usize| g(i, j, k0) + wk * (g(i, j, k1) - g(i, j, k0));
        let plane = |i: usize| line(i, j0) + wj * (line(i, j1) - line(i, j0));
        plane(i0) + wi * (plane(i1) - plane(i0))
    }
}

fn check_axis(a: &[f64], name: &str) -> Result<(), String> {
    if a.is_empty() {
        return Err(format!("axis {name} is empty"));
    }
    if let Some(k) = a.iter().position(|v| !v.is_finite()) {
        return Err(format!("axis {name} value {} is not a finite number", k + 1));
    }
    if let Some(k) = a.windows(2).position(|w| w[1] <= w[0]) {
        return Err(format!(
            "axis {name} is not strictly increasing at value {} ({} after {})",
            k + 2,
            a[k + 1],
            a[k]
        ));
    }
    Ok(())
}

/// The numeric rows of a CSV file: '#' starts a comment, the first non-comment line is a header.
/// Errors name the file and the 1-based line.
#[derive(Debug)]
pub struct Csv {
    pub path: String,
    pub header: Vec<String>,
    /// (line number, values)
    pub rows: Vec<(usize, Vec<f64>)>,
}

/// The largest table file read: far above any cycle or map (the longest shipped is 80 kB).
pub const MAX_FILE_BYTES: u64 = 64 << 20;

impl Csv {
    /// Reads a table file. Only a regular file of at most `MAX_FILE_BYTES` is read: a device,
    /// a pipe or a huge file named by mistake must not block or exhaust the host.
    pub fn read(path: &Path) -> Result<Csv, String> {
        Self::read_at_most(path, MAX_FILE_BYTES)
    }

    fn read_at_most(path: &Path, max: u64) -> Result<Csv, String> {
        use std::io::Read;
        let shown = path.display().to_string();
        let cannot = |e: std::io::Error| format!("{shown}: cannot be read: {e}");
        let file = std::fs::File::open(path).map_err(cannot)?;
        if !file.metadata().map_err(cannot)?.is_file() {
            return Err(format!("{shown}: is not a regular file"));
        }
        let mut text = String::new();
        file.take(max + 1).read_to_string(&mut text).map_err(cannot)?;
        if text.len() as u64 > max {
            let size = if max.is_multiple_of(1 << 20) {
                format!("{} MiB", max >> 20)
            } else {
                format!("{max} bytes")
            };
            return Err(format!("{shown}: larger than {size}, which no table of this kind needs"));
        }
        Self::parse(&text, &shown)
    }

    pub fn parse(text: &str, shown: &str) -> Result<Csv, String> {
        let mut header = None;
        let mut rows = Vec::new();
        for (n, line) in text.lines().enumerate() {
            let line = line.split('#').next().unwrap_or("").trim();
            if line.is_empty() {
                continue;
            }
            let fields: Vec<&str> = line.split(',').map(str::trim).collect();
            if header.is_none() {
                header = Some(fields.iter().map(|s| s.to_string()).collect::<Vec<_>>());
                continue;
            }
            let mut values = Vec::with_capacity(fields.len());
            for (k, f) in fields.iter().enumerate() {
                match f.parse::<f64>() {
                    Ok(v) if v.is_finite() => values.push(v),
                    _ => {
                        return Err(format!(
                            "{shown}, line {}: field {} '{f}' is not a finite number",
                            n + 1,
                            k + 1
                        ))
                    }
                }
            }
            rows.push((n + 1, values));
        }
        let header = header.ok_or_else(|| format!("{shown}: no header line"))?;
        if rows.is_empty() {
            return Err(format!("{shown}: no data rows"));
        }
        for (line, r) in &rows {
            if r.len() != header.len() {
                return Err(format!(
                    "{shown}, line {line}: {} fields, the header has {}",
                    r.len(),
                    header.len()
                ));
            }
        }
        Ok(Csv { path: shown.to_string(), header, rows })
    }

    /// Column k as an axis or curve, with the line of the first bad value named.
    pub fn column(&self, k: usize) -> Vec<f64> {
        self.rows.iter().map(|(_, r)| r[k]).collect()
    }

    /// Checks that column k increases strictly, naming the line where it does not.
    pub fn increasing(&self, k: usize) -> Result<(), String> {
        for w in self.rows.windows(2) {
            if w[1].1[k] <= w[0].1[k] {
                return Err(format!(
                    "{}, line {}: {} = {} does not increase (previous {})",
                    self.path, w[1].0, self.header[k], w[1].1[k], w[0].1[k]
                ));
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_table_at_one_x_gives_the_tables_values_and_its_nodes_without_a_search() {
        let x: Vec<f64> = vec![100.0, 150.0, 230.0];
        let y: Vec<f64> = vec![0.1, 0.4, 0.5, 1.2];
        let z: Vec<Vec<f64>> = x.iter().map(|a| y.iter().map(|b| a * b + (a - b).sin()).collect()).collect();
        let t = Table2::new(x, y.clone(), z).unwrap();
        for u in [90.0, 100.0, 120.5, 150.0, 229.9, 300.0] {
            let at = t.at_x(u);
            for v in [0.0, 0.1, 0.25, 0.4, 0.47, 1.2, 2.0] {
                assert_eq!(at.eval(v), t.eval(u, v), "({u}, {v})");
            }
            let nodes: Vec<(f64, f64)> = at.nodes().collect();
            assert_eq!(nodes.len(), y.len());
            for (j, (v, z)) in nodes.into_iter().enumerate() {
                assert_eq!(v, y[j]);
                assert!((z - t.eval(u, v)).abs() < 1e-12, "({u}, node {j})");
            }
        }
    }

    #[test]
    fn locate_finds_the_interval_a_binary_search_finds() {
        // uneven axes, every point and the midpoints and near-points between them
        let axes = [
            vec![0.0, 1.0],
            vec![104.5, 149.2, 193.9, 238.6, 283.4, 328.1, 372.8, 417.5, 462.2, 506.9, 551.6, 596.9],
            vec![-3.0, -2.9, 0.0, 0.1, 0.2, 50.0, 1e3],
            (0..40).map(|k| (k as f64).powi(3)).collect(),
        ];
        for axis in axes.map(Axis::from) {
            let n = axis.len();
            let mut probes = vec![axis[0] - 1.0, axis[n - 1] + 1.0];
            for w in axis.windows(2) {
                let step = w[1] - w[0];
                probes.extend([w[0], w[1], 0.5 * (w[0] + w[1]), w[0] + 1e-9 * step, w[1] - 1e-9 * step]);
            }
            for v in probes {
                let binary = if v <= axis[0] {
                    0
                } else if v >= axis[n - 1] {
                    n - 2
                } else {
                    axis.partition_point(|a| *a <= v) - 1
                };
                assert_eq!(locate(&axis, v).0, binary, "{v} on {axis:?}");
            }
        }
    }

    #[test]
    fn the_guess_is_the_interval_on_an_even_axis_and_next_to_it_on_a_near_even_one() {
        // What makes the lookup one or two comparisons: an evenly spaced axis (from 100, by
        // 1.5) guessed exactly at the midpoints of its intervals; the motor map's speed axis,
        // spaced within 1.5 % of even, guessed within one interval everywhere.
        let even = Axis::from((0..9).map(|k| 100.0 + 1.5 * k as f64).collect::<Vec<f64>>());
        for k in 0..8 {
            assert_eq!(guess(&even, 100.75 + 1.5 * k as f64), k, "interval {k}");
        }
        let near = Axis::from(vec![
            104.5, 149.2, 193.9, 238.6, 283.4, 328.1, 372.8, 417.5, 462.2, 506.9, 551.6, 596.9,
        ]);
        for k in 0..1100 {
            let v = 105.0 + 0.447 * k as f64;
            let at = near.partition_point(|a| *a <= v) - 1;
            assert!(guess(&near, v).abs_diff(at) <= 1, "{v}: {} for {at}", guess(&near, v));
        }
        // the last interval at most, when rounding puts v - axis[0] on the axis' whole span
        // (1 - 2^-53 + 1000 rounds to 1001)
        let below_one = 1.0 - f64::EPSILON / 2.0;
        assert_eq!((below_one + 1000.0, guess(&Axis::from(vec![-1000.0, 1.0]), below_one)), (1001.0, 0));
    }

    #[test]
    fn trilinear_tables_are_exact_on_trilinear_functions_and_clamp() {
        let (x, y, z) = (vec![0.0, 1.0, 3.0], vec![-1.0, 2.0], vec![10.0, 20.0, 40.0, 50.0]);
        let f = |a: f64, b: f64, c: f64| {
            1.0 + 2.0 * a - b + 0.1 * c + 0.5 * a * b - 0.01 * b * c + 0.003 * a * b * c
        };
        let mut v = Vec::new();
        for a in &x {
            for b in &y {
                for c in &z {
                    v.push(f(*a, *b, *c));
                }
            }
        }
        let t = Table3::new(x, y, z, v).unwrap();
        for (a, b, c) in [(0.5, 0.0, 15.0), (2.0, 1.5, 45.0), (3.0, 2.0, 50.0), (0.1, -0.9, 33.3)] {
            assert!((t.eval(a, b, c) - f(a, b, c)).abs() < 1e-12, "{a} {b} {c}");
        }
        assert_eq!(t.eval(9.0, 5.0, 99.0), f(3.0, 2.0, 50.0));
        assert!(Table3::new(vec![0.0, 1.0], vec![0.0], vec![0.0], vec![1.0]).is_err());
    }

    #[test]
    fn only_regular_files_are_read() {
        // A device named by mistake (or /dev/zero, which never ends) is refused, not read.
        for dev in ["/dev/null", "/dev/zero"] {
            let e = Csv::read(Path::new(dev)).unwrap_err();
            assert!(e.contains("is not a regular file"), "{e}");
        }
        let e = Csv::read(Path::new("/nonexistent/table.csv")).unwrap_err();
        assert!(e.contains("/nonexistent/table.csv: cannot be read"), "{e}");
    }

    #[test]
    fn a_last_lookup_gives_the_tables_own_bits_and_forgets_a_table_replaced() {
        let t = Table1::new(vec![0.0, 100.0, 300.0], vec![50.0, 90.0, 70.0]).unwrap();
        let memo = LastLookup::default();
        for v in [150.0, 150.0, -0.0, 0.0, 299.9, 1e9, 150.0, f64::NAN, f64::NAN] {
            let (a, b) = (memo.eval(&t, v), t.eval(v));
            assert!(a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan()), "at {v}: {a} against {b}");
        }
        let other = Table1::new(vec![0.0, 100.0], vec![1.0, 2.0]).unwrap();
        memo.eval(&t, 50.0);
        memo.forget();
        assert_eq!(memo.eval(&other, 50.0), 1.5);
    }

    #[test]
    fn bilinear_is_exact_at_nodes_and_between() {
        let t = Table2::new(
            vec![0.0, 1.0, 3.0],
            vec![10.0, 20.0],
            vec![vec![1.0, 2.0], vec![3.0, 5.0], vec![7.0, 11.0]],
        )
        .unwrap();
        assert_eq!(t.eval(1.0, 20.0), 5.0);
        assert_eq!(t.eval(0.5, 15.0), 0.25 * (1.0 + 2.0 + 3.0 + 5.0));
        assert_eq!(t.eval(-5.0, 0.0), 1.0, "clamped");
        assert_eq!(t.eval(9.0, 99.0), 11.0, "clamped");
        let c = Table1::new(vec![0.0, 2.0], vec![0.0, 4.0]).unwrap();
        assert_eq!(c.eval(0.5), 1.0);
        assert_eq!(c.eval(3.0), 4.0);
    }

    #[test]
    fn axes_and_grids_that_are_no_tables_are_refused_naming_what_is_wrong() {
        let axis = |a: &[f64]| check_axis(a, "x").err();
        assert_eq!(axis(&[]).unwrap(), "axis x is empty");
        assert_eq!(axis(&[0.0, f64::NAN]).unwrap(), "axis x value 2 is not a finite number");
        assert_eq!(
            axis(&[0.0, 1.0, 1.0]).unwrap(),
            "axis x is not strictly increasing at value 3 (1 after 1)"
        );
        assert_eq!(
            axis(&[0.0, 2.0, 1.5]).unwrap(),
            "axis x is not strictly increasing at value 3 (1.5 after 2)"
        );
        assert_eq!(axis(&[7.0]), None);
        assert_eq!(axis(&[0.0, 1e-300, 1.0]), None);
        let one = "y must have one finite value per x";
        assert_eq!(Table1::new(vec![0.0, 1.0], vec![1.0]).unwrap_err(), one);
        assert_eq!(Table1::new(vec![0.0, 1.0], vec![1.0, f64::INFINITY]).unwrap_err(), one);
        assert_eq!(
            Table1::new(vec![f64::NAN], vec![1.0]).unwrap_err(),
            "axis x value 1 is not a finite number"
        );
        let t2 = |z: Vec<Vec<f64>>| Table2::new(vec![0.0, 1.0], vec![0.0, 1.0, 2.0], z);
        assert_eq!(t2(vec![vec![0.0; 3]]).unwrap_err(), "the grid must be 2 x 3");
        assert_eq!(t2(vec![vec![0.0; 3], vec![0.0; 2]]).unwrap_err(), "the grid must be 2 x 3");
        assert!(t2(vec![vec![0.0; 3]; 2]).is_ok());
        assert_eq!(
            Table2::new(vec![0.0], vec![1.0, 1.0], vec![vec![0.0; 2]]).unwrap_err(),
            "axis y is not strictly increasing at value 2 (1 after 1)"
        );
        let t3 = |v: Vec<f64>| Table3::new(vec![0.0, 1.0], vec![0.0], vec![0.0, 1.0, 2.0], v);
        let grid = "the grid must hold 2 x 1 x 3 finite values";
        assert_eq!(t3(vec![0.0; 5]).unwrap_err(), grid);
        assert_eq!(t3(vec![0.0, 0.0, 0.0, f64::NAN, 0.0, 0.0]).unwrap_err(), grid);
        assert!(t3(vec![0.0; 6]).is_ok());
        assert_eq!(Table3::new(vec![0.0], vec![0.0], vec![], vec![]).unwrap_err(), "axis z is empty");
        assert_eq!(
            Table3::new(vec![0.0], vec![0.0, -1.0], vec![0.0], vec![0.0; 2]).unwrap_err(),
            "axis y is not strictly increasing at value 2 (-1 after 0)"
        );
    }

    #[test]
    fn one_point_axes_are_constant_along_them() {
        let t1 = Table1::new(vec![5.0], vec![2.5]).unwrap();
        assert_eq!((t1.eval(-1e9), t1.eval(5.0), t1.eval(1e9)), (2.5, 2.5, 2.5));
        // z = 1 + 2 x along x, constant along a one-point y; and the other way round
        let t2 = Table2::new(vec![0.0, 1.0], vec![7.0], vec![vec![1.0], vec![3.0]]).unwrap();
        assert_eq!((t2.eval(0.25, -4.0), t2.eval(0.5, 99.0)), (1.5, 2.0));
        let t2 = Table2::new(vec![7.0], vec![0.0, 1.0], vec![vec![1.0, 3.0]]).unwrap();
        assert_eq!((t2.eval(-4.0, 0.25), t2.eval(99.0, 0.75)), (1.5, 2.5));
        let t3 = Table3::new(vec![7.0], vec![0.0, 2.0], vec![1.0], vec![4.0, 8.0]).unwrap();
        assert_eq!((t3.eval(0.0, 1.0, 0.0), t3.eval(-7.0, 3.0, 9.0)), (6.0, 8.0));
    }

    #[test]
    fn a_table_file_is_read_whole_up_to_its_size_limit() {
        // Files in the system's temporary directory, removed after: a small table; files of
        // exactly a limit of 1 kB (read: its NUL bytes make one header line, no rows) and one
        // byte over it (refused without parsing); a limit of whole MiB named in MiB.
        let dir = std::env::temp_dir().join(format!("powertrain-table-test-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let small = dir.join("small.csv");
        std::fs::write(&small, "# speed map\nx, y\n0, 1 # first\n\n2,3.5\n").unwrap();
        let c = Csv::read(&small).unwrap();
        assert_eq!(
            (c.path.as_str(), c.header.clone()),
            (small.to_str().unwrap(), vec!["x".into(), "y".into()])
        );
        assert_eq!(c.rows, vec![(3, vec![0.0, 1.0]), (5, vec![2.0, 3.5])]);
        assert_eq!((c.column(0), c.column(1)), (vec![0.0, 2.0], vec![1.0, 3.5]));
        assert_eq!(c.increasing(0), Ok(()));
        let sized = |name: &str, len: u64, max: u64| {
            let p = dir.join(name);
            std::fs::File::create(&p).unwrap().set_len(len).unwrap();
            let e = Csv::read_at_most(&p, max).unwrap_err();
            std::fs::remove_file(&p).unwrap();
            e
        };
        let at = sized("limit.csv", 1000, 1000);
        assert!(at.ends_with(": no data rows"), "{at}");
        let over = sized("over.csv", 1001, 1000);
        assert!(over.ends_with(": larger than 1000 bytes, which no table of this kind needs"), "{over}");
        let over = sized("over.csv", 3 << 20, 2 << 20);
        assert!(over.ends_with(": larger than 2 MiB, which no table of this kind needs"), "{over}");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn bad_files_name_the_line() {
        let e = Csv::parse("a,b\n1,2\n3,x\n", "f.csv").err().unwrap();
        assert_eq!(e, "f.csv, line 3: field 2 'x' is not a finite number");
        let e = Csv::parse("a,b\n1,2\n3\n", "f.csv").err().unwrap();
        assert!(e.contains("line 3: 1 fields"), "{e}");
        let c = Csv::parse("# c\na,b\n1,2\n1,3\n", "f.csv").unwrap();
        assert_eq!(c.increasing(0).unwrap_err(), "f.csv, line 4: a = 1 does not increase (previous 1)");
        assert_eq!(c.increasing(1), Ok(()));
        let c = Csv::parse("a,b\n1,2\n3,1\n", "f.csv").unwrap();
        assert_eq!(c.increasing(1).unwrap_err(), "f.csv, line 3: b = 1 does not increase (previous 2)");
        assert_eq!(Csv::parse("# only\n\n", "f.csv").unwrap_err(), "f.csv: no header line");
        assert_eq!(Csv::parse("a,b\n# none\n", "f.csv").unwrap_err(), "f.csv: no data rows");
        assert_eq!(
            Csv::parse("a,b\n1,inf\n", "f.csv").unwrap_err(),
            "f.csv, line 2: field 2 'inf' is not a finite number"
        );
        assert!(Csv::parse("a,b\nnan,1\n", "f.csv").is_err());
        assert!(Table1::new(vec![0.0, 0.0], vec![1.0, 2.0]).is_err());
    }
}
