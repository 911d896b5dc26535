//! A model's variables, declared once: name, causality, variability, unit, range, description and
//! the accessors that read and write the model's own fields. The model description, the HTML
//! documentation and the value-reference tables are all generated from these declarations.
//!
//! Value references are assigned by position: the n-th Real variable of a model has value
//! reference n (likewise for Integer, Boolean and String, enumerations counting as Integer).
//! Appending a variable therefore never changes an existing reference.

use crate::units::Unit;
use std::borrow::Cow;
use std::marker::PhantomData;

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

/// A field of type `T` at a fixed place inside every `M`: what `real!`, `integer!` and `boolean!`
/// declare, read and written without a call. A component's field inside a car is the same kind of
/// place, at the sum of the two offsets (`Var::child`), however deep it is nested: fmi2GetReal
/// of a car's ten outputs cost 45 ns through nested closures, and costs what the battery's do.
pub struct Field<M, T> {
    offset: usize,
    of: PhantomData<fn(&M) -> T>,
}

impl<M, T> Clone for Field<M, T> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<M, T> Copy for Field<M, T> {}

impl<M, T: Copy> Field<M, T> {
    /// # Safety
    /// `offset` must be the offset (`core::mem::offset_of!`) of a field of type `T` in `M`; the
    /// `real!`, `integer!` and `boolean!` macros compute it and check the field's type.
    pub const unsafe fn new(offset: usize) -> Self {
        Field { offset, of: PhantomData }
    }

    #[inline(always)]
    pub fn read(self, m: &M) -> T {
        // SAFETY: by `new`'s contract a T lives at this offset of every M, initialized and
        // aligned since `m` is a reference to a whole M.
        unsafe { *(m as *const M).cast::<u8>().add(self.offset).cast::<T>() }
    }

    #[inline(always)]
    pub fn write(self, m: &mut M, x: T) {
        // SAFETY: as in `read`, through the exclusive reference.
        unsafe { *(m as *mut M).cast::<u8>().add(self.offset).cast::<T>() = x }
    }

    /// The same field seen from a model that holds its component at `part`.
    fn within<P>(self, part: Part<P, M>) -> Option<Field<P, T>> {
        part.offset.map(|o| Field { offset: o + self.offset, of: PhantomData })
    }
}

/// Where a model holds a component `C`: its projections and, when the component is a field of the
/// model itself (not behind a pointer), its offset, through which the component's fields become
/// the model's (`part!`).
pub struct Part<M, C> {
    pub get: fn(&M) -> &C,
    pub get_mut: fn(&mut M) -> &mut C,
    offset: Option<usize>,
}

impl<M, C> Clone for Part<M, C> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<M, C> Copy for Part<M, C> {}

impl<M, C> Part<M, C> {
    /// A component reached through `get` and `get_mut` only: its variables are read through them.
    pub fn new(get: fn(&M) -> &C, get_mut: fn(&mut M) -> &mut C) -> Self {
        Part { get, get_mut, offset: None }
    }

    /// # Safety
    /// `get` and `get_mut` must return the component stored at byte `offset` of the model they
    /// are given (`part!` writes all three from one field path).
    pub const unsafe fn at(offset: usize, get: fn(&M) -> &C, get_mut: fn(&mut M) -> &mut C) -> Self {
        Part { get, get_mut, offset: Some(offset) }
    }
}

/// The length of an array field, from its projection (`part!`: the projection must be an array).
pub fn array_len<M, T, const N: usize>(_: fn(&M) -> &[T; N]) -> usize {
    N
}

/// Reads a field of the model: at a fixed offset (`Field`, the macros' declarations), through a
/// plain function, or through a boxed closure (an enumeration's conversion, or a component's
/// field reached through its container's projection, see `Var::child`).
pub enum Get<M: 'static, T: 'static> {
    Field(Field<M, T>),
    Fn(fn(&M) -> T),
    Boxed(Box<dyn Fn(&M) -> T + Send + Sync>),
}

type Writer<M, T> = dyn Fn(&mut M, T) + Send + Sync;
type StrWriter<M> = dyn Fn(&mut M, &str) + Send + Sync;

/// Writes a field of the model; as `Get`.
pub enum Set<M: 'static, T: 'static> {
    Field(Field<M, T>),
    Fn(fn(&mut M, T)),
    Boxed(Box<Writer<M, T>>),
}

