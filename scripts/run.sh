#!/usr/bin/env bash
# The main job, from a fresh clone: set up, build and package every FMU and the composite cars'
# SSP files, validate each FMU with fmpy, then run each FMU through what it is for and plot it
# (the README lists what lands in out/). Leaves the source tree as it found it (checked at the end).
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/tree.sh
tree_before=$(tree_state)
scripts/setup.sh
scripts/package.sh
pt=.venv/bin/powertrain
$pt validate
$pt simulate build/Battery.fmu \
    --input scripts/profiles/battery_urban.csv --stop 3600 --step 1 \
    --outputs current voltage SOC power temperature energyLoss \
    --csv out/battery_urban.csv --plot out/battery_urban.png
# The motor's characterization (thesis Figure 2.3.4): envelope, efficiency map, points A, B, C.
cargo run --release --quiet --bin characterize_motor -- --out out/motor
$pt plot-motor --dir out/motor
# The engine through a 700 s urban profile with start&stop, its map (thesis Figure 3.4.1) and the
# share of fuel burnt in each region of it (Figure 3.7.2).
$pt simulate build/Engine.fmu \
    --input scripts/profiles/engine_urban.csv --stop 700 --step 0.5 \
    --outputs speed torque power fuelMassFlow fuelMass efficiency \
    --csv out/engine/engine_urban.csv --plot out/engine/engine_urban.png
$pt plot-engine build/Engine.fmu --result out/engine/engine_urban.csv --out out/engine
# The small urban electric car (configuration 1, tau_T = 4.5) following the NEDC.
$pt simulate build/ElectricVehicle.fmu --step 1 \
    --outputs speed referenceSpeed EM1.torque EM1.temperature busPower energyBus \
    --csv out/vehicle/nedc.csv --plot out/vehicle/nedc.png
# The same car as a composite of the ElectricChassis, Motor and Battery FMUs (build/ssp/), in libcosim.
$pt ssp build/ssp/ElectricCar1.ssp --step 0.01 \
    --outputs chassis.speed chassis.referenceSpeed EM1.torque EM1.temperature battery.SOC battery.voltage \
    battery.current chassis.energyBus --csv out/composite/car1.csv --plot out/composite/car1.png
# The simple hybrid as a composite of the HybridChassis, Engine, Motor and Battery FMUs, in fmpy
# (its TMK0175-050 is an Enumeration parameter, which libcosim cannot set), at the car's 5 ms.
$pt ssp build/ssp/HybridCar4.ssp --engine fmpy --step 0.005 \
    --outputs chassis.speed chassis.referenceSpeed engine.torque EM.torque chassis.engine.speed battery.SOC \
    engine.fuelMass --csv out/composite/hybrid4.csv --plot out/composite/hybrid4.png
# And the parallel hybrid of chapter 3 (simple-hybrid strategy) on the NEDC: traces and energy flows.
$pt plot-hybrid build/HybridVehicle.fmu --start strategy=simpleHybrid --out out/hybrid
tree_unchanged "$tree_before" run.sh
