//! The Engine FMU's model: the map-based combustion engine (`combustion`) with its fuel
//! accounting, idle, start&stop and over-running torque, its variables declared once.

use crate::cases::{Case, Shape::*, Signal};
use crate::model::{Env, Model, ModelInfo, StepError};
use crate::numerics::table::LastLookup;
use crate::physics::combustion::{closed_throttle_torque, pme, EngineMaps, FuelModel};
use crate::units::*;
use crate::variables::{Text, Var};
use crate::{boolean, enumeration, fmi_enum, integer, real, string};
use serde::{Deserialize, Serialize};
use std::path::PathBuf;
use std::sync::Arc;
use std::sync::LazyLock;

fmi_enum! {
    pub enum FuelChoice: FUEL_MODEL = "FuelModel", "Where the fuel consumption comes from" {
        Map = 1, "map", "BSFC map over speed and pme, bilinear, clamped at its edges (thesis 3.4)";
        Willans = 2, "willans", "Willans line: T = e T_fuel - (T0 + T2 w^2)";
    }
}

fmi_enum! {
    pub enum OverrunModel: OVERRUN_MODEL = "OverrunModel", "The resistant torque when the engine is driven with the throttle closed or switched off" {
        Fraction = 1, "fraction", "overrun.fraction of the wide-open-throttle torque (the thesis studies 0, 10 % and 22 %)";
        ClosedThrottle = 2, "closedThrottle", "ADVISOR's closed-throttle motoring correlation for this displacement";
    }
}

fmi_enum! {
    pub enum EngineMap: ENGINE_MAP = "EngineMap", "Which engine's maps the FMU reads from its resources when map.bsfcFile and map.torqueFile are empty" {
        Si41 = 1, "FC_SI41", "ADVISOR's FC_SI41: 1991 Geo Metro 1.0 L, 41 kW, best BSFC 248 g/kWh (34 %)";
        Insight = 2, "FC_INSIGHT", "ADVISOR's FC_INSIGHT: Honda Insight 1.0 L VTEC-E lean burn, 50 kW, best BSFC 213 g/kWh (40 %), ANL test data";
    }
}

impl EngineMap {
    /// The stem of its resource files, `<stem>_bsfc.csv` and `<stem>_max_torque.csv`.
    fn stem(self) -> &'static str {
        match self {
            EngineMap::Si41 => "fc_si41",
            EngineMap::Insight => "fc_insight",
        }
    }
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct EngineFmu {
    // parameters
    pub fuel_model: FuelChoice,
    pub willans: Willans,
    pub displacement: f64,
    pub strokes: i32,
    pub lhv: f64,
    pub density: f64,
    pub inertia: f64,
    pub idle_fuel_on: bool,
    pub idle_fuel_rate: f64,
    pub idle_speed: f64,
    pub stall_speed: f64,
    pub overrun_model: OverrunModel,
    pub overrun_fraction: f64,
    pub restart_fuel: f64,
    pub bsfc_file: Text,
    pub wot_file: Text,
    pub map_choice: EngineMap,
    // inputs
    pub throttle: f64,
    pub omega: f64,
    pub on: bool,
    // from the parameters
    pub maps: Option<Arc<EngineMaps>>,
    /// The full-load curve's last lookup: the car asks it four to six times a piece, mostly at
    /// one speed.
    #[serde(skip)]
    pub wot_lookup: LastLookup,
    pub w_max: f64,
    pub best_efficiency: f64,
    // states
    pub was_on: bool,
    pub stalled: bool,
    pub restarts: i32,
    pub fuel_mass: f64,
    pub fuel_energy: f64,
    pub positive_energy: f64,
    pub overrun_energy: f64,
    // outputs
    pub out: Point,
    pub fuel_volume: f64,
    pub reach: Reach,
}

/// What a controller outside the engine needs to decide its torque and whether to run it, at
/// the present speed (or the idle speed, below it): the car's strategy reads these.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Reach {
    /// Wide-open-throttle torque, running or not.
    pub full_load: f64,
    /// Resisting torque (<= 0) at the present speed, throttle closed or switched off.
    pub overrun: f64,
    /// Torque of best efficiency between 0 and full load (equation 3.6.14 without bounds).
    pub best: f64,
}

/// Willans-line parameters: T = e T_fuel - (t0 + t2 w^2).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Willans {
    pub e: f64,
    pub t0: f64,
    pub t2: f64,
}

/// The operating point with the inputs as they are now.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Point {
    pub torque: f64,
    pub max_torque: f64,
    pub pme: f64,
    pub power: f64,
    pub fuel_flow: f64,
    pub bsfc: f64,
    pub efficiency: f64,
    pub fuel_power: f64,
    pub stalled: bool,
}

