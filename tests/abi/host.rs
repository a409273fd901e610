//! The test host itself, on every pair: a name addresses the same elements in every version, and
//! setting some elements of an FMI 3.0 array sets the array with its other elements kept.

use crate::host::{pairs, Kind, OK};

#[test]
fn setting_one_element_keeps_the_others_of_its_variable() {
    for pair in pairs() {
        let f = pair.instantiate("one-element");
        assert_eq!(f.enter(0.0, None), OK);
        let d = f.description();
        for v in d.interface().filter(|v| v.kind == Kind::Float64 && v.causality.known()) {
            let name = v.elements.last().unwrap();
            let before: Vec<f64> = v.elements.iter().map(|e| f.get_f64(&[e])[0]).collect();
            let x = before[before.len() - 1] + 0.25;
            if f.set_f64(&[name], &[x]) != OK {
                // A value this model refuses (a gain past its limit) tells nothing here.
                assert_eq!(f.reset(), OK);
                assert_eq!(f.enter(0.0, None), OK);
                continue;
            }
            let after: Vec<f64> = v.elements.iter().map(|e| f.get_f64(&[e])[0]).collect();
            assert_eq!(after[..after.len() - 1], before[..before.len() - 1], "{pair}: {name}");
            assert_eq!(after[after.len() - 1], x, "{pair}: {name}");
        }
    }
}

#[test]
fn a_base_name_addresses_every_element_in_order_in_every_version() {
    for pair in pairs() {
        let f = pair.ready("base-names");
        let d = f.description();
        for v in d.interface().filter(|v| v.kind == Kind::Float64 && v.size() > 1) {
            let whole = f.get_f64(&[&v.name]);
            let one_by_one: Vec<f64> = v.elements.iter().flat_map(|e| f.get_f64(&[e])).collect();
            assert_eq!(whole, one_by_one, "{pair}: {}", v.name);
        }
        // "q" is q[1], q[2], … whether the version has an array q or not.
        if let Some(q) = d.resolve("q") {
            assert_eq!(q.len(), pair.model.joints(), "{pair}");
        }
    }
}
