//! The Battery FMU's model: a pack of Tremblay cells (`tremblay`) with an optional one-node
//! thermal model (`thermal`), its variables declared once.

use crate::cases::{Case, Shape::*, Signal};
use crate::model::{Env, Model, ModelInfo, StepError};
use crate::physics::pack_power::{self, Ratings, Window};
use crate::physics::thermal::{Decay, ThermalNode};
use crate::physics::tremblay::{Cell, LastExp, NCR18650B, NCR18650B_RATINGS};
use crate::units::*;
use crate::variables::{Text, Var};
use crate::{boolean, integer, real, string};
use serde::{Deserialize, Serialize};
use std::sync::LazyLock;

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct BatteryFmu {
    // parameters
    pub cell: Cell,
    pub ratings: Ratings,
    pub n_series: i32,
    pub n_parallel: i32,
    pub soc0: f64,
    /// Open-circuit voltage per cell at which the cell counts as empty, V.
    pub e_cutoff: f64,
    pub thermal_on: bool,
    pub thermal: ThermalNode,
    #[serde(skip)]
    pub decay: Decay,
    #[serde(skip)]
    pub last_exp: LastExp,
    pub t0: f64,
    pub cell_name: Text,
    // inputs
    pub current: f64,
    pub ambient: f64,
    // states
    /// Charge extracted from one cell since it was full, C.
    pub x: f64,
    /// Extracted charge at which E reaches 0, from the parameters.
    pub x_empty: f64,
    pub temperature: f64,
    pub charge_drawn: f64,
    pub energy_chemical: f64,
    pub energy_terminal: f64,
    pub energy_loss: f64,
    // outputs and calculated parameters
    pub voltage: f64,
    pub ocv: f64,
    pub soc: f64,
    pub power: f64,
    pub loss_power: f64,
    pub empty: bool,
    pub full: bool,
    pub pack_capacity: f64,
    pub pack_resistance: f64,
    pub pack_voltage_full: f64,
    /// What the pack allows now (a battery-management system's limits).
    pub window: Window,
}

impl Default for BatteryFmu {
    fn default() -> Self {
        let cell = NCR18650B.identify().expect("the default datasheet identifies (unit-tested)");
        let mut b = BatteryFmu {
            cell,
            ratings: NCR18650B_RATINGS,
            n_series: 96,
            n_parallel: 10,
            soc0: 0.9,
            e_cutoff: 2.5,
            thermal_on: true,
            thermal: ThermalNode { r_th: 0.05, tau: 2000.0 },
            decay: Decay::default(),
            last_exp: LastExp::default(),
            t0: ZERO_CELSIUS + 25.0,
            cell_name: "Panasonic NCR18650B".into(),
            current: 0.0,
            ambient: ZERO_CELSIUS + 25.0,
            x: 0.0,
            x_empty: cell.q,
            temperature: ZERO_CELSIUS + 25.0,
            charge_drawn: 0.0,
            energy_chemical: 0.0,
            energy_terminal: 0.0,
            energy_loss: 0.0,
            voltage: 0.0,
            ocv: 0.0,
            soc: 0.0,
            power: 0.0,
            loss_power: 0.0,
            empty: false,
            full: false,
            pack_capacity: 0.0,
            pack_resistance: 0.0,
            pack_voltage_full: 0.0,
            window: Window::default(),
        };
        b.reset_states();
        b.update_outputs();
        b
    }
}

impl BatteryFmu {
    /// This pack with its states and outputs at the start of a run, for a pack built from another's
    /// parameters.
    pub fn started(mut self) -> Self {
        self.reset_states();
        self.update_outputs();
        self
    }

    /// The current that delivers the terminal power `p` (W, negative charging) with the
    /// open-circuit voltage and resistance of now: P = (E - R i) i, on the root that tends to
    /// p / E for small p. A power above E^2 / 4R cannot be delivered at all.
    pub fn current_for_power(&self, p: f64) -> Result<f64, String> {
        let (e, r) = (self.ocv, self.pack_resistance);
        let disc = e * e - 4.0 * r * p;
        if disc < 0.0 {
            return Err(format!(
                "the battery cannot deliver {p:.0} W (at most E^2 / 4R = {:.0} W now)",
                e * e / (4.0 * r)
            ));
        }
        Ok(2.0 * p / (e + disc.sqrt()))
    }

    fn cells(&self) -> f64 {
        self.n_series as f64 * self.n_parallel as f64
    }
    fn cell_current(&self) -> f64 {
        self.current / self.n_parallel as f64
    }