impl Default for EngineFmu {
    fn default() -> Self {
        EngineFmu {
            fuel_model: FuelChoice::Map,
            willans: Willans { e: 0.330, t0: 8.05, t2: 2.25e-5 },
            displacement: 1.0e-3,
            strokes: 4,
            lhv: 42.6e6,
            density: 749.0,
            inertia: 0.1,
            idle_fuel_on: true,
            // The Willans line at 800 rpm and zero brake torque: w T0(w) / (e H_L).
            idle_fuel_rate: 4.89e-5,
            idle_speed: 800.0 * std::f64::consts::PI / 30.0,
            stall_speed: 50.0,
            overrun_model: OverrunModel::Fraction,
            overrun_fraction: 0.10,
            restart_fuel: 0.0,
            bsfc_file: "".into(),
            wot_file: "".into(),
            map_choice: EngineMap::Si41,
            throttle: 0.0,
            omega: 800.0 * std::f64::consts::PI / 30.0,
            on: true,
            maps: None,
            wot_lookup: LastLookup::default(),
            w_max: 596.9,
            best_efficiency: 0.0,
            was_on: true,
            stalled: false,
            restarts: 0,
            fuel_mass: 0.0,
            fuel_energy: 0.0,
            positive_energy: 0.0,
            overrun_energy: 0.0,
            out: Point::default(),
            fuel_volume: 0.0,
            reach: Reach::default(),
        }
    }
}

impl EngineFmu {
    pub fn fuel_model(&self) -> FuelModel {
        match self.fuel_model {
            FuelChoice::Willans => {
                FuelModel::Willans { e: self.willans.e, t0: self.willans.t0, t2: self.willans.t2 }
            }
            FuelChoice::Map => FuelModel::Map,
        }
    }

    pub fn overrun_torque(&self, maps: &EngineMaps) -> f64 {
        if self.omega <= 0.0 {
            return 0.0;
        }
        match self.overrun_model {
            OverrunModel::ClosedThrottle => closed_throttle_torque(self.omega, self.displacement, self.w_max),
            OverrunModel::Fraction => -self.overrun_fraction * self.wot_lookup.eval(&maps.wot, self.omega),
        }
    }

    /// The operating point of the held inputs: constant over a step, so every integral of it is exact.
    pub fn point(&self) -> Point {
        let Some(maps) = &self.maps else {
            return Point::default();
        };
        let w = self.omega;
        let wot = self.wot_lookup.eval(&maps.wot, w);
        let mut p = Point::default();
        if !self.on {
            // Switched off (start&stop, or driven through the belt): it only resists.
            p.torque = self.overrun_torque(maps);
        } else if w < self.stall_speed {
            // Stalled: neither torque nor fuel out of nothing; the flag tells the driveline.
            p.stalled = true;
        } else if self.throttle > 0.0 {
            p.max_torque = wot;
            p.torque = self.throttle * wot;
            p.pme = pme(p.torque, self.displacement, self.strokes);
            p.power = p.torque * w;
            let (flow, bsfc) = self.fuel_model().fuel(maps, p.torque, w, p.pme, self.lhv);
            // Fired, it burns at least what it burns idling: below the map's lowest torque the
            // map's power times BSFC falls to nothing with the torque, where the engine's own
            // friction still has to be fed.
            let floor = if self.idle_fuel_on { self.idle_fuel_rate } else { 0.0 };
            p.fuel_flow = flow.max(floor);
            p.bsfc = if flow >= floor { bsfc } else { p.fuel_flow / p.power };
        } else {
            p.max_torque = wot;
            // Closed throttle: idling at or below the idle speed, engine braking above it.
            p.torque = if w > self.idle_speed { self.overrun_torque(maps) } else { 0.0 };
            p.fuel_flow = if self.idle_fuel_on { self.idle_fuel_rate } else { 0.0 };
        }
        if p.torque != 0.0 {
            p.pme = pme(p.torque, self.displacement, self.strokes);
        }
        p.power = p.torque * w;
        p.fuel_power = p.fuel_flow * self.lhv;
        if p.power > 0.0 && p.fuel_power > 0.0 {
            p.efficiency = p.power / p.fuel_power;
        }
        p
    }

    fn load_maps(&self, env: &dyn Env) -> Result<EngineMaps, String> {
        let resource = |name: &str| -> Result<PathBuf, String> {
            let dir = env.resource_dir().ok_or(
                "the engine reads its default maps from the FMU's resources, but no fmuResourceLocation was given",
            )?;
            Ok(dir.join(name))
        };
        let stem = self.map_choice.stem();
        let bsfc = if self.bsfc_file.is_empty() {
            resource(&format!("{stem}_bsfc.csv"))?
        } else {
            PathBuf::from(&*self.bsfc_file)
        };
        let wot = if self.wot_file.is_empty() {
            resource(&format!("{stem}_max_torque.csv"))?
        } else {
            PathBuf::from(&*self.wot_file)
        };
        EngineMaps::from_csv(&*env.table(&bsfc)?, &*env.table(&wot)?, self.displacement, self.strokes)
    }
}

