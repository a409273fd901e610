//! A model's variables as FMI 3.0 value references see them: per-joint signals and vectors are
//! arrays (the description's [`Array`](crate::fmu::description::Array)s), or in the scalar
//! [`Flavour`] scalars as in FMI 2.0, and every FMI 3.0 variable's value reference is its position
//! in ModelVariables (crate::fmu::xml::fmi3::variables), the independent variable `time` first
//! with value reference [`TIME`] = 1. A get or set of an array moves all its values, element 1
//! first.

use crate::fmu::description::ModelDescription;
pub use crate::fmu::edition::Flavour;
pub use crate::fmu::xml::fmi3::{type_name, Fmi3Variable, TIME, TIME_NAME};
use std::collections::HashMap;
use std::sync::{Arc, Mutex};

#[derive(Debug)]
pub struct Layout {
    /// In the order of the description's variables (an array where its first element is).
    pub variables: Vec<Fmi3Variable<'static>>,
    by_reference: HashMap<u32, usize>,
}

impl Layout {
    pub fn new(d: &'static ModelDescription, flavour: Flavour) -> Layout {
        let variables = crate::fmu::xml::fmi3::variables(d, flavour);
        let by_reference = variables.iter().enumerate().map(|(i, v)| (v.value_reference, i)).collect();
        Layout { variables, by_reference }
    }

    /// The layout of this description in this flavour, computed once per model (by GUID) and
    /// flavour, and shared.
    pub fn of(d: &'static ModelDescription, flavour: Flavour) -> Arc<Layout> {
        type Cache = Vec<((&'static str, Flavour), Arc<Layout>)>;
        static CACHE: Mutex<Cache> = Mutex::new(Vec::new());
        let mut cache = CACHE.lock().unwrap_or_else(|poisoned| poisoned.into_inner());
        let key = (d.guid.as_str(), flavour);
        if let Some((_, layout)) = cache.iter().find(|(k, _)| *k == key) {
            return layout.clone();
        }
        let layout = Arc::new(Layout::new(d, flavour));
        cache.push((key, layout.clone()));
        layout
    }

    /// The variable with this FMI 3.0 value reference (not the independent variable).
    pub fn get(&self, value_reference: u32) -> Option<&Fmi3Variable<'static>> {
        self.by_reference.get(&value_reference).map(|&i| &self.variables[i])
    }

    pub fn by_name(&self, name: &str) -> Option<&Fmi3Variable<'static>> {
        self.variables.iter().find(|v| v.name == name)
    }

    /// A message of the value layer, which names scalars by their FMI 2.0 value references
    /// ("q[2] (value reference 2)"), in FMI 3.0 terms: an array's element by its place in the
    /// array ("q[2] (element 2 of q, value reference 1)"), a scalar by its FMI 3.0 value reference.
    /// One pass, left to right, a name only where no longer name ends (`dq_hat[1]` is not
    /// `q_hat[1]`): what it wrote is never read again, so no rewritten number is taken for another
    /// variable's.
    pub fn in_fmi3_terms(&self, message: &str) -> String {
        const TAG: &str = " (value reference ";
        if !message.contains(TAG) {
            return message.to_string();
        }
        let mut named: Vec<(String, String)> = Vec::new();
        for v in &self.variables {
            for (k, element) in v.elements.iter().enumerate() {
                let scalar = format!("{}{TAG}{})", element.name, element.value_reference);
                let fmi3 = if v.array {
                    format!("{} (element {} of {}, value reference {})", element.name, k + 1, v.name, v.value_reference)
                } else {
                    format!("{}{TAG}{})", element.name, v.value_reference)
                };
                named.push((scalar, fmi3));
            }
        }
        let part_of_a_name = |c: char| c.is_alphanumeric() || "_.[]".contains(c);
        let mut out = String::with_capacity(message.len() + 32);
        let mut rest = message;
        'scan: while !rest.is_empty() {
            let starts_a_name = !out.chars().next_back().is_some_and(part_of_a_name);
            if starts_a_name {
                for (scalar, fmi3) in &named {
                    if let Some(after) = rest.strip_prefix(scalar.as_str()) {
                        out.push_str(fmi3);
                        rest = after;
                        continue 'scan;
                    }
                }
            }
            let c = rest.chars().next().expect("not empty");
            out.push(c);
            rest = &rest[c.len_utf8()..];
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmu::model::FixedModel;
    use crate::models::controller::ArmController;

    fn reference(layout: &Layout, name: &str) -> u32 {
        layout.by_name(name).unwrap().value_reference
    }

    #[test]
    fn messages_name_fmi3_value_references_in_both_flavours() {
        let d = ArmController::description();
        let fmi2 = |name: &str| d.variables.iter().find(|v| v.name == name).unwrap().value_reference;
        let message = format!(
            "kp (value reference {}) and q[2] (value reference {}); xq[2] (value reference {})",
            fmi2("kp"),
            fmi2("q[2]"),
            fmi2("q[2]")
        );
        let arrays = Layout::new(d, Flavour::Arrays);
        assert_eq!(
            arrays.in_fmi3_terms(&message),
            format!(
                "kp (value reference {}) and q[2] (element 2 of q, value reference {}); xq[2] (value reference {})",
                reference(&arrays, "kp"),
                reference(&arrays, "q"),
                fmi2("q[2]")
            ),
            "a longer name that ends in a known one is left as it is"
        );
        let scalars = Layout::new(d, Flavour::Scalars);
        assert_eq!(
            scalars.in_fmi3_terms(&message),
            format!(
                "kp (value reference {}) and q[2] (value reference {}); xq[2] (value reference {})",
                reference(&scalars, "kp"),
                reference(&scalars, "q[2]"),
                fmi2("q[2]")
            )
        );
    }
}
