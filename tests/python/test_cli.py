"""The `powertrain` command as a new user meets it: every ordinary mistake gets one line on stderr
naming what is wrong, and exit status 2, never a traceback; the defaults do what the help says."""
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

from conftest import fmu_path

POWERTRAIN = Path(sys.executable).parent / "powertrain"


def run(*args, cwd=None):
    return subprocess.run([str(POWERTRAIN), *map(str, args)], capture_output=True, text=True, cwd=cwd, timeout=300)


def refused(r, *fragments):
    """The run failed with one clear line on stderr holding every fragment."""
    assert r.returncode == 2, (r.returncode, r.stdout, r.stderr)
    assert "Traceback" not in r.stderr, r.stderr
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1, r.stderr
    for f in fragments:
        assert f in lines[0], (f, lines[0])
    return lines[0]


def write(path, text):
    path.write_text(text)
    return path


def test_the_command_lists_its_sub_commands():
    r = run("--help")
    assert r.returncode == 0
    for name in ("simulate", "validate", "ssp", "study", "hybrid-study", "fidelity", "bench"):
        assert f"  {name} " in r.stdout


def test_an_unknown_sub_command_names_the_closest():
    refused(run("simulat"), "no command 'simulat'", "simulate")


def test_a_missing_fmu(tmp_path):
    refused(run("simulate", tmp_path / "Batery.fmu"), "powertrain simulate: no such file", "Batery.fmu")


def test_a_file_that_is_not_a_zip(tmp_path):
    refused(run("simulate", write(tmp_path / "notes.fmu", "hello")), "is not an FMU (not a zip archive)")


def test_a_zip_without_a_model_description(tmp_path):
    path = tmp_path / "empty.fmu"
    with zipfile.ZipFile(path, "w") as z:
        z.writestr("readme.txt", "no model here")
    refused(run("simulate", path), "is not an FMU (no modelDescription.xml")


def test_a_misspelt_parameter_names_the_closest():
    refused(run("simulate", fmu_path("ElectricVehicle"), "--start", "cycel=FTP75"),
            "ElectricVehicle has no variable 'cycel'", "closest: cycle")


def test_an_unknown_enumeration_item_lists_the_items():
    refused(run("simulate", fmu_path("ElectricVehicle"), "--start", "cycle=FTP76"),
            "cycle: no item 'FTP76'", "FTP75", "NEDC")


def test_a_value_that_is_not_a_number():
    refused(run("simulate", fmu_path("Battery"), "--start", "SOC0=abc"), "SOC0 is a Real", "'abc' is not a number")


def test_a_start_value_without_its_equals_sign():
    refused(run("simulate", fmu_path("Battery"), "--start", "SOC0"), "'SOC0': a start value is NAME=VALUE")


def test_an_output_cannot_be_given_a_start_value():
    refused(run("simulate", fmu_path("Battery"), "--start", "voltage=300"), "voltage is an output of Battery")


def test_a_value_the_fmu_refuses_gives_its_message_once():
    line = refused(run("simulate", fmu_path("Battery"), "--start", "SOC0=1.5", "--stop", "10"), "SOC0 = 1.5 refused")
    # the FMU's own words: the variable, the value and the range it allows
    assert line.count("1.5") >= 2 and "SOC0" in line.split("refused:", 1)[1], line


def test_an_unknown_output_names_the_closest():
    refused(run("simulate", fmu_path("Battery"), "--stop", "10", "--outputs", "voltag"),
            "Battery has no variable 'voltag'", "voltage")


def test_an_empty_input_file(tmp_path):
    refused(run("simulate", fmu_path("Battery"), "--input", write(tmp_path / "in.csv", "")), "is empty")


def test_a_ragged_input_file(tmp_path):
    path = write(tmp_path / "in.csv", "time,current\n0,10\n5,20,30\n")
    refused(run("simulate", fmu_path("Battery"), "--input", path), "line 3: 3 values for 2 columns")


def test_a_misspelt_input_column(tmp_path):
    path = write(tmp_path / "in.csv", "time,curent\n0,10\n5,10\n")
    refused(run("simulate", fmu_path("Battery"), "--input", path), "column 'curent' is not a variable",
            "closest: current")


def test_an_output_as_input_column(tmp_path):
    path = write(tmp_path / "in.csv", "time,voltage\n0,10\n5,10\n")
    refused(run("simulate", fmu_path("Battery"), "--input", path), "column 'voltage' is output, not an input")


def test_input_times_that_go_back(tmp_path):
    path = write(tmp_path / "in.csv", "time,current\n0,10\n10,10\n5,10\n")
    refused(run("simulate", fmu_path("Battery"), "--input", path), "line 4: time 5 is before the row above's 10")


