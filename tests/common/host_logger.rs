//! The host's logger callback, as a test needs it: `forward_logger` in tests/c, compiled once per
//! test process with the system's C compiler and loaded with dlopen, forwards each message to a
//! Rust sink. (A variadic function cannot be written in stable Rust; reading the sixth argument
//! as if it were a fixed one only works where the calling convention happens to agree.)
#![allow(dead_code)]

use std::ffi::{c_void, CString};
use std::os::raw::{c_char, c_int};
use std::path::PathBuf;
use std::sync::OnceLock;

/// What the C logger calls: (environment, status, category, format, message).
pub type SinkFn = unsafe extern "C" fn(*mut c_void, c_int, *const c_char, *const c_char, *const c_char);

/// The environment pointer handed to the FMU: the C logger reads it as this struct.
#[repr(C)]
pub struct Forward {
    pub sink: SinkFn,
    pub env: *mut c_void,
}

/// The address of the compiled `forward_logger`, to be transmuted into the callback type.
pub fn forward_logger() -> *mut c_void {
    static ADDRESS: OnceLock<usize> = OnceLock::new();
    *ADDRESS.get_or_init(|| {
        let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
        let out = option_env!("CARGO_TARGET_TMPDIR")
            .map_or_else(std::env::temp_dir, PathBuf::from)
            .join(format!("forward_logger-{}.so", std::process::id()));
        let cc = std::env::var("CC").unwrap_or_else(|_| "cc".into());
        let ok = std::process::Command::new(&cc)
            .args(["-shared", "-fPIC", "-O2", "-Wall", "-Werror", "-o"])
            .arg(&out)
            .arg(root.join("tests/c/forward_logger.c"))
            .status()
            .unwrap_or_else(|e| panic!("running the C compiler '{cc}': {e}"))
            .success();
        assert!(ok, "compiling tests/c/forward_logger.c failed");
        let path = CString::new(out.to_str().unwrap()).unwrap();
        // SAFETY: a library just built from our own source; its constructor-free code runs nothing on load.
        let lib = unsafe { libc::dlopen(path.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL) };
        assert!(!lib.is_null(), "dlopen {}", out.display());
        let name = CString::new("forward_logger").unwrap();
        // SAFETY: `lib` is a live handle (never closed: the function must outlive every instance).
        let f = unsafe { libc::dlsym(lib, name.as_ptr()) };
        assert!(!f.is_null(), "forward_logger not found");
        std::fs::remove_file(&out).ok();
        f as usize
    }) as *mut c_void
}
