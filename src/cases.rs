//! Reference cases in the FMI Cross-Check's terms: an experiment that exercises a model (start,
//! stop, communication step, parameters, inputs over time) and the outputs an importer must
//! reproduce. Each model declares its cases once, beside its variables (`Model::CASES`); the
//! packager writes from them the cross-check files (`<Model>_in.csv`, `<Model>_ref.csv`,
//! `<Model>_ref.opt`, `ReadMe.txt`), the copies inside each FMU and the documentation's plots.
//!
//! Inputs follow the cross-check rules, which are also fmpy's: a signal is linear between its
//! points and a repeated time is a jump; an importer sets, at each communication point, the value
//! just after any jump there and holds it over the step (no input derivatives).

use crate::model::Model;
use crate::variables::{Access, BaseType, Causality, Var};

/// A parameter's value for a case, in the variable's own base type (an enumeration's item by its
/// integer value).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

impl Value {
    pub fn as_f64(self) -> f64 {
        match self {
            Value::Real(x) => x,
            Value::Integer(i) => i as f64,
            Value::Boolean(b) => b as i32 as f64,
        }
    }
}

/// How a signal goes between its points.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Shape {
    /// Held from each point to the next: a jump at every point.
    Steps,
    /// Linear between points.
    Ramps,
}

/// One input over time.
#[derive(Clone, Copy, Debug)]
pub struct Signal {
    pub name: &'static str,
    pub shape: Shape,
    /// (time, value), in increasing time; before the first point the first value holds, after
    /// the last the last.
    pub points: &'static [(f64, f64)],
}

/// The cross-check's notion of "at the same instant" (fmpy uses Python's `math.isclose`).
pub fn same_instant(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * a.abs().max(b.abs())
}

impl Signal {
    /// The value an importer sets at time t: just after a jump at t, linear between points.
    pub fn at(&self, t: f64) -> f64 {
        let p = self.points;
        // the last point at or before t (a point at t counts: the value after its jump)
        let Some(i) = p.iter().rposition(|&(tp, _)| tp < t || same_instant(tp, t)) else {
            return p[0].1;
        };
        match (self.shape, p.get(i + 1)) {
            (Shape::Ramps, Some(&(t1, v1))) if !same_instant(t1, p[i].0) => {
                let (t0, v0) = p[i];
                v0 + (v1 - v0) * (t - t0) / (t1 - t0)
            }
            _ => p[i].1,
        }
    }

    /// The value just before t (where a jump at t has not happened yet).
    pub fn before(&self, t: f64) -> f64 {
        let p = self.points;
        match p.iter().position(|&(tp, _)| tp > t || same_instant(tp, t)) {
            None => p[p.len() - 1].1,
            Some(0) => p[0].1,
            Some(k) => match self.shape {
                Shape::Steps => p[k - 1].1,
                Shape::Ramps => {
                    let ((t0, v0), (t1, v1)) = (p[k - 1], p[k]);
                    if same_instant(t1, t) {
                        v1
                    } else {
                        v0 + (v1 - v0) * (t - t0) / (t1 - t0)
                    }
                }
            },
        }
    }

    /// Whether the signal jumps at t.
    fn jumps_at(&self, t: f64) -> bool {
        self.before(t) != self.at(t)
    }
}

/// One reference case.
#[derive(Clone, Copy, Debug)]
pub struct Case {
    /// Folder name: lower-case words joined by '-'.
    pub name: &'static str,
    /// What the case exercises, for ReadMe.txt and the documentation page.
    pub description: &'static str,
    pub start: f64,
    pub stop: f64,
    /// Communication step.
    pub step: f64,
    /// Parameters set before initialization; the first case of a model has none, so that it can
    /// stand in the cross-check's vendor layout, which has no place for them.
    pub parameters: &'static [(&'static str, Value)],
    pub inputs: &'static [Signal],
    /// The Real outputs compared.
    pub outputs: &'static [&'static str],
}

/// The relative tolerance written into `<Model>_ref.opt` (our models take their accuracy from
/// their internal steps, not from a tolerance).
pub const REL_TOL: f64 = 1e-6;

impl Case {
    pub fn steps(&self) -> usize {
        ((self.stop - self.start) / self.step).round() as usize
    }

    /// The communication points, start included.
    pub fn time(&self, k: usize) -> f64 {
        self.start + k as f64 * self.step
    }

    /// The rows of `<Model>_in.csv`: every point of every signal, a jump as two rows at the same
    /// time (the values before it, then after it), with the start and stop times.
    pub fn input_rows(&self) -> Vec<(f64, Vec<f64>)> {
        let mut times: Vec<f64> = vec![self.start, self.stop];
        for s in self.inputs {
            times.extend(s.points.iter().map(|p| p.0).filter(|&t| t > self.start && t < self.stop));
        }
        times.sort_by(f64::total_cmp);
        times.dedup_by(|a, b| same_instant(*a, *b));
        let mut rows = Vec::new();
        for t in times {
            if t > self.start && self.inputs.iter().any(|s| s.jumps_at(t)) {
                rows.push((t, self.inputs.iter().map(|s| s.before(t)).collect()));
            }
            rows.push((t, self.inputs.iter().map(|s| s.at(t)).collect()));
        }
        rows
    }
}

