"""One FMU instance through fmpy's FMU2Slave, its variables set and read by name, as every script
and test of this project drives our FMUs. Types come from the model description: Real, Integer,
Boolean and String by their own calls, an Enumeration by its item's name (or its number), so
no script repeats an enumeration's numbering.

    from fmu import Slave
    s = Slave("build/ElectricVehicle.fmu")
    s.initialize({"EM1": "TMK0175_100", "cycle": "FTP75", "transmissionRatio": 4.5})
    s.do_step(0.0, 1874.0)
    print(s.get("consumption"))
"""
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

_extracted = {}

def _unzipped(path):
    """Each FMU is extracted once per process, however many instances it gets."""
    if path not in _extracted:
        _extracted[path] = extract(path)
    return _extracted[path]

def item_number(md, name, item):
    """The number of enumeration item `item` of variable `name` (a number is returned as it is)."""
    if not isinstance(item, str):
        return int(item)
    items = next(v for v in md.modelVariables if v.name == name).declaredType.items
    for i in items:
        if i.name == item:
            return int(i.value)
    raise ValueError(f"{name}: no item '{item}' (items: {', '.join(i.name for i in items)})")

def start_values(path, values):
    """`values` with every enumeration item given by name replaced by its number, for fmpy's
    simulate_fmu, which takes numbers only."""
    md = read_model_description(str(path))
    kinds = {v.name: v.type for v in md.modelVariables}
    return {n: item_number(md, n, x) if kinds[n] == "Enumeration" else x for n, x in values.items()}

class Slave:
    def __init__(self, path, instance_name="instance"):
        self.path = str(path)
        self.md = read_model_description(self.path)
        self.var = {v.name: v for v in self.md.modelVariables}
        self.slave = FMU2Slave(guid=self.md.guid, unzipDirectory=_unzipped(self.path),
                               modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=instance_name)
        self.slave.instantiate()

    def set(self, values):
        """Sets each name = value with the call its declared type needs."""
        for name, value in values.items():
            v = self.var[name]
            vr = [v.valueReference]
            if v.type == "Real":
                self.slave.setReal(vr, [float(value)])
            elif v.type == "Integer":
                self.slave.setInteger(vr, [int(value)])
            elif v.type == "Enumeration":
                self.slave.setInteger(vr, [item_number(self.md, name, value)])
            elif v.type == "Boolean":
                self.slave.setBoolean(vr, [bool(value)])
            else:
                self.slave.setString(vr, [str(value)])

    def get(self, *names):
        """The values of Real variables, one float or a list for several names."""
        values = self.slave.getReal([self.var[n].valueReference for n in names])
        return values[0] if len(names) == 1 else values

    def initialize(self, values=None, start_time=0.0, stop_time=None):
        """setupExperiment, the start values in initialization mode, then exitInitializationMode."""
        self.slave.setupExperiment(startTime=start_time, stopTime=stop_time)
        self.slave.enterInitializationMode()
        self.set(values or {})
        self.slave.exitInitializationMode()

    def do_step(self, t, h):
        return self.slave.doStep(t, h)

    def reset(self):
        self.slave.reset()

    def terminate(self):
        self.slave.terminate()

    def free(self):
        self.slave.freeInstance()
