//! What a model must provide to be exported as an FMI 2.0 co-simulation FMU. The FMI layer
//! (`crate::fmi2`) is generic over this trait and never knows what the model computes.

use crate::numerics::table::Csv;
use crate::variables::Var;
use serde::{de::DeserializeOwned, Serialize};
use std::path::Path;
use std::sync::Arc;

/// Static facts about a model, written into modelDescription.xml.
pub struct ModelInfo {
    /// modelName, and the name of the .fmu file.
    pub name: &'static str,
    /// modelIdentifier: the shared library's file name inside the FMU.
    pub identifier: &'static str,
    pub description: &'static str,
    pub version: &'static str,
    pub default_start: f64,
    pub default_stop: f64,
    pub default_step: f64,
    /// Log categories of the model itself, beyond the layer's status categories.
    pub log_categories: &'static [(&'static str, &'static str)],
    /// A few paragraphs of HTML for the documentation page: what the model is, its equations,
    /// its numerics and its limits.
    pub documentation: &'static str,
    /// Files shipped in the FMU's resources/ folder: (name inside resources/, path in this repository).
    pub resources: &'static [(&'static str, &'static str)],
}

/// Where the model runs: what it may read, and where it may report what happened.
pub trait Env {
    /// The FMU's resources/ folder, when the importer gave one.
    fn resource_dir(&self) -> Option<&Path>;
    /// A model event worth telling the user (a limit reached, a mode changed).
    fn event(&self, message: &str);
    fn warning(&self, message: &str);
    /// The experiment's start time (fmi2SetupExperiment's startTime): where a model whose inputs
    /// are its own schedules (a drive cycle, a mission) starts them.
    fn start_time(&self) -> f64 {
        0.0
    }
    /// The table in a CSV file (`crate::numerics::table::Csv`): an FMU instance keeps what it
    /// has read while the file stays the same, so a re-initialization does not parse it again.
    fn table(&self, path: &Path) -> Result<Arc<Csv>, String> {
        Csv::read(path).map(Arc::new)
    }
}

/// Why a model could not complete a step.
#[derive(Debug, Clone, PartialEq)]
pub enum StepError {
    /// The model left its domain of validity at time `at` (< the end of the step); its state is
    /// the state at `at`, and the step is reported as fmi2Discard with fmi2LastSuccessfulTime = at.
    Discard { at: f64, reason: String },
    /// The step could not be computed at all; the layer restores the state before the step.
    Error(String),
}

pub trait Model: Default + Clone + Serialize + DeserializeOwned + 'static {
    const INFO: ModelInfo;

    /// Every variable, once. The start values are the values of `Self::default()`.
    fn variables() -> &'static [Var<Self>];

    /// Experiments that exercise the model, with the outputs an importer must reproduce: the
    /// cross-check cases and the reference results shipped in the FMU (`crate::cases`).
    const CASES: &'static [crate::cases::Case] = &[];

    /// Check the parameters, read resources, and set the states from the parameters. Called when
    /// initialization mode is entered, whenever a value set during it is read back, and on exit.
    fn initialize(&mut self, env: &dyn Env) -> Result<(), String>;

    /// Recompute the outputs from the current inputs and states, without advancing time.
    fn update_outputs(&mut self);

    /// The longest internal step with which the model's solver meets its accuracy; the layer
    /// splits each communication step into equal sub-steps no longer than this.
    fn max_internal_step(&self) -> f64 {
        f64::INFINITY
    }

    /// The internal step the model's accuracy is stated at: its longest, or for a model that
    /// cuts a communication step into pieces of its own (an infinite `max_internal_step`), the
    /// longest of those.
    fn nominal_step(&self) -> f64 {
        self.max_internal_step()
    }

    /// Advance from `t` to `t + h` with the inputs held constant.
    fn step(&mut self, t: f64, h: f64, env: &dyn Env) -> Result<(), StepError>;
}

/// An environment that reports nothing and has no resources: for unit tests, benchmarks and
/// tools that run a model outside an FMU.
pub struct Silent;

impl Env for Silent {
    fn resource_dir(&self) -> Option<&Path> {
        None
    }
    fn event(&self, _: &str) {}
    fn warning(&self, _: &str) {}
}

/// An environment with a resources folder and no reporting: for unit tests and tools that run a
/// model reading the files an FMU would find in its resources/.
pub struct Resources(pub std::path::PathBuf);

