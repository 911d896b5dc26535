//! modelDescription.xml for FMI 2.0 co-simulation, written with quick-xml.

use crate::model::Model;
use crate::units::{self, Unit};
use crate::variables::{format_real, Access, Causality, EnumType, Initial, Var, Variability};
use quick_xml::events::{BytesDecl, Event};
use quick_xml::Writer;
use std::io;

/// Log categories every FMU of this project has, from the FMI layer.
pub const LOG_CATEGORIES_OF_LAYER: &[(&str, &str)] = &[
    ("logEvents", "Model events: a limit reached, a mode changed"),
    ("logStatusWarning", "Warnings: something is not quite right, the computation goes on"),
    ("logStatusDiscard", "A step the model could not complete (fmi2Discard), with the time and the reason"),
    ("logStatusError", "Errors: a call refused or failed, with the reason"),
    ("logStatusFatal", "Fatal errors: the instance can no longer be used"),
    ("logCalls", "Every call of the FMI interface, with the state it finds"),
    ("logAll", "Everything above"),
];

/// The whole modelDescription.xml, with its GUID.
pub fn model_description<M: Model>() -> Result<String, String> {
    let unguided = render::<M>("")?;
    render::<M>(&super::guid_of(&unguided))
}

pub(crate) fn causality(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
    }
}

pub(crate) fn variability(v: Variability) -> &'static str {
    match v {
        Variability::Constant => "constant",
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

pub(crate) fn initial(i: Initial) -> &'static str {
    match i {
        Initial::Exact => "exact",
        Initial::Approx => "approx",
        Initial::Calculated => "calculated",
    }
}

/// Value references by position within each base type, in declaration order.
pub fn value_references<M: Model>() -> Vec<u32> {
    let mut next = [0u32; 4];
    M::variables()
        .iter()
        .map(|v| {
            let slot = &mut next[v.base_type() as usize];
            let vr = *slot;
            *slot += 1;
            vr
        })
        .collect()
}

pub(crate) fn render<M: Model>(guid: &str) -> Result<String, String> {
    super::check_declarations::<M>()?;
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    write_document::<M>(&mut w, guid).map_err(|e| e.to_string())?;
    let mut text = String::from_utf8(w.into_inner()).map_err(|e| e.to_string())?;
    text.push('\n');
    Ok(text)
}

fn write_document<M: Model>(w: &mut Writer<Vec<u8>>, guid: &str) -> io::Result<()> {
    let info = &M::INFO;
    let vars = M::variables();
    let vrs = value_references::<M>();
    let model = M::default();
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    w.create_element("fmiModelDescription")
        .with_attribute(("fmiVersion", "2.0"))
        .with_attribute(("modelName", info.name))
        .with_attribute(("guid", guid))
        .with_attribute(("description", info.description))
        .with_attribute(("version", info.version))
        .with_attribute(("generationTool", concat!("powertrain ", env!("CARGO_PKG_VERSION"))))
        .with_attribute(("variableNamingConvention", "structured"))
        .with_attribute(("numberOfEventIndicators", "0"))
        .write_inner_content(|w| {
            // Each flag states what the code does: see crate::fmi2.
            w.create_element("CoSimulation")
                .with_attribute(("modelIdentifier", info.identifier))
                .with_attribute(("needsExecutionTool", "false"))
                .with_attribute(("canHandleVariableCommunicationStepSize", "true"))
                .with_attribute(("canInterpolateInputs", "false"))
                .with_attribute(("maxOutputDerivativeOrder", "0"))
                .with_attribute(("canRunAsynchronuously", "false"))
                .with_attribute(("canBeInstantiatedOnlyOncePerProcess", "false"))
                .with_attribute(("canNotUseMemoryManagementFunctions", "true"))
                .with_attribute(("canGetAndSetFMUstate", "true"))
                .with_attribute(("canSerializeFMUstate", "true"))
                .with_attribute(("providesDirectionalDerivative", "false"))
                .write_empty()?;
            write_units::<M>(w, vars, &[])?;
            write_types::<M>(w)?;
            write_log_categories::<M>(w)?;
            write_default_experiment::<M>(w)?;
            w.create_element("ModelVariables").write_inner_content(|w| {
                for (v, vr) in vars.iter().zip(&vrs) {
                    write_variable(w, v, *vr, &model)?;
                }
                Ok(())
            })?;
            write_structure(w, vars)?;
            Ok(())
        })?;
    Ok(())
}

