"""Runs the packaged FMU in libcosim (DNV's Open Simulation Platform, via libcosimpy) and prints
one JSON object: the outputs named on the command line at t = 0 (the observer's first sample,
taken after initialisation), at t = 0.05 and at t = 0.1, with 1 ms steps; an initial value equal
to the start value for `collective` and `airfoil_file` (libcosim then re-sets them before exiting
initialization mode, the pattern that exposed stale outputs); `collective` set to COLL2 at
t = 0.05 through an override manipulator. Runs in its own process so that a libcosim abort
cannot take the test runner with it, and so that FMI Library's warnings on stderr can be read.

usage: libcosim_driver.py FMU COLL0 COLL2 NAME [NAME ...]
"""
import json
import sys

from libcosimpy.CosimEnums import CosimVariableType
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimManipulator import CosimManipulator
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave


def main():
    fmu, coll0, coll2, names = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), sys.argv[4:]
    # Warnings and above go to stderr: FMI Library's load-time warnings among them.
    log_output_level(CosimLogLevel.WARNING)
    ex = CosimExecution.from_step_size(step_size=1_000_000)  # nanoseconds
    # Keep the local slave referenced: libcosimpy frees it in __del__.
    local = CosimLocalSlave(fmu_path=fmu, instance_name="rotor")
    slave = ex.add_local_slave(local)
    vr = {v.name.decode(): v.reference for v in ex.slave_variables(slave)}
    ex.real_initial_value(slave, vr["collective"], coll0)
    ex.string_initial_value(slave, vr["airfoil_file"], "naca0012.csv")
    obs = CosimObserver.create_time_series()
    ex.add_observer(obs)
    last = CosimObserver.create_last_value()
    ex.add_observer(last)
    for n in names:
        obs.start_time_series(slave, vr[n], CosimVariableType.REAL)
    over = CosimManipulator.create_override()
    ex.add_manipulator(over)
    out = {"vr_collective": vr["collective"]}
    assert ex.simulate_until(target_time=50_000_000)
    # libcosimpy 0.0.6 trims samples by counting step numbers equal to 0, so ask for two
    # samples from step 0 to get the step-0 one (time 0, after initialisation).
    t0 = {}
    for n in names:
        times, steps, values = obs.time_series_real_samples(slave, vr[n], from_step=0, sample_count=2)
        assert times[0] == 0 and steps[0] == 0, (times, steps)
        t0[n] = values[0]
    out["t0"] = t0
    out["t05"] = dict(zip(names, last.last_real_values(slave, [vr[n] for n in names])))
    over.slave_real_values(slave, [vr["collective"]], [coll2])
    assert ex.simulate_until(target_time=100_000_000)
    out["t10"] = dict(zip(names, last.last_real_values(slave, [vr[n] for n in names])))
    out["status_time"] = ex.status().current_time
    print(json.dumps(out))


if __name__ == "__main__":
    main()