fn find<'a, M: Model>(name: &str) -> Option<&'a Var<M>> {
    M::variables().iter().find(|v| v.name == name)
}

/// The value reference and base type of a variable, by name.
pub fn reference<M: Model>(name: &str) -> Option<(BaseType, u32)> {
    let v = find::<M>(name)?;
    let ty = v.base_type();
    let vr = M::variables().iter().filter(|w| w.base_type() == ty).position(|w| w.name == name)?;
    Some((ty, vr as u32))
}

/// Every case of M names variables that exist, in the roles the case gives them, and is an
/// experiment an importer can run; the first has no parameters.
pub fn check_cases<M: Model>() -> Result<(), String> {
    let model = M::INFO.name;
    let mut names = Vec::new();
    for (k, c) in M::CASES.iter().enumerate() {
        let at = |m: String| format!("{model} case '{}': {m}", c.name);
        if names.contains(&c.name) {
            return Err(at("the name is used twice".into()));
        }
        names.push(c.name);
        if !c.name.chars().all(|ch| ch.is_ascii_lowercase() || ch.is_ascii_digit() || ch == '-') {
            return Err(at("the name must be lower-case words joined by '-'".into()));
        }
        if k == 0 && !c.parameters.is_empty() {
            return Err(
                at("the first case must have no parameters (the cross-check layout has none)".into()),
            );
        }
        let n = (c.stop - c.start) / c.step;
        if !(c.step > 0.0 && c.stop > c.start && (n - n.round()).abs() < 1e-9) {
            return Err(at(format!("the step {} must divide {} .. {}", c.step, c.start, c.stop)));
        }
        for (p, value) in c.parameters {
            let v = find::<M>(p).ok_or_else(|| at(format!("no variable '{p}'")))?;
            let fits = matches!(
                (&v.access, value),
                (Access::Real { .. }, Value::Real(_))
                    | (Access::Integer { .. } | Access::Enumeration { .. }, Value::Integer(_))
                    | (Access::Boolean { .. }, Value::Boolean(_))
            );
            if v.causality != Causality::Parameter || !fits {
                return Err(at(format!("'{p}' is not a parameter of the type given")));
            }
        }
        for s in c.inputs {
            let v = find::<M>(s.name).ok_or_else(|| at(format!("no variable '{}'", s.name)))?;
            if v.causality != Causality::Input {
                return Err(at(format!("'{}' is not an input", s.name)));
            }
            if s.points.is_empty() || s.points.windows(2).any(|w| w[1].0 < w[0].0) {
                return Err(at(format!("the points of '{}' must be in increasing time", s.name)));
            }
            if matches!(v.access, Access::Boolean { .. }) && s.shape != Shape::Steps {
                return Err(at(format!("the Boolean '{}' can only change in steps", s.name)));
            }
        }
        if c.outputs.is_empty() {
            return Err(at("no outputs".into()));
        }
        for o in c.outputs {
            let v = find::<M>(o).ok_or_else(|| at(format!("no variable '{o}'")))?;
            if v.causality != Causality::Output || !matches!(v.access, Access::Real { .. }) {
                return Err(at(format!("'{o}' is not a Real output")));
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    const STEPS: Signal = Signal { name: "u", shape: Shape::Steps, points: &[(0.0, 1.0), (2.0, 3.0)] };
    const RAMPS: Signal =
        Signal { name: "w", shape: Shape::Ramps, points: &[(1.0, 0.0), (3.0, 4.0), (3.0, 0.0)] };

    #[test]
    fn signals_take_the_value_after_a_jump_and_interpolate_ramps() {
        assert_eq!(
            (STEPS.at(1.9), STEPS.before(2.0), STEPS.at(2.0), STEPS.at(2.0 - 1e-12)),
            (1.0, 1.0, 3.0, 3.0)
        );
        assert_eq!(
            (RAMPS.at(0.0), RAMPS.at(2.0), RAMPS.before(3.0), RAMPS.at(3.0), RAMPS.at(9.0)),
            (0.0, 2.0, 4.0, 0.0, 0.0)
        );
    }

    #[test]
    fn input_rows_repeat_the_time_of_a_jump() {
        let c = Case {
            name: "t",
            description: "",
            start: 0.0,
            stop: 4.0,
            step: 0.5,
            parameters: &[],
            inputs: &[STEPS, RAMPS],
            outputs: &["y"],
        };
        let rows = c.input_rows();
        let expect = vec![
            (0.0, vec![1.0, 0.0]),
            (1.0, vec![1.0, 0.0]),
            (2.0, vec![1.0, 2.0]),
            (2.0, vec![3.0, 2.0]),
            (3.0, vec![3.0, 4.0]),
            (3.0, vec![3.0, 0.0]),
            (4.0, vec![3.0, 0.0]),
        ];
        assert_eq!(rows, expect);
    }
}
