"""One FMU instance through fmpy's FMU2Slave (or FMU3Slave for an FMI 3.0 FMU), its variables
set and read by name, as every tool and test of this project drives our FMUs. Types come from the model description: Real, Integer,
Boolean and String by their own calls, an Enumeration by its item's name (or its number), so
no tool repeats an enumeration's numbering. The FMU's log messages are kept (`Slave.messages`),
so that a refused value can be reported with the FMU's own words.

    from powertrain_tools.fmu import Slave
    s = Slave("build/ElectricVehicle.fmu")
    s.initialize({"EM1": "TMK0175_100", "cycle": "FTP75", "transmissionRatio": 4.5})
    s.do_step(0.0, 1874.0)
    print(s.get("consumption"))
"""
import difflib
import itertools
import zipfile
from pathlib import Path

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

from .errors import UserError

_extracted = {}

STATUS = ["OK", "Warning", "Discard", "Error", "Fatal", "Pending"]


def _unzipped(path):
    """Each FMU is extracted once per process, however many instances it gets."""
    if path not in _extracted:
        _extracted[path] = extract(path)
    return _extracted[path]


def read_description(path):
    """The model description of the FMU at `path`, or a UserError that says why there is none."""
    p = Path(path)
    if not p.exists():
        raise UserError(f"no such file: {path}")
    if p.is_dir():
        raise UserError(f"{path} is a folder, not an FMU")
    if not zipfile.is_zipfile(p):
        raise UserError(f"{path} is not an FMU (not a zip archive)")
    with zipfile.ZipFile(p) as z:
        if "modelDescription.xml" not in z.namelist():
            raise UserError(f"{path} is not an FMU (no modelDescription.xml in the archive)")
    try:
        return normalized(read_model_description(str(p)))
    except Exception as e:  # fmpy's parser: XML, schema or version errors
        raise UserError(f"{path}: its modelDescription.xml cannot be read ({e})") from None


# FMI 3.0's names of the types FMI 2.0 calls Real and Integer; an Enumeration, a Boolean and a
# String keep their names.
_FMI2_NAME = {"Float64": "Real", "Int32": "Integer"}


def normalized(md):
    """An FMI 3.0 description read with FMI 2.0's type names and its token as `guid`, so that the
    tools treat both standards' FMUs alike (the Slave makes each standard's calls)."""
    if md.fmiVersion.startswith("3"):
        for v in md.modelVariables:
            v.type = _FMI2_NAME.get(v.type, v.type)
        md.guid = md.instantiationToken
    return md


def closest(name, names):
    """' (closest: a, b)' for a misspelt name, or ''."""
    near = difflib.get_close_matches(name, list(names), n=4, cutoff=0.6)
    if not near:
        near = [n for n in names if name.lower() in n.lower()][:4]
    return f" (closest: {', '.join(near)})" if near else ""


def variable(md, name):
    """The variable `name` of the model description, or a UserError naming the closest ones."""
    for v in md.modelVariables:
        if v.name == name:
            return v
    raise UserError(f"{md.modelName} has no variable '{name}'{closest(name, [v.name for v in md.modelVariables])}")


def item_number(md, name, item):
    """The number of enumeration item `item` of variable `name` (a number is returned as it is)."""
    items = variable(md, name).declaredType.items
    if not isinstance(item, str):
        number = int(item)
        if number not in [int(i.value) for i in items]:
            raise UserError(f"{name}: no item {number} (items: {', '.join(f'{i.name} = {i.value}' for i in items)})")
        return number
    for i in items:
        if i.name == item or i.value == item:
            return int(i.value)
    raise UserError(f"{name}: no item '{item}' (items: {', '.join(i.name for i in items)})")


def parse_value(md, name, text):
    """The value the text `text` gives variable `name`, by its declared type."""
    v = variable(md, name)
    if not isinstance(text, str):
        return item_number(md, name, text) if v.type == "Enumeration" else text
    if v.type == "Real":
        try:
            return float(text)
        except ValueError:
            raise UserError(f"{name} is a Real{f' in {v.unit}' if v.unit else ''}, and '{text}' is not a number") from None
    if v.type == "Integer":
        try:
            return int(text)
        except ValueError:
            raise UserError(f"{name} is an Integer, and '{text}' is not one") from None
    if v.type == "Boolean":
        value = {"true": True, "false": False, "1": True, "0": False}.get(text.lower())
        if value is None:
            raise UserError(f"{name} is a Boolean: give true or false, not '{text}'")
        return value
    if v.type == "Enumeration":
        return item_number(md, name, int(text) if text.lstrip("-").isdigit() else text)
    return text


def start_values(path, values):
    """`values` with every enumeration item given by name replaced by its number, for fmpy's
    simulate_fmu, which takes numbers only."""
    md = normalized(read_model_description(str(path)))
    return {n: parse_value(md, n, x) if variable(md, n).type == "Enumeration" else x for n, x in values.items()}


# fmpy's native logger proxy (which formats the FMU's variadic message) keeps one logger function
# for the whole process, whichever callbacks it was last given, fmpy's own default ones included.
# So there is one logger here, made once and never freed, and each instance's messages reach it
# through the callbacks' componentEnvironment, a number per instance; a message of an instance
# this module did not make (fmpy's simulate_fmu) is printed as fmpy prints it.
_sinks = {}
_keys = itertools.count(1)