    fn reset_states(&mut self) {
        self.x = (1.0 - self.soc0) * self.cell.q;
        self.x_empty = self.cell.charge_at_ocv(self.e_cutoff).unwrap_or(0.0);
        self.temperature = if self.thermal_on { self.t0 } else { self.ambient };
        self.charge_drawn = 0.0;
        self.energy_chemical = 0.0;
        self.energy_terminal = 0.0;
        self.energy_loss = 0.0;
    }

    /// Advance by `dt` with the current held: every integral here is exact.
    fn advance(&mut self, dt: f64) {
        let i_cell = self.cell_current();
        let dx = i_cell * dt;
        let chemical = self.cells() * self.cell.ocv_energy_kept(self.x, dx, &self.last_exp);
        let loss = self.pack_resistance() * self.current * self.current * dt;
        self.energy_chemical += chemical;
        self.energy_loss += loss;
        self.energy_terminal += chemical - loss;
        self.charge_drawn += self.current * dt;
        self.x += dx;
        if self.thermal_on {
            let p = self.pack_resistance() * self.current * self.current;
            self.temperature =
                self.thermal.step_cached(&mut self.decay, self.temperature, self.ambient, p, dt);
        }
    }

    /// What the pack can give and take at its state of now.
    pub fn window_now(&self) -> Window {
        let (n_s, n_p) = (self.n_series as f64, self.n_parallel as f64);
        let (left, room) = (n_p * (self.x_empty - self.x), n_p * self.x);
        pack_power::window(self.ocv, self.pack_resistance(), n_s, n_p, &self.ratings, left, room)
    }

    fn pack_resistance(&self) -> f64 {
        self.cell.r * self.n_series as f64 / self.n_parallel as f64
    }
}

