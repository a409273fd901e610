//! The FMI life cycle of every (version, model) pair under valgrind memcheck (the full tier): no
//! leak, no invalid access over 1000 instantiate/free cycles of each model of the library's table
//! (50 of each robot's, whose every instantiation reads and checks its URDF: a leak or a bad
//! access shows in the first) with gets, sets and steps, FMU-state copies, serialization and
//! refused calls in between, through the exported C functions. The test runs its own binary
//! under valgrind, restricted to the ignored workload test below.

use crate::host::{pairs, Causality, FmuState, Host, Kind, Pair, Raw, ERROR, OK};
use std::process::Command;

fn check(status: crate::host::Status, pair: Pair, what: &str) {
    assert_eq!(status, OK, "{pair}: {what}");
}

/// An output and an input of the model (whole variables) and their values' counts.
fn exchanged(f: &dyn Host) -> ((u32, usize), (u32, usize)) {
    let first = |c: Causality| {
        let v = f.description().interface().find(|v| v.causality == c && v.kind == Kind::Float64).unwrap();
        (v.value_reference, v.size())
    };
    (first(Causality::Output), first(Causality::Input))
}

/// One life of an instance.
fn cycle(pair: Pair) {
    let mut f = pair.instantiate("stress");
    f.initialise();
    let ((output, n_out), (input, n_in)) = exchanged(&*f);
    let mut out = vec![0.0; n_out];
    let x: Vec<f64> = (0..n_in).map(|i| 0.01 * (1.0 - 2.0 * (i % 2) as f64)).collect();
    let mut t = 0.0;
    for _ in 0..10 {
        check(f.get_f64_raw(&[output], &mut out), pair, "get");
        check(f.set_f64_raw(&[input], &x), pair, "set");
        check(f.step(t, 1e-3), pair, "step");
        t += 1e-3;
    }
    let mut state = FmuState::NULL;
    check(f.get_state_into(&mut state), pair, "get state");
    check(f.get_state_into(&mut state), pair, "overwrite state");
    let mut size = 0;
    check(f.serialized_size(state, &mut size), pair, "size");
    let mut bytes = vec![0u8; size];
    check(f.serialize_into(state, &mut bytes, size), pair, "serialize");
    let mut copy = FmuState::NULL;
    check(f.deserialize_raw(&bytes, size, &mut copy), pair, "deserialize");
    check(f.step(t, 1e-3), pair, "step");
    check(f.set_state(copy), pair, "set state");
    // Refused calls (an unknown reference, a wrong count, a type that does not exist) allocate
    // their messages and must free them too.
    assert_eq!(f.get_f64_raw(&[999], &mut [0.0]), ERROR);
    check(f.set_state(state), pair, "recover");
    if let Raw::Fmi3(c) = f.raw() {
        assert_eq!(f.get_f64_ptr(&output, 1, out.as_mut_ptr(), n_out + 1), ERROR);
        let status = unsafe { ftc_fmu::fmi3::fmi3GetInt8(c, [999u32].as_ptr(), 1, [0i8].as_mut_ptr(), 1) };
        assert_eq!(crate::host::fmi3::status(status), ERROR);
        check(f.set_state(state), pair, "recover");
    }
    check(f.free_state_raw(&mut state), pair, "free state");
    check(f.free_state_raw(&mut copy), pair, "free copy");
    if pair.version.is_fmi3() {
        check(f.terminate(), pair, "terminate");
    }
    check(f.reset(), pair, "reset");
    f.free();
    if pair.version.is_fmi3() {
        crate::host::fmi3::refused_instantiations(pair);
    }
}

/// A robot's FMUs take one cycle in this many of the table's.
const ROBOT_EVERY: usize = 20;

fn completed(rounds: usize, table: usize, robots: usize) -> String {
    format!(
        "{rounds} instantiate/free cycles of each of the {table} FMUs of the table and {} of each of the {robots} robot FMUs completed",
        rounds.div_ceil(ROBOT_EVERY)
    )
}

/// The workload valgrind watches; ignored in ordinary runs (it is slow under valgrind only).
#[test]
#[ignore]
fn lifecycle_cycles() {
    let rounds: usize = std::env::var("LIFECYCLE_ROUNDS").ok().and_then(|s| s.parse().ok()).unwrap_or(1000);
    let (robots, table): (Vec<Pair>, Vec<Pair>) = pairs().partition(|p| p.model.role().is_some());
    for k in 0..rounds {
        for &pair in &table {
            cycle(pair);
        }
        if k % ROBOT_EVERY == 0 {
            for &pair in &robots {
                cycle(pair);
            }
        }
    }
    println!("{}", completed(rounds, table.len(), robots.len()));
}

#[test]
#[cfg_attr(not(feature = "slow-tests"), ignore = "slow tier: cargo test --features slow-tests")]
fn lifecycle_under_valgrind_has_no_leak_and_no_invalid_access() {
    let output = Command::new("valgrind")
        .args([
            "--tool=memcheck",
            "--leak-check=full",
            "--show-leak-kinds=definite,indirect",
            "--errors-for-leak-kinds=definite,indirect",
            "--error-exitcode=99",
        ])
        .arg(std::env::current_exe().unwrap())
        .args(["--ignored", "--exact", "abi::valgrind::lifecycle_cycles", "--nocapture", "--test-threads=1"])
        .output()
        .expect("valgrind must be installed (scripts/setup.sh installs Debian's valgrind)");
    let report = String::from_utf8_lossy(&output.stderr);
    let stdout = String::from_utf8_lossy(&output.stdout);
    assert!(output.status.success(), "valgrind found problems:\n{report}\n{stdout}");
    let robots = pairs().filter(|p| p.model.role().is_some()).count();
    let expected = completed(1000, pairs().count() - robots, robots);
    assert!(stdout.contains(&expected), "{stdout}");
    assert!(report.contains("ERROR SUMMARY: 0 errors"), "{report}");
    assert!(report.contains("definitely lost: 0 bytes") || report.contains("All heap blocks were freed"), "{report}");
}
