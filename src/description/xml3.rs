//! modelDescription.xml for FMI 3.0 co-simulation, from the same declarations as the FMI 2.0
//! one (`xml.rs`, whose helpers it shares). The differences are the standard's: one value
//! reference per variable (0 for the independent variable `time`, then the declarations in their
//! order, so appending one never renumbers), typed elements (Float64, Int32, Enumeration read as
//! Int64), dependencies by value reference, and the capability flags FMI 3.0 names. The
//! instantiation token is the FMI 2.0 GUID: the same declarations, the same binary.

use super::xml::{
    bound, causality, enum_types, explicit_initial, is_initial_unknown, variability,
    write_default_experiment, write_log_categories, write_units,
};
use crate::model::Model;
use crate::variables::{Access, Causality, Var};
use quick_xml::events::{BytesDecl, Event};
use quick_xml::Writer;
use std::io;

/// The value reference of the independent variable.
pub const TIME: u32 = 0;

/// FMI 3.0 value references, in declaration order: the first declaration is 1.
pub fn value_references<M: Model>() -> Vec<u32> {
    (1..=M::variables().len() as u32).collect()
}

/// The whole FMI 3.0 modelDescription.xml.
pub fn model_description<M: Model>() -> Result<String, String> {
    let token = super::guid::<M>()?;
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    write_document::<M>(&mut w, &token).map_err(|e| e.to_string())?;
    let mut text = String::from_utf8(w.into_inner()).map_err(|e| e.to_string())?;
    text.push('\n');
    Ok(text)
}

fn write_document<M: Model>(w: &mut Writer<Vec<u8>>, token: &str) -> io::Result<()> {
    let info = &M::INFO;
    let vars = M::variables();
    let model = M::default();
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    w.create_element("fmiModelDescription")
        .with_attribute(("fmiVersion", "3.0"))
        .with_attribute(("modelName", info.name))
        .with_attribute(("instantiationToken", token))
        .with_attribute(("description", info.description))
        .with_attribute(("version", info.version))
        .with_attribute(("generationTool", concat!("powertrain ", env!("CARGO_PKG_VERSION"))))
        .with_attribute(("variableNamingConvention", "structured"))
        .write_inner_content(|w| {
            // Each flag states what the code does: see crate::fmi3.
            w.create_element("CoSimulation")
                .with_attribute(("modelIdentifier", info.identifier))
                .with_attribute(("needsExecutionTool", "false"))
                .with_attribute(("canBeInstantiatedOnlyOncePerProcess", "false"))
                .with_attribute(("canGetAndSetFMUState", "true"))
                .with_attribute(("canSerializeFMUState", "true"))
                .with_attribute(("providesDirectionalDerivatives", "false"))
                .with_attribute(("providesAdjointDerivatives", "false"))
                .with_attribute(("providesPerElementDependencies", "false"))
                .with_attribute(("canHandleVariableCommunicationStepSize", "true"))
                .with_attribute(("maxOutputDerivativeOrder", "0"))
                .with_attribute(("providesIntermediateUpdate", "false"))
                .with_attribute(("mightReturnEarlyFromDoStep", "false"))
                .with_attribute(("canReturnEarlyAfterIntermediateUpdate", "false"))
                .with_attribute(("hasEventMode", "false"))
                .with_attribute(("providesEvaluateDiscreteStates", "false"))
                .write_empty()?;
            write_units::<M>(w, vars, &[&crate::units::SECOND])?;
            write_types::<M>(w)?;
            write_log_categories::<M>(w)?;
            write_default_experiment::<M>(w)?;
            w.create_element("ModelVariables").write_inner_content(|w| {
                w.create_element("Float64")
                    .with_attribute(("name", "time"))
                    .with_attribute(("valueReference", TIME.to_string().as_str()))
                    .with_attribute(("description", "Simulation time"))
                    .with_attribute(("causality", "independent"))
                    .with_attribute(("variability", "continuous"))
                    .with_attribute(("unit", "s"))
                    .write_empty()?;
                for (v, vr) in vars.iter().zip(value_references::<M>()) {
                    write_variable(w, v, vr, &model)?;
                }
                Ok(())
            })?;
            write_structure(w, vars)?;
            Ok(())
        })?;
    Ok(())
}

