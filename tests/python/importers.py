"""The same experiment run through two independent importers: fmpy's FMU2Slave and DNV's libcosim.
Inputs are piecewise constant: `inputs(t)` gives the values held over the step that starts at t."""
import numpy as np
from fmpy import read_model_description
from powertrain_tools.fmu import Slave

def variables(fmu):
    md = read_model_description(fmu)
    return md, {v.name: v for v in md.modelVariables}

def run_fmpy(fmu, t_end, h, outputs, inputs=lambda t: {}, start=None, instance="fmpy"):
    s = Slave(fmu, instance_name=instance)
    # Inputs at t = 0 are set during initialization, as libcosim does: the initial state may
    # depend on them (the Motor's integrator starts holding the back-EMF of the initial speed).
    s.initialize({**(start or {}), **inputs(0.0)})
    rows = [[0.0] + _row(s, outputs)]
    n = int(round(t_end / h))
    for k in range(n):
        t = k * h
        s.set(inputs(t))
        s.do_step(t, h)
        rows.append([(k + 1) * h] + _row(s, outputs))
    s.terminate()
    s.free()
    return np.array(rows)

def _row(s, outputs):
    values = s.get(*outputs)
    return list(values) if len(outputs) > 1 else [values]

def run_libcosim(fmu, t_end, h, outputs, inputs=lambda t: {}, start=None):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimManipulator import CosimManipulator
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    log_output_level(CosimLogLevel.WARNING)
    step_ns = int(round(h * 1e9))
    ex = CosimExecution.from_step_size(step_ns)
    idx = ex.add_local_slave(CosimLocalSlave(fmu_path=fmu, instance_name="libcosim"))
    vr = {v.name.decode(): v.reference for v in ex.slave_variables(idx)}
    _, var = variables(fmu)
    boolean = {n for n, v in var.items() if v.type == "Boolean"}

    def initial(name, value):
        if name in boolean:
            ex.boolean_initial_value(idx, vr[name], bool(value))
        else:
            ex.real_initial_value(idx, vr[name], value)

    def override(name, value):
        if name in boolean:
            manipulator.slave_boolean_values(idx, [vr[name]], [bool(value)])
        else:
            manipulator.slave_real_values(idx, [vr[name]], [value])

    observer = CosimObserver.create_last_value()
    ex.add_observer(observer)
    manipulator = CosimManipulator.create_override()
    ex.add_manipulator(manipulator)
    for name, value in {**(start or {}), **inputs(0.0)}.items():
        initial(name, value)
    refs = [vr[n] for n in outputs]
    rows = []
    n = int(round(t_end / h))
    for k in range(n):
        t = k * h
        if k > 0:
            for name, value in inputs(t).items():
                override(name, value)
        assert ex.step(), f"libcosim step {k} failed"
        rows.append([(k + 1) * h] + observer.last_real_values(idx, refs))
    return np.array(rows)
