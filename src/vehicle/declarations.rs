//! Declarations the cars share, written once: the car's body of Table 2.2.1 (`vehicle.*`) and
//! the reference speed (`speedSource`, `cycle`, `cycleFile`, `repetitions`, `speedReference`).
//! A car takes them with `Var::children`, so both cars name, bound and describe them alike.

use crate::physics::road_load::Vehicle;
use crate::units::*;
use crate::variables::Var;
use crate::vehicle::reference::Reference;
use crate::{enumeration, integer, real, string};
use std::sync::LazyLock;

/// The body's parameters, `vehicle.<name>` in a car.
pub static BODY: LazyLock<Vec<Var<Vehicle>>> = LazyLock::new(|| {
    type B = Vehicle;
    vec![
        real!(B, "wheelInertia", wheel_inertia)
            .parameter()
            .unit(&KG_M2)
            .min(0.0)
            .describe("Inertia J_W of one of the four wheels"),
        real!(B, "radius", radius)
            .parameter()
            .unit(&METRE)
            .range(0.05, 2.0)
            .describe("Loaded rolling radius r_L"),
        real!(B, "frontalArea", area).parameter().unit(&SQUARE_METRE).min(0.0).describe("Frontal area S"),
        real!(B, "cx", cx).parameter().unit(&ONE).min(0.0).describe("Drag coefficient C_x"),
        real!(B, "f0", f0).parameter().unit(&ONE).min(0.0).describe("Rolling coefficient f_0"),
        real!(B, "K", k)
            .parameter()
            .unit(&S2_PER_M2)
            .min(0.0)
            .describe("Speed-squared rolling coefficient K"),
        real!(B, "airDensity", rho)
            .parameter()
            .unit(&KG_PER_CUBIC_METRE)
            .range(0.5, 2.0)
            .describe("Air density"),
    ]
});

/// Where the reference speed comes from, and the input for it.
pub static REFERENCE: LazyLock<Vec<Var<Reference>>> = LazyLock::new(|| {
    type R = Reference;
    vec![
        enumeration!(R, "speedSource", source)
            .parameter()
            .describe("Where the reference speed comes from")
            .begins(REFERENCE_PARAMETERS),
        enumeration!(R, "cycle", cycle_choice).parameter().describe("Standard driving cycle"),
        string!(R, "cycleFile", cycle_file)
            .parameter()
            .describe("A user's cycle, CSV time_s,speed_kmh (speedSource = file)"),
        integer!(R, "repetitions", repetitions)
            .parameter()
            .range(1.0, 1000.0)
            .describe("Passes of the cycle back to back (the thesis drives three NEDCs)"),
        real!(R, "speedReference", input)
            .input()
            .display(&METRE_PER_SECOND, "km/h")
            .range(0.0, 100.0)
            .describe("Reference speed from outside (speedSource = input)")
            .begins(REFERENCE_INPUT),
    ]
});

/// The reference's groups: its parameters, and its input (which a car declares among its inputs).
pub const REFERENCE_PARAMETERS: &str = "reference parameters";
pub const REFERENCE_INPUT: &str = "reference input";