pub enum GetStr<M: 'static> {
    Fn(for<'a> fn(&'a M) -> &'a str),
    Boxed(Box<dyn for<'a> Fn(&'a M) -> &'a str + Send + Sync>),
}

pub enum SetStr<M: 'static> {
    Fn(fn(&mut M, &str)),
    Boxed(Box<StrWriter<M>>),
}

impl<M, T: Copy> Get<M, T> {
    #[inline(always)]
    pub fn call(&self, m: &M) -> T {
        match self {
            Get::Field(f) => f.read(m),
            Get::Fn(f) => f(m),
            Get::Boxed(f) => f(m),
        }
    }

    /// This reader of a component, for the model that holds the component at `part`.
    fn within<P: 'static>(&'static self, part: Part<P, M>) -> Get<P, T> {
        match self {
            Get::Field(f) => match f.within(part) {
                Some(f) => Get::Field(f),
                None => {
                    let (f, get) = (*f, part.get);
                    Get::Boxed(Box::new(move |m| f.read(get(m))))
                }
            },
            _ => {
                let get = part.get;
                Get::Boxed(Box::new(move |m| self.call(get(m))))
            }
        }
    }
}

impl<M, T: Copy> Set<M, T> {
    #[inline(always)]
    pub fn call(&self, m: &mut M, x: T) {
        match self {
            Set::Field(f) => f.write(m, x),
            Set::Fn(f) => f(m, x),
            Set::Boxed(f) => f(m, x),
        }
    }

    /// As `Get::within`.
    fn within<P: 'static>(&'static self, part: Part<P, M>) -> Set<P, T> {
        match self {
            Set::Field(f) => match f.within(part) {
                Some(f) => Set::Field(f),
                None => {
                    let (f, get_mut) = (*f, part.get_mut);
                    Set::Boxed(Box::new(move |m, x| f.write(get_mut(m), x)))
                }
            },
            _ => {
                let get_mut = part.get_mut;
                Set::Boxed(Box::new(move |m, x| self.call(get_mut(m), x)))
            }
        }
    }
}

impl<M> GetStr<M> {
    pub fn call<'a>(&self, m: &'a M) -> &'a str {
        match self {
            GetStr::Fn(f) => f(m),
            GetStr::Boxed(f) => f(m),
        }
    }
}

impl<M> SetStr<M> {
    pub fn call(&self, m: &mut M, x: &str) {
        match self {
            SetStr::Fn(f) => f(m, x),
            SetStr::Boxed(f) => f(m, x),
        }
    }
}

pub enum Access<M: 'static> {
    Real {
        get: Get<M, f64>,
        set: Set<M, f64>,
    },
    Integer {
        get: Get<M, i32>,
        set: Set<M, i32>,
    },
    Boolean {
        get: Get<M, bool>,
        set: Set<M, bool>,
    },
    String {
        get: GetStr<M>,
        set: SetStr<M>,
    },
    /// Read and written as the FMI Integer of the item; the layer only ever sets an item of `ty`.
    Enumeration {
        ty: &'static EnumType,
        get: Get<M, i32>,
        set: Set<M, i32>,
    },
}

/// A Rust enum that is an FMI enumeration: declared with `fmi_enum!`, which writes both.
pub trait FmiEnum: Copy + Send + Sync + 'static {
    const TYPE: &'static EnumType;
    fn to_i32(self) -> i32;
    fn from_i32(value: i32) -> Option<Self>;
}

pub struct Var<M: 'static> {
    /// `Cow` because a component's variable seen through its container gets a prefixed name.
    pub name: Cow<'static, str>,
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
    /// Set on the first variable of a group of a shared table (a car's parameters, its signals,
    /// its books...): the group runs to the next marked variable. An FMU takes whole groups
    /// (`Var::group`), so a variable is named once, in its declaration, and its value reference
    /// follows from where its group stands in the FMU.
    pub begins: Option<&'static str>,
}

