//! The reference results of every case (`crate::cases`), made by running the model through the
//! same FMI layer an importer calls (`fmi2::instance::Instance`: the same sub-steps, the same
//! checks), and the files the FMI Cross-Check expects: `<Model>_in.csv`, `<Model>_ref.csv`,
//! `<Model>_ref.opt`, `ReadMe.txt`, plus `parameters.csv` for a case that sets parameters.
//!
//! The committed copies live in `data/reference/<Model>/<case>/`; `package --references`
//! rewrites them and a test fails when a model change moves a result beyond `STALE_TOLERANCE`.

use crate::cases::{reference, same_instant, Case, Value, REL_TOL};
use crate::fmi2::instance::{Boolean, Instance, Integer, Real};
use crate::fmi2::logger::{Callback, Logger};
use crate::fmi2::types::Status;
use crate::model::Model;
use crate::variables::BaseType;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// A committed reference result is stale when a value moved by more than this fraction of its
/// output's largest magnitude in the case: far above the last-bit changes a refactoring brings
/// (1e-15), far below any change of the physics a reviewer should see.
pub const STALE_TOLERANCE: f64 = 1e-9;

/// Columns of values over time, the first named "time".
#[derive(Clone, Debug, PartialEq)]
pub struct Table {
    pub names: Vec<String>,
    pub rows: Vec<Vec<f64>>,
}

impl Table {
    /// CSV as the cross-check reads it: a header, then shortest round-trip decimals.
    pub fn to_csv(&self) -> String {
        let mut s = self.names.iter().map(|n| csv_name(n)).collect::<Vec<_>>().join(",");
        s.push('\n');
        for r in &self.rows {
            let cells: Vec<String> = r.iter().map(|x| format!("{x:?}")).collect();
            s.push_str(&cells.join(","));
            s.push('\n');
        }
        s
    }

    pub fn from_csv(text: &str) -> Result<Table, String> {
        let mut lines = text.lines();
        let names: Vec<String> =
            lines.next().ok_or("empty file")?.split(',').map(|n| n.trim_matches('"').to_string()).collect();
        let mut rows = Vec::new();
        for (i, line) in lines.enumerate() {
            let row: Result<Vec<f64>, _> = line.split(',').map(|c| c.trim().parse::<f64>()).collect();
            let row = row.map_err(|e| format!("line {}: {e}", i + 2))?;
            if row.len() != names.len() {
                return Err(format!("line {}: {} values for {} columns", i + 2, row.len(), names.len()));
            }
            rows.push(row);
        }
        Ok(Table { names, rows })
    }

    pub fn column(&self, k: usize) -> impl Iterator<Item = f64> + '_ {
        self.rows.iter().map(move |r| r[k])
    }
}

/// Names with a '.' are quoted, as the cross-check rules ask for structured names.
fn csv_name(n: &str) -> String {
    if n.contains(['.', ',', ' ']) {
        format!("\"{n}\"")
    } else {
        n.to_string()
    }
}

/// Runs a case of M through the FMI layer as an importer following the cross-check rules does,
/// with the model's resources in `resources`.
pub fn run<M: Model>(case: &Case, resources: Option<&Path>) -> Result<Table, String> {
    run_with::<M>(case, case.parameters, resources)
}