static VARS: LazyLock<Vec<Var<EngineFmu>>> = LazyLock::new(|| {
    type E = EngineFmu;
    const INPUTS: &[&str] = &["throttle", "speed", "engineOn"];
    vec![
        enumeration!(E, "fuelModel", fuel_model)
            .parameter()
            .describe("BSFC map (thesis 3.4) or Willans line"),
        real!(E, "willans.e", willans.e)
            .parameter()
            .display(&ONE, "%")
            .range(0.01, 1.0)
            .describe("Willans line: indicated efficiency e"),
        real!(E, "willans.T0", willans.t0)
            .parameter()
            .unit(&NEWTON_METRE)
            .min(0.0)
            .describe("Willans line: friction torque at standstill"),
        real!(E, "willans.T2", willans.t2)
            .parameter()
            .unit(&N_M_S2)
            .min(0.0)
            .describe("Willans line: friction torque rising with speed squared"),
        real!(E, "displacement", displacement)
            .parameter()
            .display(&CUBIC_METRE, "l")
            .range(1e-5, 0.1)
            .describe("Total displacement V of equation 3.4.1"),
        integer!(E, "strokes", strokes)
            .parameter()
            .range(2.0, 4.0)
            .describe("2 or 4 strokes (i = 1 or 2 in equation 3.4.1)"),
        real!(E, "fuel.lowerHeatingValue", lhv)
            .parameter()
            .display(&J_PER_KG, "MJ/kg")
            .min(1e6)
            .describe("Lower heating value H_L of the fuel (equation 3.4.4)"),
        real!(E, "fuel.density", density)
            .parameter()
            .unit(&KG_PER_CUBIC_METRE)
            .range(100.0, 2000.0)
            .describe("Fuel density, for the fuel volume"),
        real!(E, "inertia", inertia)
            .parameter()
            .unit(&KG_M2)
            .min(0.0)
            .describe("Rotating inertia of the engine, for the driveline that owns the speed"),
        boolean!(E, "idle.fuelOn", idle_fuel_on)
            .parameter()
            .describe("Count idle fuel (engine on, no positive power): the thesis' switch"),
        real!(E, "idle.fuelRate", idle_fuel_rate)
            .parameter()
            .display(&KG_PER_SECOND, "g/s")
            .min(0.0)
            .describe("Fuel flow with the engine on and no positive brake power"),
        real!(E, "idle.speed", idle_speed).parameter().display(&RAD_PER_SECOND, "rpm").min(0.0).describe(
            "Idle speed: with the throttle closed the engine idles at or below it and brakes above it",
        ),
        real!(E, "stallSpeed", stall_speed)
            .parameter()
            .display(&RAD_PER_SECOND, "rpm")
            .min(0.0)
            .describe("Below this speed a running engine stalls: no torque, no fuel, the stalled flag"),
        enumeration!(E, "overrun.model", overrun_model).parameter().describe(
            "Resistant torque in over-running: a fraction of the WOT torque, or the closed-throttle curve",
        ),
        real!(E, "overrun.fraction", overrun_fraction)
            .parameter()
            .display(&ONE, "%")
            .range(0.0, 1.0)
            .describe("Over-running resistant torque as a fraction of the wide-open-throttle torque"),
        real!(E, "fuel.perRestart", restart_fuel)
            .parameter()
            .display(&KILOGRAM, "g")
            .min(0.0)
            .describe("Fuel used by each restart (start&stop); the thesis leaves it out for lack of data"),
        string!(E, "map.bsfcFile", bsfc_file)
            .parameter()
            .describe("CSV of the BSFC map (g/kWh over speed and torque); empty: map.engine's from resources/"),
        string!(E, "map.torqueFile", wot_file)
            .parameter()
            .describe("CSV of the wide-open-throttle torque; empty: map.engine's from resources/"),
        real!(E, "throttle", throttle)
            .input()
            .display(&ONE, "%")
            .range(0.0, 1.0)
            .describe("Throttle: 0 closed, 1 wide open"),
        real!(E, "speed", omega)
            .input()
            .display(&RAD_PER_SECOND, "rpm")
            .range(0.0, 1200.0)
            .describe("Engine speed, from the driveline that owns the inertia"),
        boolean!(E, "engineOn", on)
            .input()
            .describe("Engine running (false: switched off by start&stop, it only resists when turned)"),
        real!(E, "torque", out.torque)
            .output()
            .unit(&NEWTON_METRE)
            .depends_on(INPUTS)
            .describe("Brake torque; negative in over-running"),
        real!(E, "maxTorque", out.max_torque)
            .output()
            .unit(&NEWTON_METRE)
            .depends_on(INPUTS)
            .describe("Wide-open-throttle torque at this speed (0 when off or stalled)"),
        real!(E, "pme", out.pme)
            .output()
            .display(&PASCAL, "bar")
            .depends_on(INPUTS)
            .describe("Brake mean effective pressure, equation 3.4.1"),
        real!(E, "power", out.power)
            .output()
            .display(&WATT, "kW")
            .depends_on(INPUTS)
            .describe("Brake power, torque * speed"),
        real!(E, "fuelMassFlow", out.fuel_flow)
            .output()
            .display(&KG_PER_SECOND, "g/s")
            .depends_on(INPUTS)
            .describe("Fuel mass flow, equation 3.4.2 (idle rate with no positive power)"),
        real!(E, "BSFC", out.bsfc)
            .output()
            .display(&KG_PER_JOULE, "g/kWh")
            .depends_on(INPUTS)
            .describe("Brake-specific fuel consumption in use (0 with no positive power)"),
        real!(E, "efficiency", out.efficiency)
            .output()
            .display(&ONE, "%")
            .depends_on(INPUTS)
            .describe("Brake power / fuel chemical power, equation 3.4.4 (0 with no positive power)"),
        real!(E, "fuelPower", out.fuel_power)
            .output()
            .display(&WATT, "kW")
            .depends_on(INPUTS)
            .describe("Chemical power of the fuel flow, mass flow * H_L"),
        real!(E, "fuelMass", fuel_mass)
            .output()
            .display(&KILOGRAM, "g")
            .describe("Cumulative fuel mass, equation 3.4.3"),
        real!(E, "fuelVolume", fuel_volume)
            .output()
            .display(&CUBIC_METRE, "l")
            .describe("Cumulative fuel volume"),
        real!(E, "fuelEnergy", fuel_energy)
            .output()
            .display(&JOULE, "kWh")
            .describe("Cumulative chemical energy of the fuel"),
        real!(E, "positiveEnergy", positive_energy)
            .output()
            .display(&JOULE, "kWh")
            .describe("Cumulative positive brake energy"),
        real!(E, "overrunEnergy", overrun_energy)
            .output()
            .display(&JOULE, "kWh")
            .describe("Cumulative energy absorbed in over-running (thesis 3.6.7)"),
        boolean!(E, "stalled", out.stalled)
            .output()
            .depends_on(INPUTS)
            .describe("True when the engine is on below stallSpeed"),
        integer!(E, "restarts", restarts)
            .output()
            .describe("Number of restarts (engineOn from false to true)"),
        real!(E, "bestEfficiency", best_efficiency)
            .calculated_parameter()
            .display(&ONE, "%")
            .describe("Best efficiency of the fuel model, 1 / (H_L min BSFC) for the map"),
        real!(E, "fullLoadTorque", reach.full_load)
            .output()
            .unit(&NEWTON_METRE)
            .depends_on(&["speed"])
            .describe("Wide-open-throttle torque at this speed or at idle.speed, whichever is higher, running or not: what a controller that may start the engine can count on"),
        real!(E, "overrunTorque", reach.overrun)
            .output()
            .unit(&NEWTON_METRE)
            .depends_on(&["speed"])
            .describe("Torque (<= 0) with which the engine resists being turned at this speed with the throttle closed or switched off"),
        real!(E, "bestTorque", reach.best)
            .output()
            .unit(&NEWTON_METRE)
            .depends_on(&["speed"])
            .describe("Torque of lowest BSFC at the speed of fullLoadTorque, up to fullLoadTorque (thesis 3.6.14; the Willans line: fullLoadTorque)"),
        enumeration!(E, "map.engine", map_choice)
            .parameter()
            .describe("The engine whose maps are read from resources/ when map.bsfcFile and map.torqueFile are empty"),
    ]
});

