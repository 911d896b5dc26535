#!/usr/bin/env bash
# The main job, from a fresh clone: set up, build and package every FMU, validate each with
# fmpy, then run the Battery FMU through an hour of an urban current profile and plot it.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/package.sh
.venv/bin/python scripts/validate.py
.venv/bin/python scripts/simulate.py build/Battery.fmu \
    --input scripts/profiles/battery_urban.csv --stop 3600 --step 1 \
    --outputs current voltage SOC power temperature energyLoss \
    --csv out/battery_urban.csv --plot out/battery_urban.png
# The motor's characterization (thesis Figure 2.3.4): envelope, efficiency map, points A, B, C.
cargo run --release --quiet --bin characterize_motor -- --out out/motor
.venv/bin/python scripts/plot_motor.py --dir out/motor
# The engine through a 700 s urban profile with start&stop, its map (thesis Figure 3.4.1) and the
# share of fuel burnt in each region of it (Figure 3.7.2).
.venv/bin/python scripts/simulate.py build/Engine.fmu \
    --input scripts/profiles/engine_urban.csv --stop 700 --step 0.5 \
    --outputs speed torque power fuelMassFlow fuelMass efficiency \
    --csv out/engine/engine_urban.csv --plot out/engine/engine_urban.png
.venv/bin/python scripts/plot_engine.py build/Engine.fmu --result out/engine/engine_urban.csv --out out/engine
# The small urban electric car (configuration 1, tau_T = 4.5) following the NEDC.
.venv/bin/python scripts/simulate.py build/ElectricVehicle.fmu --stop 1180 --step 1 \
    --outputs speed referenceSpeed EM1.torque EM1.temperature busPower energyBus \
    --csv out/vehicle/nedc.csv --plot out/vehicle/nedc.png
# The same car as a composite of the ElectricChassis, Motor and Battery FMUs (build/ssp/), in libcosim.
.venv/bin/python scripts/ssp.py build/ssp/ElectricCar1.ssp --step 0.01 \
    --csv out/composite/car1.csv --plot out/composite/car1.png
# The simple hybrid as a composite of the HybridChassis, Engine, Motor and Battery FMUs, in fmpy
# (its TMK0175-050 is an Enumeration parameter, which libcosim cannot set), at the car's 5 ms.
.venv/bin/python scripts/ssp.py build/ssp/HybridCar4.ssp --engine fmpy --step 0.005 \
    --outputs chassis.speed chassis.referenceSpeed engine.torque EM.torque chassis.engine.speed battery.SOC \
    engine.fuelMass --csv out/composite/hybrid4.csv --plot out/composite/hybrid4.png
# And the parallel hybrid of chapter 3 (simple-hybrid strategy) on the NEDC: traces and energy flows.
.venv/bin/python scripts/plot_hybrid.py build/HybridVehicle.fmu --start strategy=simpleHybrid --out out/hybrid
