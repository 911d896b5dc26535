"""The project's tools: simulate an FMU, validate, run the composite cars and the studies, plot,
benchmark. One command, `powertrain`, with a sub-command each (`powertrain --help`)."""