impl Model for EngineFmu {
    const INFO: ModelInfo = ModelInfo {
        name: "Engine",
        identifier: "Engine",
        description: "Map-based combustion engine: throttle-scaled wide-open-throttle torque, BSFC map in pme or Willans line, fuel accounting, idle, start&stop and over-running torque",
        version: env!("CARGO_PKG_VERSION"),
        default_start: 0.0,
        default_stop: 100.0,
        default_step: 0.1,
        log_categories: &[],
        documentation: include_str!("engine.html"),
        resources: &[
            ("fc_si41_bsfc.csv", "data/engines/fc_si41_bsfc.csv"),
            ("fc_si41_max_torque.csv", "data/engines/fc_si41_max_torque.csv"),
            ("fc_insight_bsfc.csv", "data/engines/fc_insight_bsfc.csv"),
            ("fc_insight_max_torque.csv", "data/engines/fc_insight_max_torque.csv"),
            ("README.md", "data/engines/README.md"),
        ],
    };

    /// Idle, part and full load on the BSFC map, over-running with the throttle closed, a stop
    /// with the engine off (start&stop) and a restart.
    const CASES: &'static [Case] = &[Case {
        name: "throttle-speed-start-stop",
        description: "Engine (FC_SI41): idle, throttle steps to full load over a speed ramp, over-running with the throttle closed, ten seconds off (start&stop) and a restart",
        start: 0.0,
        stop: 120.0,
        step: 0.1,
        parameters: &[],
        inputs: &[
            Signal {
                name: "throttle",
                shape: Steps,
                points: &[(0.0, 0.0), (12.0, 0.3), (20.0, 0.8), (30.0, 1.0), (38.0, 0.0), (62.0, 0.5), (80.0, 0.2), (100.0, 0.0)],
            },
            Signal {
                name: "speed",
                shape: Ramps,
                points: &[
                    (0.0, 83.8), (10.0, 83.8), (25.0, 400.0), (36.0, 550.0), (48.0, 83.8), (51.0, 0.0), (59.0, 0.0),
                    (60.0, 83.8), (62.0, 83.8), (80.0, 450.0), (100.0, 300.0), (110.0, 83.8),
                ],
            },
            Signal { name: "engineOn", shape: Steps, points: &[(0.0, 1.0), (50.0, 0.0), (60.0, 1.0)] },
        ],
        outputs: &[
            "torque", "pme", "power", "fuelMassFlow", "BSFC", "efficiency", "fuelMass", "fuelEnergy",
            "positiveEnergy", "overrunEnergy",
        ],
    }];

    fn variables() -> &'static [Var<Self>] {
        &VARS
    }

    fn initialize(&mut self, env: &dyn Env) -> Result<(), String> {
        if self.strokes != 2 && self.strokes != 4 {
            return Err(format!("strokes = {} must be 2 or 4", self.strokes));
        }
        let maps = self.load_maps(env)?;
        self.w_max = *maps.wot.x.last().expect("a table has points");
        self.best_efficiency = match self.fuel_model() {
            FuelModel::Map => 1.0 / (self.lhv * maps.best_bsfc()),
            FuelModel::Willans { e, .. } => e,
        };
        self.maps = Some(Arc::new(maps));
        self.wot_lookup.forget();
        self.was_on = self.on;
        self.stalled = false;
        self.restarts = 0;
        self.fuel_mass = 0.0;
        self.fuel_energy = 0.0;
        self.positive_energy = 0.0;
        self.overrun_energy = 0.0;
        self.update_outputs();
        Ok(())
    }

    fn update_outputs(&mut self) {
        self.out = self.point();
        self.fuel_volume = self.fuel_mass / self.density;
        self.reach = self.reach();
    }

    fn step(&mut self, _t: f64, h: f64, env: &dyn Env) -> Result<(), StepError> {
        if self.on && !self.was_on {
            self.restarts += 1;
            self.fuel_mass += self.restart_fuel;
            self.fuel_energy += self.restart_fuel * self.lhv;
        }
        self.was_on = self.on;
        let p = self.point();
        if p.stalled != self.stalled {
            self.stalled = p.stalled;
            if p.stalled {
                env.event(&format!(
                    "stalled: {:.1} rad/s is below the stall speed {} rad/s",
                    self.omega, self.stall_speed
                ));
            }
        }
        // Every quantity is constant over the step: the integrals are exact.
        self.fuel_mass += p.fuel_flow * h;
        self.fuel_energy += p.fuel_power * h;
        self.positive_energy += p.power.max(0.0) * h;
        self.overrun_energy += (-p.power).max(0.0) * h;
        // The point of the held inputs is what update_outputs would find: a car that drives the
        // engine every internal step reads it here without working it out twice.
        self.out = p;
        Ok(())
    }
}