static VARS: LazyLock<Vec<Var<BatteryFmu>>> = LazyLock::new(|| {
    type B = BatteryFmu;
    vec![
        // parameters of one cell
        real!(B, "cell.E0", cell.e0).parameter().unit(&VOLT).min(0.0)
            .describe("Battery constant voltage E0 of one cell"),
        real!(B, "cell.K", cell.k).parameter().unit(&VOLT).min(0.0)
            .describe("Polarization voltage K of one cell"),
        real!(B, "cell.Q", cell.q).parameter().display(&COULOMB, "Ah").min(0.0)
            .describe("Maximum capacity Q of one cell"),
        real!(B, "cell.A", cell.a).parameter().unit(&VOLT).min(0.0)
            .describe("Exponential zone amplitude A of one cell"),
        real!(B, "cell.B", cell.b).parameter().display(&PER_COULOMB, "1/Ah").min(0.0)
            .describe("Exponential zone time constant inverse B of one cell"),
        real!(B, "cell.R", cell.r).parameter().display(&OHM, "mOhm").min(0.0)
            .describe("Internal resistance R of one cell (constant, as the thesis assumes)"),
        // pack
        integer!(B, "pack.nSeries", n_series).parameter().range(1.0, 10000.0)
            .describe("Number of cells in series"),
        integer!(B, "pack.nParallel", n_parallel).parameter().range(1.0, 10000.0)
            .describe("Number of cells in parallel"),
        real!(B, "cell.Ecutoff", e_cutoff).parameter().unit(&VOLT).min(0.0)
            .describe("Open-circuit voltage of one cell at which it counts as empty and the model stops; 0 V is the model's own limit"),
        real!(B, "SOC0", soc0).parameter().display(&ONE, "%").range(0.0, 1.0)
            .describe("Initial state of charge (equation 3.3.3); must be above the SOC at which E reaches 0"),
        // thermal node
        boolean!(B, "thermal.enabled", thermal_on).parameter()
            .describe("Use the thermal node; when false the temperature follows the ambient temperature"),
        real!(B, "thermal.Rth", thermal.r_th).parameter().unit(&KELVIN_PER_WATT).min(0.0)
            .describe("Thermal resistance from the pack to the ambient"),
        real!(B, "thermal.tau", thermal.tau).parameter().unit(&SECOND).min(0.0)
            .describe("Thermal time constant of the pack"),
        real!(B, "thermal.T0", t0).parameter().display(&KELVIN, "degC").range(173.15, 473.15)
            .describe("Initial pack temperature"),
        string!(B, "cellName", cell_name).parameter()
            .describe("Name of the cell the parameters describe (a label only)"),
        // inputs
        real!(B, "current", current).input().unit(&AMPERE)
            .describe("Pack current, positive when discharging"),
        real!(B, "ambientTemperature", ambient).input().display(&KELVIN, "degC").range(173.15, 473.15)
            .describe("Ambient temperature"),
        // outputs
        real!(B, "voltage", voltage).output().unit(&VOLT).depends_on(&["current"])
            .describe("Terminal voltage of the pack, V = E - R i (equation 3.3.2)"),
        real!(B, "openCircuitVoltage", ocv).output().unit(&VOLT)
            .describe("Open-circuit voltage E of the pack (equation 3.3.4)"),
        real!(B, "SOC", soc).output().display(&ONE, "%")
            .describe("State of charge (equation 3.3.5)"),
        real!(B, "chargeDrawn", charge_drawn).output().display(&COULOMB, "Ah")
            .describe("Charge drawn from the pack since the start, the integral of the current"),
        real!(B, "power", power).output().display(&WATT, "kW").depends_on(&["current"])
            .describe("Electric power at the terminals, positive when drawn from the battery"),
        real!(B, "lossPower", loss_power).output().display(&WATT, "kW").depends_on(&["current"])
            .describe("Power dissipated in the internal resistance, R i^2"),
        real!(B, "energyChemical", energy_chemical).output().display(&JOULE, "kWh")
            .describe("Integral of E i: energy taken from the open-circuit source since the start"),
        real!(B, "energyTerminal", energy_terminal).output().display(&JOULE, "kWh")
            .describe("Integral of V i: electric energy delivered at the terminals since the start"),
        real!(B, "energyLoss", energy_loss).output().display(&JOULE, "kWh")
            .describe("Integral of R i^2: energy dissipated since the start"),
        real!(B, "temperature", temperature).output().display(&KELVIN, "degC").depends_on(&["ambientTemperature"])
            .describe("Pack temperature (thermal node, equation 2.3.9 heated by R i^2)"),
        boolean!(B, "empty", empty).output()
            .describe("True when the open-circuit voltage of a cell has reached cell.Ecutoff: the end of discharge"),
        boolean!(B, "full", full).output()
            .describe("True at SOC = 1: the model's end on charge"),
        // calculated parameters
        real!(B, "pack.capacity", pack_capacity).calculated_parameter().display(&COULOMB, "Ah")
            .describe("Capacity of the pack, nParallel * Q"),
        real!(B, "pack.resistance", pack_resistance).calculated_parameter().display(&OHM, "mOhm")
            .describe("Internal resistance of the pack, nSeries / nParallel * R"),
        real!(B, "pack.voltageFull", pack_voltage_full).calculated_parameter().unit(&VOLT)
            .describe("Open-circuit voltage of the full pack, nSeries * (E0 - K + A)"),
        // the cell's ratings and the window they give the pack now
        real!(B, "cell.iMaxDischarge", ratings.i_discharge).parameter().unit(&AMPERE).min(0.0)
            .describe("Largest discharge current of one cell (datasheet)"),
        real!(B, "cell.iMaxCharge", ratings.i_charge).parameter().unit(&AMPERE).min(0.0)
            .describe("Largest charge current of one cell, a magnitude (datasheet)"),
        real!(B, "cell.Vmax", ratings.v_max).parameter().unit(&VOLT).min(0.0)
            .describe("Charge voltage of one cell: its terminal voltage is not taken above it"),
        real!(B, "cell.Vmin", ratings.v_min).parameter().unit(&VOLT).min(0.0)
            .describe("Discharge cut-off voltage of one cell: its terminal voltage is not taken below it"),
        real!(B, "maxPower", window.max).output().display(&WATT, "kW")
            .describe("Largest terminal power the pack can give now: the cells' discharge current, the cut-off voltage and 0.9 of E^2 / 4R, whichever is tightest"),
        real!(B, "minPower", window.min).output().display(&WATT, "kW")
            .describe("Largest terminal power it can take now, negative: the cells' charge current and the charge voltage (0 when full)"),
    ]
});

impl Model for BatteryFmu {
    const INFO: ModelInfo = ModelInfo {
        name: "Battery",
        identifier: "Battery",
        description: "Tremblay's generic battery model: a pack of Li-ion cells with SOC, open-circuit voltage, internal resistance, dissipation and an optional thermal node",
        version: env!("CARGO_PKG_VERSION"),
        default_start: 0.0,
        default_stop: 3600.0,
        default_step: 1.0,
        log_categories: &[],
        documentation: include_str!("battery.html"),
        resources: &[],
    };

