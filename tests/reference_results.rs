//! The committed reference results in data/reference/ are what the models give now: a change of
//! the physics moves them and fails here, so it shows in review as a changed file. Regenerate
//! with `scripts/package.sh --references`.

use powertrain::tools::cross_check::{deviation, Table, STALE_TOLERANCE};
use powertrain::tools::packaging::{all, case_index};

#[test]
fn every_case_is_consistent_with_its_model() {
    for spec in all() {
        (spec.check_cases)().unwrap();
        assert!(!spec.cases.is_empty(), "{} has no reference case", spec.name);
    }
}

#[test]
fn committed_reference_results_are_current() {
    for spec in all() {
        let index = powertrain::tools::packaging::repository_root()
            .join("data/reference")
            .join(spec.name)
            .join("cases.txt");
        assert_eq!(
            std::fs::read_to_string(&index).unwrap_or_default(),
            case_index(&spec),
            "{} is stale",
            index.display()
        );
        for case in spec.cases {
            let committed = spec.committed_case(case).unwrap();
            let generated = (spec.case_files)(case, spec.resource_dir().as_deref()).unwrap();
            let names = |files: Vec<&String>| files.into_iter().cloned().collect::<Vec<_>>();
            let mut expected = names(generated.iter().map(|f| &f.0).collect());
            expected.sort();
            assert_eq!(
                names(committed.iter().map(|f| &f.0).collect()),
                expected,
                "{} {}",
                spec.name,
                case.name
            );
            for (name, text) in &generated {
                let old = &committed.iter().find(|f| &f.0 == name).unwrap().1;
                let old = String::from_utf8_lossy(old);
                let what = format!(
                    "data/reference/{}/{}/{name} is stale: run scripts/package.sh --references",
                    spec.name, case.name
                );
                if name.ends_with("_ref.csv") {
                    let moved =
                        deviation(&Table::from_csv(&old).unwrap(), &Table::from_csv(text).unwrap()).unwrap();
                    assert!(
                        moved <= STALE_TOLERANCE,
                        "{what} (moved by {moved:.1e} of an output's magnitude)"
                    );
                } else {
                    assert!(old == *text, "{what}");
                }
            }
        }
    }
}

#[test]
fn a_moved_reference_value_is_caught() {
    let spec = all().into_iter().find(|s| s.name == "Engine").unwrap();
    let case = &spec.cases[0];
    let committed = spec.committed_case(case).unwrap();
    let csv = committed.iter().find(|f| f.0.ends_with("_ref.csv")).unwrap();
    let reference = Table::from_csv(&String::from_utf8_lossy(&csv.1)).unwrap();
    let mut moved = reference.clone();
    // the largest torque, moved by 1e-8 of itself: ten times the tolerance
    let k = (0..moved.rows.len())
        .max_by(|&i, &j| moved.rows[i][1].abs().total_cmp(&moved.rows[j][1].abs()))
        .unwrap();
    moved.rows[k][1] *= 1.0 + 1e-8;
    assert!(deviation(&reference, &moved).unwrap() > STALE_TOLERANCE);
}