/// What the car's controllers read of the engine: its full load, its over-running torque and its
/// best-efficiency torque (the FMU's outputs fullLoadTorque, overrunTorque, bestTorque).
impl EngineFmu {
    /// Wide-open-throttle torque at speed w (0 before the maps are read).
    #[inline]
    pub fn wot_at(&self, w: f64) -> f64 {
        self.maps.as_ref().map_or(0.0, |m| self.wot_lookup.eval(&m.wot, w))
    }

    /// The resistant torque (<= 0) of the engine turned at its present speed with the throttle
    /// closed or switched off.
    #[inline]
    pub fn overrun_now(&self) -> f64 {
        self.maps.as_ref().map_or(0.0, |m| self.overrun_torque(m))
    }

    /// The brake torque of best efficiency within [lo, hi] (0 < lo <= hi) at speed w. On the BSFC
    /// map the efficiency at a fixed speed is 1 / (H_L bsfc), and the bilinear map is linear in
    /// pme between its pme breakpoints: the best point is an end of [lo, hi] or a breakpoint
    /// inside, so trying those finds it exactly. The Willans line's efficiency only rises with
    /// torque: hi.
    pub fn best_torque(&self, w: f64, lo: f64, hi: f64) -> f64 {
        let Some(maps) = &self.maps else {
            return hi;
        };
        match self.fuel_model() {
            FuelModel::Willans { .. } => hi,
            FuelModel::Map => {
                let per_torque = pme(1.0, self.displacement, self.strokes);
                // at this speed, searched along pme: the speed located once, the breakpoints read
                // in order up to hi (the breakpoints rise), a torque taken only for the best
                let at_w = maps.bsfc.at_x(w);
                let (p_lo, p_hi) = (lo * per_torque, hi * per_torque);
                let (mut best, mut best_bsfc) = (hi, at_w.eval(p_hi));
                let b = at_w.eval(p_lo);
                if b < best_bsfc {
                    (best, best_bsfc) = (lo, b);
                }
                for (p, b) in at_w.nodes() {
                    if p >= p_hi {
                        break;
                    }
                    if p > p_lo && b < best_bsfc {
                        (best, best_bsfc) = (p / per_torque, b);
                    }
                }
                best
            }
        }
    }
}

impl EngineFmu {
    /// The controller's view of the engine now (the Engine FMU's outputs fullLoadTorque,
    /// overrunTorque, bestTorque).
    pub fn reach(&self) -> Reach {
        let w = self.omega.max(self.idle_speed);
        let full_load = self.wot_at(w);
        let best = if full_load > 0.0 { self.best_torque(w, 1e-3 * full_load, full_load) } else { 0.0 };
        Reach { full_load, overrun: self.overrun_now(), best }
    }
}

#[cfg(test)]
mod accounting_tests {
    use super::*;
    use crate::model::{Resources, Silent};
    use crate::test_support::repository_root;

