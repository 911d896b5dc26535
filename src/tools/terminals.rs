//! FMI 3.0 terminals (`terminalsAndIcons/terminalsAndIcons.xml`): the physical connectors where a
//! chassis meets its machines, so that a tool which wires by terminal can build a composite car.
//! Nothing here is a second list of variables: a chassis connector `<place>.<member>` and the
//! component's variable `<member>` meet when their causalities are opposite and their units
//! agree, exactly as the SSP files wire them (a test holds the two together). A component FMU's
//! terminal is every member any chassis place meets; the terminal kind names the connector
//! (`powertrain.MotorPort`, `powertrain.BusPort`, `powertrain.EnginePort`) and the matching rule
//! is "bus": members are matched by name, and a member one side lacks stays unconnected.

use super::packaging::{spec, Port};
use crate::variables::Causality;
use quick_xml::events::{BytesDecl, Event};
use quick_xml::Writer;

/// Where a chassis meets a machine: the chassis, the place (its connectors' prefix) and the FMU
/// that sits there.
pub const PLACES: &[(&str, &str, &str)] = &[
    ("ElectricChassis", "EM1", "Motor"),
    ("ElectricChassis", "EM2", "Motor"),
    ("ElectricChassis", "battery", "Battery"),
    ("HybridChassis", "engine", "Engine"),
    ("HybridChassis", "EM", "Motor"),
    ("HybridChassis", "battery", "Battery"),
];

