//! One instance (an fmi2Component or an fmi3Instance): the model, its FMI state, its logger and
//! the buffers handed to the host. Every rule about *when* and *what* may be called is enforced
//! here, once, for every model and both standards; `Standard` holds where they differ (the names
//! in messages, the value references, where an error leaves the instance).

use super::logger::Logger;
use super::snapshot::Snapshot;
use super::state::FmiState;
use super::tables::Tables;
use super::types::Status;
use crate::model::{Env, Model, StepError};
use crate::numerics::table::Csv;
use crate::units::DisplayUnit;
use crate::variables::{Access, BaseType, Causality, Field, Get, Var, Variability};
use std::ffi::CString;
use std::path::{Path, PathBuf};
use std::sync::Arc;

pub(crate) const MAGIC: u64 = 0x5054_464d_5532_494e; // "PTFMU2IN"

/// The model's view of where it runs.
struct ModelEnv<'a> {
    logger: &'a Logger,
    resource_dir: Option<&'a Path>,
    tables: &'a Tables,
    time: f64,
    start_time: f64,
}

impl Env for ModelEnv<'_> {
    fn resource_dir(&self) -> Option<&Path> {
        self.resource_dir
    }
    fn event(&self, message: &str) {
        self.logger.log(Status::Ok, "logEvents", &format!("t = {} s: {message}", self.time));
    }
    fn warning(&self, message: &str) {
        self.logger.warning(&format!("t = {} s: {message}", self.time));
    }
    fn start_time(&self) -> f64 {
        self.start_time
    }
    fn table(&self, path: &Path) -> Result<Arc<Csv>, String> {
        self.tables.read(path)
    }
}

/// The C API an instance was made through.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Standard {
    Fmi2,
    Fmi3,
}

impl Standard {
    /// The prefix of its function names, for messages ("fmi2DoStep", "fmi3DoStep").
    pub fn prefix(self) -> &'static str {
        match self {
            Standard::Fmi2 => "fmi2",
            Standard::Fmi3 => "fmi3",
        }
    }

    /// A state as this standard names it.
    pub fn state_name(self, s: FmiState) -> &'static str {
        match self {
            Standard::Fmi2 => s.name(),
            Standard::Fmi3 => super::super::fmi3::state::name(s),
        }
    }
}

/// The variables by value reference: FMI 2.0 numbers each base type from 0, FMI 3.0 numbers all
/// variables together from 1 (0 is the independent variable, time).
pub struct Index<M: 'static> {
    by_type: [Vec<&'static Var<M>>; 4],
    all: Vec<&'static Var<M>>,
}

impl<M: Model> Index<M> {
    fn new() -> Self {
        let mut by_type: [Vec<&'static Var<M>>; 4] = Default::default();
        for v in M::variables() {
            by_type[v.base_type() as usize].push(v);
        }
        Index { by_type, all: M::variables().iter().collect() }
    }
    /// FMI 2.0: the variable `vr` of base type `ty`.
    #[inline(always)]
    pub fn of_type(&self, ty: BaseType, vr: u32) -> Option<&'static Var<M>> {
        self.by_type[ty as usize].get(vr as usize).copied()
    }
    /// FMI 3.0: the variable `vr`, of whatever type (None for 0, time, and unknown references).
    #[inline(always)]
    pub fn at(&self, vr: u32) -> Option<&'static Var<M>> {
        self.all.get((vr as usize).wrapping_sub(1)).copied()
    }
}

pub struct Instance<M: Model> {
    pub(crate) magic: u64,
    pub(crate) standard: Standard,
    pub(crate) model: M,
    pub(crate) state: FmiState,
    pub(crate) time: f64,
    start_time: f64,
    stop_time: Option<f64>,
    last_successful_time: f64,
    terminate_requested: bool,
    /// A value was set since the outputs were last computed.
    dirty: bool,
    pub(crate) logger: Logger,
    logging_on_at_instantiation: bool,
    resource_dir: Option<PathBuf>,
    /// The table files read so far, kept across initializations and fmi2Reset.
    tables: Tables,
    pub(crate) guid: String,
    /// Value reference -> its declaration (resolved once: the declarations sit behind a
    /// LazyLock, whose check would otherwise run for every value).
    index: Index<M>,
    /// The Real outputs, which must be finite after every step.
    real_outputs: Vec<&'static Var<M>>,
    /// Those of them that are plain fields, and the others (read through functions): the
    /// check after each step reads the fields in one pass without a branch per output.
    real_output_fields: Vec<Field<M, f64>>,
    real_output_others: Vec<&'static Get<M, f64>>,
    /// Strings handed out by fmi2GetString, alive until the next fmi2GetString.
    strings: Vec<CString>,
    /// FMU states allocated by this instance and not yet freed.
    pub(crate) snapshots: Vec<*mut Snapshot<M>>,
}

