//! Messages to the host's logger, by category. Every message is passed as
//! `logger(env, instance, status, category, "%s", text)`, so a '%' in it reaches the host intact.

use fmi_sys::fmi2::{
    fmi2CallbackLogger, fmi2ComponentEnvironment, fmi2Status, fmi2Status_fmi2Discard, fmi2Status_fmi2Error,
    fmi2Status_fmi2Fatal, fmi2Status_fmi2OK, fmi2Status_fmi2Warning,
};
use std::ffi::{CStr, CString};

/// The log categories every model declares (build.rs checks the XML for them).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(u8)]
pub enum Category {
    StatusWarning = 1 << 0,
    StatusDiscard = 1 << 1,
    StatusError = 1 << 2,
    StatusFatal = 1 << 3,
    Calls = 1 << 4,
}

const CATEGORIES: [(&str, u8); 6] = [
    ("logStatusWarning", Category::StatusWarning as u8),
    ("logStatusDiscard", Category::StatusDiscard as u8),
    ("logStatusError", Category::StatusError as u8),
    ("logStatusFatal", Category::StatusFatal as u8),
    ("logCalls", Category::Calls as u8),
    ("logAll", 0x1f),
];

/// Errors and fatal errors always reach the host: it must be able to learn why a call failed.
const ALWAYS: u8 = Category::StatusError as u8 | Category::StatusFatal as u8;
/// Warnings and refused steps are logged unless switched off; calls only when switched on.
const DEFAULT: u8 = ALWAYS | Category::StatusWarning as u8 | Category::StatusDiscard as u8;

impl Category {
    fn name(self) -> &'static CStr {
        match self {
            Category::StatusWarning => c"logStatusWarning",
            Category::StatusDiscard => c"logStatusDiscard",
            Category::StatusError => c"logStatusError",
            Category::StatusFatal => c"logStatusFatal",
            Category::Calls => c"logCalls",
        }
    }

    /// The category of a message that accompanies a returned status.
    pub fn of_status(status: fmi2Status) -> Category {
        match status {
            s if s == fmi2Status_fmi2Warning => Category::StatusWarning,
            s if s == fmi2Status_fmi2Discard => Category::StatusDiscard,
            s if s == fmi2Status_fmi2Fatal => Category::StatusFatal,
            s if s == fmi2Status_fmi2OK => Category::Calls,
            _ => Category::StatusError,
        }
    }
}

/// The host's logger callback, the instance's name, and which categories are on.
#[derive(Debug, Clone)]
pub struct Logger {
    callback: fmi2CallbackLogger,
    environment: fmi2ComponentEnvironment,
    instance_name: CString,
    enabled: u8,
}

// The environment pointer is the host's; we only hand it back to the host's own callback.
unsafe impl Send for Logger {}

impl Logger {
    pub fn new(callback: fmi2CallbackLogger, environment: fmi2ComponentEnvironment, instance_name: &CStr, logging_on: bool) -> Logger {
        let enabled = if logging_on { 0x1f } else { DEFAULT };
        Logger { callback, environment, instance_name: instance_name.to_owned(), enabled }
    }

    pub fn instance_name(&self) -> &str {
        self.instance_name.to_str().unwrap_or("<non-UTF-8 name>")
    }

    pub fn enabled(&self, category: Category) -> bool {
        self.enabled & category as u8 != 0
    }

    /// fmi2SetDebugLogging: with no categories, all of them; otherwise the named ones. Errors stay
    /// on. Returns the first unknown name, and changes nothing then.
    pub fn set_debug_logging<'a>(&mut self, on: bool, names: impl Iterator<Item = &'a str>) -> Result<(), String> {
        let mut selected = 0u8;
        let mut any = false;
        for name in names {
            any = true;
            let bits = CATEGORIES
                .iter()
                .find(|(n, _)| *n == name)
                .map(|(_, b)| *b)
                .ok_or_else(|| format!("unknown log category \"{name}\" (known: {})", CATEGORIES.map(|c| c.0).join(", ")))?;
            selected |= bits;
        }
        if !any {
            selected = 0x1f;
        }
        self.enabled = if on { self.enabled | selected } else { (self.enabled & !selected) | ALWAYS };
        Ok(())
    }

    pub fn log(&self, status: fmi2Status, category: Category, message: &str) {
        if !self.enabled(category) {
            return;
        }
        let Some(callback) = self.callback else { return };
        // An interior NUL would truncate the message; show it instead.
        let text = CString::new(message.replace('\0', "\\0")).expect("NULs replaced");
        // SAFETY: the host gave us this callback and environment in fmi2Instantiate; the strings
        // live until the call returns.
        unsafe {
            callback(self.environment, self.instance_name.as_ptr(), status, category.name().as_ptr(), c"%s".as_ptr(), text.as_ptr());
        }
    }

    pub fn error(&self, message: &str) {
        self.log(fmi2Status_fmi2Error, Category::StatusError, message);
    }
}
