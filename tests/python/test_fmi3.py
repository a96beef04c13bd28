"""The FMI 3.0 FMU through fmpy: it validates, simulates with CL and CM as blades x segments
arrays, gives the FMI 2.0 FMU's results to the bit over the FMI cross-check case, and saves,
serialises and restores its state bitwise, in the byte format the FMI 2.0 FMU writes."""
import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave
from fmpy.util import read_csv
from fmpy.validation import validate_fmu

NB, NS = 4, 10


@pytest.fixture(scope="module")
def crosscheck(fmu_path, tmp_path_factory):
    d = tmp_path_factory.mktemp("x")
    extract(fmu_path, str(d))
    doc = d / "documentation"
    opt = dict(l.strip().split(",") for l in open(doc / "RotorAirloads_ref.opt") if l.strip())
    return read_csv(str(doc / "RotorAirloads_in.csv")), opt


def test_fmi3_fmu_validates(fmu3_path):
    assert validate_fmu(fmu3_path) == []
    md = read_model_description(fmu3_path)
    assert md.fmiVersion == "3.0"
    by = {v.name: v for v in md.modelVariables}
    assert by["CL"].shape == (NB, NS) and by["r"].shape == (NS,)
    assert by["n_blades"].causality == "structuralParameter" and by["n_blades"].type == "UInt64"
    assert sum(v.causality == "independent" for v in md.modelVariables) == 1


def test_fmi3_equals_fmi2_to_the_bit_over_the_crosscheck_case(fmu_path, fmu3_path, crosscheck):
    """simulate_fmu on both FMUs with the cross-check inputs (forward flight with
    retreating-side stall, 0.1 s at 0.2 ms): thrust and every section's CL and CM equal bitwise
    at every output point; fmpy returns CL and CM of the FMI 3.0 FMU as (blades, segments)."""
    inp, opt = crosscheck
    kw = dict(start_time=float(opt["StartTime"]), stop_time=float(opt["StopTime"]),
              output_interval=float(opt["StepSize"]), input=inp)
    elems = [f"{q}[{b},{j}]" for q in ("CL", "CM") for b in range(1, NB + 1)
             for j in range(1, NS + 1)]
    r2 = simulate_fmu(fmu_path, output=["thrust"] + elems, **kw)
    r3 = simulate_fmu(fmu3_path, output=["thrust", "CL", "CM"], **kw)
    assert r3["CL"].shape == (len(r3), NB, NS)
    assert np.array_equal(r2["time"], r3["time"])
    assert np.array_equal(r2["thrust"], r3["thrust"])
    for q in ("CL", "CM"):
        flat2 = np.stack([r2[f"{q}[{b},{j}]"] for b in range(1, NB + 1)
                          for j in range(1, NS + 1)], axis=1)
        # Row-major: blade b, segment j is element [b-1, j-1] of the array.
        assert np.array_equal(flat2, r3[q].reshape(len(r3), NB * NS)), q
    # The case is not trivial: the loads move over the run.
    assert np.ptp(r3["thrust"]) > 10.0 and np.ptp(r3["CL"][:, 0, NS - 1]) > 0.05


def _slave3(fmu3_path, d, name="t"):
    md = read_model_description(fmu3_path)
    f = FMU3Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier,
                  instanceName=name)
    f.instantiate()
    vr = {v.name: v.valueReference for v in md.modelVariables}
    return f, vr


def test_fmi3_state_round_trip_is_bitwise_and_in_the_fmi2_byte_format(fmu_path, fmu3_path,
                                                                       tmp_path):
    """Save after 20 steps, run 20 more, restore (from the handle and from the serialised
    bytes in a new instance) and run the 20 again: the same bits. The serialised state equals
    the FMI 2.0 FMU's after the same run byte for byte, and an FMI 2.0 state restores into
    the FMI 3.0 FMU."""
    d3, d2 = str(tmp_path / "f3"), str(tmp_path / "f2")
    extract(fmu3_path, d3)
    extract(fmu_path, d2)
    h = 2e-4
    f, vr = _slave3(fmu3_path, d3)
    f.enterInitializationMode(startTime=0.0, stopTime=1.0)
    f.setFloat64([vr["collective"], vr["V_inf"]], [0.2, 60.0])
    f.exitInitializationMode()
    outs = [vr["thrust"], vr["CL"], vr["CM"]]
    n = 1 + 2 * NB * NS

    def run(fmu, t0):
        rows = []
        for k in range(20):
            fmu.doStep(t0 + k * h, h)
            rows.append(fmu.getFloat64(outs, n))
        return np.array(rows)

    run(f, 0.0)
    s = f.getFMUState()
    data = f.serializeFMUState(s)
    first = run(f, 20 * h)
    f.setFMUState(s)
    again = run(f, 20 * h)
    assert np.array_equal(first, again) and np.ptp(first[:, 0]) > 0.0

    g, _ = _slave3(fmu3_path, d3, "restored")
    s2 = g.deserializeFMUState(data)
    g.setFMUState(s2)
    assert np.array_equal(first, run(g, 20 * h))

    # The same run through FMI 2.0: the same state bytes.
    md2 = read_model_description(fmu_path)
    v2 = {v.name: v.valueReference for v in md2.modelVariables}
    f2 = FMU2Slave(guid=md2.guid, unzipDirectory=d2,
                   modelIdentifier=md2.coSimulation.modelIdentifier, instanceName="t2")
    f2.instantiate()
    f2.setupExperiment(startTime=0.0, stopTime=1.0)
    f2.enterInitializationMode()
    f2.setReal([v2["collective"], v2["V_inf"]], [0.2, 60.0])
    f2.exitInitializationMode()
    for k in range(20):
        f2.doStep(k * h, h)
    data2 = f2.serializeFMUState(f2.getFMUState())
    assert data2 == data
    # ... and it continues bitwise in the FMI 3.0 FMU.
    k, _ = _slave3(fmu3_path, d3, "from-fmi2")
    k.setFMUState(k.deserializeFMUState(data2))
    assert np.array_equal(first, run(k, 20 * h))
    for x in (f, g, k):
        x.freeInstance()
    f2.freeInstance()