pub(crate) fn log_categories<M: Model>() -> Vec<&'static str> {
    crate::description::LOG_CATEGORIES_OF_LAYER.iter().chain(M::INFO.log_categories).map(|c| c.0).collect()
}

impl<M: Model> Instance<M> {
    pub fn new(logger: Logger, logging_on: bool, resource_dir: Option<PathBuf>, guid: String) -> Self {
        Self::of_standard(Standard::Fmi2, logger, logging_on, resource_dir, guid)
    }

    pub fn of_standard(
        standard: Standard,
        logger: Logger,
        logging_on: bool,
        resource_dir: Option<PathBuf>,
        guid: String,
    ) -> Self {
        let real_outputs: Vec<&'static Var<M>> = M::variables()
            .iter()
            .filter(|v| v.causality == Causality::Output && matches!(v.access, Access::Real { .. }))
            .collect();
        let (mut real_output_fields, mut real_output_others) = (Vec::new(), Vec::new());
        for v in &real_outputs {
            match &v.access {
                Access::Real { get: Get::Field(f), .. } => real_output_fields.push(*f),
                Access::Real { get, .. } => real_output_others.push(get),
                _ => {}
            }
        }
        Instance {
            magic: MAGIC,
            standard,
            model: M::default(),
            state: FmiState::Instantiated,
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            last_successful_time: 0.0,
            terminate_requested: false,
            dirty: true,
            logger,
            logging_on_at_instantiation: logging_on,
            resource_dir,
            tables: Tables::default(),
            guid,
            index: Index::new(),
            real_outputs,
            real_output_fields,
            real_output_others,
            strings: Vec::new(),
            snapshots: Vec::new(),
        }
    }

