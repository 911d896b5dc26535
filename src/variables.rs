//! A model's variables, declared once: name, causality, variability, unit, range, description and
//! the accessors that read and write the model's own fields. The model description, the HTML
//! documentation and the value-reference tables are all generated from these declarations.
//!
//! Value references are assigned by position: the n-th Real variable of a model has value
//! reference n (likewise for Integer, Boolean and String, enumerations counting as Integer).
//! Appending a variable therefore never changes an existing reference.

use crate::units::Unit;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

/// The FMI base type of a variable, which is also the family its value reference belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BaseType {
    Real,
    Integer,
    Boolean,
    String,
}

impl BaseType {
    pub fn name(self) -> &'static str {
        match self {
            BaseType::Real => "Real",
            BaseType::Integer => "Integer",
            BaseType::Boolean => "Boolean",
            BaseType::String => "String",
        }
    }
}

/// An enumeration type (FMI `TypeDefinitions/SimpleType/Enumeration`).
#[derive(Debug)]
pub struct EnumType {
    pub name: &'static str,
    pub description: &'static str,
    /// (value, name, description)
    pub items: &'static [(i32, &'static str, &'static str)],
}

impl EnumType {
    pub fn item_name(&self, value: i32) -> Option<&'static str> {
        self.items.iter().find(|i| i.0 == value).map(|i| i.1)
    }
}

pub enum Access<M: 'static> {
    Real {
        get: fn(&M) -> f64,
        set: fn(&mut M, f64),
    },
    Integer {
        get: fn(&M) -> i32,
        set: fn(&mut M, i32),
    },
    Boolean {
        get: fn(&M) -> bool,
        set: fn(&mut M, bool),
    },
    String {
        get: for<'a> fn(&'a M) -> &'a str,
        set: fn(&mut M, &str),
    },
    Enumeration {
        ty: &'static EnumType,
        get: fn(&M) -> i32,
        set: fn(&mut M, i32),
    },
}

pub struct Var<M: 'static> {
    pub name: &'static str,
    pub description: &'static str,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    pub access: Access<M>,
    pub unit: Option<&'static Unit>,
    pub display_unit: Option<&'static str>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// Names of the inputs this output depends on directly (within the same instant).
    pub depends_on: &'static [&'static str],
}

