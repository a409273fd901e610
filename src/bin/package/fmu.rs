//! One FMU archive, for either FMI version (FMI 3.0 in both flavours): modelDescription.xml from the model's description,
//! the library under binaries/<platform>/<modelIdentifier>.<so|dll>, documentation/ (index.html
//! and the project's documents) and resources/.

use super::documentation::{self, Page};
use ftc_fmu::fmu::description::ModelDescription;
use ftc_fmu::fmu::edition::FmiVersion;
use ftc_fmu::fmu::xml;
use std::borrow::Cow;
use std::io::Write;
use zip::write::SimpleFileOptions;

/// One platform's build of the FMU library: the FMI 2.0 platform folder, the file extension, and
/// the library (read from what cargo wrote, or the packager's own copy).
pub struct Binary {
    pub platform: &'static str,
    pub extension: &'static str,
    pub library: Cow<'static, [u8]>,
}

pub use ftc_fmu::fmu::edition::Edition;

/// FMI 3.0's platform tuple for an FMI 2.0 platform folder.
fn platform_folder(version: FmiVersion, fmi2_platform: &str) -> Result<&'static str, String> {
    match (version, fmi2_platform) {
        (FmiVersion::Fmi2, "linux64") => Ok("linux64"),
        (FmiVersion::Fmi2, "win64") => Ok("win64"),
        (FmiVersion::Fmi3, "linux64") => Ok("x86_64-linux"),
        (FmiVersion::Fmi3, "win64") => Ok("x86_64-windows"),
        (_, other) => Err(format!("no binaries folder for the platform {other}")),
    }
}

/// An FMU a run writes: its folder under the output folder (see [`Edition::folder`]), its file
/// name and the archive.
pub struct Archive {
    pub folder: String,
    pub name: String,
    pub bytes: Vec<u8>,
}

/// The file name of the model's archive: `<modelIdentifier>.fmu`.
pub fn file_name(d: &ModelDescription) -> String {
    format!("{}.fmu", d.model_identifier)
}

/// The model's archive, for the packager to write (output.rs) as [`file_name`].
pub fn archive(
    edition: Edition,
    d: &ModelDescription,
    page: &Page,
    binaries: &[Binary],
    resources: &[(String, Vec<u8>)],
) -> Result<Vec<u8>, Box<dyn std::error::Error>> {
    let xml = match edition {
        Edition::Fmi2 => xml::fmi2::model_description(d),
        Edition::Fmi3(flavour) => xml::fmi3::model_description(d, flavour),
    };
    let mut folders = Vec::new();
    for b in binaries {
        folders.push((platform_folder(edition.version(), b.platform)?, b));
    }
    let platforms: Vec<&str> = folders.iter().map(|(folder, _)| *folder).collect();
    let mut zip = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    // A fixed timestamp keeps the archive reproducible.
    let options = SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .last_modified_time(zip::DateTime::default());
    zip.start_file("modelDescription.xml", options)?;
    zip.write_all(xml.as_bytes())?;
    for (folder, b) in &folders {
        zip.start_file(
            format!("binaries/{folder}/{}.{}", d.model_identifier, b.extension),
            options.unix_permissions(0o755),
        )?;
        zip.write_all(&b.library)?;
    }
    zip.start_file("documentation/index.html", options)?;
    zip.write_all(documentation::index(edition, d, page, &platforms).as_bytes())?;
    for (name, text) in documentation::DOCUMENTS {
        zip.start_file(format!("documentation/{name}"), options)?;
        zip.write_all(text.as_bytes())?;
    }
    for (name, bytes) in resources {
        zip.start_file(format!("resources/{name}"), options)?;
        zip.write_all(bytes)?;
    }
    Ok(zip.finish()?.into_inner())
}