    fn env(&self) -> ModelEnv<'_> {
        ModelEnv {
            logger: &self.logger,
            resource_dir: self.resource_dir.as_deref(),
            tables: &self.tables,
            time: self.time,
            start_time: self.start_time,
        }
    }

    /// After an error: FMI 2.0's error state, FMI 3.0's Terminated (a fatal instance stays fatal).
    pub(crate) fn enter_error_state(&mut self) {
        if self.state != FmiState::Fatal {
            self.state = match self.standard {
                Standard::Fmi2 => FmiState::Error,
                Standard::Fmi3 => FmiState::Terminated,
            };
        }
    }

    /// The current state as the instance's standard names it.
    pub fn state_name(&self) -> &'static str {
        self.standard.state_name(self.state)
    }

    fn func(&self, name: &str) -> String {
        format!("{}{name}", self.standard.prefix())
    }

    fn fail(&self, message: String) -> Status {
        self.logger.error(&message);
        Status::Error
    }

    // ---- set-up and initialization -------------------------------------------------------

    pub fn setup_experiment(&mut self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> Status {
        if !start.is_finite() {
            let f = self.func("SetupExperiment");
            return self.fail(format!("{f}: startTime {start} is not finite"));
        }
        if let Some(stop) = stop {
            if !(stop.is_finite() && stop >= start) {
                let f = self.func("SetupExperiment");
                return self
                    .fail(format!("{f}: stopTime {stop} is not a finite time after startTime {start}"));
            }
        }
        if let Some(tol) = tolerance {
            // The solvers are exact or fixed-step (see the model's documentation): nothing to tune.
            self.logger.log(
                Status::Ok,
                "logEvents",
                &format!("tolerance {tol} noted; this model's solver does not use one"),
            );
        }
        self.start_time = start;
        self.stop_time = stop;
        self.time = start;
        self.last_successful_time = start;
        Status::Ok
    }

    pub fn enter_initialization_mode(&mut self) -> Status {
        self.state = FmiState::InitializationMode;
        self.dirty = true;
        Status::Ok
    }

    pub fn exit_initialization_mode(&mut self) -> Status {
        let env = ModelEnv {
            logger: &self.logger,
            resource_dir: self.resource_dir.as_deref(),
            tables: &self.tables,
            time: self.start_time,
            start_time: self.start_time,
        };
        if let Err(e) = self.model.initialize(&env) {
            return self.fail(format!("{}: {e}", self.func("ExitInitializationMode")));
        }
        self.model.update_outputs();
        self.dirty = false;
        self.time = self.start_time;
        self.last_successful_time = self.start_time;
        self.state = FmiState::StepComplete;
        Status::Ok
    }

    /// Bring outputs up to date before they are read: in initialization mode the states follow
    /// the parameters as they are now; afterwards only the algebraic outputs are recomputed.
    fn refresh(&mut self) -> Result<(), String> {
        if !self.dirty {
            return Ok(());
        }
        if self.state == FmiState::InitializationMode {
            let env = self.env();
            let mut trial = self.model.clone();
            trial.initialize(&env)?;
            trial.update_outputs();
            self.model = trial;
        } else if self.state == FmiState::StepComplete {
            self.model.update_outputs();
        }
        self.dirty = false;
        Ok(())
    }

    // ---- getting and setting values ---------------------------------------------------------

    /// May `v` be set in the current state (FMI 2.0, section 2.2.7, table of fmi2SetXXX)? The
    /// answer is on every value's path; the explanation, when it is no, is not.
    #[inline(always)]
    fn check_settable(&self, v: &Var<M>, func: &str) -> Result<(), String> {
        if self.settable(v) {
            Ok(())
        } else {
            Err(self.not_settable(v, func))
        }
    }

    #[inline(always)]
    fn settable(&self, v: &Var<M>) -> bool {
        use FmiState::*;
        const WHILE_RUNNING: u16 = Instantiated.bit() | InitializationMode.bit() | StepComplete.bit();
        const BEFORE_RUNNING: u16 = Instantiated.bit() | InitializationMode.bit();
        match (v.causality, v.variability) {
            (_, Variability::Constant) => false,
            (Causality::Input, _) | (Causality::Parameter, Variability::Tunable) => {
                self.state.is_in(WHILE_RUNNING)
            }
            (Causality::Parameter, _) => self.state.is_in(BEFORE_RUNNING),
            _ => false,
        }
    }

    #[cold]
    #[inline(never)]
    fn not_settable(&self, v: &Var<M>, func: &str) -> String {
        let what = match (v.causality, v.variability) {
            (Causality::Output, _) => "an output".to_string(),
            (Causality::CalculatedParameter, _) => "a calculated parameter".to_string(),
            (_, Variability::Constant) => "a constant".to_string(),
            (Causality::Parameter, Variability::Fixed) => {
                format!("a fixed parameter, which cannot change in state '{}'", self.state_name())
            }
            (c, _) => format!("{c:?} in state '{}'", self.state_name()),
        };
        format!("{func}: '{}' is {what} and cannot be set", v.name)
    }

    /// fmi2GetReal, fmi3GetFloat64, ...: one path, `K` says which.
    pub fn get_values<K: Kind>(&mut self, vrs: &[u32], out: &mut [K::C]) -> Status {
        if let Err(e) = self.refresh() {
            return self.fail(format!("{}: {e}", K::GET));
        }
        for (vr, o) in vrs.iter().zip(out.iter_mut()) {
            match K::find(&self.index, *vr) {
                Some(v) => *o = K::read(&v.access, &self.model),
                None => match K::independent(*vr, self.time) {
                    Some(t) => *o = t,
                    None => return self.unknown_reference::<K>(*vr, K::GET),
                },
            }
        }
        Status::Ok
    }

    #[cold]
    fn unknown_reference<K: Lookup>(&self, vr: u32, func: &str) -> Status {
        self.fail(format!("{func}: {}", K::unknown(&self.index, vr)))
    }

    /// The returned pointers stay valid until the next get of strings on this instance.
    pub fn get_string<K: Lookup>(&mut self, vrs: &[u32], out: &mut [*const std::os::raw::c_char]) -> Status {
        if let Err(e) = self.refresh() {
            return self.fail(format!("{}: {e}", K::GET));
        }
        let mut fresh = Vec::with_capacity(vrs.len());
        for vr in vrs {
            match K::find(&self.index, *vr) {
                Some(Var { access: Access::String { get, .. }, .. }) => {
                    fresh.push(CString::new(get.call(&self.model).replace('\0', " ")).unwrap_or_default())
                }
                _ => return self.unknown_reference::<K>(*vr, K::GET),
            }
        }
        self.strings = fresh;
        for (o, s) in out.iter_mut().zip(&self.strings) {
            *o = s.as_ptr();
        }
        Status::Ok
    }

    /// Every value is checked before any is applied: a refused call changes nothing. The second
    /// pass looks each variable up again rather than allocating a list of them.
    fn set_checked<K: Lookup, T: Copy>(
        &mut self,
        vrs: &[u32],
        values: &[T],
        check: impl Fn(&Var<M>, T) -> Result<(), String>,
        apply: impl Fn(&Access<M>, &mut M, T),
    ) -> Status {
        for (vr, x) in vrs.iter().zip(values) {
            let Some(v) = K::find(&self.index, *vr) else {
                return self.unknown_reference::<K>(*vr, K::SET);
            };
            if let Err(e) = self.check_settable(v, K::SET).and_then(|_| check(v, *x)) {
                return self.fail(e);
            }
        }
        for (vr, x) in vrs.iter().zip(values) {
            if let Some(v) = K::find(&self.index, *vr) {
                apply(&v.access, &mut self.model, *x);
            }
        }
        self.dirty = true;
        Status::Ok
    }

    /// fmi2SetReal, fmi3SetFloat64, ...: one path, `K` says which.
    pub fn set_values<K: Kind>(&mut self, vrs: &[u32], values: &[K::C]) -> Status {
        self.set_checked::<K, K::C>(vrs, values, K::check, K::write)
    }

    pub fn set_string<K: Lookup>(&mut self, vrs: &[u32], values: &[&str]) -> Status {
        self.set_checked::<K, &str>(
            vrs,
            values,
            |_, _| Ok(()),
            |a, m, x| {
                if let Access::String { set, .. } = a {
                    set.call(m, x)
                }
            },
        )
    }

    // ---- stepping -----------------------------------------------------------------------------

    pub fn do_step(&mut self, t: f64, h: f64) -> Status {
        if !(t.is_finite() && h.is_finite() && h > 0.0) {
            return self.fail(format!(
                "{}: currentCommunicationPoint {t} and communicationStepSize {h} must be finite, the step positive",
                self.func("DoStep")
            ));
        }
        let tol = 1e-9 * self.time.abs().max(1.0);
        if (t - self.time).abs() > tol {
            return self.fail(format!(
                "{}: currentCommunicationPoint {t} does not continue from the last communication point {}",
                self.func("DoStep"),
                self.time
            ));
        }
        let end = t + h;
        if let Some(stop) = self.stop_time {
            if end > stop + 1e-9 * stop.abs().max(1.0) {
                let f = self.func("DoStep");
                return self.fail(format!("{f}: the step to {end} goes past stopTime {stop}"));
            }
        }
        let max = self.model.max_internal_step();
        let n = crate::model::internal_steps(h, max);
        if n > 1e9 {
            let f = self.func("DoStep");
            return self.fail(format!("{f}: a step of {h} s would need {n} internal steps of {max} s"));
        }
        let n = n as u64;
        let before = self.model.clone();
        let mut result = Ok(());
        for (t0, dt) in crate::model::sub_steps(t, h, n) {
            let env = ModelEnv {
                logger: &self.logger,
                resource_dir: self.resource_dir.as_deref(),
                tables: &self.tables,
                time: t0,
                start_time: self.start_time,
            };
            // Matched in place: moving the whole Result out first cost a store-forwarding stall
            // on its payload every step (a tenth of a Battery step's layer cost).
            if let Err(e) = self.model.step(t0, dt, &env) {
                result = Err(e);
                break;
            }
        }
        if result.is_ok() {
            self.model.update_outputs();
            if let Some((name, bad)) = self.first_non_finite_output() {
                result = Err(StepError::Error(format!("output '{name}' became {bad}")));
            }
        }
        match result {
            Ok(()) => {
                self.time = end;
                self.last_successful_time = end;
                self.dirty = false;
                Status::Ok
            }
            Err(StepError::Discard { at, reason }) => {
                self.model.update_outputs();
                self.time = at;
                self.last_successful_time = at;
                self.terminate_requested = true;
                // FMI 2.0 has a state for it; FMI 3.0 stays in Step Mode with terminateSimulation.
                if self.standard == Standard::Fmi2 {
                    self.state = FmiState::StepFailed;
                }
                self.logger.log(
                    Status::Discard,
                    "logStatusDiscard",
                    &format!("{} from {t} to {end}: stopped at t = {at} s: {reason}", self.func("DoStep")),
                );
                Status::Discard
            }
            Err(StepError::Error(reason)) => {
                self.model = before;
                self.state = FmiState::Error;
                self.fail(format!(
                    "{} from {t} to {end} failed: {reason}; the state before the step is kept",
                    self.func("DoStep")
                ))
            }
        }
    }

    /// A safety net under every model: a NaN or an infinity never reaches the host as an output.
    fn first_non_finite_output(&self) -> Option<(&'static str, f64)> {
        let fields_finite =
            self.real_output_fields.iter().fold(true, |ok, f| ok & f.read(&self.model).is_finite());
        if fields_finite && self.real_output_others.iter().all(|g| g.call(&self.model).is_finite()) {
            return None;
        }
        self.real_outputs.iter().find_map(|v| match &v.access {
            Access::Real { get, .. } if !get.call(&self.model).is_finite() => {
                Some((&*v.name, get.call(&self.model)))
            }
            _ => None,
        })
    }

    pub fn terminate(&mut self) -> Status {
        self.state = FmiState::Terminated;
        Status::Ok
    }

    pub fn reset(&mut self) -> Status {
        self.model = M::default();
        self.state = FmiState::Instantiated;
        self.time = 0.0;
        self.start_time = 0.0;
        self.stop_time = None;
        self.last_successful_time = 0.0;
        self.terminate_requested = false;
        self.dirty = true;
        self.logger.initial(self.logging_on_at_instantiation);
        Status::Ok
    }

    pub fn last_successful_time(&self) -> f64 {
        self.last_successful_time
    }
    pub fn terminate_requested(&self) -> bool {
        self.terminate_requested
    }

    // ---- FMU states -----------------------------------------------------------------------------

    pub fn snapshot(&self) -> Snapshot<M> {
        Snapshot {
            model: self.model.clone(),
            state: self.state,
            time: self.time,
            start_time: self.start_time,
            stop_time: self.stop_time,
            last_successful_time: self.last_successful_time,
            terminate_requested: self.terminate_requested,
        }
    }

    pub fn restore(&mut self, s: &Snapshot<M>) {
        self.model = s.model.clone();
        // A state saved through the other standard's API (the format is the same) enters the
        // nearest state this one has.
        self.state = match (self.standard, s.state) {
            (Standard::Fmi3, FmiState::Error) => FmiState::Terminated,
            (Standard::Fmi3, FmiState::StepFailed | FmiState::StepCanceled | FmiState::StepInProgress) => {
                FmiState::StepComplete
            }
            (_, state) => state,
        };
        self.time = s.time;
        self.start_time = s.start_time;
        self.stop_time = s.stop_time;
        self.last_successful_time = s.last_successful_time;
        self.terminate_requested = s.terminate_requested;
        self.dirty = true;
    }

    pub fn owns(&self, p: *mut Snapshot<M>) -> bool {
        !p.is_null() && self.snapshots.contains(&p)
    }
}

