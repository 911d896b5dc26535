//! The FMUs of this workspace and how each is packed into a .fmu archive. The packager binary
//! (`src/bin/package.rs`) and the staleness test of `modelDescription/` both read this list.

use crate::description;
use crate::model::Model;
use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};

pub struct FmuSpec {
    pub name: &'static str,
    /// The cargo package in fmus/ that builds its shared library.
    pub package: &'static str,
    /// The cdylib's crate name, so the built file is lib<library>.so.
    pub library: &'static str,
    pub identifier: &'static str,
    pub model_description: fn() -> Result<String, String>,
    pub documentation: fn() -> Result<String, String>,
    pub resources: &'static [(&'static str, &'static str)],
}

impl FmuSpec {
    fn of<M: Model>(package: &'static str, library: &'static str) -> Self {
        FmuSpec {
            name: M::INFO.name,
            package,
            library,
            identifier: M::INFO.identifier,
            model_description: description::model_description::<M>,
            documentation: description::documentation_html::<M>,
            resources: M::INFO.resources,
        }
    }
}

pub fn all() -> Vec<FmuSpec> {
    vec![
        FmuSpec::of::<crate::models::battery::BatteryFmu>("battery-fmu", "Battery"),
        FmuSpec::of::<crate::models::motor::MotorFmu>("motor-fmu", "Motor"),
        FmuSpec::of::<crate::models::engine::EngineFmu>("engine-fmu", "Engine"),
        FmuSpec::of::<crate::models::electric_vehicle::ElectricVehicle>(
            "electric-vehicle-fmu",
            "ElectricVehicle",
        ),
    ]
}

/// The repository root, where `modelDescription/` and the resource files live.
pub fn repository_root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Writes `<out>/<Name>.fmu` from an already built shared library.
pub fn pack(spec: &FmuSpec, library: &Path, out_dir: &Path) -> Result<PathBuf, String> {
    let xml = (spec.model_description)()?;
    let html = (spec.documentation)()?;
    let so = fs::read(library).map_err(|e| format!("{}: {e}", library.display()))?;
    fs::create_dir_all(out_dir).map_err(|e| format!("{}: {e}", out_dir.display()))?;
    let path = out_dir.join(format!("{}.fmu", spec.name));
    let file = fs::File::create(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    // A fixed date makes the archive a function of its contents only.
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .last_modified_time(zip::DateTime::default());
    let exe = opts.unix_permissions(0o755);
    let err = |e: zip::result::ZipError| e.to_string();
    let io = |e: std::io::Error| e.to_string();
    zip.start_file("modelDescription.xml", opts).map_err(err)?;
    zip.write_all(xml.as_bytes()).map_err(io)?;
    zip.add_directory("binaries/linux64/", opts).map_err(err)?;
    zip.start_file(format!("binaries/linux64/{}.so", spec.identifier), exe).map_err(err)?;
    zip.write_all(&so).map_err(io)?;
    zip.add_directory("documentation/", opts).map_err(err)?;
    zip.start_file("documentation/index.html", opts).map_err(err)?;
    zip.write_all(html.as_bytes()).map_err(io)?;
    zip.add_directory("resources/", opts).map_err(err)?;
    for (name, source) in spec.resources {
        let src = repository_root().join(source);
        let data = fs::read(&src).map_err(|e| format!("{}: {e}", src.display()))?;
        zip.start_file(format!("resources/{name}"), opts).map_err(err)?;
        zip.write_all(&data).map_err(io)?;
    }
    zip.finish().map_err(err)?;
    Ok(path)
}