/// `run` with other parameters than the case's own.
fn run_with<M: Model>(
    case: &Case,
    parameters: &[(&str, Value)],
    resources: Option<&Path>,
) -> Result<Table, String> {
    let fail = |what: &str, s: Status| {
        Err(format!("{} case '{}': {what} returned {}", M::INFO.name, case.name, s.name()))
    };
    let look =
        |name: &str| reference::<M>(name).ok_or_else(|| format!("{}: no variable '{name}'", M::INFO.name));
    let logger = Logger::new(Callback::Fmi2(None), std::ptr::null_mut(), "reference", &[], false);
    let guid = crate::description::guid::<M>()?;
    let mut inst = Instance::<M>::new(logger, false, resources.map(Path::to_path_buf), guid);
    let inputs: Vec<(BaseType, u32)> = case.inputs.iter().map(|s| look(s.name)).collect::<Result<_, _>>()?;
    // The cross-check layout is Real columns: an output of another type would be read as the
    // Real of the same value reference, another variable.
    let real = |o: &str| match look(o)? {
        (BaseType::Real, vr) => Ok(vr),
        _ => Err(format!("{} case '{}': output '{o}' is not a Real", M::INFO.name, case.name)),
    };
    let outputs: Vec<u32> = case.outputs.iter().map(|o| real(o)).collect::<Result<_, _>>()?;
    let set_inputs = |inst: &mut Instance<M>, t: f64| -> Status {
        let mut worst = Status::Ok;
        for (s, &(ty, vr)) in case.inputs.iter().zip(&inputs) {
            worst = worst.max(set(inst, ty, vr, s.at(t)));
        }
        worst
    };
    let s = inst.setup_experiment(Some(REL_TOL), case.start, Some(case.stop));
    if s != Status::Ok {
        return fail("fmi2SetupExperiment", s);
    }
    for (name, value) in parameters {
        let (ty, vr) = look(name)?;
        let s = set(&mut inst, ty, vr, value.as_f64());
        if s != Status::Ok {
            return fail(&format!("setting {name} = {value:?}"), s);
        }
    }
    inst.enter_initialization_mode();
    let s = set_inputs(&mut inst, case.start);
    if s != Status::Ok {
        return fail("setting the inputs at the start", s);
    }
    let s = inst.exit_initialization_mode();
    if s != Status::Ok {
        return fail("fmi2ExitInitializationMode", s);
    }
    let mut names = vec!["time".to_string()];
    names.extend(case.outputs.iter().map(|o| o.to_string()));
    let mut rows = Vec::with_capacity(case.steps() + 1);
    let mut sample = |inst: &mut Instance<M>, t: f64| -> Result<(), String> {
        let mut y = vec![0.0; outputs.len()];
        let s = inst.get_values::<Real>(&outputs, &mut y);
        if s != Status::Ok {
            return Err(format!(
                "{} case '{}': fmi2GetReal at t = {t} returned {}",
                M::INFO.name,
                case.name,
                s.name()
            ));
        }
        rows.push(std::iter::once(t).chain(y).collect());
        Ok(())
    };
    sample(&mut inst, case.start)?;
    for k in 0..case.steps() {
        let t = case.time(k);
        let s = set_inputs(&mut inst, t);
        if s != Status::Ok {
            return fail(&format!("setting the inputs at t = {t}"), s);
        }
        let s = inst.do_step(t, case.step);
        if s != Status::Ok {
            return fail(&format!("fmi2DoStep at t = {t}"), s);
        }
        sample(&mut inst, case.time(k + 1))?;
    }
    Ok(Table { names, rows })
}

fn set<M: Model>(inst: &mut Instance<M>, ty: BaseType, vr: u32, x: f64) -> Status {
    match ty {
        BaseType::Real => inst.set_values::<Real>(&[vr], &[x]),
        BaseType::Integer => inst.set_values::<Integer>(&[vr], &[x as i32]),
        BaseType::Boolean => inst.set_values::<Boolean>(&[vr], &[(x != 0.0) as i32]),
        BaseType::String => Status::Error,
    }
}

/// The time column of a case and its input rows, as `<Model>_in.csv`.
pub fn input_csv(case: &Case) -> Option<String> {
    if case.inputs.is_empty() {
        return None;
    }
    let mut names = vec!["time".to_string()];
    names.extend(case.inputs.iter().map(|s| s.name.to_string()));
    let rows = case.input_rows().into_iter().map(|(t, v)| std::iter::once(t).chain(v).collect()).collect();
    Some(Table { names, rows }.to_csv())
}

pub fn options(case: &Case) -> String {
    format!(
        "StartTime,{:?}\nStopTime,{:?}\nStepSize,{:?}\nRelTol,{:?}\n",
        case.start, case.stop, case.step, REL_TOL
    )
}

pub fn parameters_csv(case: &Case) -> Option<String> {
    if case.parameters.is_empty() {
        return None;
    }
    let mut s = String::from("name,value\n");
    for (n, v) in case.parameters {
        let _ = match v {
            Value::Real(x) => writeln!(s, "{},{x:?}", csv_name(n)),
            Value::Integer(i) => writeln!(s, "{},{i}", csv_name(n)),
            Value::Boolean(b) => writeln!(s, "{},{}", csv_name(n), *b as i32),
        };
    }
    Some(s)
}

/// The largest deviation of `other` from `reference`, each value as a fraction of its column's
/// largest magnitude (time must match at every row): how stale a committed result is.
pub fn deviation(reference: &Table, other: &Table) -> Result<f64, String> {
    if reference.names != other.names {
        return Err(format!("columns {:?} against {:?}", other.names, reference.names));
    }
    if reference.rows.len() != other.rows.len() {
        return Err(format!("{} rows against {}", other.rows.len(), reference.rows.len()));
    }
    let mut worst: f64 = 0.0;
    for k in 0..reference.names.len() {
        let scale = reference.column(k).fold(0.0f64, |m, x| m.max(x.abs())).max(f64::MIN_POSITIVE);
        for (a, b) in reference.column(k).zip(other.column(k)) {
            if k == 0 && !same_instant(a, b) {
                return Err(format!("time {b} against {a}"));
            }
            worst = worst.max((a - b).abs() / scale);
        }
    }
    Ok(worst)
}

