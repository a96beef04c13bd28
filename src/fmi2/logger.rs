//! The importer's logger behind either C API: FMI 2.0's variadic callback or a text sink that
//! FMI 3.0's `fmi3LogMessageCallback` wraps, with the escaping both standards ask for.

use super::ffi::*;
use super::log_format::cut;
use std::ffi::{CStr, CString};

/// A receiver of (status, category, text), the text already escaped.
pub type TextSink = Box<dyn Fn(fmi2Status, &CStr, &CStr)>;

/// Where log messages go: the FMI 2.0 logger (variadic, printf-like), or a receiver of the
/// plain text that another C API's logger wraps (FMI 3.0's `fmi3LogMessageCallback`).
pub enum LogSink {
    Fmi2(fmi2CallbackLogger),
    Text(TextSink),
}

/// The importer's logger (fmi-conventions.md §6).
pub struct Logger {
    sink: LogSink,
    env: fmi2ComponentEnvironment,
    instance_name: CString,
    /// Rewrites the function and state names of a message into the calling API's terms (the
    /// core names them as FMI 2.0 does); None keeps them.
    rename: Option<fn(&str) -> String>,
    /// Info messages go out only when debug logging is on; warnings and errors always do.
    pub on: bool,
}

impl Logger {
    pub fn new(
        callback: fmi2CallbackLogger,
        env: fmi2ComponentEnvironment,
        name: &str,
        on: bool,
    ) -> Logger {
        Logger {
            sink: LogSink::Fmi2(callback),
            env,
            instance_name: CString::new(name.replace('\0', " ")).unwrap_or_default(),
            rename: None,
            on,
        }
    }

    /// A logger that hands each message's text to `sink`, after `rename`.
    pub fn with_sink(
        sink: LogSink,
        name: &str,
        on: bool,
        rename: Option<fn(&str) -> String>,
    ) -> Logger {
        Logger {
            sink,
            env: std::ptr::null_mut(),
            instance_name: CString::new(name.replace('\0', " ")).unwrap_or_default(),
            rename,
            on,
        }
    }

    /// Replaces the renaming of function and state names (an API that reuses a core function
    /// for another of its own, e.g. FMI 3.0's UInt64 structural parameters).
    pub fn set_rename(&mut self, rename: Option<fn(&str) -> String>) {
        self.rename = rename;
    }

    /// Logs `msg`. `#` is doubled (the spec reserves `#r<vr>#`), the text is passed as a "%s"
    /// argument so a `%` in it is never read as a format.
    pub fn log(&self, status: fmi2Status, category: &str, msg: &str) {
        if status == fmi2OK && !self.on {
            return;
        }
        let msg = match self.rename {
            Some(f) => f(msg),
            None => msg.to_string(),
        };
        let text =
            CString::new(cut(&msg).replace('#', "##").replace('\0', " ")).unwrap_or_default();
        let cat = CString::new(category).unwrap_or_default();
        let cb = match &self.sink {
            LogSink::Text(f) => return f(status, &cat, &text),
            LogSink::Fmi2(None) => return,
            LogSink::Fmi2(Some(cb)) => cb,
        };
        // SAFETY: `cb` is the importer's logger from fmi2CallbackFunctions, called as the
        // standard prescribes; every pointer passed is a NUL-terminated string that lives for the
        // duration of the call, and "%s" consumes exactly the one variadic argument we pass.
        unsafe {
            cb(
                self.env,
                self.instance_name.as_ptr(),
                status,
                cat.as_ptr(),
                c"%s".as_ptr(),
                text.as_ptr(),
            );
        }
    }
}