impl<M: 'static> Var<M> {
    fn new(name: &'static str, access: Access<M>, variability: Variability) -> Self {
        Var {
            name: Cow::Borrowed(name),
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
            begins: None,
        }
    }
    pub fn real(name: &'static str, get: fn(&M) -> f64, set: fn(&mut M, f64)) -> Self {
        Self::new(name, Access::Real { get: Get::Fn(get), set: Set::Fn(set) }, Variability::Continuous)
    }
    /// A Real that is element `k` of an array in the model (a gear's ratio, say): one accessor
    /// pair for all elements.
    pub fn real_at(
        name: &'static str,
        k: usize,
        get: fn(&M, usize) -> f64,
        set: fn(&mut M, usize, f64),
    ) -> Self {
        let access = Access::Real {
            get: Get::Boxed(Box::new(move |m| get(m, k))),
            set: Set::Boxed(Box::new(move |m, x| set(m, k, x))),
        };
        Self::new(name, access, Variability::Continuous)
    }
    /// A Real, Integer or Boolean field of the model (`real!`, `integer!`, `boolean!`).
    pub fn real_field(name: &'static str, f: Field<M, f64>) -> Self {
        Self::new(name, Access::Real { get: Get::Field(f), set: Set::Field(f) }, Variability::Continuous)
    }
    pub fn integer_field(name: &'static str, f: Field<M, i32>) -> Self {
        Self::new(name, Access::Integer { get: Get::Field(f), set: Set::Field(f) }, Variability::Discrete)
    }
    pub fn boolean_field(name: &'static str, f: Field<M, bool>) -> Self {
        Self::new(name, Access::Boolean { get: Get::Field(f), set: Set::Field(f) }, Variability::Discrete)
    }
    pub fn integer(name: &'static str, get: fn(&M) -> i32, set: fn(&mut M, i32)) -> Self {
        Self::new(name, Access::Integer { get: Get::Fn(get), set: Set::Fn(set) }, Variability::Discrete)
    }
    pub fn boolean(name: &'static str, get: fn(&M) -> bool, set: fn(&mut M, bool)) -> Self {
        Self::new(name, Access::Boolean { get: Get::Fn(get), set: Set::Fn(set) }, Variability::Discrete)
    }
    pub fn string(name: &'static str, get: for<'a> fn(&'a M) -> &'a str, set: fn(&mut M, &str)) -> Self {
        Self::new(name, Access::String { get: GetStr::Fn(get), set: SetStr::Fn(set) }, Variability::Discrete)
    }
    /// An enumeration held in the model as its Rust enum `E`.
    pub fn enumeration<E: FmiEnum>(name: &'static str, get: fn(&M) -> E, set: fn(&mut M, E)) -> Self {
        let set = move |m: &mut M, v: i32| {
            if let Some(e) = E::from_i32(v) {
                set(m, e)
            }
        };
        let access = Access::Enumeration {
            ty: E::TYPE,
            get: Get::Boxed(Box::new(move |m| get(m).to_i32())),
            set: Set::Boxed(Box::new(set)),
        };
        Self::new(name, access, Variability::Discrete)
    }

    /// An Integer twin of an enumeration parameter: the same field, read and written as the
    /// item's number, for importers that set no Enumeration variable (libcosim, Ecos) and for
    /// system files they can load. Its range is the items' (which must be contiguous, so that
    /// the range check refuses every number that is no item); setting either sets both.
    pub fn enumeration_number<E: FmiEnum>(name: &'static str, get: fn(&M) -> E, set: fn(&mut M, E)) -> Self {
        let numbers: Vec<i32> = E::TYPE.items.iter().map(|i| i.0).collect();
        let (lo, hi) = (*numbers.iter().min().unwrap_or(&0), *numbers.iter().max().unwrap_or(&0));
        assert!(
            (lo..=hi).all(|n| numbers.contains(&n)),
            "{name}: the items of {} are not contiguous, so a range cannot stand for them",
            E::TYPE.name
        );
        let access = Access::Integer {
            get: Get::Boxed(Box::new(move |m| get(m).to_i32())),
            set: Set::Boxed(Box::new(move |m: &mut M, v: i32| {
                if let Some(e) = E::from_i32(v) {
                    set(m, e)
                }
            })),
        };
        let mut v = Self::new(name, access, Variability::Discrete);
        v.min = Some(lo as f64);
        v.max = Some(hi as f64);
        v
    }

    /// The variable `name` of a component `C` that the model holds at `part`, declared in the model as `prefix.name` with the component's own unit, range and
    /// description, so that a car and its component FMUs name a quantity alike. The component's
    /// direct dependencies are dropped: its inputs are driven inside the model.
    ///
    /// Panics if `C` declares no variable `name`: declaration tables are built once, and
    /// `check_declarations` runs over every model in the tests.
    pub fn child<C: 'static>(prefix: &str, part: Part<M, C>, of: &'static [Var<C>], name: &str) -> Self {
        let c = of
            .iter()
            .find(|v| v.name == name)
            .unwrap_or_else(|| panic!("the component has no variable '{name}' for '{prefix}.{name}'"));
        Self::child_of(prefix, part, c)
    }

    /// The container's view of the component's variable `c`.
    fn child_of<C: 'static>(prefix: &str, part: Part<M, C>, c: &'static Var<C>) -> Self {
        let name = &*c.name;
        let (get_part, set_part) = (part.get, part.get_mut);
        let access = match &c.access {
            Access::Real { get, set } => Access::Real { get: get.within(part), set: set.within(part) },
            Access::Integer { get, set } => Access::Integer { get: get.within(part), set: set.within(part) },
            Access::Boolean { get, set } => Access::Boolean { get: get.within(part), set: set.within(part) },
            Access::String { get, set } => Access::String {
                get: GetStr::Boxed(Box::new(move |m| get.call(get_part(m)))),
                set: SetStr::Boxed(Box::new(move |m, x| set.call(set_part(m), x))),
            },
            Access::Enumeration { ty, get, set } => {
                Access::Enumeration { ty, get: get.within(part), set: set.within(part) }
            }
        };
        Var {
            name: Cow::Owned(if prefix.is_empty() { name.to_string() } else { format!("{prefix}.{name}") }),
            description: c.description,
            causality: c.causality,
            variability: c.variability,
            initial: c.initial,
            access,
            unit: c.unit,
            display_unit: c.display_unit,
            min: c.min,
            max: c.max,
            // The dependencies name the component's inputs: the same variables only when the
            // name is kept (a component's inputs are not the car's).
            depends_on: if prefix.is_empty() { c.depends_on } else { &[] },
            begins: None,
        }
    }

    /// `child` for every variable of the group `group` of a component's table, in declaration
    /// order (see `begins`).
    pub fn group<C: 'static>(
        prefix: &str,
        part: Part<M, C>,
        of: &'static [Var<C>],
        group: &str,
    ) -> Vec<Self> {
        let start = of
            .iter()
            .position(|v| v.begins == Some(group))
            .unwrap_or_else(|| panic!("no group '{group}' in the table for '{prefix}'"));
        let end = of[start + 1..].iter().position(|v| v.begins.is_some()).map_or(of.len(), |k| start + 1 + k);
        of[start..end].iter().map(|c| Self::child_of(prefix, part, c)).collect()
    }

    /// `child` for every variable of a component's table, in declaration order.
    pub fn all<C: 'static>(prefix: &str, part: Part<M, C>, of: &'static [Var<C>]) -> Vec<Self> {
        of.iter().map(|c| Self::child_of(prefix, part, c)).collect()
    }

    /// Marks this variable as the first of the group `group` of its table.
    pub fn begins(mut self, group: &'static str) -> Self {
        self.begins = Some(group);
        self
    }

    /// `child` for several names of one component, in the order given.
    pub fn children<C: 'static>(
        prefix: &str,
        part: Part<M, C>,
        of: &'static [Var<C>],
        names: &[&str],
    ) -> Vec<Self> {
        names.iter().map(|n| Self::child(prefix, part, of, n)).collect()
    }

    /// A fixed parameter: set before initialization only; its start value is exact.
    pub fn parameter(mut self) -> Self {
        self.causality = Causality::Parameter;
        self.variability = Variability::Fixed;
        self.initial = Some(Initial::Exact);
        self
    }
    /// A tunable parameter: may also be changed between communication steps.
    pub fn tunable(mut self) -> Self {
        self.causality = Causality::Parameter;
        self.variability = Variability::Tunable;
        self.initial = Some(Initial::Exact);
        self
    }
    /// Computed from the parameters during initialization.
    pub fn calculated_parameter(mut self) -> Self {
        self.causality = Causality::CalculatedParameter;
        self.variability = Variability::Fixed;
        self.initial = Some(Initial::Calculated);
        self
    }
    pub fn input(mut self) -> Self {
        self.causality = Causality::Input;
        self.initial = None;
        self
    }
    pub fn output(mut self) -> Self {
        self.causality = Causality::Output;
        self.initial = Some(Initial::Calculated);
        self
    }
    pub fn discrete(mut self) -> Self {
        self.variability = Variability::Discrete;
        self
    }
    pub fn unit(mut self, unit: &'static Unit) -> Self {
        self.unit = Some(unit);
        self
    }
    pub fn display(mut self, unit: &'static Unit, display_unit: &'static str) -> Self {
        self.unit = Some(unit);
        self.display_unit = Some(display_unit);
        self
    }
    pub fn min(mut self, min: f64) -> Self {
        self.min = Some(min);
        self
    }
    pub fn max(mut self, max: f64) -> Self {
        self.max = Some(max);
        self
    }
    pub fn range(self, min: f64, max: f64) -> Self {
        self.min(min).max(max)
    }
    pub fn describe(mut self, description: &'static str) -> Self {
        self.description = description;
        self
    }
    pub fn depends_on(mut self, inputs: &'static [&'static str]) -> Self {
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
            Access::Real { get, .. } => format_real(get.call(model)),
            Access::Integer { get, .. } | Access::Enumeration { get, .. } => get.call(model).to_string(),
            Access::Boolean { get, .. } => get.call(model).to_string(),
            Access::String { get, .. } => get.call(model).to_string(),
        }
    }
}

