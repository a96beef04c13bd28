"""libcosim (DNV's Open Simulation Platform, through libcosimpy) as a second, independent master:
the FMU loads in FMI Library without a warning, and libcosim and fmpy give the same results to
round-off (both call the same deterministic binary with the same inputs, so any difference would
be a master's handling of init, start values or input timing)."""
import json
import os
import subprocess
import sys

import numpy as np
import pytest

HERE = os.path.dirname(__file__)
NAMES = ["thrust", "CT", "power", "CL[1,1]", "CL[2,5]", "CL[4,10]", "CM[1,10]", "f_normal[1,10]",
         "f_normal[3,4]", "alpha[2,7]"]


def run_libcosim(fmu_path, coll0, coll2):
    p = subprocess.run([sys.executable, os.path.join(HERE, "libcosim_driver.py"), fmu_path,
                        repr(float(coll0)), repr(float(coll2))] + NAMES,
                       capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr[-3000:]
    return json.loads(p.stdout.strip().splitlines()[-1]), p.stderr


@pytest.fixture(scope="module")
def cosim(fmu_path, starts):
    pytest.importorskip("libcosimpy")
    coll0 = starts["collective"]          # the start value: libcosim re-sets it
    coll2 = float(coll0 + np.radians(1.0))
    res, err = run_libcosim(fmu_path, coll0, coll2)
    return coll0, coll2, res, err


def test_fmi_library_loads_without_warnings(cosim):
    # FMIL used to warn "[FMI2XML] Start attribute is required for this causality, variability
    # and initial combination" for the independent `time` variable on every load (item 4).
    err = cosim[3]
    bad = [l for l in err.splitlines() if "FMI2XML" in l or "FMILIB" in l or "warning" in l.lower()]
    assert not bad, "\n".join(bad)


def test_libcosim_matches_fmpy_to_round_off(cosim, slave):
    coll0, coll2, res, _ = cosim
    s = slave(stop_time=1.0)
    s.fmu.enterInitializationMode()
    s.set(collective=coll0)
    s.fmu.exitInitializationMode()
    t0 = dict(zip(NAMES, s.get(*NAMES)))
    s.run(0.05, 1e-3)
    t05 = dict(zip(NAMES, s.get(*NAMES)))
    s.set(collective=coll2)
    s.run(0.05, 1e-3)
    t10 = dict(zip(NAMES, s.get(*NAMES)))
    # Same binary, same inputs, same step sequence: agreement to round-off (libcosim's time is
    # integer nanoseconds, so its communication points are 1e-3 s exactly; fmpy accumulates
    # t += h. The FMU lands on each point, and the points differ by < 1e-15 s).
    for when, want in [("t0", t0), ("t05", t05), ("t10", t10)]:
        for n in NAMES:
            assert res[when][n] == pytest.approx(want[n], rel=1e-12, abs=1e-12), (when, n)
    # The manipulator's input change acted: 1 deg more collective is more thrust.
    assert res["t10"]["thrust"] > 1.05 * res["t05"]["thrust"]
    assert res["status_time"] == 100_000_000     # 0.1 s in libcosim's nanoseconds