def test_a_number_in_an_input_file_that_is_not_one(tmp_path):
    path = write(tmp_path / "in.csv", "time,current\n0,10\n10,ten\n")
    refused(run("simulate", fmu_path("Battery"), "--input", path), "line 3, column 'current': 'ten' is not a number")


def test_dotted_input_names_reach_the_fmu(tmp_path):
    """The ElectricChassis' inputs are named battery.voltage, EM1.torque...: a column of that name
    is that input (a pack at 400 V, then 350 V from t = 5 s)."""
    path = write(tmp_path / "in.csv", "time,battery.voltage,battery.openCircuitVoltage\n0,400,400\n5,400,400\n5,350,350\n10,350,350\n")
    out = tmp_path / "out.csv"
    r = run("simulate", fmu_path("ElectricChassis"), "--input", path, "--step", "1", "--outputs",
            "battery.voltage", "--csv", out)
    assert r.returncode == 0, r.stderr
    rows = [line.split(",") for line in out.read_text().splitlines()]
    assert rows[0] == ["time", "battery.voltage"]
    values = {float(t): float(v) for t, v in rows[1:]}
    assert values[4.0] == 400.0 and values[10.0] == 350.0


def test_a_repeated_time_is_a_jump_and_reals_are_linear_between_rows(tmp_path):
    path = write(tmp_path / "in.csv", "time,current\n0,0\n10,100\n10,-50\n20,-50\n")
    out = tmp_path / "out.csv"
    r = run("simulate", fmu_path("Battery"), "--input", path, "--step", "2.5", "--outputs", "current", "--csv", out)
    assert r.returncode == 0, r.stderr
    rows = {float(t): float(i) for t, i in (line.split(",") for line in out.read_text().splitlines()[1:])}
    # an output at t is the input set at the step's start, t - 2.5
    assert rows[5.0] == pytest.approx(25.0) and rows[12.5] == -50.0


def test_the_stop_time_follows_the_chosen_cycle(tmp_path):
    out = tmp_path / "ftp.csv"
    r = run("simulate", fmu_path("ElectricVehicle"), "--start", "cycle=FTP75", "--step", "2", "--outputs",
            "distance", "--csv", out)
    assert r.returncode == 0, r.stderr
    last = out.read_text().splitlines()[-1].split(",")
    assert float(last[0]) == 1874.0 and "FTP75" in r.stdout


def test_the_step_defaults_to_the_default_experiments(tmp_path):
    out = tmp_path / "motor.csv"
    r = run("simulate", fmu_path("Motor"), "--stop", "0.05", "--outputs", "torque", "--csv", out)
    assert r.returncode == 0, r.stderr
    times = [float(line.split(",")[0]) for line in out.read_text().splitlines()[1:]]
    assert times == pytest.approx([0.0, 0.01, 0.02, 0.03, 0.04, 0.05])


def test_without_csv_or_plot_it_prints_the_final_values():
    r = run("simulate", fmu_path("Battery"), "--stop", "60", "--start", "current=33.5")
    assert r.returncode == 0, r.stderr
    assert "Battery: 0 to 60 s" in r.stdout
    soc = next(line for line in r.stdout.splitlines() if line.split()[0] == "SOC")
    assert "%" in soc  # in its display unit


def test_the_plot_draws_the_models_usual_set(tmp_path):
    """The HybridVehicle has 79 outputs; the plot shows the usual ten in a few panels."""
    out = tmp_path / "hybrid.png"
    r = run("simulate", fmu_path("HybridVehicle"), "--stop", "60", "--plot", out)
    assert r.returncode == 0, r.stderr
    from PIL import Image
    assert Image.open(out).size[1] < 2000


def test_an_fmi3_fmu_runs_as_its_fmi2_twin(root, tmp_path):
    """`simulate` takes the FMI 3.0 build as well: the same file, byte for byte, for the same run,
    and its refusals in the same words (the FMI 3.0 function named)."""
    args = ["--start", "cycle=NYCC", "EM2=TMK0175_050", "--stop", "200", "--outputs", "speed", "EM1.torque", "energyBus"]
    a = run("simulate", fmu_path("ElectricVehicle"), *args, "--csv", tmp_path / "a.csv")
    b = run("simulate", root / "build" / "fmi3" / "ElectricVehicle.fmu", *args, "--csv", tmp_path / "b.csv")
    assert a.returncode == 0 and b.returncode == 0, a.stderr + b.stderr
    assert (tmp_path / "a.csv").read_bytes() == (tmp_path / "b.csv").read_bytes()
    line = refused(run("simulate", root / "build" / "fmi3" / "Battery.fmu", "--start", "SOC0=1.5"), "SOC0")
    assert "fmi3SetFloat64" in line and "outside its range" in line