/// The connector each component FMU provides: its terminal's name and kind.
fn connector(component: &str) -> Option<(&'static str, &'static str)> {
    match component {
        "Motor" => Some(("MotorPort", "powertrain.MotorPort")),
        "Battery" => Some(("BusPort", "powertrain.BusPort")),
        "Engine" => Some(("EnginePort", "powertrain.EnginePort")),
        _ => None,
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct Terminal {
    pub name: String,
    pub kind: &'static str,
    pub description: String,
    /// (the FMU's variable, the member name it is matched by)
    pub members: Vec<(String, String)>,
}

fn interface(fmu: &str) -> Vec<Port> {
    spec(fmu).map(|s| (s.interface)()).unwrap_or_default()
}

fn opposite(a: Causality, b: Causality) -> bool {
    matches!((a, b), (Causality::Input, Causality::Output) | (Causality::Output, Causality::Input))
}

/// The members where a chassis place meets its component, in the component's declaration order.
pub fn meeting(chassis: &[Port], place: &str, component: &[Port]) -> Vec<String> {
    component
        .iter()
        .filter(|m| {
            chassis.iter().any(|c| {
                c.name.strip_prefix(place).and_then(|r| r.strip_prefix('.')) == Some(m.name.as_str())
                    && opposite(c.causality, m.causality)
                    && c.unit == m.unit
                    && c.kind == m.kind
            })
        })
        .map(|m| m.name.clone())
        .collect()
}

/// The terminals of the FMU named `fmu`: one per place of a chassis, one for a component that a
/// chassis place takes; none for the others.
pub fn terminals(fmu: &str) -> Vec<Terminal> {
    let mut out = Vec::new();
    for (chassis, place, component) in PLACES.iter().filter(|p| p.0 == fmu) {
        let Some((_, kind)) = connector(component) else { continue };
        let members = meeting(&interface(chassis), place, &interface(component));
        out.push(Terminal {
            name: place.to_string(),
            kind,
            description: format!("Where the {component} FMU at place {place} connects"),
            members: members.into_iter().map(|m| (format!("{place}.{m}"), m)).collect(),
        });
    }
    if let Some((name, kind)) = connector(fmu) {
        let own = interface(fmu);
        let met: Vec<String> = PLACES
            .iter()
            .filter(|p| p.2 == fmu)
            .flat_map(|(chassis, place, _)| meeting(&interface(chassis), place, &own))
            .collect();
        let members: Vec<(String, String)> =
            own.iter().filter(|v| met.contains(&v.name)).map(|v| (v.name.clone(), v.name.clone())).collect();
        if !members.is_empty() {
            out.push(Terminal {
                name: name.to_string(),
                kind,
                description: format!("The {fmu} FMU's connector to a chassis place"),
                members,
            });
        }
    }
    out
}

/// terminalsAndIcons.xml with the given terminals; None when there are none.
pub fn xml(terminals: &[Terminal]) -> Option<String> {
    if terminals.is_empty() {
        return None;
    }
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    let write = |w: &mut Writer<Vec<u8>>| -> std::io::Result<()> {
        w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
        w.create_element("fmiTerminalsAndIcons").with_attribute(("fmiVersion", "3.0")).write_inner_content(
            |w| {
                w.create_element("Terminals").write_inner_content(|w| {
                    for t in terminals {
                        w.create_element("Terminal")
                            .with_attribute(("name", t.name.as_str()))
                            .with_attribute(("matchingRule", "bus"))
                            .with_attribute(("terminalKind", t.kind))
                            .with_attribute(("description", t.description.as_str()))
                            .write_inner_content(|w| {
                                for (variable, member) in &t.members {
                                    w.create_element("TerminalMemberVariable")
                                        .with_attribute(("variableName", variable.as_str()))
                                        .with_attribute(("memberName", member.as_str()))
                                        .with_attribute(("variableKind", "signal"))
                                        .write_empty()?;
                                }
                                Ok(())
                            })?;
                    }
                    Ok(())
                })?;
                Ok(())
            },
        )?;
        Ok(())
    };
    write(&mut w).ok()?;
    let mut text = String::from_utf8(w.into_inner()).ok()?;
    text.push('\n');
    Some(text)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tools::ssp;

    /// Every connection the SSP files make between a chassis place and its component is a pair of
    /// terminal members with the same member name, and the other way round: the terminals say
    /// what the system files do.
    #[test]
    fn terminals_are_what_the_system_files_wire() {
        for system in ssp::all() {
            let chassis = &system.components.iter().find(|c| c.name == "chassis").unwrap().fmu;
            for c in &system.connections {
                let (chassis_end, other) =
                    if c.from.0 == "chassis" { (&c.from, &c.to) } else { (&c.to, &c.from) };
                let component = &system.components.iter().find(|x| x.name == other.0).unwrap().fmu;
                let place = chassis_end.1.split('.').next().unwrap();
                let ours = terminals(chassis);
                let t = ours
                    .iter()
                    .find(|t| t.name == place)
                    .unwrap_or_else(|| panic!("{chassis}: no terminal {place}"));
                assert!(
                    t.members.contains(&(chassis_end.1.clone(), other.1.clone())),
                    "{}: {} -> {} is not a member of terminal {place}",
                    system.name,
                    chassis_end.1,
                    other.1
                );
                let theirs = terminals(component);
                assert!(
                    theirs.iter().any(|t| t.members.iter().any(|m| m.1 == other.1)),
                    "{component}: {} is in no terminal",
                    other.1
                );
            }
            for t in terminals(chassis) {
                for (variable, member) in &t.members {
                    let wired = system.connections.iter().any(|c| {
                        (c.from.1 == *variable && c.to.1 == *member)
                            || (c.to.1 == *variable && c.from.1 == *member)
                    });
                    let placed = system.components.iter().any(|x| x.name == t.name);
                    assert!(wired || !placed, "{}: terminal member {variable} is not wired", system.name);
                }
            }
        }
    }

    #[test]
    fn only_the_fmus_with_connectors_have_terminals() {
        for name in ["ElectricVehicle", "HybridVehicle"] {
            assert!(terminals(name).is_empty() && xml(&terminals(name)).is_none());
        }
        let motor = terminals("Motor");
        assert_eq!(motor.len(), 1);
        for m in ["torque", "speed", "torqueReference", "dcVoltage", "electricPower", "maxElectricPower"] {
            assert!(motor[0].members.iter().any(|x| x.1 == m), "Motor terminal lacks {m}");
        }
        let names: Vec<String> = terminals("ElectricChassis").into_iter().map(|t| t.name).collect();
        assert_eq!(names, ["EM1", "EM2", "battery"]);
    }
}
