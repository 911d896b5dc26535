//! SSP 1.0 system files of the composite cars: `SystemStructure.ssd` (components, their
//! connectors, the connections, one parameter binding per component to an SSV file) and the FMUs
//! in `resources/`, zipped as `.ssp`. Connectors and their units come from the FMUs' own
//! declarations and the parameter values from the physics' data (the motors' inertia, mass and
//! torque constant), so a system file cannot disagree with the FMUs it wires.
//!
//! What the files need of an engine: FMI 2.0 co-simulation FMUs, Real connections, and parameter
//! bindings to external SSV files. A parameter of an FMI Enumeration type is written as
//! `ssv:Enumeration` only where a configuration needs a value other than the FMU's start value:
//! libcosim 0.0.6 ignores Enumeration variables and stops its host process on an ssv:Enumeration,
//! so the systems it runs (configurations 1 and 4) carry none.

use crate::model::Model;
use crate::models::battery::BatteryFmu;
use crate::models::hybrid_vehicle::HybridVehicle;
use crate::models::motor::MotorType;
use crate::physics::pm_motor::{MotorData, TMK0175_050, TMK0175_100};
use crate::tools::packaging::{self, FmuSpec, Port, PortType};
use crate::variables::{format_real, Causality};
use crate::vehicle::electric_car::TorqueSplit;
use crate::vehicle::hybrid_strategy::HybridStrategy;
use quick_xml::escape::escape;
use std::fmt::Write as _;
use std::fs;
use std::io::Write as _;
use std::path::{Path, PathBuf};