impl Env for Resources {
    fn resource_dir(&self) -> Option<&Path> {
        Some(&self.0)
    }
    fn event(&self, _: &str) {}
    fn warning(&self, _: &str) {}
}

/// A model from its start values, adjusted by `f` and initialized: how tests and tools set one up
/// outside an FMU.
pub fn initialized<M: Model>(env: &dyn Env, f: impl FnOnce(&mut M)) -> Result<M, String> {
    let mut m = M::default();
    f(&mut m);
    m.initialize(env)?;
    Ok(m)
}

/// A resource list: (name inside resources/, path in this repository).
pub type ResourceList = &'static [(&'static str, &'static str)];

/// The resource lists `parts` as one, for an FMU that ships what several models read; `N` is
/// the sum of their lengths (a wrong `N` fails the build).
pub const fn join_resources<const N: usize>(parts: &[ResourceList]) -> [(&'static str, &'static str); N] {
    let mut all = [("", ""); N];
    let (mut k, mut p) = (0, 0);
    while p < parts.len() {
        let mut i = 0;
        while i < parts[p].len() {
            all[k] = parts[p][i];
            k += 1;
            i += 1;
        }
        p += 1;
    }
    assert!(k == N, "join_resources: N is not the sum of the lengths");
    all
}

/// How many equal internal steps a step of h takes for a model whose longest is `max`: an
/// importer's h may differ from a round value in its last bits (libcosim's, converted from
/// integer nanoseconds), which must not add one, so h/max is rounded first.
pub fn internal_steps(h: f64, max: f64) -> f64 {
    if max.is_finite() && max > 0.0 {
        ((h / max) * (1.0 - 1e-12)).ceil().max(1.0)
    } else {
        1.0
    }
}

/// The internal steps (start, length) of the communication step [t, t + h] in `n` equal pieces:
/// their boundaries computed from t and h each time, so that the last ends at t + h exactly; a
/// piece shorter than the clock's resolution at t (h below half an ulp of t, as a host's last
/// step to stopTime can be) moves no time, has nothing to integrate and is left out, so a model
/// is never handed a zero step to divide by. The FMI layer's doStep and `step_over` both step so.
pub fn sub_steps(t: f64, h: f64, n: u64) -> impl Iterator<Item = (f64, f64)> {
    (0..n).filter_map(move |k| {
        let t0 = if k == 0 { t } else { t + h * (k as f64) / (n as f64) };
        let t1 = if k + 1 == n { t + h } else { t + h * ((k + 1) as f64) / (n as f64) };
        (t1 > t0).then_some((t0, t1 - t0))
    })
}

/// Steps `m` over [t, t + h] in its internal steps and updates its outputs, as the FMI layer's
/// doStep does without the layer's checks: for tools and tests that couple models in one
/// process.
pub fn step_over<M: Model>(m: &mut M, t: f64, h: f64, env: &dyn Env) -> Result<(), StepError> {
    let n = internal_steps(h, m.max_internal_step()) as u64;
    for (t0, dt) in sub_steps(t, h, n) {
        m.step(t0, dt, env)?;
    }
    m.update_outputs();
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::sub_steps;

    #[test]
    fn sub_steps_are_equal_pieces_the_last_ending_at_t_plus_h_exactly() {
        let (t, h) = (0.1, 0.3);
        let pieces: Vec<_> = sub_steps(t, h, 3).collect();
        assert_eq!(pieces.len(), 3);
        assert_eq!(pieces[0].0, t);
        let (t_last, dt_last) = pieces[2];
        assert_eq!(t_last + dt_last, t + h);
        for w in pieces.windows(2) {
            assert_eq!(w[0].0 + w[0].1, w[1].0, "contiguous");
        }
        for (_, dt) in &pieces {
            assert!((dt - 0.1).abs() < 1e-15, "{dt}");
        }
    }

    #[test]
    fn a_step_below_the_clocks_resolution_gives_no_piece() {
        // 1e-17 s at t = 1 s: t + h == t, nothing to integrate
        assert_eq!(sub_steps(1.0, 1e-17, 1).count(), 0);
        // ten pieces of 1e-16 s at t = 1: only those that move the clock are kept
        let pieces: Vec<_> = sub_steps(1.0, 1e-15, 10).collect();
        assert!(!pieces.is_empty() && pieces.len() < 10, "{}", pieces.len());
        assert!(pieces.iter().all(|&(_, dt)| dt > 0.0));
    }
}
