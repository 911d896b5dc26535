//! The committed modelDescription/ files are what the code generates: an interface change shows
//! in review, and a stale copy fails here. Regenerate with
//! `cargo run --release --bin package -- --descriptions`.

use powertrain::tools::packaging::{all, repository_root};

#[test]
fn committed_model_descriptions_are_current() {
    for spec in all() {
        let generated = (spec.model_description)().unwrap();
        let path = repository_root().join("modelDescription").join(format!("{}.xml", spec.name));
        let committed = std::fs::read_to_string(&path).unwrap_or_default();
        assert!(
            generated == committed,
            "{} is stale: run `cargo run --release --bin package -- --descriptions` and commit it",
            path.display()
        );
    }
}

#[test]
fn documentation_pages_generate() {
    for spec in all() {
        let html = (spec.documentation)().unwrap();
        assert!(html.contains("<table>") && html.contains(spec.name));
    }
}
