//! Builds the release shared library of every FMU and packs it into build/<Name>.fmu; with
//! `--descriptions`, only rewrites the committed copies in modelDescription/.
//!
//!     cargo run --release --bin package [-- --out DIR] [-- --descriptions]

use powertrain::tools::packaging::{all, pack, repository_root};
use std::path::PathBuf;
use std::process::{exit, Command};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let root = repository_root();
    if args.iter().any(|a| a == "--descriptions") {
        for spec in all() {
            let xml = (spec.model_description)().unwrap_or_else(|e| fail(&e));
            let path = root.join("modelDescription").join(format!("{}.xml", spec.name));
            std::fs::write(&path, xml).unwrap_or_else(|e| fail(&format!("{}: {e}", path.display())));
            println!("wrote {}", path.display());
        }
        return;
    }
    let out = args
        .iter()
        .position(|a| a == "--out")
        .and_then(|i| args.get(i + 1))
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("build"));
    let target =
        std::env::var_os("CARGO_TARGET_DIR").map(PathBuf::from).unwrap_or_else(|| root.join("target"));
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    for spec in all() {
        let status = Command::new(&cargo)
            .args(["build", "--release", "--quiet", "-p", spec.package])
            .current_dir(&root)
            .status()
            .unwrap_or_else(|e| fail(&format!("cannot run cargo: {e}")));
        if !status.success() {
            fail(&format!("building {} failed", spec.package));
        }
        let lib = target.join("release").join(format!("lib{}.so", spec.library));
        let fmu = pack(&spec, &lib, &out).unwrap_or_else(|e| fail(&e));
        println!("{}", fmu.display());
    }
}

fn fail(msg: &str) -> ! {
    eprintln!("package: {msg}");
    exit(1)
}