impl<M: Model> Drop for Instance<M> {
    fn drop(&mut self) {
        for p in self.snapshots.drain(..) {
            // SAFETY: every pointer in the list came from Box::into_raw and was not freed.
            drop(unsafe { Box::from_raw(p) });
        }
        self.magic = 0;
    }
}

/// An enumeration's value must be one of its items.
pub(crate) fn check_item<M>(v: &Var<M>, x: i64, func: &str) -> Result<(), String> {
    let Access::Enumeration { ty, .. } = &v.access else {
        return Ok(());
    };
    if i32::try_from(x).is_ok_and(|x| ty.item_name(x).is_some()) {
        return Ok(());
    }
    Err(format!(
        "{func}: '{}' = {x} rejected: not an item of enumeration {} ({})",
        v.name,
        ty.name,
        ty.items.iter().map(|i| format!("{} = {}", i.0, i.1)).collect::<Vec<_>>().join(", ")
    ))
}

#[inline(always)]
pub(crate) fn check_range<M>(v: &Var<M>, x: f64, func: &str) -> Result<(), String> {
    let inside = x.is_finite() && v.min.is_none_or(|lo| x >= lo) && v.max.is_none_or(|hi| x <= hi);
    if inside {
        Ok(())
    } else {
        Err(out_of_range(v, x, func))
    }
}