pub(crate) fn write_units<M: Model>(
    w: &mut Writer<Vec<u8>>,
    vars: &[Var<M>],
    also: &[&'static Unit],
) -> io::Result<()> {
    let used: Vec<&Unit> = units::ALL
        .iter()
        .copied()
        .filter(|u| {
            also.iter().any(|a| std::ptr::eq(*a, *u))
                || vars.iter().any(|v| v.unit.is_some_and(|vu| std::ptr::eq(vu, *u)))
        })
        .collect();
    if used.is_empty() {
        return Ok(());
    }
    w.create_element("UnitDefinitions").write_inner_content(|w| {
        for u in used {
            w.create_element("Unit").with_attribute(("name", u.name)).write_inner_content(|w| {
                let exps = u.base.exponents();
                let texts: Vec<(&str, String)> =
                    exps.iter().filter(|(_, e)| *e != 0).map(|(n, e)| (*n, e.to_string())).collect();
                w.create_element("BaseUnit")
                    .with_attributes(texts.iter().map(|(n, e)| (*n, e.as_str())))
                    .write_empty()?;
                for d in u.display {
                    let mut el = w
                        .create_element("DisplayUnit")
                        .with_attribute(("name", d.name))
                        .with_attribute(("factor", format_real(d.factor).as_str()));
                    if d.offset != 0.0 {
                        el = el.with_attribute(("offset", format_real(d.offset).as_str()));
                    }
                    el.write_empty()?;
                }
                Ok(())
            })?;
        }
        Ok(())
    })?;
    Ok(())
}

pub(crate) fn write_log_categories<M: Model>(w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    w.create_element("LogCategories").write_inner_content(|w| {
        for (name, desc) in LOG_CATEGORIES_OF_LAYER.iter().chain(M::INFO.log_categories) {
            w.create_element("Category")
                .with_attribute(("name", *name))
                .with_attribute(("description", *desc))
                .write_empty()?;
        }
        Ok(())
    })?;
    Ok(())
}

pub(crate) fn write_default_experiment<M: Model>(w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    let info = &M::INFO;
    w.create_element("DefaultExperiment")
        .with_attribute(("startTime", format_real(info.default_start).as_str()))
        .with_attribute(("stopTime", format_real(info.default_stop).as_str()))
        .with_attribute(("stepSize", format_real(info.default_step).as_str()))
        .write_empty()?;
    Ok(())
}

/// `initial`, where it differs from the default the standard derives from causality (the same
/// rule in FMI 2.0 and 3.0).
pub(crate) fn explicit_initial<M>(v: &Var<M>) -> Option<&'static str> {
    let i = v.initial?;
    let default = match v.causality {
        Causality::Parameter => Some(Initial::Exact),
        Causality::CalculatedParameter | Causality::Output => Some(Initial::Calculated),
        _ => None,
    };
    (default != Some(i)).then(|| initial(i))
}

/// A min or max as written: integers without a decimal point.
pub(crate) fn bound<M>(v: &Var<M>, x: f64) -> String {
    if matches!(v.access, Access::Integer { .. }) {
        format!("{}", x as i64)
    } else {
        format_real(x)
    }
}

/// FMI 2.0, 2.2.8 and FMI 3.0, 2.4.8: the initial unknowns are the outputs with initial approx
/// or calculated and all calculated parameters. No dependency list: each may depend on every
/// parameter and input, which is the truth.
pub(crate) fn is_initial_unknown<M>(v: &Var<M>) -> bool {
    v.causality == Causality::CalculatedParameter
        || (v.causality == Causality::Output
            && matches!(v.initial, Some(Initial::Approx | Initial::Calculated)))
}

/// The enumeration types the variables use, each once, in the order they first appear: the
/// declarations are the only list of them.
pub(crate) fn enum_types<M: Model>() -> Vec<&'static EnumType> {
    let mut types: Vec<&'static EnumType> = Vec::new();
    for v in M::variables() {
        if let Access::Enumeration { ty, .. } = &v.access {
            if !types.iter().any(|t| std::ptr::eq(*t, *ty)) {
                types.push(ty);
            }
        }
    }
    types
}

