//! Builds the release shared library of every FMU and packs it into build/<Name>.fmu (FMI 2.0)
//! and build/fmi3/<Name>.fmu (FMI 3.0, the same library), with the cross-check's vendor layout
//! of every FMU's first reference case under build/cross-check/;
//! with `--descriptions`, only rewrites the committed copies in modelDescription/ (and
//! modelDescription/fmi3/); with
//! `--references`, only reruns every reference case into data/reference/. Then the SSP system
//! files of the composite cars (`tools::ssp`) into build/ssp/, from the FMUs just packed; with
//! `--ssp`, only those, from the FMUs already in build/.
//!
//!     cargo run --release --bin package [-- --out DIR] [-- --native] [-- --descriptions] [-- --references] [-- --ssp]
//!
//! The released libraries are linked against glibc 2.17 with `cargo zigbuild` (zig as the
//! linker, from the Python package `ziglang` that scripts/setup.sh installs), so that they load
//! on RHEL 7 and 8, Ubuntu 18.04 and 20.04 and everything newer. `--native` packs the host
//! build instead (glibc 2.34 here), for development without zig.

use powertrain::tools::packaging::{
    all, cross_check_layout, pack, repository_root, write_references, Version,
};
use powertrain::tools::ssp;
use std::path::Path;
use std::path::PathBuf;
use std::process::{exit, Command};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let root = repository_root();
    if args.iter().any(|a| a == "--descriptions") {
        for spec in all() {
            for version in [Version::Fmi2, Version::Fmi3] {
                let xml = spec.description(version).unwrap_or_else(|e| fail(&e));
                let path = spec.committed_description(version);
                std::fs::create_dir_all(path.parent().unwrap_or(&root))
                    .and_then(|_| std::fs::write(&path, xml))
                    .unwrap_or_else(|e| fail(&format!("{}: {e}", path.display())));
                println!("wrote {}", path.display());
            }
        }
        return;
    }
    if args.iter().any(|a| a == "--references") {
        for spec in all() {
            for dir in write_references(&spec).unwrap_or_else(|e| fail(&e)) {
                println!("wrote {}", dir.display());
            }
        }
        return;
    }
    let out = args
        .iter()
        .position(|a| a == "--out")
        .and_then(|i| args.get(i + 1))
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("build"));
    if args.iter().any(|a| a == "--ssp") {
        return pack_systems(&out);
    }
    let target =
        std::env::var_os("CARGO_TARGET_DIR").map(PathBuf::from).unwrap_or_else(|| root.join("target"));
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let native = args.iter().any(|a| a == "--native");
    let specs = all();
    let mut cmd = Command::new(&cargo);
    let dir = if native {
        cmd.args(["build", "--release", "--quiet"]);
        target.join("release")
    } else {
        cmd.args(["zigbuild", "--release", "--quiet", "--target", &format!("{TRIPLE}.{GLIBC}")]);
        target.join(TRIPLE).join("release")
    };
    for spec in &specs {
        cmd.args(["-p", spec.package]);
    }
    let status = cmd.current_dir(&root).status().unwrap_or_else(|e| fail(&format!("cannot run cargo: {e}")));
    if !status.success() {
        fail(if native {
            "building the FMU libraries failed"
        } else {
            "building the FMU libraries against glibc 2.17 failed (cargo zigbuild and zig come from scripts/setup.sh; --native builds for this machine only)"
        });
    }
    for spec in specs {
        let lib = dir.join(format!("lib{}.so", spec.library));
        for version in [Version::Fmi2, Version::Fmi3] {
            let fmu = pack(&spec, version, &lib, &out.join(version.folder())).unwrap_or_else(|e| fail(&e));
            println!("{}", fmu.display());
            if let Some(dir) = cross_check_layout(&spec, version, &fmu, &out.join("cross-check"))
                .unwrap_or_else(|e| fail(&e))
            {
                println!("{}", dir.display());
            }
        }
    }
    pack_systems(&out);
}

/// The composite cars' system files, from the FMUs in `out`.
fn pack_systems(out: &Path) {
    for system in ssp::all() {
        let path = system.pack(out, &out.join("ssp")).unwrap_or_else(|e| fail(&e));
        println!("{}", path.display());
    }
}

/// linux64 binaries for glibc 2.17 and newer (the oldest glibc Rust's standard library supports).
const TRIPLE: &str = "x86_64-unknown-linux-gnu";
const GLIBC: &str = "2.17";

fn fail(msg: &str) -> ! {
    eprintln!("package: {msg}");
    exit(1)
}