def test_fmi3_bad_inputs_raise_with_a_message(fmu3_path, tmp_path):
    """Through fmpy's FMI 3.0 class: nValues short of an array, a NaN input and a step before
    initialisation are errors (status 3) with a log line; a good call afterwards is still
    refused until the state is restored (the Error state)."""
    from fmpy.fmi1 import FMICallException
    d = str(tmp_path / "f3")
    extract(fmu3_path, d)
    md = read_model_description(fmu3_path)
    messages = []

    def log(env, status, category, message):
        messages.append((status, message.decode()))

    f = FMU3Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier,
                  instanceName="bad")
    f.instantiate(logMessage=log)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    with pytest.raises(FMICallException) as e:
        f.doStep(0.0, 1e-3)
    assert e.value.status == 3 and "illegal call in state Instantiated" in messages[-1][1]
    f.reset()
    f.enterInitializationMode(startTime=0.0, stopTime=1.0)
    f.exitInitializationMode()
    s = f.getFMUState()
    with pytest.raises(FMICallException) as e:
        f.getFloat64([vr["CL"]], NB * NS - 1)
    assert e.value.status == 3 and f"nValues = {NB * NS - 1}" in messages[-1][1]
    f.setFMUState(s)
    with pytest.raises(FMICallException):
        f.setFloat64([vr["collective"]], [float("nan")])
    assert "not finite" in messages[-1][1] and "fmi3SetFloat64" in messages[-1][1]
    f.setFMUState(s)
    f.doStep(0.0, 1e-3)
    f.freeFMUState(s)
    f.freeInstance()


def test_fmi3_packaging_is_byte_identical(fmu3_path, tmp_path):
    """fmu-pack --fmi-version 3 with the same inputs gives the same bytes; the package holds
    the FMI 3.0 platform folder and the same library as the FMI 2.0 FMU."""
    import subprocess
    import zipfile
    from conftest import ROOT
    out = tmp_path / "again.fmu"
    subprocess.run(["cargo", "run", "--release", "-q", "-p", "fmu-pack", "--", "--fmi-version", "3",
                    "--out", str(out)], cwd=ROOT, check=True, capture_output=True)
    assert out.read_bytes() == open(fmu3_path, "rb").read()
    names = zipfile.ZipFile(fmu3_path).namelist()
    assert "binaries/x86_64-linux/RotorAirloads.so" in names
    assert "documentation/index.html" in names and "resources/naca0012.csv" in names


def test_fmi3_early_return_through_fmpy(fmu3_path, tmp_path):
    """fmpy's FMU3Slave with earlyReturnAllowed and an intermediateUpdate callback (ctypes):
    the callback is told every internal step boundary of a 1 ms step (n = ceil(Omega h /
    max_azimuth_step) = 4 at the default 4 deg, boundaries t + k h / 4 to rounding), an early
    return requested at the second boundary ends the step there (earlyReturn, lastSuccessfulTime),
    and the step from there to the communication point lands on it. Without a request the run
    gives the thrust of the run without a callback to the bit."""
    d = str(tmp_path / "f3")
    extract(fmu3_path, d)
    md = read_model_description(fmu3_path)
    assert md.coSimulation.providesIntermediateUpdate
    assert md.coSimulation.canReturnEarlyAfterIntermediateUpdate
    vr = {v.name: v.valueReference for v in md.modelVariables}
    h = 1e-3
    seen, plan = [], {"request_at": None}

    def update(env, time, set_req, get_allowed, finished, can_return, requested, when):
        seen.append((time, set_req, get_allowed, finished, can_return))
        if plan["request_at"] == len(seen):
            requested[0] = True

    def run(callback, steps=5):
        f = FMU3Slave(guid=md.guid, unzipDirectory=d,
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName="er")
        f.instantiate(earlyReturnAllowed=callback is not None, intermediateUpdate=callback)
        f.enterInitializationMode(startTime=0.0, stopTime=1.0)
        f.setFloat64([vr["collective"]], [0.2])
        f.exitInitializationMode()
        return f, [(f.doStep(k * h, h), f.getFloat64([vr["thrust"]])[0]) for k in range(steps)]

    _, plain = run(None)
    _, told = run(update)
    assert [x[1] for x in told] == [x[1] for x in plain]
    assert all(x[0] == (False, False, False, (k + 1) * h) for k, x in enumerate(told))
    n = int(np.ceil(221.27 * h / np.radians(4.0)))
    assert len(seen) == 5 * (n - 1)
    for k in range(5):
        times = [s[0] for s in seen[k * (n - 1):(k + 1) * (n - 1)]]
        assert np.allclose(times, [k * h + j * h / n for j in range(1, n)], rtol=0, atol=1e-15)
    assert all(s[1:] == (False, False, True, True) for s in seen)

    seen.clear()
    plan["request_at"] = 2
    f, _ = run(update, steps=0)
    event, terminate, early, last = f.doStep(0.0, h)
    assert early and not (event or terminate)
    assert last == seen[1][0] and abs(last - 2 * h / n) < 1e-15
    assert f.getFloat64([vr["time"]])[0] == last
    assert f.doStep(last, h - last) == (False, False, False, h)