fn write_types<M: Model>(w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    let types = enum_types::<M>();
    if types.is_empty() {
        return Ok(());
    }
    w.create_element("TypeDefinitions").write_inner_content(|w| {
        for t in types {
            w.create_element("SimpleType")
                .with_attribute(("name", t.name))
                .with_attribute(("description", t.description))
                .write_inner_content(|w| {
                    w.create_element("Enumeration").write_inner_content(|w| {
                        for (value, name, desc) in t.items {
                            w.create_element("Item")
                                .with_attribute(("name", *name))
                                .with_attribute(("value", value.to_string().as_str()))
                                .with_attribute(("description", *desc))
                                .write_empty()?;
                        }
                        Ok(())
                    })?;
                    Ok(())
                })?;
        }
        Ok(())
    })?;
    Ok(())
}

fn write_variable<M: Model>(w: &mut Writer<Vec<u8>>, v: &Var<M>, vr: u32, model: &M) -> io::Result<()> {
    let mut el = w
        .create_element("ScalarVariable")
        .with_attribute(("name", &*v.name))
        .with_attribute(("valueReference", vr.to_string().as_str()))
        .with_attribute(("description", v.description))
        .with_attribute(("causality", causality(v.causality)))
        .with_attribute(("variability", variability(v.variability)));
    if let Some(i) = explicit_initial(v) {
        el = el.with_attribute(("initial", i));
    }
    let start = v.has_start().then(|| v.format_value(model));
    el.write_inner_content(|w| {
        let (tag, declared) = match &v.access {
            Access::Real { .. } => ("Real", None),
            Access::Integer { .. } => ("Integer", None),
            Access::Enumeration { ty, .. } => ("Enumeration", Some(ty.name)),
            Access::Boolean { .. } => ("Boolean", None),
            Access::String { .. } => ("String", None),
        };
        let mut t = w.create_element(tag);
        if let Some(d) = declared {
            t = t.with_attribute(("declaredType", d));
        }
        if let Some(u) = v.unit {
            t = t.with_attribute(("unit", u.name));
        }
        if let Some(d) = v.display_unit {
            t = t.with_attribute(("displayUnit", d));
        }
        if let Some(lo) = v.min {
            t = t.with_attribute(("min", bound(v, lo).as_str()));
        }
        if let Some(hi) = v.max {
            t = t.with_attribute(("max", bound(v, hi).as_str()));
        }
        if let Some(s) = &start {
            t = t.with_attribute(("start", s.as_str()));
        }
        t.write_empty()?;
        Ok(())
    })?;
    Ok(())
}

fn write_structure<M: Model>(w: &mut Writer<Vec<u8>>, vars: &[Var<M>]) -> io::Result<()> {
    let index_of = |name: &str| vars.iter().position(|v| v.name == name).map(|i| i + 1);
    w.create_element("ModelStructure").write_inner_content(|w| {
        let outputs: Vec<(usize, &Var<M>)> =
            vars.iter().enumerate().filter(|(_, v)| v.causality == Causality::Output).collect();
        if !outputs.is_empty() {
            w.create_element("Outputs").write_inner_content(|w| {
                for (i, v) in &outputs {
                    let deps: Vec<String> =
                        v.depends_on.iter().filter_map(|d| index_of(d)).map(|i| i.to_string()).collect();
                    let kinds = vec!["dependent"; deps.len()].join(" ");
                    let mut el = w
                        .create_element("Unknown")
                        .with_attribute(("index", (i + 1).to_string().as_str()))
                        .with_attribute(("dependencies", deps.join(" ").as_str()));
                    if !deps.is_empty() {
                        el = el.with_attribute(("dependenciesKind", kinds.as_str()));
                    }
                    el.write_empty()?;
                }
                Ok(())
            })?;
        }
        let initial: Vec<usize> =
            vars.iter().enumerate().filter(|(_, v)| is_initial_unknown(v)).map(|(i, _)| i + 1).collect();
        if !initial.is_empty() {
            w.create_element("InitialUnknowns").write_inner_content(|w| {
                for i in &initial {
                    w.create_element("Unknown")
                        .with_attribute(("index", i.to_string().as_str()))
                        .write_empty()?;
                }
                Ok(())
            })?;
        }
        Ok(())
    })?;
    Ok(())
}
