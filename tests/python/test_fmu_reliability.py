"""FMU reliability through fmpy: every bad-input case returns fmi2Error (status 3), state round
trips are bitwise, two instances side by side, and the shipped FMI cross-check files validate."""
import os
import shutil

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave
from fmpy.util import read_csv, validate_result

from conftest import Slave

FF = dict(V_inf=66.75, shaft_angle=np.radians(-5.7), collective=np.radians(12.0),
          cyclic_cos=np.radians(0.3), cyclic_sin=np.radians(-6.8))


def error_status(call):
    with pytest.raises(FMICallException) as e:
        call()
    return e.value.status


def test_do_step_before_init(md, unzipped, slave):
    s = slave()
    assert error_status(lambda: s.fmu.doStep(0.0, 1e-3)) == 3


@pytest.mark.parametrize("name,value", [("collective", float("nan")), ("V_inf", float("inf")),
                                        ("V_inf", -1.0), ("Omega", 0.0), ("collective", 2.0)])
def test_bad_input_values(md, unzipped, slave, name, value):
    s = slave().init(**FF)
    before = s.get(name)
    assert error_status(lambda: s.set(**{name: value})) == 3
    assert s.get(name) == before  # unchanged (Get is allowed in the Error state)


def test_unknown_value_reference(md, unzipped, slave):
    s = slave().init(**FF)
    assert error_status(lambda: s.fmu.setReal([123456], [1.0])) == 3
    assert error_status(lambda: s.fmu.getReal([123456])) == 3


def test_fixed_parameter_after_init(md, unzipped, slave):
    s = slave().init(**FF)
    assert error_status(lambda: s.set(radius=1.0)) == 3


def test_tunable_parameter_after_init_is_accepted(md, unzipped, slave):
    s = slave().init(**FF)
    t0 = s.get("thrust")
    s.set(rho=1.0)
    assert s.get("thrust") == pytest.approx(t0 / 1.225, rel=1e-9)  # loads scale with rho at fixed state


@pytest.mark.parametrize("h", [0.0, -1e-3, float("nan")])
def test_bad_step_size(md, unzipped, slave, h):
    s = slave().init(**FF)
    assert error_status(lambda: s.fmu.doStep(0.0, h)) == 3


def test_wrong_communication_point(md, unzipped, slave):
    s = slave().init(**FF)
    assert error_status(lambda: s.fmu.doStep(0.3, 1e-3)) == 3


def test_step_past_stop_time(md, unzipped, slave):
    s = slave(stop_time=0.01).init(**FF)
    s.run(0.01, 1e-3)
    assert error_status(lambda: s.fmu.doStep(s.t, 1e-3)) == 3


def test_call_after_terminate(md, unzipped, slave):
    s = slave().init(**FF)
    s.run(0.002, 1e-3)
    s.fmu.terminate()
    assert error_status(lambda: s.fmu.doStep(s.t, 1e-3)) == 3


def test_wrong_guid(md, unzipped):
    fmu = FMU2Slave(guid="{00000000-0000-0000-0000-000000000000}", unzipDirectory=unzipped,
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName="bad")
    with pytest.raises(Exception):
        fmu.instantiate()


def test_missing_resource_file(md, unzipped, tmp_path):
    d = tmp_path / "fmu"
    shutil.copytree(unzipped, d)
    os.remove(d / "resources" / "naca0012.csv")
    s = Slave(md, str(d))
    s.fmu.enterInitializationMode()
    assert error_status(lambda: s.fmu.exitInitializationMode()) == 3
    s.free()


def test_malformed_resource_file(md, unzipped, tmp_path):
    d = tmp_path / "fmu"
    shutil.copytree(unzipped, d)
    (d / "resources" / "naca0012.csv").write_text("alpha_deg,CL,CD,CM\n-180,0,0,0\n10,1,0\n180,0,0,0\n")
    s = Slave(md, str(d))
    s.fmu.enterInitializationMode()
    assert error_status(lambda: s.fmu.exitInitializationMode()) == 3
    s.free()