/// Why a value was refused, in the variable's units.
#[cold]
#[inline(never)]
fn out_of_range<M>(v: &Var<M>, x: f64, func: &str) -> String {
    match range_message(v, x, func) {
        Err(e) => e,
        Ok(()) => unreachable!("called for a value outside its range"),
    }
}

fn range_message<M>(v: &Var<M>, x: f64, func: &str) -> Result<(), String> {
    if !x.is_finite() {
        return Err(format!("{func}: '{}' = {x} rejected: not a finite number", v.name));
    }
    let below = v.min.is_some_and(|lo| x < lo);
    let above = v.max.is_some_and(|hi| x > hi);
    if below || above {
        // The unit "1" reads as a second number after a value: it is left out.
        let unit = v.unit.filter(|u| u.name != "1").map(|u| format!(" {}", u.name)).unwrap_or_default();
        let bound = |b: Option<f64>, inf: &str| b.map_or(inf.to_string(), |b| b.to_string());
        let mut value = format!("{x}{unit}");
        let mut range = format!("[{}, {}]{unit}", bound(v.min, "-inf"), bound(v.max, "+inf"));
        if let Some(d) = shown_unit(v) {
            let show = |b: Option<f64>, inf: &str| b.map_or(inf.to_string(), |b| in_display(d, b));
            value += &format!(" ({} {})", in_display(d, x), d.name);
            range += &format!(" ([{}, {}] {})", show(v.min, "-inf"), show(v.max, "+inf"), d.name);
        }
        return Err(format!("{func}: '{}' = {value} rejected: outside its range {range}", v.name));
    }
    Ok(())
}