/// A parameter value in an SSV file.
#[derive(Clone, Debug, PartialEq)]
pub enum Param {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    /// An item name of the variable's enumeration type.
    Enumeration(&'static str),
}

/// One FMU of a system, with the parameters its SSV file sets.
#[derive(Clone, Debug)]
pub struct Component {
    pub name: &'static str,
    /// The FMU's name: `resources/<fmu>.fmu` in the archive.
    pub fmu: &'static str,
    pub parameters: Vec<(&'static str, Param)>,
}

/// A connection from an output of one component to an input of another.
#[derive(Clone, Debug)]
pub struct Connection {
    pub from: (&'static str, String),
    pub to: (&'static str, String),
}

impl Connection {
    pub fn new(from: (&'static str, &str), to: (&'static str, &str)) -> Self {
        Connection { from: (from.0, from.1.to_string()), to: (to.0, to.1.to_string()) }
    }
}

/// A system file: what the `.ssp` holds.
#[derive(Clone, Debug)]
pub struct System {
    pub name: String,
    pub description: String,
    pub components: Vec<Component>,
    pub connections: Vec<Connection>,
    /// Outputs declared as connectors though nothing reads them, for the engines that record
    /// connectors only (fmpy): what a user compares (the fuel, the pack's energy, the books).
    pub observed: Vec<(&'static str, &'static str)>,
    pub stop_time: f64,
}

/// A car of the design study of section 2.6 (Table 2.6.1): the motors at EM1 and EM2 and the
/// torque split.
#[derive(Clone, Copy, Debug)]
pub struct Configuration {
    pub number: u32,
    pub em1: MotorType,
    pub em2: Option<MotorType>,
    pub proportional: bool,
}

pub const CONFIGURATIONS: [Configuration; 6] = [
    Configuration { number: 1, em1: MotorType::Tmk0175_100, em2: None, proportional: false },
    Configuration {
        number: 2,
        em1: MotorType::Tmk0175_050,
        em2: Some(MotorType::Tmk0175_100),
        proportional: false,
    },
    Configuration {
        number: 3,
        em1: MotorType::Tmk0175_100,
        em2: Some(MotorType::Tmk0175_050),
        proportional: false,
    },
    Configuration {
        number: 4,
        em1: MotorType::Tmk0175_100,
        em2: Some(MotorType::Tmk0175_100),
        proportional: false,
    },
    Configuration {
        number: 5,
        em1: MotorType::Tmk0175_100,
        em2: Some(MotorType::Tmk0175_050),
        proportional: true,
    },
    Configuration {
        number: 6,
        em1: MotorType::Tmk0175_100,
        em2: Some(MotorType::Tmk0175_100),
        proportional: true,
    },
];

/// The ratio the system files start with (the monolithic car's default).
pub const TRANSMISSION_RATIO: f64 = 4.5;

fn data(m: MotorType) -> MotorData {
    match m {
        MotorType::Tmk0175_050 => TMK0175_050,
        _ => TMK0175_100,
    }
}

/// The composite electric car of a configuration: the ElectricChassis, one Motor FMU per motor
/// place, the Battery FMU; the chassis' internal step (20 ms) also for the motors, as the
/// monolithic car passes its own.
pub fn electric_car(c: &Configuration) -> System {
    let mut chassis = vec![("transmissionRatio", Param::Real(TRANSMISSION_RATIO))];
    if c.proportional {
        chassis.push(("strategyNumber", Param::Integer(TorqueSplit::Proportional as i32)));
    }
    // The driver's current request is in amperes of EM1, as in the monolithic car.
    chassis.push(("driver.torquePerAmpere", Param::Real(data(c.em1).k_m)));
    let mut components = Vec::new();
    let mut connections = Vec::new();
    let places = [("EM1", Some(c.em1)), ("EM2", c.em2)];
    for (place, motor) in places {
        let (connected, d) = (motor.is_some(), data(motor.unwrap_or(MotorType::Tmk0175_100)));
        chassis.push((
            if place == "EM1" { "EM1.connected" } else { "EM2.connected" },
            Param::Boolean(connected),
        ));
        let Some(m) = motor else { continue };
        let (j, mass) = if place == "EM1" { ("EM1.J", "EM1.mass") } else { ("EM2.J", "EM2.mass") };
        chassis.push((j, Param::Real(d.j)));
        chassis.push((mass, Param::Real(d.mass)));
        let mut parameters = vec![("internalStep", Param::Real(0.02))];
        if m != MotorType::Tmk0175_100 {
            parameters.push(("motorTypeNumber", Param::Integer(m as i32)));
        }
        components.push(Component { name: place, fmu: "Motor", parameters });
        connections.extend(motor_connections(place));
    }
    components.insert(0, Component { name: "chassis", fmu: "ElectricChassis", parameters: chassis });
    // The pack the monolithic car takes (the Battery FMU's defaults), written out so that a user
    // sees it and can change it in the SSV file; its resistance for the chassis, which gives each
    // motor the pack as a source with a resistance to balance its draw against.
    let mut pack = BatteryFmu::default();
    pack.initialize(&crate::model::Silent).expect("the default pack initializes (unit-tested)");
    components[0].parameters.push(("battery.resistance", Param::Real(pack.pack_resistance)));
    let battery = pack_parameters(&pack);
    components.push(Component { name: "battery", fmu: "Battery", parameters: battery });
    connections.push(Connection::new(("chassis", "battery.current"), ("battery", "current")));
    connections.push(Connection::new(("battery", "voltage"), ("chassis", "battery.voltage")));
    connections
        .push(Connection::new(("battery", "openCircuitVoltage"), ("chassis", "battery.openCircuitVoltage")));
    for n in ["maxPower", "minPower"] {
        connections
            .push(Connection { from: ("battery", n.to_string()), to: ("chassis", format!("battery.{n}")) });
    }
    let motors = match c.em2 {
        None => format!("one {}", label(c.em1)),
        Some(m2) => {
            format!("{} and {}, strategy {}", label(c.em1), label(m2), if c.proportional { 2 } else { 1 })
        }
    };
    System {
        name: format!("ElectricCar{}", c.number),
        description: format!(
            "The electric car of thesis chapter 2, configuration {} of Table 2.6.1 ({motors}), tau_T = {TRANSMISSION_RATIO}, as a composite of the ElectricChassis, Motor and Battery FMUs",
            c.number
        ),
        components,
        connections,
        observed: Vec::new(),
        stop_time: 1180.0,
    }
}

/// The composite parallel hybrid of chapter 3 with strategy `strategy`: the HybridChassis, the
/// Engine FMU, a Motor FMU on the belt, the Battery FMU, with the monolithic HybridVehicle's
/// machines and pack (`motor`: the TMK0175-050 it takes, or another preset).
/// The internal step of the composite hybrid's chassis and motor, s.
const COMPOSITE_STEP: f64 = 0.005;

pub fn hybrid_car(strategy: HybridStrategy, motor: MotorType) -> System {
    let car = HybridVehicle::default();
    let mut chassis = Vec::new();
    if strategy != car.car.split.strategy {
        chassis.push(("strategyNumber", Param::Integer(strategy as i32)));
    }
    let (engine, d) = (&car.engine, data(motor));
    chassis.extend([
        ("engine.J", Param::Real(engine.inertia)),
        ("engine.idleSpeed", Param::Real(engine.idle_speed)),
        ("EM.J", Param::Real(d.j)),
        ("EM.mass", Param::Real(d.mass)),
    ]);
    // The chassis and the motor step at 5 ms inside whatever communication step the master takes:
    // the composite's figures (README, tests) were measured so. (The monolithic car's own steps
    // are longer, HybridCar::automatic_step and automatic_transient_step; at a 10 ms communication
    // step one chassis step a communication step trails the pack's SOC by 1e-2 instead of 7e-3.)
    chassis.push(("internalStep", Param::Real(COMPOSITE_STEP)));
    let mut em = vec![("internalStep", Param::Real(COMPOSITE_STEP))];
    if motor != MotorType::Tmk0175_100 {
        em.push(("motorTypeNumber", Param::Integer(motor as i32)));
    }
    chassis.push(("battery.voltageScale", Param::Real(car.dc.voltage_scale)));
    let battery = pack_parameters(&car.dc.battery);
    let components = vec![
        Component { name: "chassis", fmu: "HybridChassis", parameters: chassis },
        Component { name: "engine", fmu: "Engine", parameters: Vec::new() },
        Component { name: "EM", fmu: "Motor", parameters: em },
        Component { name: "battery", fmu: "Battery", parameters: battery },
    ];
    // The chassis' names are `<component>.<the other FMU's name>`.
    let wires: [(&'static str, &[&str], &[&str]); 3] = [
        (
            "engine",
            &["throttle", "speed", "engineOn"],
            &["torque", "fullLoadTorque", "overrunTorque", "bestTorque"],
        ),
        (
            "EM",
            &["torqueReference", "speed", "dcVoltage", "maxElectricPower", "minElectricPower"],
            &["torque", "maxTorque", "minTorque", "electricPower", "temperature"],
        ),
        ("battery", &["current"], &["voltage", "SOC", "temperature", "maxPower", "minPower"]),
    ];
    let mut connections = Vec::new();
    for (other, to, from) in wires {
        for n in to {
            connections
                .push(Connection { from: ("chassis", format!("{other}.{n}")), to: (other, n.to_string()) });
        }
        for n in from {
            connections
                .push(Connection { from: (other, n.to_string()), to: ("chassis", format!("{other}.{n}")) });
        }
    }
    let number = strategy as i32;
    let name = if motor == MotorType::Tmk0175_050 {
        format!("HybridCar{number}")
    } else {
        format!("HybridCar{number}-{}", label(motor))
    };
    System {
        name,
        description: format!(
            "The parallel hybrid of thesis chapter 3 with strategy {number} ({}), a {} on the belt, as a composite of the HybridChassis, Engine, Motor and Battery FMUs",
            strategy.item(),
            label(motor)
        ),
        components,
        connections,
        observed: vec![
            ("chassis", "speed"),
            ("chassis", "referenceSpeed"),
            ("chassis", "distance"),
            ("chassis", "traceErrorMax"),
            ("chassis", "energyEngineShaft"),
            ("chassis", "shaftBalanceResidual"),
            ("engine", "fuelMass"),
            ("engine", "fuelEnergy"),
            ("engine", "positiveEnergy"),
            ("engine", "restarts"),
            ("EM", "energyElectric"),
            ("battery", "energyChemical"),
        ],
        stop_time: 1180.0,
    }
}

/// A pack's parameters as the Battery FMU's SSV file sets them: its size and initial charge
/// always, and every other Real parameter of the Battery's declarations whose value differs from
/// the Battery FMU's default (so a cell, its ratings or its thermal node come along by name).
fn pack_parameters(b: &BatteryFmu) -> Vec<(&'static str, Param)> {
    use crate::variables::{Access, Causality};
    let d = BatteryFmu::default();
    let mut p = vec![
        ("pack.nSeries", Param::Integer(b.n_series)),
        ("pack.nParallel", Param::Integer(b.n_parallel)),
        ("SOC0", Param::Real(b.soc0)),
    ];
    for v in BatteryFmu::variables() {
        let (std::borrow::Cow::Borrowed(name), Causality::Parameter, Access::Real { get, .. }) =
            (&v.name, v.causality, &v.access)
        else {
            continue;
        };
        if *name != "SOC0" && get.call(b) != get.call(&d) {
            p.push((name, Param::Real(get.call(b))));
        }
    }
    p
}

fn label(m: MotorType) -> &'static str {
    match m {
        MotorType::Tmk0175_050 => "TMK0175-050",
        MotorType::Tmk0175_100 => "TMK0175-100",
        MotorType::Custom => "custom motor",
    }
}

/// The chassis' connectors of motor place `place` wired to a Motor FMU of the same name.
fn motor_connections(place: &'static str) -> Vec<Connection> {
    // the chassis' names are `<place>.<Motor FMU name>`
    let chassis = |name: &str| format!("{place}.{name}");
    let to_motor =
        ["torqueReference", "speed", "dcVoltage", "dcResistance", "maxElectricPower", "minElectricPower"];
    let from_motor = ["torque", "maxTorque", "minTorque", "electricPower"];
    let mut c: Vec<Connection> = to_motor
        .iter()
        .map(|n| Connection { from: ("chassis", chassis(n)), to: (place, n.to_string()) })
        .collect();
    c.extend(
        from_motor.iter().map(|n| Connection { from: (place, n.to_string()), to: ("chassis", chassis(n)) }),
    );
    c
}

/// The hybrid's strategies, 1 to 5.
pub const STRATEGIES: [HybridStrategy; 5] = [
    HybridStrategy::PureIce,
    HybridStrategy::StartStop,
    HybridStrategy::FullHybrid,
    HybridStrategy::SimpleHybrid,
    HybridStrategy::FullHybridNoRegeneration,
];

/// Every system the packager builds: the electric car's six configurations, the hybrid's five
/// strategies, and the simple hybrid with the Motor FMU's default motor, TMK0175-100. None sets
/// an Enumeration: a strategy or a motor is chosen by its Integer twin (`strategyNumber`,
/// `motorTypeNumber`), which libcosim and Ecos set as they set any Integer.
pub fn all() -> Vec<System> {
    let mut systems: Vec<System> = CONFIGURATIONS.iter().map(electric_car).collect();
    systems.extend(STRATEGIES.iter().map(|s| hybrid_car(*s, MotorType::Tmk0175_050)));
    systems.push(hybrid_car(HybridStrategy::SimpleHybrid, MotorType::Tmk0175_100));
    systems
}

/// The name of every component's parameter set: Ecos applies the sets of the name given at
/// initialization (`init(parameter_set="default")`), so one name gives it all of them; libcosim and
/// fmpy apply every binding whatever its name.
pub const PARAMETER_SET: &str = "default";

impl System {
    /// Whether a system avoids what libcosim 0.0.6 cannot take (an ssv:Enumeration).
    pub fn runs_in_libcosim(&self) -> bool {
        !self.components.iter().flat_map(|c| &c.parameters).any(|(_, p)| matches!(p, Param::Enumeration(_)))
    }

    /// Checks the system against the FMUs' declarations: every connection from an output to an
    /// input of the same type, every input connected at most once, every parameter a parameter
    /// of its FMU with a value of its type.
    pub fn check(&self) -> Result<(), String> {
        let mut wired = Vec::new();
        for c in &self.connections {
            let from = self.port((c.from.0, &c.from.1))?;
            let to = self.port((c.to.0, &c.to.1))?;
            if from.causality != Causality::Output || to.causality != Causality::Input {
                return Err(format!(
                    "{}: {}.{} -> {}.{} is not output to input",
                    self.name, c.from.0, c.from.1, c.to.0, c.to.1
                ));
            }
            if from.kind != to.kind {
                return Err(format!(
                    "{}: {}.{} and {}.{} differ in type",
                    self.name, c.from.0, c.from.1, c.to.0, c.to.1
                ));
            }
            if wired.contains(&c.to) {
                return Err(format!("{}: {}.{} is connected twice", self.name, c.to.0, c.to.1));
            }
            wired.push(c.to.clone());
        }
        for (comp, name) in &self.observed {
            if self.port((comp, name))?.causality != Causality::Output {
                return Err(format!("{}: observed {comp}.{name} is not an output", self.name));
            }
        }
        for comp in &self.components {
            for (name, value) in &comp.parameters {
                let p = self.port((comp.name, name))?;
                if p.causality != Causality::Parameter {
                    return Err(format!("{}: {}.{name} is not a parameter", self.name, comp.name));
                }
                let ok = match (&p.kind, value) {
                    (PortType::Real, Param::Real(_))
                    | (PortType::Integer, Param::Integer(_))
                    | (PortType::Boolean, Param::Boolean(_)) => true,
                    (PortType::Enumeration { items, .. }, Param::Enumeration(item)) => items.contains(item),
                    _ => false,
                };
                if !ok {
                    return Err(format!(
                        "{}: {}.{name} = {value:?} does not fit its type",
                        self.name, comp.name
                    ));
                }
            }
        }
        Ok(())
    }

    fn spec(&self, component: &str) -> Result<FmuSpec, String> {
        let c = self
            .components
            .iter()
            .find(|c| c.name == component)
            .ok_or(format!("{}: no component {component}", self.name))?;
        packaging::spec(c.fmu).ok_or(format!("{}: no FMU {}", self.name, c.fmu))
    }

    fn port(&self, (component, name): (&str, &str)) -> Result<Port, String> {
        let spec = self.spec(component)?;
        (spec.interface)()
            .into_iter()
            .find(|p| p.name == name)
            .ok_or(format!("{}: {} ({}) has no variable {name}", self.name, component, spec.name))
    }

    /// SystemStructure.ssd.
    pub fn ssd(&self) -> Result<String, String> {
        self.check()?;
        let mut units: Vec<&'static str> = Vec::new();
        let mut x = String::new();
        x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
        x.push_str("<ssd:SystemStructureDescription xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\" xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\"");
        let _ = writeln!(
            x,
            " version=\"1.0\" name=\"{}\" generationTool=\"powertrain {}\">",
            escape(&self.name),
            env!("CARGO_PKG_VERSION")
        );
        let _ = writeln!(
            x,
            "  <ssd:System name=\"{}\" description=\"{}\">",
            escape(&self.name),
            escape(&self.description)
        );
        x.push_str("    <ssd:Elements>\n");
        for comp in &self.components {
            let _ = writeln!(
                x,
                "      <ssd:Component name=\"{}\" type=\"application/x-fmu-sharedlibrary\" source=\"resources/{}.fmu\">",
                comp.name, comp.fmu
            );
            // Only the connected variables are connectors: an engine reads the rest from the FMU.
            x.push_str("        <ssd:Connectors>\n");
            let mut seen: Vec<&str> = Vec::new();
            let ends = self
                .connections
                .iter()
                .flat_map(|c| [(c.from.0, c.from.1.as_str()), (c.to.0, c.to.1.as_str())]);
            for (element, connector) in ends.chain(self.observed.iter().copied()) {
                {
                    if element != comp.name || seen.contains(&connector) {
                        continue;
                    }
                    seen.push(connector);
                    let p = self.port((element, connector))?;
                    let kind = if p.causality == Causality::Input { "input" } else { "output" };
                    let _ =
                        write!(x, "          <ssd:Connector name=\"{}\" kind=\"{kind}\">", escape(connector));
                    match p.unit {
                        Some(u) if p.kind == PortType::Real => {
                            if !units.contains(&u) {
                                units.push(u);
                            }
                            let _ = write!(x, "<ssc:Real unit=\"{}\"/>", escape(u));
                        }
                        _ => {
                            let _ = write!(x, "<ssc:{}/>", p.kind.ssp_name());
                        }
                    }
                    x.push_str("</ssd:Connector>\n");
                }
            }
            x.push_str("        </ssd:Connectors>\n");
            if !comp.parameters.is_empty() {
                x.push_str("        <ssd:ParameterBindings>\n");
                let _ = writeln!(
                    x,
                    "          <ssd:ParameterBinding type=\"application/x-ssp-parameter-set\" source=\"resources/{}.ssv\"/>",
                    comp.name
                );
                x.push_str("        </ssd:ParameterBindings>\n");
            }
            x.push_str("      </ssd:Component>\n");
        }
        x.push_str("    </ssd:Elements>\n    <ssd:Connections>\n");
        for c in &self.connections {
            let _ = writeln!(
                x,
                "      <ssd:Connection startElement=\"{}\" startConnector=\"{}\" endElement=\"{}\" endConnector=\"{}\"/>",
                c.from.0,
                escape(&c.from.1),
                c.to.0,
                escape(&c.to.1)
            );
        }
        x.push_str("    </ssd:Connections>\n  </ssd:System>\n");
        // The units the connectors name, in SI base-unit exponents.
        x.push_str("  <ssd:Units>\n");
        for u in units {
            let unit = crate::units::ALL.iter().find(|x| x.name == u).ok_or(format!("unknown unit {u}"))?;
            let exponents: String = unit
                .base
                .exponents()
                .iter()
                .filter(|e| e.1 != 0)
                .map(|(n, e)| format!(" {n}=\"{e}\""))
                .collect();
            let _ = writeln!(x, "    <ssc:Unit name=\"{}\"><ssc:BaseUnit{exponents}/></ssc:Unit>", escape(u));
        }
        x.push_str("  </ssd:Units>\n");
        let _ = writeln!(
            x,
            "  <ssd:DefaultExperiment startTime=\"0\" stopTime=\"{}\"/>",
            format_real(self.stop_time)
        );
        x.push_str("</ssd:SystemStructureDescription>\n");
        Ok(x)
    }

    /// The SSV file of one component.
    pub fn ssv(&self, comp: &Component) -> String {
        let mut x = String::new();
        x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
        let _ = writeln!(
            x,
            "<ssv:ParameterSet xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" version=\"1.0\" name=\"{PARAMETER_SET}\">"
        );
        x.push_str("  <ssv:Parameters>\n");
        for (name, value) in &comp.parameters {
            let v = match value {
                Param::Real(v) => format!("<ssv:Real value=\"{}\"/>", format_real(*v)),
                Param::Integer(v) => format!("<ssv:Integer value=\"{v}\"/>"),
                Param::Boolean(v) => format!("<ssv:Boolean value=\"{v}\"/>"),
                Param::Enumeration(v) => format!("<ssv:Enumeration value=\"{}\"/>", escape(*v)),
            };
            let _ = writeln!(x, "    <ssv:Parameter name=\"{}\">{v}</ssv:Parameter>", escape(*name));
        }
        x.push_str("  </ssv:Parameters>\n</ssv:ParameterSet>\n");
        x
    }

    /// Writes `<out>/<name>.ssp` with the FMUs taken from `fmus` (where the packager put them).
    pub fn pack(&self, fmus: &Path, out: &Path) -> Result<PathBuf, String> {
        let ssd = self.ssd()?;
        fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
        let path = out.join(format!("{}.ssp", self.name));
        let file = fs::File::create(&path).map_err(|e| format!("{}: {e}", path.display()))?;
        let mut zip = zip::ZipWriter::new(file);
        let opts = zip::write::SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Deflated)
            .last_modified_time(zip::DateTime::default());
        let err = |e: zip::result::ZipError| e.to_string();
        let io = |e: std::io::Error| e.to_string();
        zip.start_file("SystemStructure.ssd", opts).map_err(err)?;
        zip.write_all(ssd.as_bytes()).map_err(io)?;
        let mut packed = Vec::new();
        for comp in &self.components {
            if !packed.contains(&comp.fmu) {
                packed.push(comp.fmu);
                let src = fmus.join(format!("{}.fmu", comp.fmu));
                let data = fs::read(&src)
                    .map_err(|e| format!("{}: {e} (the FMUs are packed first)", src.display()))?;
                // already compressed
                zip.start_file(
                    format!("resources/{}.fmu", comp.fmu),
                    opts.compression_method(zip::CompressionMethod::Stored),
                )
                .map_err(err)?;
                zip.write_all(&data).map_err(io)?;
            }
            if !comp.parameters.is_empty() {
                zip.start_file(format!("resources/{}.ssv", comp.name), opts).map_err(err)?;
                zip.write_all(self.ssv(comp).as_bytes()).map_err(io)?;
            }
        }
        zip.finish().map_err(err)?;
        Ok(path)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_system_fits_the_fmus_it_wires() {
        for s in all() {
            s.check().unwrap();
            let ssd = s.ssd().unwrap();
            let wire =
                if s.name.starts_with("Electric") { "EM1.torqueReference" } else { "EM.torqueReference" };
            assert!(ssd.contains(&format!("startConnector=\"{wire}\"")), "{ssd}");
        }
        // No system sets an Enumeration: libcosim and Ecos take every one.
        assert!(all().iter().all(|s| s.runs_in_libcosim()));
    }

    #[test]
    fn a_wrong_wire_or_parameter_is_found() {
        let mut s = electric_car(&CONFIGURATIONS[0]);
        s.connections.push(Connection::new(("battery", "voltage"), ("EM1", "speed")));
        assert!(s.check().unwrap_err().contains("EM1.speed is connected twice"));
        let mut s = electric_car(&CONFIGURATIONS[0]);
        s.connections[0].to = ("EM1", "torque".into());
        assert!(s.check().unwrap_err().contains("not output to input"));
        let mut s = electric_car(&CONFIGURATIONS[0]);
        s.components[1].parameters.push(("motorType", Param::Enumeration("TMK9999")));
        assert!(s.check().unwrap_err().contains("does not fit"));
        s.components[1].parameters.pop();
        s.components[1].parameters.push(("torque", Param::Real(1.0)));
        assert!(s.check().unwrap_err().contains("not a parameter"));
    }

    #[test]
    fn the_chassis_carries_the_motors_of_its_configuration() {
        let s = electric_car(&CONFIGURATIONS[1]);
        let chassis = &s.components[0].parameters;
        assert!(chassis.contains(&("EM1.mass", Param::Real(TMK0175_050.mass))));
        assert!(chassis.contains(&("EM2.J", Param::Real(TMK0175_100.j))));
        assert!(chassis.contains(&("driver.torquePerAmpere", Param::Real(TMK0175_050.k_m))));
        let em1 = s.components.iter().find(|c| c.name == "EM1").unwrap();
        assert!(em1.parameters.contains(&("motorTypeNumber", Param::Integer(MotorType::Tmk0175_050 as i32))));
    }

    #[test]
    fn the_hybrid_is_wired_to_its_machines_and_pack_and_declares_what_fmpy_records() {
        let s = hybrid_car(HybridStrategy::FullHybrid, MotorType::Tmk0175_050);
        assert_eq!(s.name, "HybridCar3");
        // 3 + 4 engine, 5 + 5 motor, 1 + 5 battery connectors, each input once (checked)
        assert_eq!(s.connections.len(), 23);
        s.check().unwrap();
        let chassis = &s.components[0].parameters;
        assert!(chassis.contains(&("strategyNumber", Param::Integer(HybridStrategy::FullHybrid as i32))));
        assert!(chassis.contains(&("EM.J", Param::Real(TMK0175_050.j))));
        let em = s.components.iter().find(|c| c.name == "EM").unwrap();
        assert!(em.parameters.contains(&("motorTypeNumber", Param::Integer(MotorType::Tmk0175_050 as i32))));
        let ssd = s.ssd().unwrap();
        assert!(ssd.contains("<ssd:Connector name=\"fuelMass\" kind=\"output\">"), "{ssd}");
        assert!(ssd.contains("<ssd:Connector name=\"engineOn\" kind=\"input\"><ssc:Boolean/>"), "{ssd}");
        let mut wrong = s.clone();
        wrong.observed.push(("engine", "throttle"));
        assert!(wrong.check().unwrap_err().contains("not an output"));
        // the default strategy is not written
        let simple = hybrid_car(HybridStrategy::SimpleHybrid, MotorType::Tmk0175_100);
        assert!(!simple.components[0].parameters.iter().any(|(n, _)| *n == "strategyNumber"));
        assert!(simple.runs_in_libcosim());
    }
}
