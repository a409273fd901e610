//! The FMI versions and the editions of a model a host can load: FMI 2.0, FMI 3.0 with the
//! per-joint signals as arrays, FMI 3.0 with every element its own scalar. An edition says how
//! value references number the model's variables (crate::fmu::description::References), which
//! modelDescription.xml the writers produce, and where the packager puts the FMU. A leaf: what
//! the writers, the instance, the packager and the shells all need.

/// The FMI versions an FMU is written for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum FmiVersion {
    Fmi2,
    Fmi3,
}

/// How an FMI 3.0 description shows the per-joint signals and vectors.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Flavour {
    /// As arrays (`q` with `<Dimension start="n"/>`): target/fmu3/.
    Arrays,
    /// Every element its own scalar variable (`q[1]` … `q[n]`, as in FMI 2.0): target/fmu3/scalars/,
    /// for hosts that take every FMI 3.0 variable for a scalar (OMSimulator 2.x, ecos 0.7).
    Scalars,
}

impl Flavour {
    /// What the scalar flavour appends to the GUID in its instantiationToken: the token the host
    /// passes to fmi3InstantiateCoSimulation tells the instance which description it read.
    const SCALARS_TOKEN: &'static str = "+scalars";

    /// The instantiationToken of a model with this GUID in this flavour.
    pub fn token(self, guid: &str) -> String {
        match self {
            Flavour::Arrays => guid.to_string(),
            Flavour::Scalars => format!("{guid}{}", Flavour::SCALARS_TOKEN),
        }
    }

    /// The GUID and the flavour an instantiationToken names.
    pub fn of_token(token: &str) -> (&str, Flavour) {
        match token.strip_suffix(Flavour::SCALARS_TOKEN) {
            Some(guid) => (guid, Flavour::Scalars),
            None => (token, Flavour::Arrays),
        }
    }
}

/// One modelDescription.xml of a model, and the value references it gives: FMI 2.0, or FMI 3.0
/// in one of its flavours.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Edition {
    Fmi2,
    Fmi3(Flavour),
}

impl Edition {
    /// Every edition, in the order the packager writes them.
    pub const ALL: [Edition; 3] = [Edition::Fmi2, Edition::Fmi3(Flavour::Arrays), Edition::Fmi3(Flavour::Scalars)];

    /// The editions of a model written for `version`: FMI 3.0 in both flavours.
    pub fn of(version: FmiVersion) -> &'static [Edition] {
        match version {
            FmiVersion::Fmi2 => &[Edition::Fmi2],
            FmiVersion::Fmi3 => &[Edition::Fmi3(Flavour::Arrays), Edition::Fmi3(Flavour::Scalars)],
        }
    }

    pub fn version(self) -> FmiVersion {
        match self {
            Edition::Fmi2 => FmiVersion::Fmi2,
            Edition::Fmi3(_) => FmiVersion::Fmi3,
        }
    }

    /// Its position in [`Edition::ALL`].
    pub const fn index(self) -> usize {
        match self {
            Edition::Fmi2 => 0,
            Edition::Fmi3(Flavour::Arrays) => 1,
            Edition::Fmi3(Flavour::Scalars) => 2,
        }
    }

    /// Where its FMUs go under the packager's output folder (target/ by default), relative to
    /// it: fmu/, fmu3/, fmu3/scalars/ — folders users' scripts know.
    pub fn folder(self) -> &'static str {
        match self {
            Edition::Fmi2 => "fmu",
            Edition::Fmi3(Flavour::Arrays) => "fmu3",
            Edition::Fmi3(Flavour::Scalars) => "fmu3/scalars",
        }
    }

    /// The GUID as this edition's description carries it (FMI 3.0: the instantiationToken).
    pub fn token(self, guid: &str) -> String {
        match self {
            Edition::Fmi2 => guid.to_string(),
            Edition::Fmi3(flavour) => flavour.token(guid),
        }
    }
}
