//! The FMU library exports the FMI functions (FMI 2.0's and FMI 3.0's: one library serves both
//! FMUs of a model) and nothing else: fmi-sys carries a #[no_mangle] helper of its own
//! (callback_log) that would otherwise leak into the dynamic symbol table. On Linux a version
//! script says so, naming callback_log: ld merges it with rustc's own script, which lists it as
//! global, and only an explicit local wins. On Windows scripts/win64-gcc, the linker
//! .cargo/config.toml sets, keeps only the fmi2*/fmi3* lines of the export list rustc hands it.
//!
//! The packager carries the FMU library of its own build, so that an installed packager needs
//! neither cargo nor the source tree (src/bin/package/library.rs): see `embedded_library`.

use std::path::Path;

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    if std::env::var("CARGO_CFG_TARGET_OS").as_deref() == Ok("linux") {
        let out_dir = std::env::var("OUT_DIR").expect("cargo sets OUT_DIR");
        let exports = Path::new(&out_dir).join("exports.map");
        std::fs::write(&exports, "{\n  global: fmi2*; fmi3*;\n  local: callback_log; *;\n};\n")
            .expect("OUT_DIR is writable");
        println!("cargo:rustc-cdylib-link-arg=-Wl,--version-script={}", exports.display());
    }
    embedded_library();
    mujoco_shim();
}

/// Names the FMU library the packager embeds (`FTC_FMU_EMBEDDED_LIBRARY`, for its include_bytes!).
/// Cargo compiles the library's cdylib and rlib in one rustc run, into <profile>/deps/, and the
/// packager, which links the rlib, only after that run: so the packager includes the cdylib of
/// the very same build, and rebuilds whenever it changes, without a second build of the library.
/// `cargo check` and clippy link no cdylib, and a target without one (macOS here) has none: an
/// empty stand-in is written where it would be, which the packager refuses to pack. The rustc
/// of the library's build replaces that stand-in.
fn embedded_library() {
    let out_dir = std::env::var("OUT_DIR").expect("cargo sets OUT_DIR");
    let file = match std::env::var("CARGO_CFG_TARGET_OS").as_deref() {
        Ok("linux") => Some("libftc_fmu.so"),
        Ok("windows") => Some("ftc_fmu.dll"),
        _ => None,
    };
    // OUT_DIR is <profile>/build/ftc-fmu-<hash>/out, beside <profile>/deps.
    let deps = Path::new(&out_dir).join("../../../deps");
    let library = match file {
        Some(file) if deps.is_dir() => deps.join(file),
        _ => Path::new(&out_dir).join("no-fmu-library"),
    };
    if !library.exists() {
        std::fs::write(&library, b"").expect("the stand-in for the FMU library is writable");
    }
    println!("cargo:rustc-env=FTC_FMU_EMBEDDED_LIBRARY={}", library.display());
}

/// MuJoCo support (src/mujoco): compiles src/mujoco/shim.c against the headers of the pinned
/// mujoco-core wheel and sets `cfg(ftc_mujoco)`; the shim loads libmujoco at run time, so the FMU
/// library never links it. The headers are the wheel's folder `mujoco/` (with `include/mujoco/`
/// and `libmujoco.so.*`): `FTC_MUJOCO_DIR`, else the checkout's `.venv` from scripts/setup.sh.
/// Without them the build succeeds without MuJoCo support, which then says how to get it.
/// `FTC_MUJOCO_BUILD_DIR` tells the engine where the wheel was, as its default library.
fn mujoco_shim() {
    println!("cargo::rustc-check-cfg=cfg(ftc_mujoco)");
    println!("cargo:rerun-if-env-changed=FTC_MUJOCO_DIR");
    for file in ["src/mujoco/shim.c", "src/mujoco/shim.h", "requirements.txt"] {
        println!("cargo:rerun-if-changed={file}");
    }
    let manifest = std::path::PathBuf::from(std::env::var("CARGO_MANIFEST_DIR").expect("cargo sets it"));
    // scripts/setup.sh rewrites this stamp whenever it reinstalls the venv.
    let stamp = manifest.join(".venv/.requirements.sha");
    if stamp.exists() {
        println!("cargo:rerun-if-changed={}", stamp.display());
    }
    let Some(wheel) = mujoco_wheel(&manifest) else { return };
    let header = wheel.join("include/mujoco/mujoco.h");
    println!("cargo:rerun-if-changed={}", header.display());
    cc::Build::new()
        .file("src/mujoco/shim.c")
        .include(wheel.join("include"))
        .include("src/mujoco")
        .std("c11")
        .warnings(true)
        .compile("ftc_mujoco_shim");
    println!("cargo:rustc-cfg=ftc_mujoco");
    println!("cargo:rustc-env=FTC_MUJOCO_BUILD_DIR={}", wheel.display());
}

/// The wheel's `mujoco/` folder, if its headers are there.
fn mujoco_wheel(manifest: &Path) -> Option<std::path::PathBuf> {
    let has_headers = |dir: &Path| dir.join("include/mujoco/mujoco.h").is_file();
    if let Some(dir) = std::env::var_os("FTC_MUJOCO_DIR") {
        let dir = std::path::PathBuf::from(dir);
        return has_headers(&dir).then_some(dir);
    }
    let lib = manifest.join(".venv/lib");
    let mut found: Vec<_> = std::fs::read_dir(&lib)
        .ok()?
        .filter_map(|e| e.ok())
        .map(|e| e.path().join("site-packages/mujoco"))
        .filter(|dir| has_headers(dir))
        .collect();
    found.sort();
    found.pop()
}
