"""Trim and case sweeps of the RotorAirloads FMU through fmpy, on Dask distributed.

    from rotor_sweep import RotorFMU, trim, sweep, SweepOptions
    with RotorFMU("RotorAirloads.fmu", {"V_inf": 43.86, "shaft_angle": -0.053}) as rotor:
        result = trim(rotor, 0.0064)          # collective and cyclics, zero hub moments
    sweep("cases.csv", "out", "RotorAirloads.fmu", workers=2)

The command line is `python -m rotor_sweep CASES.csv --out DIR` (tools/sweep.sh in the
repository).
"""
from .fmu import FMUError, RotorFMU
from .sweep import RESULT_COLUMNS, SweepOptions, SweepReport, read_cases, run_case, sweep
from .trim import TrimFailed, TrimResult, start_controls, trim

__all__ = ["FMUError", "RotorFMU", "RESULT_COLUMNS", "SweepOptions", "SweepReport", "read_cases",
           "run_case", "sweep", "TrimFailed", "TrimResult", "start_controls", "trim"]