    #[test]
    fn overrun_energy_and_fuel_volume_are_what_their_definitions_say() {
        let env = Resources(repository_root().join("data/engines"));
        let mut e: EngineFmu = crate::model::initialized(&env, |_| {}).unwrap();
        // Driven at 300 rad/s with the throttle closed for 10 s: the over-running torque is
        // overrun.fraction of the WOT torque there, held, so its energy is exact.
        e.throttle = 0.0;
        e.omega = 300.0;
        for k in 0..100 {
            e.step(k as f64 * 0.1, 0.1, &Silent).unwrap();
        }
        e.update_outputs();
        let wot = e.maps.as_ref().unwrap().wot.eval(300.0);
        let exact = e.overrun_fraction * wot * 300.0 * 10.0;
        assert!((e.overrun_energy - exact).abs() < 1e-12 * exact, "{} J against {exact} J", e.overrun_energy);
        // At part load it burns fuel: its volume is the mass over the density.
        e.throttle = 0.4;
        for k in 0..100 {
            e.step(10.0 + k as f64 * 0.1, 0.1, &Silent).unwrap();
        }
        e.update_outputs();
        assert!(e.fuel_mass > 0.0);
        assert!((e.fuel_volume - e.fuel_mass / e.density).abs() < 1e-15 * e.fuel_volume.max(1e-300));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Resources;
    use crate::physics::combustion::G_PER_KWH;
    use crate::test_support::repository_root;

    /// The shipped data, as the FMU finds them in its resources.
    fn env() -> Resources {
        Resources(repository_root().join("data/engines"))
    }

    fn engine(f: impl FnOnce(&mut EngineFmu)) -> EngineFmu {
        crate::model::initialized(&env(), f).unwrap()
    }

    fn at(e: &mut EngineFmu, throttle: f64, w: f64) -> Point {
        e.throttle = throttle;
        e.omega = w;
        e.update_outputs();
        e.out
    }

    #[test]
    fn the_insight_map_is_read_from_the_resources_and_is_the_flatter_and_more_efficient() {
        let geo = engine(|_| {});
        let insight = engine(|e| e.map_choice = EngineMap::Insight);
        // ANL's map: 213.1 g/kWh at 2218 rpm and 60.6 N m, an efficiency of 3600 / (213.1 x 42.6)
        assert!(
            (insight.best_efficiency - 3600.0 / (213.136 * 42.6)).abs() < 1e-4,
            "{}",
            insight.best_efficiency
        );
        assert!((geo.best_efficiency - 0.341).abs() < 1e-3, "{}", geo.best_efficiency);
        // its WOT curve: 90.8 N m at 4582 rpm, 79.5 N m at 6000 rpm
        let mut e = insight.clone();
        assert!((at(&mut e, 1.0, 4582.0 * std::f64::consts::PI / 30.0).torque - 90.8).abs() < 0.05);
        assert_eq!(e.w_max, 628.3);
        // at a city car's part load, 2000 rpm and 30 N m, it burns less than the Geo's engine
        let (mut a, mut b) = (geo.clone(), insight.clone());
        let w = 2000.0 * std::f64::consts::PI / 30.0;
        let (wot_a, wot_b) = (at(&mut a, 1.0, w).torque, at(&mut b, 1.0, w).torque);
        let (pa, pb) = (at(&mut a, 30.0 / wot_a, w), at(&mut b, 30.0 / wot_b, w));
        assert!((pa.torque - 30.0).abs() < 1e-9 && (pb.torque - 30.0).abs() < 1e-9);
        assert!(pb.bsfc < 0.9 * pa.bsfc, "{} against {}", pb.bsfc, pa.bsfc);
    }

    #[test]
    fn fuel_at_grid_points_is_power_times_bsfc_exactly() {
        let mut e = engine(|_| {});
        let maps = e.maps.clone().unwrap();
        let csv = std::fs::read_to_string(repository_root().join("data/engines/fc_si41_bsfc.csv")).unwrap();
        let rows: Vec<Vec<f64>> =
            csv.lines().skip(1).map(|l| l.split(',').map(|v| v.parse().unwrap()).collect()).collect();
        let torques = [6.8, 13.6, 20.4, 27.2, 33.8, 40.6, 47.4, 54.2, 61.0, 67.8, 74.6, 81.4];
        let mut checked = 0;
        for r in &rows {
            let w = r[0];
            let wot = maps.wot.eval(w);
            for (k, t) in torques.iter().enumerate() {
                if *t > wot {
                    continue; // beyond the throttle's reach at this speed
                }
                let p = at(&mut e, t / wot, w);
                let expected = t * w * r[k + 1] * G_PER_KWH;
                assert!(
                    (p.fuel_flow - expected).abs() <= 1e-12 * expected,
                    "{w} rad/s {t} N m: {} vs {expected}",
                    p.fuel_flow
                );
                checked += 1;
            }
        }
        assert!(checked > 60, "{checked}");
    }

    #[test]
    fn between_grid_points_the_bsfc_is_bilinear() {
        let mut e = engine(|_| {});
        let maps = e.maps.clone().unwrap();
        let (w0, w1, t0, t1) = (220.9, 292.5, 33.8, 40.6);
        let g = |w: f64, t: f64| maps.bsfc.eval(w, pme(t, 1e-3, 4));
        let (w, t) = (0.3 * w0 + 0.7 * w1, 0.6 * t0 + 0.4 * t1);
        let bilinear = 0.3 * (0.6 * g(w0, t0) + 0.4 * g(w0, t1)) + 0.7 * (0.6 * g(w1, t0) + 0.4 * g(w1, t1));
        let p = at(&mut e, t / maps.wot.eval(w), w);
        assert!((p.bsfc - bilinear).abs() < 1e-12 * bilinear);
        // Clamped, not extrapolated, beyond the map.
        let edge = at(&mut e, 1.0, 700.0);
        assert!((edge.bsfc - maps.bsfc.eval(596.9, edge.pme)).abs() < 1e-18);
    }

    #[test]
    fn efficiency_never_above_the_best_and_fuel_energy_covers_brake_energy() {
        let mut e = engine(|_| {});
        let best = e.best_efficiency;
        assert!((best - 1.0 / (42.6e6 * 247.9 * G_PER_KWH)).abs() < 1e-12, "{best}");
        for k in 0..400 {
            let p = at(&mut e, 0.05 + 0.95 * ((k * 37) % 100) as f64 / 100.0, 90.0 + (k * 13 % 500) as f64);
            assert!(p.efficiency <= best + 1e-12, "{p:?}");
        }
        let mut e = engine(|_| {});
        for k in 0..3000 {
            e.throttle = [0.0, 0.3, 0.9, 0.6, 0.0][k / 200 % 5];
            e.omega = 90.0 + 400.0 * ((k as f64) / 500.0).sin().abs();
            e.step(k as f64 * 0.1, 0.1, &env()).unwrap();
        }
        assert!(e.fuel_energy >= e.positive_energy / best, "{} {}", e.fuel_energy, e.positive_energy / best);
    }

    #[test]
    fn no_fuel_when_off_and_idle_fuel_follows_its_switch() {
        let mut e = engine(|_| {});
        e.on = false;
        let off = at(&mut e, 0.7, 300.0);
        assert_eq!(off.fuel_flow, 0.0);
        assert!(off.torque < 0.0, "switched off, it resists");
        e.on = true;
        let w_idle = e.idle_speed;
        let idle = at(&mut e, 0.0, w_idle);
        assert_eq!((idle.torque, idle.fuel_flow), (0.0, e.idle_fuel_rate));
        // the default idle rate is the Willans line's at idle, w (T0 + T2 w^2) / e / LHV, to its 3 digits
        let Willans { e: eff, t0, t2 } = EngineFmu::default().willans;
        let willans = w_idle * (t0 + t2 * w_idle * w_idle) / eff / e.lhv;
        assert!((e.idle_fuel_rate - willans).abs() < 5e-4 * willans, "{} vs {willans}", e.idle_fuel_rate);
        let mut no_idle = engine(|e| e.idle_fuel_on = false);
        assert_eq!(at(&mut no_idle, 0.0, 83.0).fuel_flow, 0.0);
    }

    #[test]
    fn fired_it_burns_at_least_its_idle_fuel_where_the_map_would_give_less() {
        let mut e = engine(|_| {});
        let w = 150.0;
        let wot = e.maps.clone().unwrap().wot.eval(w);
        // a throttle just open: the map's power times BSFC is next to nothing, the floor holds
        let just_open = at(&mut e, 1e-9 / wot, w);
        assert_eq!(just_open.fuel_flow, e.idle_fuel_rate);
        assert!((just_open.bsfc * just_open.power - e.idle_fuel_rate).abs() < 1e-12 * e.idle_fuel_rate);
        // from the map's first torque row on, the map alone (0.19 g/s at 6.8 N m here)
        let row = at(&mut e, 6.8 / wot, w);
        assert!(row.fuel_flow > 2.0 * e.idle_fuel_rate, "{}", row.fuel_flow);
        assert!((row.fuel_flow - row.power * row.bsfc).abs() < 1e-15);
        // and without idle fuel, no floor
        let mut no_idle = engine(|e| e.idle_fuel_on = false);
        assert!(at(&mut no_idle, 1e-9 / wot, w).fuel_flow < 1e-12);
    }

    #[test]
    fn over_running_torque_per_setting() {
        let w = 400.0;
        for f in [0.0, 0.10, 0.22] {
            let mut e = engine(|e| e.overrun_fraction = f);
            let wot = e.maps.clone().unwrap().wot.eval(w);
            let closed = at(&mut e, 0.0, w);
            assert!((closed.torque + f * wot).abs() < 1e-12, "fraction {f}: {}", closed.torque);
            e.on = false;
            assert!((at(&mut e, 0.5, w).torque + f * wot).abs() < 1e-12);
        }
        let mut ct = engine(|e| e.overrun_model = OverrunModel::ClosedThrottle);
        let w = 3477.0 * std::f64::consts::PI / 30.0;
        let t = at(&mut ct, 0.0, w).torque;
        // FC_SI41: 1.0 l, highest speed 596.9 rad/s (5700 rpm)
        let expected = closed_throttle_torque(w, 1e-3, 596.9);
        assert!((t - expected).abs() < 1e-12 * expected.abs(), "{t} vs {expected}");
    }

    #[test]
    fn a_stalled_engine_makes_neither_torque_nor_fuel() {
        let mut e = engine(|_| {});
        let p = at(&mut e, 1.0, 30.0);
        assert!(p.stalled && p.torque == 0.0 && p.fuel_flow == 0.0);
    }

    #[test]
    fn constant_point_for_100_s_gives_the_same_fuel_with_any_step() {
        let fuel = |h: f64| {
            let mut e = engine(|_| {});
            e.throttle = 0.63;
            e.omega = 333.3;
            let n = (100.0 / h).round() as usize;
            for k in 0..n {
                e.step(k as f64 * h, h, &env()).unwrap();
            }
            e.fuel_mass
        };
        let reference = fuel(100.0);
        for h in [0.001f64, 0.01, 0.37, 1.0, 12.5] {
            // 100 / 0.37 is not whole: that run covers 270 steps of 0.37 s = 99.9 s.
            let covered = (100.0 / h).round() * h;
            assert!((fuel(h) - reference * covered / 100.0).abs() <= 1e-9 * reference, "h = {h}");
        }
    }

    #[test]
    fn restarts_cost_their_fuel() {
        let mut e = engine(|e| e.restart_fuel = 0.5e-3);
        e.omega = 150.0;
        for k in 0..10 {
            e.on = k % 2 == 0;
            e.step(k as f64, 1.0, &env()).unwrap();
        }
        assert_eq!(e.restarts, 4);
        let idle_and_restarts = 5.0 * e.idle_fuel_rate + 4.0 * e.restart_fuel;
        assert!((e.fuel_mass - idle_and_restarts).abs() < 1e-15);
    }

    #[test]
    fn the_willans_option_uses_its_line() {
        let mut e = engine(|e| e.fuel_model = FuelChoice::Willans);
        let p = at(&mut e, 0.5, 300.0);
        let flow = 300.0 * (p.torque + 8.05 + 2.25e-5 * 300.0 * 300.0) / (0.330 * 42.6e6);
        assert!((p.fuel_flow - flow).abs() < 1e-15 && e.best_efficiency == 0.330);
        // the BSFC it reports is the flow per brake power (two roundings apart)
        let bsfc = flow / (p.torque * 300.0);
        assert!((p.bsfc - bsfc).abs() < 1e-14 * bsfc, "{} against {bsfc}", p.bsfc);
    }
}

#[cfg(test)]
mod reach_tests {
    use super::*;
    use crate::test_support::repository_root;

