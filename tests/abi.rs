//! The C-ABI suites, each written once and run over every (version, model) pair of the models'
//! table (tests/host/models.rs: every entry of MODELS in the FMI versions it declares, and the
//! test robots in every role and version).

mod host;

mod abi {
    pub mod coverage;
    pub mod host;
}