/// The display unit people read for this variable, where one is declared.
fn shown_unit<M>(v: &Var<M>) -> Option<&'static DisplayUnit> {
    v.unit.zip(v.display_unit).and_then(|(u, d)| u.display_unit(d))
}

/// A value in a display unit, without the noise of the conversion's last bits (26.85, not
/// 26.850000000000023).
fn in_display(d: &DisplayUnit, x: f64) -> String {
    let y = d.factor * x + d.offset;
    let s = format!("{y:.9}");
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

/// An FMI base type as the C API passes it (fmi2Integer and fmi2Boolean are both C ints, so the
/// kind is a marker type, not the C type): how a variable is read into it, checked and written.
pub trait Kind: Lookup {
    type C: Copy;
    fn read<M>(access: &Access<M>, model: &M) -> Self::C;
    fn check<M>(v: &Var<M>, x: Self::C) -> Result<(), String>;
    fn write<M>(access: &Access<M>, model: &mut M, x: Self::C);
    /// The independent variable's value, where `vr` is its reference (FMI 3.0's `time`).
    #[inline(always)]
    fn independent(_vr: u32, _time: f64) -> Option<Self::C> {
        None
    }
}

/// How a get or set function finds its variables, and its name for messages.
pub trait Lookup {
    const GET: &'static str;
    const SET: &'static str;
    /// The variable `vr` if it is one this function reads and writes.
    fn find<M: Model>(index: &Index<M>, vr: u32) -> Option<&'static Var<M>>;
    /// Why `vr` is not one of them.
    fn unknown<M: Model>(index: &Index<M>, vr: u32) -> String;
}

/// FMI 2.0's lookup: the reference's place among the variables of the base type `B`.
pub struct Fmi2Lookup<const B: u8>;

fn base_of(b: u8) -> BaseType {
    [BaseType::Real, BaseType::Integer, BaseType::Boolean, BaseType::String][b as usize]
}

const fn fmi2_names(b: u8) -> (&'static str, &'static str) {
    match b {
        0 => ("fmi2GetReal", "fmi2SetReal"),
        1 => ("fmi2GetInteger", "fmi2SetInteger"),
        2 => ("fmi2GetBoolean", "fmi2SetBoolean"),
        _ => ("fmi2GetString", "fmi2SetString"),
    }
}

impl<const B: u8> Lookup for Fmi2Lookup<B> {
    const GET: &'static str = fmi2_names(B).0;
    const SET: &'static str = fmi2_names(B).1;
    #[inline(always)]
    fn find<M: Model>(index: &Index<M>, vr: u32) -> Option<&'static Var<M>> {
        index.of_type(base_of(B), vr)
    }
    fn unknown<M: Model>(_: &Index<M>, vr: u32) -> String {
        format!("value reference {vr} is not a {} variable of {}", base_of(B).name(), M::INFO.name)
    }
}