    fn engine() -> EngineFmu {
        crate::model::initialized(&crate::model::Resources(repository_root().join("data/engines")), |_| {})
            .unwrap()
    }

    #[test]
    fn the_best_torque_is_the_best_of_a_fine_search() {
        let e = engine();
        let maps = e.maps.clone().unwrap();
        for w in [120.0, 200.0, 300.0, 450.0] {
            let wot = e.wot_at(w);
            for (lo, hi) in [(5.0, wot), (10.0, 30.0), (20.0, 0.7 * wot), (0.5 * wot, wot)] {
                let best = e.best_torque(w, lo, hi);
                let bsfc = |t: f64| maps.bsfc.eval(w, pme(t, e.displacement, e.strokes));
                let fine = (0..=10_000)
                    .map(|k| lo + (hi - lo) * k as f64 / 10_000.0)
                    .map(bsfc)
                    .fold(f64::INFINITY, f64::min);
                assert!(best >= lo && best <= hi);
                assert!(
                    bsfc(best) <= fine * (1.0 + 1e-12),
                    "{w} rad/s [{lo}, {hi}]: {} > {fine}",
                    bsfc(best)
                );
            }
        }
    }

    #[test]
    fn on_the_shipped_map_the_unbounded_best_held_within_bounds_costs_little() {
        // An engine FMU outside the car reports its best point at a speed (bestTorque), not the
        // best within the strategy's bounds: held within them, it is the bounded best where the
        // efficiency at that speed has one peak over torque. On the shipped map that holds up to
        // about 4800 rpm; above, where a second peak appears, the held point costs at most 0.7 %
        // of BSFC (measured on this grid), and the NEDC's shifting at 2500 rpm never goes there.
        let mut e = engine();
        let maps = e.maps.clone().unwrap();
        let (mut checked, mut low, mut high) = (0, 0.0f64, 0.0f64);
        for k in 0..=40 {
            e.omega = 80.0 + 12.0 * k as f64;
            let r = e.reach();
            let w = e.omega.max(e.idle_speed);
            assert_eq!(r.full_load, e.wot_at(w));
            let bsfc = |t: f64| maps.bsfc.eval(w, pme(t, e.displacement, e.strokes));
            for a in 0..20 {
                for b in (a + 1)..=20 {
                    let lo = (r.full_load * a as f64 / 20.0).max(1e-3 * r.full_load);
                    let hi = r.full_load * b as f64 / 20.0;
                    let excess = bsfc(r.best.clamp(lo, hi)) / bsfc(e.best_torque(w, lo, hi)) - 1.0;
                    assert!(excess >= -1e-12, "the bounded search is the best within bounds");
                    if w < 500.0 {
                        low = low.max(excess);
                    } else {
                        high = high.max(excess);
                    }
                    checked += 1;
                }
            }
        }
        assert!(checked > 8000);
        assert!(low < 1e-12, "below 500 rad/s: {low}");
        assert!(high < 1e-2, "above: {high}");
    }
}
