//! The status of an FMI call. FMI 2.0 and 3.0 number OK … Fatal alike (0 … 4), so a shell
//! converts with `as`; fmi2Pending (asynchronous steps) is never returned.

#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
#[repr(u32)]
pub enum Status {
    Ok = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
}