def test_diverging_model_gives_error_not_nan(md, unzipped, tmp_path):
    """A table with absurd coefficients makes the loads overflow: DoStep must refuse with
    fmi2Error and never hand out non-finite outputs."""
    d = tmp_path / "fmu"
    shutil.copytree(unzipped, d)
    (d / "resources" / "naca0012.csv").write_text(
        "alpha_deg,CL,CD,CM\n-180,-1e306,1e306,0\n0,0,1e306,0\n180,1e306,1e306,0\n")
    s = Slave(md, str(d))
    s.fmu.enterInitializationMode()
    try:
        s.fmu.exitInitializationMode()
    except FMICallException as e:
        assert e.status == 3
        s.free()
        return
    with pytest.raises(FMICallException) as e:
        for _ in range(100):
            s.fmu.doStep(s.t, 1e-3)
            s.t += 1e-3
            assert np.all(np.isfinite(s.fmu.getReal(list(s.vr.values())[:50])))
    assert e.value.status == 3
    s.free()


def test_state_round_trip_is_bitwise(md, unzipped, slave):
    a = slave(name="a").init(**FF)
    a.run(0.005, 2e-4)
    st = a.fmu.getFMUstate()
    ser = a.fmu.serializeFMUstate(st)
    outs = ["thrust", "torque", "CL[1,9]", "CM[2,5]", "inflow_mean"]
    ref = []
    for _ in range(20):
        a.fmu.doStep(a.t, 2e-4)
        a.t += 2e-4
        ref.append(a.get(*outs))
    # restore in the same instance
    a.fmu.setFMUstate(st)
    a.t = 0.005
    again = []
    for _ in range(20):
        a.fmu.doStep(a.t, 2e-4)
        a.t += 2e-4
        again.append(a.get(*outs))
    assert np.array_equal(np.array(ref), np.array(again))
    # restore the serialised state in a new instance
    b = slave(name="b")
    st2 = b.fmu.deSerializeFMUstate(ser)
    b.fmu.setFMUstate(st2)
    b.t = 0.005
    other = []
    for _ in range(20):
        b.fmu.doStep(b.t, 2e-4)
        b.t += 2e-4
        other.append(b.get(*outs))
    assert np.array_equal(np.array(ref), np.array(other))
    a.fmu.freeFMUstate(st)
    b.fmu.freeFMUstate(st2)


def test_garbage_state_bytes(md, unzipped, slave):
    s = slave().init(**FF)
    assert error_status(lambda: s.fmu.deSerializeFMUstate(b"\x00" * 64)) == 3


def test_two_instances_side_by_side(md, unzipped, slave):
    a = slave(name="a").init(collective=np.radians(6.0))
    b = slave(name="b").init(collective=np.radians(10.0))
    for _ in range(10):
        a.run(1e-3, 1e-3)
        b.run(1e-3, 1e-3)
    alone = slave(name="c").init(collective=np.radians(6.0))
    alone.run(0.01, 1e-3)
    assert a.get("thrust") == alone.get("thrust")
    assert b.get("thrust") > a.get("thrust")


def test_crosscheck_reference_validates(fmu_path, tmp_path):
    """The FMI cross-check files shipped in documentation/ reproduce with fmpy's
    validate_result (no outliers). Regenerate with tools/make_crosscheck.py after a deliberate
    change of the physics."""
    d = tmp_path / "x"
    extract(fmu_path, str(d))
    doc = d / "documentation"
    opt = dict(l.strip().split(",") for l in open(doc / "RotorAirloads_ref.opt") if l.strip())
    inp = read_csv(str(doc / "RotorAirloads_in.csv"))
    ref = read_csv(str(doc / "RotorAirloads_ref.csv"))
    assert 1 <= len(ref.dtype.names) - 1 <= 10
    res = simulate_fmu(fmu_path, start_time=float(opt["StartTime"]), stop_time=float(opt["StopTime"]),
                       output_interval=float(opt["StepSize"]), input=inp,
                       output=list(ref.dtype.names[1:]))
    assert validate_result(res, ref, stop_time=float(opt["StopTime"])) == 0