/// Shortest text that reads back as the same f64.
pub fn format_real(v: f64) -> String {
    let s = format!("{v:?}");
    s.strip_suffix(".0").map(str::to_string).unwrap_or(s)
}

/// The type of a String variable's field: cloning it (every step, for the roll-back copy) must
/// not allocate, and for a name of up to 23 bytes it copies bytes (no atomic reference count, a
/// third of a Battery step's layer cost when it was an Arc<str>).
pub type Text = smol_str::SmolStr;

/// Field accessors for a declaration: `real!(Battery, "cell.E0", params.e0)` and friends.
#[macro_export]
macro_rules! real {
    ($t:ty, $name:expr, $($f:tt)+) => {
        $crate::variables::Var::<$t>::real_field($name, $crate::field!($t, f64, $($f)+))
    };
}
#[macro_export]
macro_rules! integer {
    ($t:ty, $name:expr, $($f:tt)+) => {
        $crate::variables::Var::<$t>::integer_field($name, $crate::field!($t, i32, $($f)+))
    };
}
#[macro_export]
macro_rules! boolean {
    ($t:ty, $name:expr, $($f:tt)+) => {
        $crate::variables::Var::<$t>::boolean_field($name, $crate::field!($t, bool, $($f)+))
    };
}
/// The `Field` of type `$ty` at the field path `$f` of `$t`.
#[macro_export]
macro_rules! field {
    ($t:ty, $ty:ty, $($f:tt)+) => {{
        // the path names a field of type $ty (not a conversion of one): checked here
        let _: fn(&$t) -> &$ty = |m: &$t| &m.$($f)+;
        // SAFETY: the offset of that very field, of the type just checked
        unsafe { $crate::variables::Field::<$t, $ty>::new(::core::mem::offset_of!($t, $($f)+)) }
    }};
}
/// The `Part` of `$t` at the field path `$f` (a component held inline, not behind a pointer).
#[macro_export]
macro_rules! part {
    // element k of an array field `$arr` of `$e`, or a field path inside that element
    ($t:ty, $arr:ident [$k:literal] : $e:ty $(=> $($f:tt)+)?) => {{
        // an array held inline (not a Vec), with an element k (an index past the end does not
        // compile: rustc's unconditional_panic), of elements of type $e
        assert!($k < $crate::variables::array_len(|m: &$t| &m.$arr), "part!: no element {}", $k);
        let _: fn(&$t) -> &$e = |m: &$t| &m.$arr[$k];
        // SAFETY: the elements of [$e; N] lie size_of::<$e>() apart from the array's offset,
        // and the projections name the same element and path
        unsafe {
            $crate::variables::Part::<$t, _>::at(
                ::core::mem::offset_of!($t, $arr)
                    + $k * ::core::mem::size_of::<$e>()
                    $(+ ::core::mem::offset_of!($e, $($f)+))?,
                |m: &$t| &m.$arr[$k] $(.$($f)+)?,
                |m: &mut $t| &mut m.$arr[$k] $(.$($f)+)?,
            )
        }
    }};
    ($t:ty, $($f:tt)+) => {
        // SAFETY: the projections and the offset are of the same field path
        unsafe {
            $crate::variables::Part::<$t, _>::at(
                ::core::mem::offset_of!($t, $($f)+),
                |m: &$t| &m.$($f)+,
                |m: &mut $t| &mut m.$($f)+,
            )
        }
    };
}
#[macro_export]
macro_rules! string {
    ($t:ty, $name:expr, $($f:tt)+) => {
        $crate::variables::Var::<$t>::string($name, |m: &$t| &m.$($f)+, |m: &mut $t, v| m.$($f)+ = v.into())
    };
}
/// An enumeration field: its type, declared with `fmi_enum!`, gives the FMI enumeration type.
#[macro_export]
macro_rules! enumeration {
    ($t:ty, $name:expr, $($f:tt)+) => {
        $crate::variables::Var::<$t>::enumeration($name, |m: &$t| m.$($f)+, |m: &mut $t, v| m.$($f)+ = v)
    };
}