    /// Through most of the SOC window (0.9 down to 0.2) in discharges, rests, charges and pulses,
    /// the thermal node on, the ambient air cooling and warming again.
    const CASES: &'static [Case] = &[Case {
        name: "charge-discharge",
        description: "Battery: 1.8C discharge, rest, charge, 80/-20 A pulses, 1.8C charge and a last discharge from SOC 0.9 to 0.2, with the thermal node and a varying ambient",
        start: 0.0,
        stop: 6000.0,
        step: 5.0,
        parameters: &[],
        inputs: &[
            Signal {
                name: "current",
                shape: Steps,
                points: &[
                    (0.0, 60.0), (1200.0, 0.0), (1800.0, -30.0), (3000.0, 80.0), (3060.0, -20.0),
                    (3120.0, 80.0), (3180.0, -20.0), (3240.0, 80.0), (3300.0, -20.0), (3360.0, 80.0),
                    (3420.0, -20.0), (3480.0, 80.0), (3540.0, -20.0), (3600.0, 80.0), (3660.0, -20.0),
                    (3720.0, 80.0), (3780.0, -20.0), (3840.0, 80.0), (3900.0, -20.0), (3960.0, 80.0),
                    (4020.0, -20.0), (4080.0, 80.0), (4140.0, -20.0), (4200.0, -60.0), (4800.0, 40.0),
                ],
            },
            Signal { name: "ambientTemperature", shape: Ramps, points: &[(0.0, 298.15), (3000.0, 278.15), (6000.0, 303.15)] },
        ],
        outputs: &[
            "voltage", "openCircuitVoltage", "SOC", "chargeDrawn", "power", "lossPower", "energyChemical",
            "energyTerminal", "energyLoss", "temperature",
        ],
    }];

    fn variables() -> &'static [Var<Self>] {
        &VARS
    }

    fn initialize(&mut self, _env: &dyn Env) -> Result<(), String> {
        self.cell.check()?;
        self.ratings.check()?;
        if self.thermal_on {
            self.thermal.check()?;
        }
        if !(self.soc0 > 0.0) {
            return Err(format!("SOC0 = {} is not above 0: E is singular there", self.soc0));
        }
        self.reset_states();
        if self.cell.ocv(self.x) <= self.e_cutoff {
            return Err(format!(
                "SOC0 = {} is at or below {:.6}, where the open-circuit voltage of a cell reaches cell.Ecutoff = {} V",
                self.soc0,
                self.cell.soc(self.x_empty),
                self.e_cutoff
            ));
        }
        self.update_outputs();
        Ok(())
    }

    fn update_outputs(&mut self) {
        let e = self.cell.ocv_kept(self.x, &self.last_exp);
        let n = self.n_series as f64;
        self.ocv = n * e;
        self.voltage = n * (e - self.cell.r * self.cell_current());
        self.soc = self.cell.soc(self.x);
        self.power = self.voltage * self.current;
        self.loss_power = self.pack_resistance() * self.current * self.current;
        if !self.thermal_on {
            self.temperature = self.ambient;
        }
        self.empty = self.x >= self.x_empty;
        self.full = self.x <= 0.0;
        self.pack_capacity = self.n_parallel as f64 * self.cell.q;
        self.pack_resistance = self.pack_resistance();
        self.pack_voltage_full = n * self.cell.ocv_full();
        self.window = self.window_now();
    }

    fn step(&mut self, t: f64, h: f64, env: &dyn Env) -> Result<(), StepError> {
        let i_cell = self.cell_current();
        let x1 = self.x + i_cell * h;
        // The charge is linear in time under a held current, so a boundary crossing has an
        // exact time: the step stops there, and the FMU reports fmi2Discard.
        let boundary = if i_cell > 0.0 && x1 >= self.x_empty {
            Some((self.x_empty, "the open-circuit voltage reached cell.Ecutoff (battery empty)"))
        } else if i_cell < 0.0 && x1 <= 0.0 {
            Some((0.0, "SOC reached 1 (battery full; the model does not hold SOC > 1)"))
        } else {
            None
        };
        match boundary {
            None => {
                self.advance(h);
                Ok(())
            }
            Some((x_end, why)) => {
                let dt = ((x_end - self.x) / i_cell).clamp(0.0, h);
                self.advance(dt);
                self.x = x_end;
                env.event(why);
                Err(StepError::Discard {
                    at: t + dt,
                    reason: format!("{why} with current {} A", self.current),
                })
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Silent;

    fn battery() -> BatteryFmu {
        let mut b = BatteryFmu::default();
        b.initialize(&Silent).unwrap();
        b
    }

    #[test]
    fn declarations_are_consistent() {
        crate::description::check_declarations::<BatteryFmu>().unwrap();
    }

    #[test]
    fn constant_current_discharge_matches_closed_form() {
        let mut b = battery();
        // 1 C: the cell's capacity in an hour, through each of the pack's parallel strings
        let (np, ns) = (b.n_parallel as f64, b.n_series as f64);
        let i_cell = NCR18650B.q_max / 3600.0;
        b.current = i_cell * np;
        for k in 0..1800 {
            b.step(k as f64, 1.0, &Silent).unwrap();
        }
        b.update_outputs();
        let c = b.cell;
        let x = (1.0 - b.soc0) * c.q + i_cell * 1800.0;
        let e = c.e0 - c.k * c.q / (c.q - x) + c.a * (-c.b * x).exp();
        let v = ns * (e - c.r * i_cell);
        assert!((b.voltage - v).abs() < 1e-9 * v, "{} vs {v}", b.voltage);
        assert!((b.soc - (b.soc0 - 0.5)).abs() < 1e-12, "half an hour at 1 C");
        assert!((b.charge_drawn - b.current * 1800.0).abs() < 1e-6);
    }

    /// The energies against their integrals worked out here: with the current held over each
    /// interval, the chemical energy is int cells E(x) I_cell dt and the terminal energy
    /// int V I dt, with E of equation 3.3.4 and V = nS (E - R I_cell), by Simpson's rule on 2000
    /// panels an interval (error h^4 / 180 times the fourth derivative: below 1e-12 of the
    /// result); the loss is R_pack I^2 t exactly.
    #[test]
    fn energies_are_the_integrals_of_their_powers() {
        let mut b = battery();
        let c = b.cell;
        let (ns, np) = (b.n_series as f64, b.n_parallel as f64);
        let e = |x: f64| c.e0 - c.k * c.q / (c.q - x) + c.a * (-c.b * x).exp();
        let (mut chemical, mut terminal, mut loss) = (0.0, 0.0, 0.0);
        let mut x = b.x;
        for (k, i) in [40.0, -25.0, 80.0, 0.0, -60.0, 10.0].iter().enumerate() {
            let (dt, ic) = (300.0, i / np);
            let simpson = |f: &dyn Fn(f64) -> f64| {
                let n = 2000;
                let h = dt / n as f64;
                let weight = |j: usize| {
                    if j == 0 || j == n {
                        1.0
                    } else if j % 2 == 1 {
                        4.0
                    } else {
                        2.0
                    }
                };
                let sum: f64 = (0..=n).map(|j| f(j as f64 * h) * weight(j)).sum();
                sum * h / 3.0
            };
            chemical += simpson(&|t| ns * np * e(x + ic * t) * ic);
            terminal += simpson(&|t| ns * (e(x + ic * t) - c.r * ic) * i);
            loss += c.r * ns / np * i * i * dt;
            x += ic * dt;
            b.current = *i;
            b.step(k as f64 * dt, dt, &Silent).unwrap();
        }
        let rel = |a: f64, r: f64| ((a - r) / r).abs();
        assert!(rel(b.energy_chemical, chemical) < 1e-9, "{} vs {chemical}", b.energy_chemical);
        assert!(rel(b.energy_terminal, terminal) < 1e-9, "{} vs {terminal}", b.energy_terminal);
        assert!(rel(b.energy_loss, loss) < 1e-12, "{} vs {loss}", b.energy_loss);
        assert!(rel(b.x, x) < 1e-12);
    }

    #[test]
    fn discharge_stops_exactly_where_e_vanishes() {
        let mut b = battery();
        b.current = 100.0;
        let mut t = 0.0;
        let at = loop {
            match b.step(t, 60.0, &Silent) {
                Ok(()) => t += 60.0,
                Err(StepError::Discard { at, .. }) => break at,
                Err(e) => panic!("{e:?}"),
            }
        };
        b.update_outputs();
        assert!(b.empty && (b.ocv - 96.0 * 2.5).abs() < 1e-6, "E = {}", b.ocv);
        let expected = (b.x_empty - 0.1 * b.cell.q) / 10.0;
        assert!((at - expected).abs() < 1e-9 * expected, "{at} vs {expected}");
    }

    #[test]
    fn charge_stops_at_full() {
        let mut b = battery();
        b.current = -33.5;
        let r = b.step(0.0, 3600.0, &Silent);
        let at = 0.1 * b.cell.q / 3.35;
        assert!(matches!(r, Err(StepError::Discard { at: a, .. }) if (a - at).abs() < 1e-9));
        b.update_outputs();
        assert!(b.full && b.soc == 1.0);
    }
}
