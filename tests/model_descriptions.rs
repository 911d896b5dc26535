//! The committed modelDescription/ files are what the code generates: an interface change shows
//! in review, and a stale copy fails here. Regenerate with
//! `cargo run --release --bin package -- --descriptions`.

use powertrain::tools::packaging::{all, repository_root, Version};

#[test]
fn committed_model_descriptions_are_current() {
    for spec in all() {
        for version in [Version::Fmi2, Version::Fmi3] {
            let generated = spec.description(version).unwrap();
            let path = spec.committed_description(version);
            let committed = std::fs::read_to_string(&path).unwrap_or_default();
            assert!(
                generated == committed,
                "{} is stale: run `cargo run --release --bin package -- --descriptions` and commit it",
                path.display()
            );
        }
    }
}

/// FMI 3.0: every variable has its own value reference, `time` is 0, the instantiation token is
/// the FMI 2.0 GUID (the same binary checks it), and every committed reference holds.
#[test]
fn fmi3_value_references_are_unique_and_unchanged() {
    let parse = |xml: &str| -> Vec<(String, u32)> {
        let vars = xml.split("<ModelVariables>").nth(1).unwrap().split("</ModelVariables>").next().unwrap();
        vars.split(" name=\"")
            .skip(1)
            .map(|s| {
                let name = s.split('"').next().unwrap().to_string();
                let vr = s.split("valueReference=\"").nth(1).unwrap().split('"').next().unwrap();
                (name, vr.parse().unwrap())
            })
            .collect()
    };
    for spec in all() {
        let xml = spec.description(Version::Fmi3).unwrap();
        let generated = parse(&xml);
        assert_eq!(generated[0], ("time".to_string(), 0), "{}: time first, at 0", spec.name);
        let mut seen = std::collections::HashMap::new();
        for (name, vr) in &generated {
            if let Some(other) = seen.insert(*vr, name) {
                panic!("{}: {name} and {other} share value reference {vr}", spec.name);
            }
        }
        let guid = spec.description(Version::Fmi2).unwrap();
        let guid = guid.split("guid=\"").nth(1).unwrap().split('"').next().unwrap();
        assert!(xml.contains(&format!("instantiationToken=\"{guid}\"")), "{}: token is the GUID", spec.name);
        let committed = parse(&std::fs::read_to_string(spec.committed_description(Version::Fmi3)).unwrap());
        for (name, vr) in &committed {
            let now = generated.iter().find(|(n, _)| n == name);
            assert_eq!(now.map(|(_, v)| *v), Some(*vr), "{}: {name} moved or went", spec.name);
        }
    }
}

#[test]
fn documentation_pages_generate() {
    for spec in all() {
        let html = (spec.documentation)().unwrap();
        assert!(html.contains("<table>") && html.contains(spec.name));
    }
}

/// No two variables of one FMU share a value reference within a base type (an Enumeration is
/// read and written as an Integer), and every committed variable keeps its reference: the
/// references follow from where each variable's group stands, so a slip in an FMU's order of
/// groups shows here by name, besides the staleness test above.
#[test]
fn value_references_are_unique_and_unchanged() {
    let parse = |xml: &str| -> Vec<(String, &'static str, u32)> {
        xml.split("<ScalarVariable ")
            .skip(1)
            .map(|s| {
                let attr = |a: &str| {
                    s.split(&format!("{a}=\"")).nth(1).unwrap().split('"').next().unwrap().to_string()
                };
                let body = s.split('>').nth(1).unwrap_or("");
                let kind = ["Real", "Integer", "Enumeration", "Boolean", "String"]
                    .into_iter()
                    .find(|k| body.trim_start().starts_with(&format!("<{k}")))
                    .unwrap();
                let base = if kind == "Enumeration" { "Integer" } else { kind };
                (attr("name"), base, attr("valueReference").parse().unwrap())
            })
            .collect()
    };
    for spec in all() {
        let generated = parse(&(spec.model_description)().unwrap());
        let mut seen = std::collections::HashMap::new();
        for (name, base, vr) in &generated {
            if let Some(other) = seen.insert((*base, *vr), name) {
                panic!("{}: {name} and {other} share {base} value reference {vr}", spec.name);
            }
        }
        let path = repository_root().join("modelDescription").join(format!("{}.xml", spec.name));
        let committed = parse(&std::fs::read_to_string(&path).unwrap());
        for (name, base, vr) in &committed {
            let now = generated.iter().find(|(n, ..)| n == name);
            assert_eq!(
                now.map(|(_, b, v)| (*b, *v)),
                Some((*base, *vr)),
                "{}: {name} moved or went",
                spec.name
            );
        }
    }
}
