"""Another team's battery, as a team with no Rust would make one: PythonFMU 0.7.0, its own
equations (a constant open-circuit voltage behind an internal resistance, a charge counter), and
the connector names, units and signs of the powertrain Battery FMU: current in A (positive
discharging); voltage, openCircuitVoltage in V; SOC in 1; temperature in K; maxPower and minPower
in W (positive drawn)."""
from pythonfmu import Fmi2Causality, Fmi2Slave, Fmi2Variability, Real


class OtherTeamBattery(Fmi2Slave):
    author = "another team"
    description = "Constant open-circuit voltage behind a resistance, with a charge counter"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.E = 345.6        # V, open-circuit voltage
        self.R = 0.0          # Ohm, internal resistance
        self.Q = 33.5 * 3600  # C, capacity
        self.SOC0 = 0.8
        self.current = 0.0
        self.SOC = self.SOC0
        self.voltage = self.E
        self.openCircuitVoltage = self.E
        self.temperature = 298.15
        self.maxPower = 1e6
        self.minPower = -1e6
        for name in ("E", "R", "Q", "SOC0"):
            self.register_variable(Real(name, causality=Fmi2Causality.parameter, variability=Fmi2Variability.fixed))
        self.register_variable(Real("current", causality=Fmi2Causality.input))
        for name in ("voltage", "openCircuitVoltage", "SOC", "temperature", "maxPower", "minPower"):
            self.register_variable(Real(name, causality=Fmi2Causality.output))

    def exit_initialization_mode(self):
        self.SOC = self.SOC0
        self.openCircuitVoltage = self.E
        self.voltage = self.E - self.R * self.current

    def do_step(self, current_time, step_size):
        self.SOC -= self.current * step_size / self.Q
        self.voltage = self.E - self.R * self.current
        return True
