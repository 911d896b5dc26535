//! The C types of `fmi3PlatformTypes.h` and `fmi3FunctionTypes.h` this layer's signatures use,
//! spelled as the standard's headers spell them.
#![allow(non_camel_case_types)]

use std::os::raw::{c_char, c_void};

pub type fmi3Instance = *mut c_void;
pub type fmi3InstanceEnvironment = *mut c_void;
pub type fmi3FMUState = *mut c_void;
pub type fmi3ValueReference = u32;
pub type fmi3Float32 = f32;
pub type fmi3Float64 = f64;
pub type fmi3Int8 = i8;
pub type fmi3UInt8 = u8;
pub type fmi3Int16 = i16;
pub type fmi3UInt16 = u16;
pub type fmi3Int32 = i32;
pub type fmi3UInt32 = u32;
pub type fmi3Int64 = i64;
pub type fmi3UInt64 = u64;
/// C's `bool`: one byte, received as a byte so that a value other than 0 or 1 cannot be
/// undefined behaviour (any non-zero byte reads as true).
pub type fmi3Boolean = u8;
pub type fmi3Char = c_char;
pub type fmi3String = *const fmi3Char;
pub type fmi3Byte = u8;
pub type fmi3Binary = *const fmi3Byte;
pub type fmi3Clock = u8;

/// `fmi3Status` has FMI 2.0's values without fmi2Pending, which this layer never returns.
pub use crate::fmi2::types::Status;

/// `fmi3DependencyKind` and `fmi3IntervalQualifier`, received and written as C ints.
pub type fmi3DependencyKind = std::os::raw::c_int;
pub type fmi3IntervalQualifier = std::os::raw::c_int;

pub use crate::fmi2::logger::Fmi3LogMessage as fmi3LogMessageCallback;
pub type fmi3IntermediateUpdateCallback = Option<
    unsafe extern "C" fn(
        fmi3InstanceEnvironment,
        fmi3Float64,
        fmi3Boolean,
        fmi3Boolean,
        fmi3Boolean,
        fmi3Boolean,
        *mut fmi3Boolean,
        *mut fmi3Float64,
    ),
>;
pub type fmi3ClockUpdateCallback = Option<unsafe extern "C" fn(fmi3InstanceEnvironment)>;
pub type fmi3LockPreemptionCallback = Option<unsafe extern "C" fn()>;
pub type fmi3UnlockPreemptionCallback = Option<unsafe extern "C" fn()>;
