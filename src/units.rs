//! The units every model may declare: SI units with the display units people read.
//! A display value is `factor * value + offset` (FMI 2.0, section 2.2.2).

/// Exponents of the SI base units (kg, m, s, A, K, mol, cd) and rad, FMI's `BaseUnit`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Base {
    pub kg: i8,
    pub m: i8,
    pub s: i8,
    pub a: i8,
    pub k: i8,
    pub mol: i8,
    pub cd: i8,
    pub rad: i8,
}

impl Base {
    /// The exponents by the attribute names of FMI's and SSP's BaseUnit, in their order.
    pub fn exponents(&self) -> [(&'static str, i8); 8] {
        [
            ("kg", self.kg),
            ("m", self.m),
            ("s", self.s),
            ("A", self.a),
            ("K", self.k),
            ("mol", self.mol),
            ("cd", self.cd),
            ("rad", self.rad),
        ]
    }
}

const fn base(kg: i8, m: i8, s: i8, a: i8, k: i8, rad: i8) -> Base {
    Base { kg, m, s, a, k, mol: 0, cd: 0, rad }
}

#[derive(Debug)]
pub struct DisplayUnit {
    pub name: &'static str,
    pub factor: f64,
    pub offset: f64,
}

#[derive(Debug)]
pub struct Unit {
    pub name: &'static str,
    pub base: Base,
    pub display: &'static [DisplayUnit],
}

impl Unit {
    pub fn display_unit(&self, name: &str) -> Option<&DisplayUnit> {
        self.display.iter().find(|d| d.name == name)
    }
}

const fn du(name: &'static str, factor: f64, offset: f64) -> DisplayUnit {
    DisplayUnit { name, factor, offset }
}

pub static ONE: Unit = Unit { name: "1", base: base(0, 0, 0, 0, 0, 0), display: &[du("%", 100.0, 0.0)] };
pub static SECOND: Unit =
    Unit { name: "s", base: base(0, 0, 1, 0, 0, 0), display: &[du("h", 1.0 / 3600.0, 0.0)] };
pub static AMPERE: Unit = Unit { name: "A", base: base(0, 0, 0, 1, 0, 0), display: &[] };
pub static VOLT: Unit = Unit { name: "V", base: base(1, 2, -3, -1, 0, 0), display: &[] };
pub static OHM: Unit = Unit { name: "Ohm", base: base(1, 2, -3, -2, 0, 0), display: &[du("mOhm", 1e3, 0.0)] };
pub static WATT: Unit = Unit { name: "W", base: base(1, 2, -3, 0, 0, 0), display: &[du("kW", 1e-3, 0.0)] };
pub static JOULE: Unit = Unit {
    name: "J",
    base: base(1, 2, -2, 0, 0, 0),
    display: &[du("Wh", 1.0 / 3600.0, 0.0), du("kWh", 1.0 / 3.6e6, 0.0)],
};
pub static COULOMB: Unit = Unit {
    name: "C",
    base: base(0, 0, 1, 1, 0, 0),
    display: &[du("Ah", 1.0 / 3600.0, 0.0), du("mAh", 1.0 / 3.6, 0.0)],
};
pub static PER_COULOMB: Unit =
    Unit { name: "1/C", base: base(0, 0, -1, -1, 0, 0), display: &[du("1/Ah", 3600.0, 0.0)] };
pub static KELVIN: Unit =
    Unit { name: "K", base: base(0, 0, 0, 0, 1, 0), display: &[du("degC", 1.0, -273.15)] };
pub static KELVIN_PER_WATT: Unit = Unit { name: "K/W", base: base(-1, -2, 3, 0, 1, 0), display: &[] };

pub static NEWTON_METRE: Unit = Unit { name: "N.m", base: base(1, 2, -2, 0, 0, 0), display: &[] };
pub static RAD_PER_SECOND: Unit = Unit {
    name: "rad/s",
    base: base(0, 0, -1, 0, 0, 1),
    display: &[du("rpm", 30.0 / std::f64::consts::PI, 0.0)],
};
pub static HENRY: Unit =
    Unit { name: "H", base: base(1, 2, -2, -2, 0, 0), display: &[du("mH", 1e3, 0.0), du("uH", 1e6, 0.0)] };
pub static HERTZ: Unit = Unit { name: "Hz", base: base(0, 0, -1, 0, 0, 0), display: &[] };
pub static KILOGRAM: Unit = Unit { name: "kg", base: base(1, 0, 0, 0, 0, 0), display: &[du("g", 1e3, 0.0)] };
pub static KG_M2: Unit = Unit { name: "kg.m2", base: base(1, 2, 0, 0, 0, 0), display: &[] };
/// A torque per squared speed: the windage coefficient T_2.
pub static N_M_S2: Unit = Unit { name: "N.m.s2", base: base(1, 2, 0, 0, 0, 0), display: &[] };
/// Torque constant = back-EMF constant.
pub static N_M_PER_A: Unit = Unit { name: "N.m/A", base: base(1, 2, -2, -1, 0, 0), display: &[] };

pub static KG_PER_SECOND: Unit =
    Unit { name: "kg/s", base: base(1, 0, -1, 0, 0, 0), display: &[du("g/s", 1e3, 0.0)] };
/// Brake-specific fuel consumption.
pub static KG_PER_JOULE: Unit =
    Unit { name: "kg/J", base: base(0, -2, 2, 0, 0, 0), display: &[du("g/kWh", 3.6e9, 0.0)] };
pub static CUBIC_METRE: Unit =
    Unit { name: "m3", base: base(0, 3, 0, 0, 0, 0), display: &[du("l", 1e3, 0.0)] };
pub static KG_PER_CUBIC_METRE: Unit = Unit { name: "kg/m3", base: base(1, -3, 0, 0, 0, 0), display: &[] };
pub static PASCAL: Unit =
    Unit { name: "Pa", base: base(1, -1, -2, 0, 0, 0), display: &[du("bar", 1e-5, 0.0)] };
/// Heating value.
pub static J_PER_KG: Unit =
    Unit { name: "J/kg", base: base(0, 2, -2, 0, 0, 0), display: &[du("MJ/kg", 1e-6, 0.0)] };

pub static METRE: Unit = Unit { name: "m", base: base(0, 1, 0, 0, 0, 0), display: &[du("km", 1e-3, 0.0)] };
pub static SQUARE_METRE: Unit = Unit { name: "m2", base: base(0, 2, 0, 0, 0, 0), display: &[] };
pub static METRE_PER_SECOND: Unit =
    Unit { name: "m/s", base: base(0, 1, -1, 0, 0, 0), display: &[du("km/h", 3.6, 0.0)] };
pub static METRE_PER_SECOND2: Unit = Unit { name: "m/s2", base: base(0, 1, -2, 0, 0, 0), display: &[] };
/// The speed-squared rolling coefficient K.
pub static S2_PER_M2: Unit = Unit { name: "s2/m2", base: base(0, -2, 2, 0, 0, 0), display: &[] };
/// The driver's gains, thesis equation 2.4.1.
pub static AMPERE_SECOND_PER_METRE: Unit =
    Unit { name: "A.s/m", base: base(0, -1, 1, 1, 0, 0), display: &[] };
pub static AMPERE_PER_METRE: Unit = Unit { name: "A/m", base: base(0, -1, 0, 1, 0, 0), display: &[] };
/// Energy per distance: 1 Wh/km = 3.6 J/m.
pub static J_PER_M: Unit =
    Unit { name: "J/m", base: base(1, 1, -2, 0, 0, 0), display: &[du("Wh/km", 1.0 / 3.6, 0.0)] };
/// Forces and the hybrid driver's gains (its PI asks for a force at the wheels).
pub static NEWTON: Unit = Unit { name: "N", base: base(1, 1, -2, 0, 0, 0), display: &[du("kN", 1e-3, 0.0)] };
pub static N_S_PER_M: Unit = Unit { name: "N.s/m", base: base(1, 0, -1, 0, 0, 0), display: &[] };
pub static N_PER_M: Unit = Unit { name: "N/m", base: base(1, 0, -2, 0, 0, 0), display: &[] };
/// A torsional spring's stiffness and damping.
pub static N_M_PER_RAD: Unit = Unit { name: "N.m/rad", base: base(1, 2, -2, 0, 0, -1), display: &[] };
pub static N_M_S_PER_RAD: Unit = Unit { name: "N.m.s/rad", base: base(1, 2, -1, 0, 0, -1), display: &[] };
/// Fuel volume per distance: 1 l/100km = 1e-8 m3/m.
pub static M3_PER_M: Unit =
    Unit { name: "m3/m", base: base(0, 2, 0, 0, 0, 0), display: &[du("l/100km", 1e8, 0.0)] };

/// Every unit a model may use, in the order UnitDefinitions lists them.
pub static ALL: &[&Unit] = &[
    &ONE,
    &SECOND,
    &AMPERE,
    &VOLT,
    &OHM,
    &WATT,
    &JOULE,
    &COULOMB,
    &PER_COULOMB,
    &KELVIN,
    &KELVIN_PER_WATT,
    &NEWTON_METRE,
    &RAD_PER_SECOND,
    &HENRY,
    &HERTZ,
    &KILOGRAM,
    &KG_M2,
    &N_M_S2,
    &N_M_PER_A,
    &KG_PER_SECOND,
    &KG_PER_JOULE,
    &CUBIC_METRE,
    &KG_PER_CUBIC_METRE,
    &PASCAL,
    &J_PER_KG,
    &METRE,
    &SQUARE_METRE,
    &METRE_PER_SECOND,
    &METRE_PER_SECOND2,
    &S2_PER_M2,
    &AMPERE_SECOND_PER_METRE,
    &AMPERE_PER_METRE,
    &J_PER_M,
    &NEWTON,
    &N_S_PER_M,
    &N_PER_M,
    &M3_PER_M,
    &N_M_PER_RAD,
    &N_M_S_PER_RAD,
];

/// 0 degC in kelvin, for start values written in degrees.
pub const ZERO_CELSIUS: f64 = 273.15;
/// One revolution per minute, in rad/s.
pub const RPM: f64 = std::f64::consts::PI / 30.0;
