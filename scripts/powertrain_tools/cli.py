"""`powertrain`: the project's tools as sub-commands.

    powertrain simulate build/ElectricVehicle.fmu --start cycle=FTP75 --plot out/ftp.png
    powertrain validate
    powertrain ssp build/ssp/ElectricCar1.ssp --step 0.01 --plot out/car1.png
    powertrain study

Every ordinary mistake (a missing file, an unknown variable, a value that is not a number, a
value the FMU refuses, a malformed input file) is said in one line on stderr, with exit status 2;
a traceback means a fault of the tool, worth reporting.
"""
import importlib
import sys

from .errors import UserError

# sub-command -> (module, what it does); each module has main(argv) and its own --help.
COMMANDS = {
    "simulate": ("simulate", "run one FMU (its default experiment or as given) and write CSV, plot or a summary"),
    "validate": ("validate", "validate packaged FMUs with fmpy (default: every FMU in build/)"),
    "ssp": ("ssp", "run a composite car's SSP system file in libcosim, Ecos or fmpy"),
    "containers": ("container", "build each composite car of build/ssp/ as one FMU into build/containers/"),
    "composite": ("composite", "the composite cars against the monolithic ones"),
    "study": ("study", "the electric car's design study (thesis section 2.6)"),
    "hybrid-study": ("hybrid_study", "the hybrid's studies (thesis section 3.7)"),
    "fidelity": ("fidelity", "the electric car against the thesis' Table 2.6.2"),
    "cross-check": ("cross_check", "replay every reference case in fmpy and libcosim"),
    "plot-motor": ("plot_motor", "plot the motors' characterization (characterize_motor's output)"),
    "plot-engine": ("plot_engine", "plot the Engine FMU's maps and a run's fuel per map region"),
    "plot-hybrid": ("plot_hybrid", "run the HybridVehicle and plot its traces and energy flows"),
    "bench": ("bench_vehicle", "the cars against NREL's FASTSim, side by side"),
    "bench-c": ("bench_c", "per-call costs as a native C host sees them"),
    "mutants-table": ("mutants_table", "the table of a cargo-mutants run"),
    "gearbox-example": ("gearbox_example", "write the gearbox efficiency table example"),
}


def usage():
    width = max(map(len, COMMANDS))
    lines = ["usage: powertrain COMMAND [options]   (powertrain COMMAND --help for its options)", "", "commands:"]
    lines += [f"  {name:<{width}}  {what}" for name, (_, what) in COMMANDS.items()]
    return "\n".join(lines)


def run(argv):
    """The exit status of `powertrain argv...`."""
    if not argv or argv[0] in ("-h", "--help", "help"):
        print(usage())
        return 0 if argv else 2
    name, rest = argv[0], argv[1:]
    if name not in COMMANDS:
        import difflib
        close = difflib.get_close_matches(name, COMMANDS, n=3)
        hint = f" (did you mean {', '.join(close)}?)" if close else ""
        print(f"powertrain: no command '{name}'{hint}; `powertrain --help` lists them", file=sys.stderr)
        return 2
    module = importlib.import_module(f"powertrain_tools.{COMMANDS[name][0]}")
    sys.argv[0] = f"powertrain {name}"  # argparse names the command in its messages
    try:
        status = module.main(rest)
    except UserError as e:
        print(f"powertrain {name}: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"powertrain {name}: interrupted", file=sys.stderr)
        return 130
    return status if isinstance(status, int) else 0


def main():
    sys.exit(run(sys.argv[1:]))


if __name__ == "__main__":
    main()
