//! Consistency rules of FMI 2.0 (sections 2.2.7 and 2.2.8) checked on a model's declarations, so
//! that a mistake in a declaration is a failing test, not an invalid FMU.

use crate::model::Model;
use crate::variables::{Access, Causality, Initial, Variability};
use std::collections::HashSet;

pub fn check_declarations<M: Model>() -> Result<(), String> {
    let vars = M::variables();
    let model = M::default();
    let mut names = HashSet::new();
    for v in vars {
        let here = |msg: &str| format!("variable '{}': {msg}", v.name);
        if !names.insert(&*v.name) {
            return Err(here("declared twice"));
        }
        if !is_structured_name(&v.name) {
            return Err(here("not a structured name (identifiers separated by dots)"));
        }
        if v.description.is_empty() {
            return Err(here("has no description"));
        }
        match (v.causality, v.variability) {
            (Causality::Parameter, Variability::Fixed | Variability::Tunable)
            | (Causality::CalculatedParameter, Variability::Fixed | Variability::Tunable)
            | (Causality::Input | Causality::Output, Variability::Discrete | Variability::Continuous)
            | (Causality::Local, _) => {}
            (c, va) => return Err(here(&format!("causality {c:?} with variability {va:?} is not allowed"))),
        }
        if v.variability == Variability::Continuous && !matches!(v.access, Access::Real { .. }) {
            return Err(here("only Real variables can be continuous"));
        }
        match (v.causality, v.initial) {
            (Causality::Parameter, Some(Initial::Exact)) => {}
            (
                Causality::CalculatedParameter | Causality::Output,
                Some(Initial::Calculated | Initial::Approx),
            ) => {}
            (Causality::Input, None) => {}
            (Causality::Local, _) => {}
            (c, i) => return Err(here(&format!("causality {c:?} with initial {i:?} is not allowed"))),
        }
        if let (Some(unit), Some(du)) = (v.unit, v.display_unit) {
            if unit.display_unit(du).is_none() {
                return Err(here(&format!("display unit '{du}' is not declared for unit '{}'", unit.name)));
            }
        }
        if let (Some(lo), Some(hi)) = (v.min, v.max) {
            if lo > hi {
                return Err(here("min is above max"));
            }
        }
        if v.has_start() {
            let value = match &v.access {
                Access::Real { get, .. } => Some(get.call(&model)),
                Access::Integer { get, .. } => Some(get.call(&model) as f64),
                Access::Enumeration { ty, get, .. } => {
                    if ty.item_name(get.call(&model)).is_none() {
                        return Err(here("start value is not an item of its enumeration"));
                    }
                    None
                }
                _ => None,
            };
            if let Some(x) = value {
                if !x.is_finite() || v.min.is_some_and(|lo| x < lo) || v.max.is_some_and(|hi| x > hi) {
                    return Err(here(&format!("start value {x} is outside [{:?}, {:?}]", v.min, v.max)));
                }
            }
        }
        for d in v.depends_on {
            match vars.iter().find(|u| u.name == *d) {
                Some(u) if u.causality == Causality::Input => {}
                _ => return Err(here(&format!("depends on '{d}', which is not an input"))),
            }
        }
        if !v.depends_on.is_empty() && v.causality != Causality::Output {
            return Err(here("only outputs declare dependencies"));
        }
    }
    Ok(())
}

fn is_structured_name(name: &str) -> bool {
    name.split('.').all(|part| {
        let mut chars = part.chars();
        matches!(chars.next(), Some(c) if c.is_ascii_alphabetic() || c == '_')
            && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
    })
}
