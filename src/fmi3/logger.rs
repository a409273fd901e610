//! The FMI 3.0 logMessage callback as a [`LogSink`]. FMI 3.0 passes the text as it is (no format
//! string, so a '%' needs nothing) but reads `#<valueReference>#` in it as a reference to a
//! variable, with "##" for a literal '#': every '#' of a message is doubled.

use crate::fmu::logger::LogSink;
use crate::fmu::status::Status;
use fmi_sys::fmi3::{fmi3InstanceEnvironment, fmi3LogMessageCallback, fmi3Status};
use std::borrow::Cow;
use std::ffi::{CStr, CString};

pub struct Fmi3Sink {
    pub callback: fmi3LogMessageCallback,
    pub environment: fmi3InstanceEnvironment,
}

// The environment pointer is the host's; we only hand it back to the host's own callback.
unsafe impl Send for Fmi3Sink {}
unsafe impl Sync for Fmi3Sink {}

/// The text with every '#' escaped as FMI 3.0 requires.
pub fn escape(text: &CStr) -> Cow<'_, CStr> {
    let bytes = text.to_bytes();
    if !bytes.contains(&b'#') {
        return Cow::Borrowed(text);
    }
    let mut escaped = Vec::with_capacity(bytes.len() + 8);
    for &b in bytes {
        escaped.push(b);
        if b == b'#' {
            escaped.push(b'#');
        }
    }
    Cow::Owned(CString::new(escaped).expect("no NUL in a C string"))
}

impl LogSink for Fmi3Sink {
    // FMI 3.0's callback has no instance name: the environment tells the host which instance.
    fn emit(&self, _instance_name: &CStr, status: Status, category: &CStr, text: &CStr) {
        let Some(callback) = self.callback else { return };
        let text = escape(text);
        // SAFETY: the host gave us this callback and environment in fmi3Instantiate*; the strings
        // live until the call returns.
        unsafe { callback(self.environment, status as fmi3Status, category.as_ptr(), text.as_ptr()) }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hashes_are_doubled_and_nothing_else_changes() {
        assert_eq!(&*escape(c"100% of #1"), c"100% of ##1");
        assert!(matches!(escape(c"no hash"), Cow::Borrowed(_)));
    }
}
