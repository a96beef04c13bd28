"""Shared fixtures: the packaged FMU (tools/test.sh packages it and sets ROTOR_AIRLOADS_FMU)."""
import os
import shutil
import subprocess
import tempfile

import numpy as np
import pytest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


@pytest.fixture(scope="session")
def fmu_path():
    p = os.environ.get("ROTOR_AIRLOADS_FMU")
    if not p:
        out = subprocess.run(["cargo", "run", "--release", "-q", "-p", "fmu-pack"], cwd=ROOT,
                             check=True, capture_output=True, text=True).stdout.strip()
        p = out.splitlines()[-1]
    assert os.path.exists(p), p
    return os.path.abspath(p)


@pytest.fixture(scope="session")
def fmu3_path():
    """The packaged FMI 3.0 FMU (tools/test.sh packages it and sets ROTOR_AIRLOADS_FMU3)."""
    p = os.environ.get("ROTOR_AIRLOADS_FMU3")
    if not p:
        out = subprocess.run(["cargo", "run", "--release", "-q", "-p", "fmu-pack", "--",
                              "--fmi-version", "3"], cwd=ROOT, check=True, capture_output=True,
                             text=True).stdout.strip()
        p = out.splitlines()[-1]
    assert os.path.exists(p), p
    return os.path.abspath(p)


@pytest.fixture(scope="session")
def md(fmu_path):
    from fmpy import read_model_description
    return read_model_description(fmu_path)


@pytest.fixture(scope="session")
def unzipped(fmu_path):
    from fmpy import extract
    d = tempfile.mkdtemp(prefix="rotor_fmu_")
    extract(fmu_path, d)
    yield d
    shutil.rmtree(d, ignore_errors=True)


@pytest.fixture(scope="session")
def starts(md):
    """Start values of the XML by name (parameters and inputs)."""
    out = {}
    for v in md.modelVariables:
        if v.start is not None:
            try:
                out[v.name] = float(v.start)
            except ValueError:
                out[v.name] = v.start
    return out


class Slave:
    """A thin wrapper over fmpy's FMU2Slave with name-based access."""

    def __init__(self, md, unzipped, name="t", stop_time=1.0, logger=None):
        from fmpy.fmi2 import FMU2Slave
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipped,
                             modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        self.fmu.instantiate(loggingOn=False)
        self.fmu.setupExperiment(startTime=0.0, stopTime=stop_time)
        self.t = 0.0
        self.freed = False

    def init(self, **values):
        self.fmu.enterInitializationMode()
        self.set(**values)
        self.fmu.exitInitializationMode()
        return self

    def set(self, **values):
        if values:
            self.fmu.setReal([self.vr[k] for k in values], list(values.values()))

    def get(self, *names):
        v = self.fmu.getReal([self.vr[n] for n in names])
        return v[0] if len(names) == 1 else np.array(v)

    def run(self, duration, h):
        n = int(round(duration / h))
        for _ in range(n):
            self.fmu.doStep(currentCommunicationPoint=self.t, communicationStepSize=h)
            self.t += h

    def close(self):
        self.fmu.terminate()
        self.free()

    def free(self):
        if not self.freed:
            self.freed = True
            self.fmu.freeInstance()


@pytest.fixture
def slave(md, unzipped):
    made = []

    def make(**kw):
        s = Slave(md, unzipped, **kw)
        made.append(s)
        return s
    yield make
    for s in made:
        s.free()


@pytest.fixture(scope="session")
def structural_fmu(tmp_path_factory):
    """The FMU packaged with `fmu-pack --structural-inputs` (per-segment twist_elastic,
    twist_rate, v_normal, v_inplane inputs), unzipped."""
    from fmpy import extract, read_model_description
    out = str(tmp_path_factory.mktemp("structural") / "RotorAirloads_structural.fmu")
    subprocess.run(["cargo", "run", "--release", "-q", "-p", "fmu-pack", "--", "--structural-inputs",
                    "--out", out], cwd=ROOT, check=True, capture_output=True)
    d = tempfile.mkdtemp(prefix="rotor_fmu_structural_")
    extract(out, d)
    yield out, read_model_description(out), d
    shutil.rmtree(d, ignore_errors=True)
