//! The FMUs of this workspace and how each is packed into a .fmu archive. The packager binary
//! (`src/bin/package.rs`) and the staleness test of `modelDescription/` both read this list.

use crate::cases::Case;
use crate::description;
use crate::model::Model;
use crate::tools::cross_check;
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
    /// The FMI 3.0 description of the same declarations.
    pub model_description3: fn() -> Result<String, String>,
    pub documentation: fn() -> Result<String, String>,
    pub resources: &'static [(&'static str, &'static str)],
    pub cases: &'static [Case],
    /// Runs a case and gives its files (see `cross_check::case_files`).
    pub case_files: fn(&Case, Option<&Path>) -> Result<cross_check::Files, String>,
    pub check_cases: fn() -> Result<(), String>,
    /// Its variables as a system file sees them (`tools::ssp`).
    pub interface: fn() -> Vec<Port>,
}

/// A variable of an FMU as a system file wires it: name, causality, type and unit.
#[derive(Clone, Debug, PartialEq)]
pub struct Port {
    pub name: String,
    pub causality: crate::variables::Causality,
    pub kind: PortType,
    pub unit: Option<&'static str>,
}

#[derive(Clone, Debug, PartialEq)]
pub enum PortType {
    Real,
    Integer,
    Boolean,
    String,
    Enumeration { items: Vec<&'static str> },
}

impl PortType {
    /// The element name in SSP's common types (ssc:Real, ...).
    pub fn ssp_name(&self) -> &'static str {
        match self {
            PortType::Real => "Real",
            PortType::Integer => "Integer",
            PortType::Boolean => "Boolean",
            PortType::String => "String",
            PortType::Enumeration { .. } => "Enumeration",
        }
    }
}

fn interface<M: Model>() -> Vec<Port> {
    use crate::variables::Access;
    M::variables()
        .iter()
        .map(|v| Port {
            name: v.name.to_string(),
            causality: v.causality,
            kind: match &v.access {
                Access::Real { .. } => PortType::Real,
                Access::Integer { .. } => PortType::Integer,
                Access::Boolean { .. } => PortType::Boolean,
                Access::String { .. } => PortType::String,
                Access::Enumeration { ty, .. } => {
                    PortType::Enumeration { items: ty.items.iter().map(|i| i.1).collect() }
                }
            },
            unit: v.unit.map(|u| u.name),
        })
        .collect()
}

impl FmuSpec {
    fn of<M: Model>(package: &'static str, library: &'static str) -> Self {
        FmuSpec {
            name: M::INFO.name,
            package,
            library,
            identifier: M::INFO.identifier,
            model_description: description::model_description::<M>,
            model_description3: description::xml3::model_description::<M>,
            documentation: description::documentation_html::<M>,
            resources: M::INFO.resources,
            cases: M::CASES,
            case_files: cross_check::case_files::<M>,
            check_cases: crate::cases::check_cases::<M>,
            interface: interface::<M>,
        }
    }

    /// A folder that holds the model's resources under their FMU names, for running the model
    /// outside its FMU with it as its resources/: the repository folder they all come from, or,
    /// when they come from several (the hybrid's cycles and engine maps), copies of them gathered
    /// in target/resources/<name>/. None for a model without resources.
    pub fn resource_dir(&self) -> Option<PathBuf> {
        let folder = |(name, path): &(&str, &str)| -> Option<PathBuf> {
            let full = repository_root().join(path);
            Some(full.to_string_lossy().strip_suffix(name)?.into())
        };
        let first = folder(self.resources.first()?)?;
        if self.resources.iter().all(|r| folder(r).as_ref() == Some(&first)) {
            return Some(first);
        }
        let dir = repository_root().join("target/resources").join(self.name);
        fs::create_dir_all(&dir).ok()?;
        for (name, path) in self.resources {
            let data = fs::read(repository_root().join(path)).ok()?;
            let to = dir.join(name);
            if fs::read(&to).ok().as_deref() != Some(&data[..]) {
                fs::write(&to, &data).ok()?;
            }
        }
        Some(dir)
    }

    /// The committed files of a case, as `case_files` made them.
    pub fn committed_case(&self, case: &Case) -> Result<Vec<(String, Vec<u8>)>, String> {
        let dir = cross_check::committed_dir(self.name, case);
        let mut files = Vec::new();
        let entries = fs::read_dir(&dir).map_err(|e| {
            format!("{}: {e} (scripts/package.sh --references writes the reference results)", dir.display())
        })?;
        for entry in entries {
            let path = entry.map_err(|e| e.to_string())?.path();
            let data = fs::read(&path).map_err(|e| format!("{}: {e}", path.display()))?;
            files.push((path.file_name().unwrap_or_default().to_string_lossy().into_owned(), data));
        }
        files.sort();
        Ok(files)
    }
}

/// Rewrites `data/reference/<Model>/<case>/` of every case of `spec`.
pub fn write_references(spec: &FmuSpec) -> Result<Vec<PathBuf>, String> {
    let mut written = Vec::new();
    for case in spec.cases {
        let dir = cross_check::committed_dir(spec.name, case);
        if dir.exists() {
            fs::remove_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        }
        fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        for (name, text) in (spec.case_files)(case, spec.resource_dir().as_deref())? {
            let path = dir.join(name);
            fs::write(&path, text).map_err(|e| format!("{}: {e}", path.display()))?;
        }
        written.push(dir);
    }
    let index = repository_root().join("data/reference").join(spec.name).join("cases.txt");
    fs::write(&index, case_index(spec)).map_err(|e| format!("{}: {e}", index.display()))?;
    Ok(written)
}

/// `data/reference/<Model>/cases.txt`: the cases in their declared order, the cross-check case
/// first, one name a line, for scripts that need no Rust.
pub fn case_index(spec: &FmuSpec) -> String {
    spec.cases.iter().map(|c| format!("{}\n", c.name)).collect()
}