impl<M: 'static> Var<M> {
    const fn new(name: &'static str, access: Access<M>, variability: Variability) -> Self {
        Var {
            name,
            description: "",
            causality: Causality::Local,
            variability,
            initial: None,
            access,
            unit: None,
            display_unit: None,
            min: None,
            max: None,
            depends_on: &[],
        }
    }
    pub const fn real(name: &'static str, get: fn(&M) -> f64, set: fn(&mut M, f64)) -> Self {
        Self::new(name, Access::Real { get, set }, Variability::Continuous)
    }
    pub const fn integer(name: &'static str, get: fn(&M) -> i32, set: fn(&mut M, i32)) -> Self {
        Self::new(name, Access::Integer { get, set }, Variability::Discrete)
    }
    pub const fn boolean(name: &'static str, get: fn(&M) -> bool, set: fn(&mut M, bool)) -> Self {
        Self::new(name, Access::Boolean { get, set }, Variability::Discrete)
    }
    pub const fn string(
        name: &'static str,
        get: for<'a> fn(&'a M) -> &'a str,
        set: fn(&mut M, &str),
    ) -> Self {
        Self::new(name, Access::String { get, set }, Variability::Discrete)
    }
    pub const fn enumeration(
        name: &'static str,
        ty: &'static EnumType,
        get: fn(&M) -> i32,
        set: fn(&mut M, i32),
    ) -> Self {
        Self::new(name, Access::Enumeration { ty, get, set }, Variability::Discrete)
    }

    /// A fixed parameter: set before initialization only; its start value is exact.
    pub const fn parameter(mut self) -> Self {
        self.causality = Causality::Parameter;
        self.variability = Variability::Fixed;
        self.initial = Some(Initial::Exact);
        self
    }
    /// A tunable parameter: may also be changed between communication steps.
    pub const fn tunable(mut self) -> Self {
        self.causality = Causality::Parameter;
        self.variability = Variability::Tunable;
        self.initial = Some(Initial::Exact);
        self
    }
    /// Computed from the parameters during initialization.
    pub const fn calculated_parameter(mut self) -> Self {
        self.causality = Causality::CalculatedParameter;
        self.variability = Variability::Fixed;
        self.initial = Some(Initial::Calculated);
        self
    }
    pub const fn input(mut self) -> Self {
        self.causality = Causality::Input;
        self.initial = None;
        self
    }
    pub const fn output(mut self) -> Self {
        self.causality = Causality::Output;
        self.initial = Some(Initial::Calculated);
        self
    }
    pub const fn discrete(mut self) -> Self {
        self.variability = Variability::Discrete;
        self
    }
    pub const fn unit(mut self, unit: &'static Unit) -> Self {
        self.unit = Some(unit);
        self
    }
    pub const fn display(mut self, unit: &'static Unit, display_unit: &'static str) -> Self {
        self.unit = Some(unit);
        self.display_unit = Some(display_unit);
        self
    }
    pub const fn min(mut self, min: f64) -> Self {
        self.min = Some(min);
        self
    }
    pub const fn max(mut self, max: f64) -> Self {
        self.max = Some(max);
        self
    }
    pub const fn range(self, min: f64, max: f64) -> Self {
        self.min(min).max(max)
    }
    pub const fn describe(mut self, description: &'static str) -> Self {
        self.description = description;
        self
    }
    pub const fn depends_on(mut self, inputs: &'static [&'static str]) -> Self {
        self.depends_on = inputs;
        self
    }

    pub fn base_type(&self) -> BaseType {
        match self.access {
            Access::Real { .. } => BaseType::Real,
            Access::Integer { .. } | Access::Enumeration { .. } => BaseType::Integer,
            Access::Boolean { .. } => BaseType::Boolean,
            Access::String { .. } => BaseType::String,
        }
    }

    /// FMI 2.0 requires a start value for inputs, parameters and variables with initial exact/approx.
    pub fn has_start(&self) -> bool {
        self.causality == Causality::Input
            || self.variability == Variability::Constant
            || matches!(self.initial, Some(Initial::Exact) | Some(Initial::Approx))
    }

    /// The value as the model holds it now, formatted for XML and documentation.
    pub fn format_value(&self, model: &M) -> String {
        match &self.access {
            Access::Real { get, .. } => format_real(get(model)),
            Access::Integer { get, .. } | Access::Enumeration { get, .. } => get(model).to_string(),
            Access::Boolean { get, .. } => get(model).to_string(),
            Access::String { get, .. } => get(model).to_string(),
        }
    }
}

/// Shortest text that reads back as the same f64.
pub fn format_real(v: f64) -> String {
    let s = format!("{v:?}");
    s.strip_suffix(".0").map(str::to_string).unwrap_or(s)
}

/// The type of a String variable's field: cloning it (every step, for the roll-back copy) must
/// not allocate.
pub type Text = std::sync::Arc<str>;

/// Field accessors for a declaration: `real!(Battery, "cell.E0", params.e0)` and friends.
#[macro_export]
macro_rules! real {
    ($t:ty, $name:expr, $($f:tt)+) => {
        $crate::variables::Var::<$t>::real($name, |m: &$t| m.$($f)+, |m: &mut $t, v| m.$($f)+ = v)
    };
}
#[macro_export]
macro_rules! integer {
    ($t:ty, $name:expr, $($f:tt)+) => {
        $crate::variables::Var::<$t>::integer($name, |m: &$t| m.$($f)+, |m: &mut $t, v| m.$($f)+ = v)
    };
}
#[macro_export]
macro_rules! boolean {
    ($t:ty, $name:expr, $($f:tt)+) => {
        $crate::variables::Var::<$t>::boolean($name, |m: &$t| m.$($f)+, |m: &mut $t, v| m.$($f)+ = v)
    };
}
#[macro_export]
macro_rules! string {
    ($t:ty, $name:expr, $($f:tt)+) => {
        $crate::variables::Var::<$t>::string($name, |m: &$t| &m.$($f)+, |m: &mut $t, v| m.$($f)+ = v.into())
    };
}
#[macro_export]
macro_rules! enumeration {
    ($t:ty, $name:expr, $ty:expr, $($f:tt)+) => {
        $crate::variables::Var::<$t>::enumeration($name, $ty, |m: &$t| m.$($f)+,
            |m: &mut $t, v| m.$($f)+ = v)
    };
}