/// What ReadMe.txt says of a case.
pub fn readme(model: &str, case: &Case, fine: Option<(f64, f64)>) -> String {
    let mut s = format!("{model}, case '{}'\n\n{}\n\n", case.name, case.description);
    let _ = writeln!(
        s,
        "Experiment: from {} s to {} s, communication step {} s (see {model}_ref.opt).",
        case.start, case.stop, case.step
    );
    if case.parameters.is_empty() {
        s.push_str("Parameters: the FMU's start values.\n");
    } else {
        s.push_str(
            "Parameters set before initialization (parameters.csv; the others at their start values):\n",
        );
        for (n, v) in case.parameters {
            let _ = writeln!(s, "  {n} = {}", v.as_f64());
        }
    }
    if case.inputs.is_empty() {
        s.push_str("Inputs: none, every input at its start value.\n");
    } else {
        let names: Vec<&str> = case.inputs.iter().map(|i| i.name).collect();
        let _ = writeln!(
            s,
            "Inputs ({model}_in.csv): {}. Linear between rows; a repeated time is a jump, and at a\n\
             communication point the value after the jump is set and held over the step.",
            names.join(", ")
        );
    }
    let _ = writeln!(s, "Outputs compared ({model}_ref.csv): {}.", case.outputs.join(", "));
    s.push_str(
        "\nThe reference results are this FMU's own model run through its FMI layer with the start\n\
         values above, in the sequence the cross-check rules give (inputs at the start set in\n\
         initialization mode, then set before each doStep). An importer should reproduce them to\n\
         1e-6 relative; the cross-check's own test allows 10 % of each output's range.\n",
    );
    if let Some((step, dev)) = fine {
        let _ = writeln!(
            s,
            "Numerical accuracy: with the internal step divided by 10 (internalStep = {step} s) no output moves\n\
             by more than {dev:.1e} of its largest magnitude in this case."
        );
    }
    s
}

/// Where the committed copies of a model's cases are.
pub fn committed_dir(model: &str, case: &Case) -> PathBuf {
    super::packaging::repository_root().join("data/reference").join(model).join(case.name)
}

/// The files of a case: (file name, contents).
pub type Files = Vec<(String, String)>;

/// The files of one case.
pub fn case_files<M: Model>(case: &Case, resources: Option<&Path>) -> Result<Files, String> {
    let model = M::INFO.name;
    let table = run::<M>(case, resources)?;
    let fine = fine_step_deviation::<M>(case, resources, &table)?;
    let mut files = vec![
        (format!("{model}_ref.csv"), table.to_csv()),
        (format!("{model}_ref.opt"), options(case)),
        ("ReadMe.txt".to_string(), readme(model, case, fine)),
    ];
    if let Some(csv) = input_csv(case) {
        files.push((format!("{model}_in.csv"), csv));
    }
    if let Some(csv) = parameters_csv(case) {
        files.push(("parameters.csv".to_string(), csv));
    }
    Ok(files)
}

/// For a model with an `internalStep` parameter: the same case at a tenth of it, as the
/// deviation from the reference (what the shipped internal step costs in accuracy).
fn fine_step_deviation<M: Model>(
    case: &Case,
    resources: Option<&Path>,
    reference: &Table,
) -> Result<Option<(f64, f64)>, String> {
    if !M::variables().iter().any(|v| v.name == "internalStep") {
        return Ok(None);
    }
    let given = case.parameters.iter().find(|p| p.0 == "internalStep").map(|p| p.1.as_f64());
    // Not given: the step the model uses by default (an internalStep of 0 may mean "its own").
    let step = given.unwrap_or_else(|| M::default().nominal_step()) / 10.0;
    let mut params: Vec<(&str, Value)> =
        case.parameters.iter().filter(|p| p.0 != "internalStep").copied().collect();
    params.push(("internalStep", Value::Real(step)));
    let fine = run_with::<M>(case, &params, resources)?;
    Ok(Some((step, deviation(reference, &fine)?)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tables_survive_their_csv() {
        let t = Table {
            names: vec!["time".into(), "EM1.torque".into()],
            rows: vec![vec![0.0, 0.1 + 0.2], vec![1.0, -1e-300]],
        };
        let csv = t.to_csv();
        assert!(csv.starts_with("time,\"EM1.torque\"\n"), "{csv}");
        assert_eq!(Table::from_csv(&csv).unwrap(), t);
    }

    #[test]
    fn deviation_is_relative_to_each_columns_magnitude() {
        let a =
            Table { names: vec!["time".into(), "y".into()], rows: vec![vec![0.0, 100.0], vec![1.0, -50.0]] };
        let mut b = a.clone();
        b.rows[1][1] = -50.001;
        assert!((deviation(&a, &b).unwrap() - 1e-5).abs() < 1e-12);
        b.rows[1][0] = 1.5;
        assert!(deviation(&a, &b).is_err());
    }
}