def _log(env, instance, status, category, message):
    text = message.decode("utf-8", "replace") if message else ""
    label = STATUS[status] if 0 <= status < len(STATUS) else str(status)
    sink = _sinks.get(env)
    if sink is None:
        print(f"[{label.upper()}] {text}")
    else:
        sink.append((label, text))


_logger = None


def _callbacks(key):
    global _logger
    from ctypes import byref

    from fmpy import calloc, free
    from fmpy.fmi2 import (fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE, fmi2CallbackFunctions,
                           fmi2CallbackLoggerTYPE)
    from fmpy.logging import addLoggerProxy
    if _logger is None:
        _logger = fmi2CallbackLoggerTYPE(_log)
    callbacks = fmi2CallbackFunctions()
    callbacks.logger = _logger
    callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    callbacks.componentEnvironment = key
    addLoggerProxy(byref(callbacks))
    return callbacks


class Slave:
    def __init__(self, path, instance_name="instance"):
        self.path = str(path)
        self.md = normalized(read_model_description(self.path))
        self.var = {v.name: v for v in self.md.modelVariables}
        self.messages = []  # (status, message) as the FMU logged them
        self._key = next(_keys)
        _sinks[self._key] = self.messages
        self.fmi3 = self.md.fmiVersion.startswith("3")
        if self.fmi3:
            from fmpy.fmi3 import FMU3Slave

            # FMI 3.0's logger is not variadic and fmpy passes no environment: a function per
            # instance collects its messages.
            def log3(env, status, category, message):
                label = STATUS[status] if 0 <= status < len(STATUS) else str(status)
                self.messages.append((label, message.decode("utf-8", "replace") if message else ""))

            self.slave = FMU3Slave(guid=self.md.guid, unzipDirectory=_unzipped(self.path),
                                   modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=instance_name)
            self.slave.instantiate(loggingOn=True, logMessage=log3)
        else:
            self._callbacks = _callbacks(self._key)
            self.slave = FMU2Slave(guid=self.md.guid, unzipDirectory=_unzipped(self.path),
                                   modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=instance_name)
            self.slave.instantiate(callbacks=self._callbacks)
        # Errors reach the logger always; discards and warnings only when asked for, and a tool
        # that reports why a step stopped needs them.
        wanted = [c for c in ("logStatusWarning", "logStatusDiscard")
                  if c in [getattr(k, "name", k) for k in self.md.logCategories]]
        if wanted:
            self.slave.setDebugLogging(True, wanted)

    def last_error(self):
        """The FMU's last Error or Discard message, or ''."""
        for status, message in reversed(self.messages):
            if status in ("Error", "Fatal", "Discard"):
                return message
        return ""

    def set(self, values):
        """Sets each name = value with the call its declared type needs."""
        for name, value in values.items():
            v = self.var[name]
            vr = [v.valueReference]
            f3 = self.fmi3
            if v.type == "Real":
                (self.slave.setFloat64 if f3 else self.slave.setReal)(vr, [float(value)])
            elif v.type == "Integer":
                (self.slave.setInt32 if f3 else self.slave.setInteger)(vr, [int(value)])
            elif v.type == "Enumeration":
                (self.slave.setInt64 if f3 else self.slave.setInteger)(vr, [item_number(self.md, name, value)])
            elif v.type == "Boolean":
                self.slave.setBoolean(vr, [bool(value)])
            else:
                self.slave.setString(vr, [str(value)])

    def get(self, *names):
        """The values of Real variables, one float or a list for several names."""
        get = self.slave.getFloat64 if self.fmi3 else self.slave.getReal
        values = get([self.var[n].valueReference for n in names])
        return values[0] if len(names) == 1 else values

    def get_any(self, names):
        """The values of variables of any type, in the order of `names` (Booleans as 0/1, an
        Enumeration as its number)."""
        out = {}
        sl = self.slave
        calls = ((("Real", sl.getFloat64), ("Integer", sl.getInt32), ("Enumeration", sl.getInt64))
                 if self.fmi3 else
                 (("Real", sl.getReal), ("Integer", sl.getInteger), ("Enumeration", sl.getInteger)))
        for kind, call in calls + (("Boolean", sl.getBoolean),):
            some = [n for n in names if self.var[n].type == kind]
            if some:
                out.update(zip(some, call([self.var[n].valueReference for n in some])))
        return [float(out[n]) for n in names]

    def enter(self, start_time=0.0, stop_time=None):
        """Into initialization mode (FMI 2.0: setupExperiment first)."""
        if self.fmi3:
            self.slave.enterInitializationMode(startTime=start_time, stopTime=stop_time)
        else:
            self.slave.setupExperiment(startTime=start_time, stopTime=stop_time)
            self.slave.enterInitializationMode()

    def exit(self):
        self.slave.exitInitializationMode()

    def initialize(self, values=None, start_time=0.0, stop_time=None):
        """Into initialization mode, the start values, then exitInitializationMode."""
        self.enter(start_time, stop_time)
        self.set(values or {})
        self.exit()

    def do_step(self, t, h):
        return self.slave.doStep(t, h)

    def last_successful_time(self):
        """Where the last step ended: FMI 2.0's fmi2LastSuccessfulTime, FMI 3.0's time."""
        if self.fmi3:
            return self.slave.getFloat64([0])[0]
        from fmpy.fmi2 import fmi2LastSuccessfulTime
        return self.slave.getRealStatus(fmi2LastSuccessfulTime)

    def reset(self):
        self.slave.reset()

    def terminate(self):
        self.slave.terminate()

    def free(self):
        self.slave.freeInstance()
        _sinks.pop(self._key, None)