fn write_types<M: Model>(w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    let types = enum_types::<M>();
    if types.is_empty() {
        return Ok(());
    }
    w.create_element("TypeDefinitions").write_inner_content(|w| {
        for t in types {
            w.create_element("EnumerationType")
                .with_attribute(("name", t.name))
                .with_attribute(("description", t.description))
                .write_inner_content(|w| {
                    for (value, name, desc) in t.items {
                        w.create_element("Item")
                            .with_attribute(("name", *name))
                            .with_attribute(("value", value.to_string().as_str()))
                            .with_attribute(("description", *desc))
                            .write_empty()?;
                    }
                    Ok(())
                })?;
        }
        Ok(())
    })?;
    Ok(())
}

fn write_variable<M: Model>(w: &mut Writer<Vec<u8>>, v: &Var<M>, vr: u32, model: &M) -> io::Result<()> {
    let tag = match &v.access {
        Access::Real { .. } => "Float64",
        Access::Integer { .. } => "Int32",
        Access::Enumeration { .. } => "Enumeration",
        Access::Boolean { .. } => "Boolean",
        Access::String { .. } => "String",
    };
    let mut el = w
        .create_element(tag)
        .with_attribute(("name", &*v.name))
        .with_attribute(("valueReference", vr.to_string().as_str()))
        .with_attribute(("description", v.description))
        .with_attribute(("causality", causality(v.causality)))
        .with_attribute(("variability", variability(v.variability)));
    if let Some(i) = explicit_initial(v) {
        el = el.with_attribute(("initial", i));
    }
    if let Access::Enumeration { ty, .. } = &v.access {
        el = el.with_attribute(("declaredType", ty.name));
    }
    if let Some(u) = v.unit {
        el = el.with_attribute(("unit", u.name));
    }
    if let Some(d) = v.display_unit {
        el = el.with_attribute(("displayUnit", d));
    }
    if let Some(lo) = v.min {
        el = el.with_attribute(("min", bound(v, lo).as_str()));
    }
    if let Some(hi) = v.max {
        el = el.with_attribute(("max", bound(v, hi).as_str()));
    }
    let start = v.has_start().then(|| v.format_value(model));
    match (&v.access, &start) {
        // A String's start value is an element of its own in FMI 3.0.
        (Access::String { .. }, Some(s)) => el.write_inner_content(|w| {
            w.create_element("Start").with_attribute(("value", s.as_str())).write_empty()?;
            Ok(())
        })?,
        (_, Some(s)) => el.with_attribute(("start", s.as_str())).write_empty()?,
        (_, None) => el.write_empty()?,
    };
    Ok(())
}

fn write_structure<M: Model>(w: &mut Writer<Vec<u8>>, vars: &[Var<M>]) -> io::Result<()> {
    let vrs = value_references::<M>();
    let vr_of = |name: &str| vars.iter().position(|v| v.name == name).map(|i| vrs[i]);
    w.create_element("ModelStructure").write_inner_content(|w| {
        for (v, vr) in vars.iter().zip(&vrs) {
            if v.causality != Causality::Output {
                continue;
            }
            let deps: Vec<String> =
                v.depends_on.iter().filter_map(|d| vr_of(d)).map(|r| r.to_string()).collect();
            let mut el = w
                .create_element("Output")
                .with_attribute(("valueReference", vr.to_string().as_str()))
                .with_attribute(("dependencies", deps.join(" ").as_str()));
            if !deps.is_empty() {
                el =
                    el.with_attribute(("dependenciesKind", vec!["dependent"; deps.len()].join(" ").as_str()));
            }
            el.write_empty()?;
        }
        for (v, vr) in vars.iter().zip(&vrs) {
            if is_initial_unknown(v) {
                w.create_element("InitialUnknown")
                    .with_attribute(("valueReference", vr.to_string().as_str()))
                    .write_empty()?;
            }
        }
        Ok(())
    })?;
    Ok(())
}
