//! The instance's logger: the host's callback (FMI 2.0's or FMI 3.0's), the categories the host
//! switched on, and a message formatter that is safe against `%` in messages (FMI 2.0's callback
//! is variadic) and against `#` (FMI 3.0 reads `#vr#` as a variable reference).

use super::types::{fmi2CallbackLogger, fmi2ComponentEnvironment, Status};
use std::ffi::CString;
use std::os::raw::{c_char, c_int, c_void};

/// FMI 3.0's `fmi3LogMessageCallback`: no instance name, no format.
pub type Fmi3LogMessage = Option<unsafe extern "C" fn(*mut c_void, c_int, *const c_char, *const c_char)>;

/// Where the messages go: the callback of the standard the instance was made through.
#[derive(Clone, Copy)]
pub enum Callback {
    Fmi2(fmi2CallbackLogger),
    Fmi3(Fmi3LogMessage),
}

pub struct Logger {
    callback: Callback,
    environment: fmi2ComponentEnvironment,
    instance_name: CString,
    categories: Vec<CString>,
    names: Vec<String>,
    /// Bit i set: category i is switched on.
    enabled: u64,
    logging_on: bool,
    /// Cached: is per-call logging on? Checked on every call, so it must cost nothing.
    calls: bool,
}

const FORMAT: &[u8] = b"%s\0";

fn c_string(s: &str) -> CString {
    // An interior NUL would cut the message short; show it instead.
    CString::new(s.replace('\0', "\\0")).unwrap_or_default()
}

impl Logger {
    pub fn new(
        callback: Callback,
        environment: fmi2ComponentEnvironment,
        instance_name: &str,
        categories: &[&str],
        logging_on: bool,
    ) -> Self {
        let mut l = Logger {
            callback,
            environment,
            instance_name: c_string(instance_name),
            categories: categories.iter().map(|c| c_string(c)).collect(),
            names: categories.iter().map(|c| c.to_string()).collect(),
            enabled: 0,
            logging_on: false,
            calls: false,
        };
        l.initial(logging_on);
        l
    }

    /// The categories `loggingOn` at instantiation (and fmi2Reset / fmi3Reset) switches on:
    /// FMI 2.0's every category; FMI 3.0's "vendor defined set", here the statuses' categories
    /// (warnings, discards, errors, fatal errors), which explain a return status without the
    /// per-call trace.
    pub fn initial(&mut self, logging_on: bool) {
        match self.callback {
            Callback::Fmi2(_) => self.set_all(logging_on),
            Callback::Fmi3(_) => {
                self.set_all(false);
                if logging_on {
                    let statuses =
                        ["logStatusWarning", "logStatusDiscard", "logStatusError", "logStatusFatal"];
                    let names: Vec<String> =
                        statuses.iter().filter(|c| self.index(c).is_some()).map(|c| c.to_string()).collect();
                    // Every name is one of ours (filtered above), so this cannot fail.
                    let _ = self.set_categories(true, &names);
                }
            }
        }
    }

    pub fn set_all(&mut self, on: bool) {
        self.logging_on = on;
        self.enabled = if on { u64::MAX } else { 0 };
        self.calls = self.index("logCalls").is_some_and(|i| self.is_on(i));
    }

    pub fn calls_on(&self) -> bool {
        self.calls
    }

    /// fmi2SetDebugLogging with a list of categories: every name is checked before anything changes.
    pub fn set_categories(&mut self, on: bool, names: &[String]) -> Result<(), String> {
        let mut bits = 0u64;
        for n in names {
            match self.index(n) {
                // logAll stands for every category, so that one named later can still be switched.
                Some(_) if n == "logAll" => bits = u64::MAX,
                Some(i) => bits |= 1 << i,
                None => return Err(format!("unknown log category '{n}'")),
            }
        }
        if on {
            self.enabled |= bits;
        } else {
            self.enabled &= !bits;
        }
        self.logging_on = self.enabled != 0;
        self.calls = self.index("logCalls").is_some_and(|i| self.is_on(i));
        Ok(())
    }

    fn index(&self, category: &str) -> Option<usize> {
        self.names.iter().position(|c| c == category)
    }

    fn is_on(&self, category: usize) -> bool {
        self.logging_on && self.enabled & (1 << category) != 0
    }

    /// FMI 2.0: error and fatal messages always reach the host, as they explain a failing return
    /// status; everything else only when its category is switched on. FMI 3.0 says the FMU logs
    /// "respecting the current logging settings", and with `loggingOn` false "the logMessage
    /// callback function is not called": there every message follows its category.
    pub fn log(&self, status: Status, category: &str, message: &str) {
        let Some(i) = self.index(category) else {
            return;
        };
        let always = matches!(self.callback, Callback::Fmi2(_)) && status >= Status::Error;
        if !always && !self.is_on(i) {
            return;
        }
        match self.callback {
            Callback::Fmi2(Some(cb)) => {
                let msg = c_string(message);
                // SAFETY: every pointer is a live NUL-terminated string; the format "%s" consumes
                // exactly the one variadic argument we pass.
                unsafe {
                    cb(
                        self.environment,
                        self.instance_name.as_ptr(),
                        status as c_int,
                        self.categories[i].as_ptr(),
                        FORMAT.as_ptr().cast(),
                        msg.as_ptr(),
                    )
                }
            }
            Callback::Fmi3(Some(cb)) => {
                // The host knows the instance by its environment pointer; '#' is escaped as '##'.
                let msg = c_string(&message.replace('#', "##"));
                // SAFETY: both pointers are live NUL-terminated strings for the call's duration.
                unsafe { cb(self.environment, status as c_int, self.categories[i].as_ptr(), msg.as_ptr()) }
            }
            Callback::Fmi2(None) | Callback::Fmi3(None) => {}
        }
    }

    pub fn error(&self, message: &str) {
        self.log(Status::Error, "logStatusError", message)
    }
    pub fn warning(&self, message: &str) {
        self.log(Status::Warning, "logStatusWarning", message)
    }
}
