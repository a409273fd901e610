//! What the suites run over: every entry of the library's model table in each FMI version it is
//! written for, and the test robots, derived from MODELS, so that a new entry is covered with no
//! edit to the tests.

use crate::host::models::{all, ROBOTS};
use crate::host::{pairs, Version};
use ftc_fmu::fmu::edition::FmiVersion;
use ftc_fmu::models::registry::MODELS;

#[test]
fn the_pairs_are_every_entry_of_the_model_table_in_its_versions_and_the_test_robots() {
    let covered: Vec<String> = pairs().map(|p| p.to_string()).collect();
    println!("{} (version, model) pairs:\n{}", covered.len(), covered.join("\n"));
    for entry in MODELS {
        let id = &(entry.description)().model_identifier;
        for &version in entry.versions {
            let versions: &[Version] = match version {
                FmiVersion::Fmi2 => &[Version::Fmi2],
                FmiVersion::Fmi3 => &[Version::Fmi3, Version::Fmi3Scalars],
            };
            for v in versions {
                assert!(covered.contains(&format!("{v} {id}")), "{v} {id} is not covered");
            }
        }
    }
    for robot in &ROBOTS {
        for role in ftc_fmu::models::robot::Role::ALL {
            let id = robot.spec().model_identifier(role);
            for v in Version::ALL {
                assert!(covered.contains(&format!("{v} {id}")), "{v} {id} is not covered");
            }
        }
    }
    let versions_of_entries: usize =
        MODELS.iter().flat_map(|e| e.versions).map(|v| if *v == FmiVersion::Fmi2 { 1 } else { 2 }).sum();
    assert_eq!(covered.len(), versions_of_entries + ROBOTS.len() * 3 * Version::ALL.len());
    assert_eq!(all().len(), MODELS.len() + ROBOTS.len() * 3);
}

#[test]
fn every_pair_reads_its_description_from_the_xml_its_fmu_carries() {
    for pair in pairs() {
        let d = pair.description();
        assert_eq!(d.model_identifier, pair.model.identifier, "{pair}");
        assert_eq!(d.is_fmi3(), pair.version.is_fmi3(), "{pair}");
        assert!(d.interface().next().is_some(), "{pair}: no variables");
        // Value references are unique, and every element resolves to itself.
        let mut vrs: Vec<u32> = d.variables.iter().map(|v| v.value_reference).collect();
        vrs.sort();
        vrs.dedup();
        assert_eq!(vrs.len(), d.variables.len(), "{pair}: value references repeat");
        for (element, _) in d.elements() {
            assert_eq!(d.resolve(element).map(|e| e.len()), Some(1), "{pair}: {element}");
        }
    }
}
