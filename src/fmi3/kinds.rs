//! The FMI 3.0 get and set functions as `Kind`s of the shared instance: how each finds its
//! variables (one value reference per variable, 1 for the first declaration, 0 for `time`), reads,
//! checks and writes them. Every variable of ours is a Float64, an Int32, an Enumeration (read and
//! written as Int64, as FMI 3.0 stores them), a Boolean or a String; the other types' functions
//! exist and refuse every reference with the variable's true type named.

use crate::fmi2::instance::{check_item, check_range, Index, Kind, Lookup};
use crate::model::Model;
use crate::variables::{Access, Var};
use std::marker::PhantomData;

/// The type an FMI 3.0 importer reads a declaration as, with its article.
pub fn type_of<M>(v: &Var<M>) -> &'static str {
    match v.access {
        Access::Real { .. } => "a Float64",
        Access::Integer { .. } => "an Int32",
        Access::Enumeration { .. } => "an Enumeration (read and written as Int64)",
        Access::Boolean { .. } => "a Boolean",
        Access::String { .. } => "a String",
    }
}

/// Why `vr` is not a variable of the type `wanted`.
fn unknown<M: Model>(index: &Index<M>, vr: u32, wanted: &str) -> String {
    if vr == 0 {
        return format!("value reference 0 is 'time', the independent variable (a Float64 that can only be read), not {wanted}");
    }
    match index.at(vr) {
        Some(v) => format!("value reference {vr} is '{}', {}, not {wanted}", v.name, type_of(v)),
        None => format!(
            "value reference {vr} is not a variable of {} (its references run from 0 to {})",
            M::INFO.name,
            M::variables().len()
        ),
    }
}

macro_rules! lookup {
    ($kind:ty, $get:literal, $set:literal, $wanted:literal, $pattern:pat) => {
        impl Lookup for $kind {
            const GET: &'static str = $get;
            const SET: &'static str = $set;
            #[inline(always)]
            fn find<M: Model>(index: &Index<M>, vr: u32) -> Option<&'static Var<M>> {
                index.at(vr).filter(|v| matches!(v.access, $pattern))
            }
            fn unknown<M: Model>(index: &Index<M>, vr: u32) -> String {
                unknown(index, vr, $wanted)
            }
        }
    };
}

pub struct Float64;
pub struct Int32;
pub struct Int64;
pub struct Boolean;
pub struct Str;

lookup!(Float64, "fmi3GetFloat64", "fmi3SetFloat64", "a Float64", Access::Real { .. });
lookup!(Int32, "fmi3GetInt32", "fmi3SetInt32", "an Int32", Access::Integer { .. });
lookup!(Int64, "fmi3GetInt64", "fmi3SetInt64", "an Int64", Access::Enumeration { .. });
lookup!(Boolean, "fmi3GetBoolean", "fmi3SetBoolean", "a Boolean", Access::Boolean { .. });
lookup!(Str, "fmi3GetString", "fmi3SetString", "a String", Access::String { .. });

const WRONG: &str = "a lookup finds only variables of its own type";

impl Kind for Float64 {
    type C = f64;
    fn read<M>(access: &Access<M>, model: &M) -> f64 {
        match access {
            Access::Real { get, .. } => get.call(model),
            _ => unreachable!("{WRONG}"),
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
    #[inline(always)]
    fn independent(vr: u32, time: f64) -> Option<f64> {
        (vr == 0).then_some(time)
    }
}

impl Kind for Int32 {
    type C = i32;
    fn read<M>(access: &Access<M>, model: &M) -> i32 {
        match access {
            Access::Integer { get, .. } => get.call(model),
            _ => unreachable!("{WRONG}"),
        }
    }
    fn check<M>(v: &Var<M>, x: i32) -> Result<(), String> {
        check_range(v, x as f64, Self::SET)
    }
    fn write<M>(access: &Access<M>, model: &mut M, x: i32) {
        if let Access::Integer { set, .. } = access {
            set.call(model, x)
        }
    }
}

impl Kind for Int64 {
    type C = i64;
    fn read<M>(access: &Access<M>, model: &M) -> i64 {
        match access {
            Access::Enumeration { get, .. } => get.call(model) as i64,
            _ => unreachable!("{WRONG}"),
        }
    }
    fn check<M>(v: &Var<M>, x: i64) -> Result<(), String> {
        check_item(v, x, Self::SET)
    }
    fn write<M>(access: &Access<M>, model: &mut M, x: i64) {
        // `check` has made sure x is one of the items, all of which fit an i32.
        if let Access::Enumeration { set, .. } = access {
            set.call(model, x as i32)
        }
    }
}

impl Kind for Boolean {
    type C = u8;
    fn read<M>(access: &Access<M>, model: &M) -> u8 {
        match access {
            Access::Boolean { get, .. } => get.call(model) as u8,
            _ => unreachable!("{WRONG}"),
        }
    }
    fn check<M>(_: &Var<M>, _: u8) -> Result<(), String> {
        Ok(())
    }
    fn write<M>(access: &Access<M>, model: &mut M, x: u8) {
        if let Access::Boolean { set, .. } = access {
            set.call(model, x != 0)
        }
    }
}

/// A type none of our variables has: its functions find nothing and say what each reference is.
/// `N` indexes `ABSENT`.
pub struct Absent<C, const N: usize>(PhantomData<C>);

const ABSENT: [(&str, &str, &str); 9] = [
    ("fmi3GetFloat32", "fmi3SetFloat32", "a Float32"),
    ("fmi3GetInt8", "fmi3SetInt8", "an Int8"),
    ("fmi3GetUInt8", "fmi3SetUInt8", "a UInt8"),
    ("fmi3GetInt16", "fmi3SetInt16", "an Int16"),
    ("fmi3GetUInt16", "fmi3SetUInt16", "a UInt16"),
    ("fmi3GetUInt32", "fmi3SetUInt32", "a UInt32"),
    ("fmi3GetUInt64", "fmi3SetUInt64", "a UInt64"),
    ("fmi3GetBinary", "fmi3SetBinary", "a Binary"),
    ("fmi3GetClock", "fmi3SetClock", "a Clock"),
];

pub type Float32 = Absent<f32, 0>;
pub type Int8 = Absent<i8, 1>;
pub type UInt8 = Absent<u8, 2>;
pub type Int16 = Absent<i16, 3>;
pub type UInt16 = Absent<u16, 4>;
pub type UInt32 = Absent<u32, 5>;
pub type UInt64 = Absent<u64, 6>;
pub type Binary = Absent<*const u8, 7>;
pub type Clock = Absent<u8, 8>;

impl<C, const N: usize> Lookup for Absent<C, N> {
    const GET: &'static str = ABSENT[N].0;
    const SET: &'static str = ABSENT[N].1;
    fn find<M: Model>(_: &Index<M>, _: u32) -> Option<&'static Var<M>> {
        None
    }
    fn unknown<M: Model>(index: &Index<M>, vr: u32) -> String {
        unknown(index, vr, ABSENT[N].2)
    }
}

impl<C: Copy, const N: usize> Kind for Absent<C, N> {
    type C = C;
    fn read<M>(_: &Access<M>, _: &M) -> C {
        unreachable!("{WRONG}")
    }
    fn check<M>(_: &Var<M>, _: C) -> Result<(), String> {
        Ok(())
    }
    fn write<M>(_: &Access<M>, _: &mut M, _: C) {}
}