/// The two standards an FMU is packed for: the same library, a description and a binaries folder
/// each.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Version {
    Fmi2,
    Fmi3,
}

impl Version {
    /// The platform folder under binaries/ (FMI 3.0 names platforms by architecture-OS).
    pub fn platform(self) -> &'static str {
        match self {
            Version::Fmi2 => "linux64",
            Version::Fmi3 => "x86_64-linux",
        }
    }
    /// The standard's version as the cross-check layout writes it.
    pub fn number(self) -> &'static str {
        match self {
            Version::Fmi2 => "2.0",
            Version::Fmi3 => "3.0",
        }
    }
    /// Where the packed FMUs go under the build folder, and the committed descriptions under
    /// modelDescription/.
    pub fn folder(self) -> &'static str {
        match self {
            Version::Fmi2 => "",
            Version::Fmi3 => "fmi3",
        }
    }
}

impl FmuSpec {
    pub fn description(&self, version: Version) -> Result<String, String> {
        match version {
            Version::Fmi2 => (self.model_description)(),
            Version::Fmi3 => (self.model_description3)(),
        }
    }
    /// The committed copy of its description in modelDescription/.
    pub fn committed_description(&self, version: Version) -> PathBuf {
        repository_root().join("modelDescription").join(version.folder()).join(format!("{}.xml", self.name))
    }
}

/// The cross-check's vendor layout under `out`: `fmus/<2.0|3.0>/cs/<platform>/<tool>/<version>/<Model>/`
/// with the FMU and its first case (the cross-check has one experiment per model, without
/// parameters; the others are in the FMU's resources/reference/).
pub fn cross_check_layout(
    spec: &FmuSpec,
    version: Version,
    fmu: &Path,
    out: &Path,
) -> Result<Option<PathBuf>, String> {
    let Some(case) = spec.cases.first() else {
        return Ok(None);
    };
    let dir = out.join(format!(
        "fmus/{}/cs/{}/{TOOL}/{}/{}",
        version.number(),
        version.platform(),
        env!("CARGO_PKG_VERSION"),
        spec.name
    ));
    fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    fs::copy(fmu, dir.join(format!("{}.fmu", spec.name))).map_err(|e| format!("{}: {e}", fmu.display()))?;
    for (name, data) in spec.committed_case(case)? {
        fs::write(dir.join(&name), data).map_err(|e| format!("{name}: {e}"))?;
    }
    Ok(Some(dir))
}

/// The exporting tool's name in the cross-check layouts.
pub const TOOL: &str = "powertrain";

pub fn all() -> Vec<FmuSpec> {
    vec![
        FmuSpec::of::<crate::models::battery::BatteryFmu>("battery-fmu", "Battery"),
        FmuSpec::of::<crate::models::motor::MotorFmu>("motor-fmu", "Motor"),
        FmuSpec::of::<crate::models::engine::EngineFmu>("engine-fmu", "Engine"),
        FmuSpec::of::<crate::models::electric_vehicle::ElectricVehicle>(
            "electric-vehicle-fmu",
            "ElectricVehicle",
        ),
        FmuSpec::of::<crate::models::hybrid_vehicle::HybridVehicle>("hybrid-vehicle-fmu", "HybridVehicle"),
        FmuSpec::of::<crate::models::electric_chassis::ElectricChassis>(
            "electric-chassis-fmu",
            "ElectricChassis",
        ),
        FmuSpec::of::<crate::models::hybrid_chassis::HybridChassis>("hybrid-chassis-fmu", "HybridChassis"),
    ]
}

/// The spec of the FMU named `name`.
pub fn spec(name: &str) -> Option<FmuSpec> {
    all().into_iter().find(|s| s.name == name)
}

/// The repository root, where `modelDescription/` and the resource files live.
pub fn repository_root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Writes `<out>/<Name>.fmu` for the standard `version` from an already built shared library
/// (which exports both standards' functions).
pub fn pack(spec: &FmuSpec, version: Version, library: &Path, out_dir: &Path) -> Result<PathBuf, String> {
    let xml = spec.description(version)?;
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
    let platform = version.platform();
    zip.add_directory(format!("binaries/{platform}/"), opts).map_err(err)?;
    zip.start_file(format!("binaries/{platform}/{}.so", spec.identifier), exe).map_err(err)?;
    zip.write_all(&so).map_err(io)?;
    if version == Version::Fmi3 {
        if let Some(t) = super::terminals::xml(&super::terminals::terminals(spec.name)) {
            zip.add_directory("terminalsAndIcons/", opts).map_err(err)?;
            zip.start_file("terminalsAndIcons/terminalsAndIcons.xml", opts).map_err(err)?;
            zip.write_all(t.as_bytes()).map_err(io)?;
        }
    }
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
    // The reference cases, so that an importer can be checked without this repository, and a
    // plot of each on the documentation page.
    for case in spec.cases {
        let files = spec.committed_case(case)?;
        for (name, data) in &files {
            zip.start_file(format!("resources/reference/{}/{name}", case.name), opts).map_err(err)?;
            zip.write_all(data).map_err(io)?;
        }
        let reference = files.iter().find(|f| f.0.ends_with("_ref.csv")).ok_or("no _ref.csv")?;
        let table = cross_check::Table::from_csv(&String::from_utf8_lossy(&reference.1))
            .map_err(|e| format!("{} case {}: {e}", spec.name, case.name))?;
        zip.start_file(format!("documentation/reference_{}.svg", case.name), opts).map_err(err)?;
        zip.write_all(super::plot::svg(&table, case.description).as_bytes()).map_err(io)?;
    }
    zip.finish().map_err(err)?;
    Ok(path)
}