/// fmi2GetString and fmi2SetString.
pub type String2 = Fmi2Lookup<3>;

impl<const B: u8> Lookup for Fmi2Kind<B> {
    const GET: &'static str = Fmi2Lookup::<B>::GET;
    const SET: &'static str = Fmi2Lookup::<B>::SET;
    #[inline(always)]
    fn find<M: Model>(index: &Index<M>, vr: u32) -> Option<&'static Var<M>> {
        Fmi2Lookup::<B>::find(index, vr)
    }
    fn unknown<M: Model>(index: &Index<M>, vr: u32) -> String {
        Fmi2Lookup::<B>::unknown(index, vr)
    }
}

/// The FMI 2.0 kinds: `B` is the base type's index (Real 0, Integer 1, Boolean 2).
pub struct Fmi2Kind<const B: u8>;

pub type Real = Fmi2Kind<0>;
pub type Integer = Fmi2Kind<1>;
pub type Boolean = Fmi2Kind<2>;

const WRONG_INDEX: &str = "a value-reference index holds only variables of its base type";

impl Kind for Real {
    type C = f64;
    fn read<M>(access: &Access<M>, model: &M) -> f64 {
        match access {
            Access::Real { get, .. } => get.call(model),
            _ => unreachable!("{WRONG_INDEX}"),
        }
    }
    fn check<M>(v: &Var<M>, x: f64) -> Result<(), String> {
        check_range(v, x, Self::SET)
    }
    fn write<M>(access: &Access<M>, model: &mut M, x: f64) {
        if let Access::Real { set, .. } = access {
            set.call(model, x)
        }
    }
}

impl Kind for Integer {
    type C = i32;
    fn read<M>(access: &Access<M>, model: &M) -> i32 {
        match access {
            Access::Integer { get, .. } | Access::Enumeration { get, .. } => get.call(model),
            _ => unreachable!("{WRONG_INDEX}"),
        }
    }
    fn check<M>(v: &Var<M>, x: i32) -> Result<(), String> {
        match &v.access {
            Access::Enumeration { .. } => check_item(v, x as i64, Self::SET),
            _ => check_range(v, x as f64, Self::SET),
        }
    }
    fn write<M>(access: &Access<M>, model: &mut M, x: i32) {
        if let Access::Integer { set, .. } | Access::Enumeration { set, .. } = access {
            set.call(model, x)
        }
    }
}

impl Kind for Boolean {
    type C = i32;
    fn read<M>(access: &Access<M>, model: &M) -> i32 {
        match access {
            Access::Boolean { get, .. } => get.call(model) as i32,
            _ => unreachable!("{WRONG_INDEX}"),
        }
    }
    fn check<M>(_: &Var<M>, _: i32) -> Result<(), String> {
        Ok(())
    }
    fn write<M>(access: &Access<M>, model: &mut M, x: i32) {
        if let Access::Boolean { set, .. } = access {
            set.call(model, x != 0)
        }
    }
}
