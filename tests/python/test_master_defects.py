"""Regressions, through fmpy, for the defects other masters found (issue 11): stale section
outputs after an init-mode read and a re-set (libcosim), a foreign FMUstate handle (fmusim),
value references that collided across types (cofmpy), a bad airfoil file reported late."""
import ctypes
import numpy as np
import shutil

import pytest
from fmpy.fmi1 import FMICallException


def section_names(md):
    return [v.name for v in md.modelVariables
            if v.type == "Real" and v.causality == "output" and "," in v.name]


def test_init_read_then_same_value_set_gives_current_outputs(md, slave, starts):
    names = section_names(md)
    for v_inf in (0.0, 40.0):
        fresh = slave(name="fresh")
        fresh.fmu.enterInitializationMode()
        fresh.set(V_inf=v_inf)
        fresh.fmu.exitInitializationMode()
        want = fresh.get(*names)
        s = slave(name="reread")
        s.fmu.enterInitializationMode()
        s.set(V_inf=v_inf)
        s.get(*names)                              # libcosim reads in initialization mode
        s.set(collective=starts["collective"])     # ... sets the start value again
        s.fmu.setString([s.vr["airfoil_file"]], ["naca0012.csv"])
        s.fmu.exitInitializationMode()
        got = s.get(*names)
        stale = [n for n, a, b in zip(names, got, want) if a != b]
        assert not stale, f"V_inf {v_inf}: {len(stale)} stale, e.g. {stale[:3]}"


def test_unique_value_references_and_wrong_type_set_is_an_error(md, slave):
    vrs = [v.valueReference for v in md.modelVariables]
    assert len(vrs) == len(set(vrs)), "value references must be unique across types"
    assert "time" not in [v.name for v in md.modelVariables]
    s = slave()
    s.fmu.enterInitializationMode()
    before = s.get("cyclic_sin")
    with pytest.raises(FMICallException):
        s.fmu.setReal([s.vr["inflow_model"]], [0.0])   # what cofmpy does with every start value
    s.fmu.reset()
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.enterInitializationMode()
    assert s.get("cyclic_sin") == before


def test_fmusim_style_free_of_the_state_itself_is_caught(slave):
    s = slave().init()
    s.run(2e-3, 1e-3)
    state = s.fmu.getFMUstate()
    lib = s.fmu.dll
    f = lib.fmi2FreeFMUstate
    f.argtypes = [ctypes.c_void_p, ctypes.c_void_p]
    f.restype = ctypes.c_uint
    # fmusim 0.0.39 passes the state where fmi2FMUstate* is expected: a warning, never a crash.
    assert f(s.fmu.component, state) == 1          # fmi2Warning
    g = lib.fmi2SetFMUstate
    g.argtypes = [ctypes.c_void_p, ctypes.c_void_p]
    g.restype = ctypes.c_uint
    assert g(s.fmu.component, state) == 3          # freed: fmi2Error, not a use-after-free
    # A block of foreign memory is refused and left as it was.
    block = (ctypes.c_ubyte * 128)(*([0xA5] * 128))
    s.fmu.reset()
    s.fmu.setupExperiment(startTime=0.0)
    s.init()
    assert g(s.fmu.component, ctypes.addressof(block)) == 3
    assert all(b == 0xA5 for b in block)


@pytest.fixture
def broken_resources(md, unzipped, tmp_path):
    d = tmp_path / "fmu"
    shutil.copytree(unzipped, d)
    (d / "resources" / "broken.csv").write_text("alpha_deg,CL,CD,CM\n0,0.1,0.01,0\nten,1,0.02,0\n")
    return str(d)


def test_bad_airfoil_file_fails_at_set_string(md, broken_resources):
    """The SetString that names a missing or malformed table fails (fmpy raises on fmi2Error),
    instead of a later GetReal or ExitInitializationMode (where libcosim aborts)."""
    from fmpy.fmi2 import FMU2Slave
    vr = [v.valueReference for v in md.modelVariables if v.name == "airfoil_file"]
    for bad in ("missing.csv", "broken.csv", "../modelDescription.xml"):
        fmu = FMU2Slave(guid=md.guid, unzipDirectory=broken_resources,
                        modelIdentifier=md.coSimulation.modelIdentifier, instanceName="files")
        fmu.instantiate(loggingOn=False)
        fmu.setupExperiment(startTime=0.0)
        with pytest.raises(FMICallException):
            fmu.setString(vr, [bad])
        fmu.freeInstance()
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=broken_resources,
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName="good")
    fmu.instantiate(loggingOn=False)
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.setString(vr, ["naca0012.csv"])
    fmu.exitInitializationMode()
    fmu.terminate()
    fmu.freeInstance()


def test_double_free_and_calls_after_free_do_not_kill_the_host(slave):
    """Through the packaged binary, with fmpy's raw C calls (as a misbehaving master makes
    them): a second fmi2FreeInstance and an fmi2DoStep on the freed instance return (fmi2Error
    for the step) instead of aborting the Python process; a foreign pointer likewise. Another
    instance steps on unaffected."""
    other = slave().init()
    s = slave().init()
    s.run(2e-3, 1e-3)
    lib = s.fmu.dll
    c = s.fmu.component
    free = lib.fmi2FreeInstance
    free.argtypes = [ctypes.c_void_p]
    free.restype = None
    step = lib.fmi2DoStep
    step.argtypes = [ctypes.c_void_p, ctypes.c_double, ctypes.c_double, ctypes.c_int]
    step.restype = ctypes.c_uint
    free(c)
    s.freed = True
    free(c)                                         # aborted the process before (double free)
    assert step(c, 2e-3, 1e-3, 1) == 3              # panicked across the boundary before
    block = (ctypes.c_ubyte * 256)(*([0x5A] * 256))
    assert step(ctypes.addressof(block), 0.0, 1e-3, 1) == 3
    free(ctypes.addressof(block))
    assert all(b == 0x5A for b in block)
    other.run(2e-3, 1e-3)
    assert np.isfinite(other.get("thrust"))