/// The Integer twin of an enumeration field (`Var::enumeration_number`).
#[macro_export]
macro_rules! enumeration_number {
    ($t:ty, $name:expr, $($f:tt)+) => {
        $crate::variables::Var::<$t>::enumeration_number($name, |m: &$t| m.$($f)+, |m: &mut $t, v| m.$($f)+ = v)
    };
}

/// Declares a `#[repr(i32)]` Rust enum and its FMI enumeration type together, so that the model
/// matches on names and the modelDescription.xml lists the same items with the same numbers:
///
/// ```ignore
/// fmi_enum! {
///     /// Where the reference speed comes from.
///     pub enum SpeedSource: SPEED_SOURCE = "SpeedSource", "Where the reference speed comes from" {
///         Cycle = 1, "cycle", "a standard cycle";
///         Input = 3, "input", "the speedReference input";
///     }
/// }
/// ```
///
/// The enum serializes as its i32, so an FMU state holds the same bytes as an integer would.
///
/// `fmi_enum! { impl path::Enum: TYPE = "Name", "description" { Variant = 0, "item", "..."; } }`
/// gives an enum defined elsewhere (a component's state in `physics`, which knows no FMI) its
/// FMI enumeration type, so that a car declares that state as it is, with no mirrored enum; the
/// enum keeps its own serialization.
#[macro_export]
macro_rules! fmi_enum {
    (
        impl $name:path : $ty:ident = $fmi_name:literal, $description:literal {
            $($variant:ident = $value:literal, $item:literal, $item_description:literal;)+
        }
    ) => {
        pub static $ty: $crate::variables::EnumType = $crate::variables::EnumType {
            name: $fmi_name,
            description: $description,
            items: &[$(($value, $item, $item_description),)+],
        };

        impl $crate::variables::FmiEnum for $name {
            const TYPE: &'static $crate::variables::EnumType = &$ty;
            fn to_i32(self) -> i32 {
                use $name as E;
                match self {
                    $(E::$variant => $value,)+
                }
            }
            fn from_i32(value: i32) -> Option<Self> {
                use $name as E;
                match value {
                    $($value => Some(E::$variant),)+
                    _ => None,
                }
            }
        }
    };
    (
        $(#[$meta:meta])*
        $vis:vis enum $name:ident : $ty:ident = $fmi_name:literal, $description:literal {
            $($(#[$vmeta:meta])* $variant:ident = $value:literal, $item:literal, $item_description:literal;)+
        }
    ) => {
        $(#[$meta])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        #[repr(i32)]
        $vis enum $name {
            $($(#[$vmeta])* $variant = $value,)+
        }

        $crate::fmi_enum! {
            impl $name: $ty = $fmi_name, $description {
                $($variant = $value, $item, $item_description;)+
            }
        }

        #[allow(dead_code)]
        impl $name {
            /// The item's name in the model description.
            pub fn item(self) -> &'static str {
                match self {
                    $($name::$variant => $item,)+
                }
            }
        }

        impl $crate::__serde::Serialize for $name {
            fn serialize<S: $crate::__serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
                s.serialize_i32(*self as i32)
            }
        }

        impl<'de> $crate::__serde::Deserialize<'de> for $name {
            fn deserialize<D: $crate::__serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
                let v = <i32 as $crate::__serde::Deserialize>::deserialize(d)?;
                <$name as $crate::variables::FmiEnum>::from_i32(v).ok_or_else(|| {
                    <D::Error as $crate::__serde::de::Error>::custom(format!(
                        "{v} is not an item of enumeration {}",
                        $fmi_name
                    ))
                })
            }
        }
    };
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Default)]
    struct Inner {
        _pad: u8,
        x: f64,
        n: i32,
        on: bool,
        label: String,
    }

    #[derive(Default)]
    struct Middle {
        _pad: [u16; 3],
        inner: Inner,
        slots: [Inner; 3],
        boxed: Box<Inner>,
    }

    #[derive(Default)]
    struct Outer {
        _pad: u32,
        middle: Middle,
    }

    fn inner_vars() -> &'static [Var<Inner>] {
        Box::leak(Box::new(vec![
            crate::real!(Inner, "x", x),
            crate::integer!(Inner, "n", n),
            crate::boolean!(Inner, "on", on),
            crate::string!(Inner, "label", label),
        ]))
    }

    fn real(v: &Var<Outer>) -> (&Get<Outer, f64>, &Set<Outer, f64>) {
        match &v.access {
            Access::Real { get, set } => (get, set),
            _ => panic!("not a Real"),
        }
    }

    /// Fields reached through two levels of components, an array element and a pointer: each
    /// read and write lands on its own field, and the inline ones compose to one offset.
    #[test]
    fn nested_fields_are_read_and_written_in_place() {
        let of_inner = inner_vars();
        let middle: &'static [Var<Middle>] = Box::leak(Box::new(
            [
                Var::children("inner", crate::part!(Middle, inner), of_inner, &["x", "n", "on", "label"]),
                Var::children("slot2", crate::part!(Middle, slots[2]: Inner), of_inner, &["x"]),
                Var::children(
                    "boxed",
                    Part::new(|m: &Middle| &*m.boxed, |m| &mut *m.boxed),
                    of_inner,
                    &["x"],
                ),
            ]
            .into_iter()
            .flatten()
            .collect::<Vec<_>>(),
        ));
        let outer =
            Var::children("m", crate::part!(Outer, middle), middle, &["inner.x", "slot2.x", "boxed.x"]);
        assert_eq!(
            outer.iter().map(|v| &*v.name).collect::<Vec<_>>(),
            ["m.inner.x", "m.slot2.x", "m.boxed.x"]
        );
        let mut o = Outer::default();
        for (k, v) in outer.iter().enumerate() {
            let (get, set) = real(v);
            set.call(&mut o, 1.5 + k as f64);
            assert_eq!(get.call(&o), 1.5 + k as f64, "{}", v.name);
        }
        assert_eq!((o.middle.inner.x, o.middle.slots[2].x, o.middle.boxed.x), (1.5, 2.5, 3.5));
        assert_eq!((o.middle.slots[0].x, o.middle.slots[1].x), (0.0, 0.0), "only element 2");
        // inline all the way: one offset; behind the Box: a projection
        assert!(matches!(real(&outer[0]).0, Get::Field(_)) && matches!(real(&outer[1]).1, Set::Field(_)));
        assert!(matches!(real(&outer[2]).0, Get::Boxed(_)));
        // the other base types of a component
        let mut m = Middle::default();
        for v in &middle[1..4] {
            match &v.access {
                Access::Integer { get, set } => {
                    set.call(&mut m, -7);
                    assert_eq!(get.call(&m), -7)
                }
                Access::Boolean { get, set } => {
                    set.call(&mut m, true);
                    assert!(get.call(&m))
                }
                Access::String { get, set } => {
                    set.call(&mut m, "ok");
                    assert_eq!(get.call(&m), "ok")
                }
                _ => panic!("{}", v.name),
            }
        }
        assert_eq!((m.inner.n, m.inner.on, &*m.inner.label), (-7, true, "ok"));
    }
}
