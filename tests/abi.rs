//! The C-ABI suites, each written once and run over every (version, model) pair of the models'
//! table (tests/host/models.rs: every entry of MODELS in the FMI versions it declares, and the
//! test robots in every role and version), plus what only one C ABI has (abi/fmi2.rs,
//! abi/fmi3.rs). One binary: each links the library, and fewer build faster.

mod host;

mod abi {
    pub mod allocations;
    pub mod call_sequences;
    pub mod conformance;
    pub mod coverage;
    pub mod fmi2;
    pub mod fmi3;
    pub mod host;
    pub mod hostile_counts;
    pub mod hostile_input;
    pub mod states;
    pub mod strict_host;
    pub mod valgrind;
    pub mod versions;
}
