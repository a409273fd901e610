//! The files written from a [`ModelDescription`](super::description::ModelDescription), one
//! writer per format: FMI 2.0 and FMI 3.0 modelDescription.xml, the SSP's SSD and SSV files, and
//! an FMU's documentation/index.html.
//! They share the text rules below, so that whatever a name or a description holds, every file
//! written is well-formed XML.

pub mod fmi2;
pub mod fmi3;
pub mod html;
pub mod ssp;

use super::description::{Causality, Kind, Variability};
use crate::core::num::Num;

/// `text` as XML character data or an attribute value. Characters XML 1.0 cannot hold at all
/// (most C0 controls, lone surrogates cannot occur in a Rust string) become U+FFFD; tab, line
/// feed and carriage return become character references, so that an attribute keeps them.
pub fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\t' => out.push_str("&#9;"),
            '\n' => out.push_str("&#10;"),
            '\r' => out.push_str("&#13;"),
            c if (c as u32) < 0x20 || c == '\u{FFFE}' || c == '\u{FFFF}' => out.push('\u{FFFD}'),
            c => out.push(c),
        }
    }
    out
}

/// A number as the files write it: the shortest text that reads back as the same double.
pub fn number(x: f64) -> String {
    Num(x).to_string()
}

/// A value of `kind` as an XML start value.
pub fn value(kind: Kind, x: f64) -> String {
    match kind {
        Kind::Real => number(x),
        Kind::Integer => (x as i64).to_string(),
        Kind::Boolean => (x != 0.0).to_string(),
    }
}

pub fn causality_name(c: Causality) -> &'static str {
    match c {
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Independent => "independent",
    }
}

pub fn variability_name(v: Variability) -> &'static str {
    match v {
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

/// The attributes of an FMI BaseUnit or SSP ssc:BaseUnit of `unit`, e.g. `kg="1" m="2" s="-2"`.
pub fn base_unit_attributes(unit: &str) -> String {
    let base = super::units::base_unit(unit).expect("ModelDescription::check refuses units without a base unit");
    base.exponents().map(|(name, e)| format!("{name}=\"{e}\"")).collect::<Vec<_>>().join(" ")
}

/// Who wrote a file: the attributes every description carries.
pub const AUTHOR: &str = "ftc-fmu";
pub const GENERATION_TOOL: &str = "ftc-fmu (Rust)";
pub const VERSION: &str = env!("CARGO_PKG_VERSION");

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escaped_text_is_well_formed_whatever_it_holds() {
        assert_eq!(escape("a<b & \"c\">"), "a&lt;b &amp; &quot;c&quot;&gt;");
        assert_eq!(escape("line\nnext\ttab"), "line&#10;next&#9;tab");
        assert_eq!(escape("bell\u{1}"), "bell\u{FFFD}");
        assert_eq!(number(1e-6), "1e-6");
        assert_eq!(number(0.001), "0.001");
        assert_eq!(number(150.0), "150");
    }
}
