//! documentation/ of an FMU: its index.html, written from the model's description in the
//! edition of the archive (ftc_fmu::fmu::xml::html), and the project's documents beside it.

use ftc_fmu::fmu::description::ModelDescription;
use ftc_fmu::fmu::edition::Edition;
pub use ftc_fmu::fmu::xml::html::Page;
use ftc_fmu::fmu::xml::html::{self, Loop};
use ftc_fmu::models::closed_loop::{PARTS, WIRES};

/// The project's documents every FMU carries beside its index.html.
pub const DOCUMENTS: [(&str, &str); 2] = [
    ("equations.md", include_str!("../../../docs/equations.md")),
    ("architecture.md", include_str!("../../../docs/architecture.md")),
];

/// index.html of the FMU of `d` in `edition`, with binaries in the platform folders `folders`:
/// its wiring is the closed loop's, which every model of this library takes part in or is.
pub fn index(edition: Edition, d: &ModelDescription, page: &Page, folders: &[&str]) -> String {
    html::index(edition, d, page, folders, &Loop { parts: &PARTS, wires: &WIRES })
}
