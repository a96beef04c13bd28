"""`fmu-pack --blade FILE --out PATH` (a contract): the FMU it writes carries the blade file and
every table the blade names, starts with `blade_file` naming that blade, and flies it exactly as
the in-repo FMU flies the same blade set through `blade_file`."""
import os
import shutil
import subprocess
import tempfile
import zipfile

import numpy as np
import pytest
from fmpy import extract, read_model_description

from conftest import ROOT, Slave

BLADE = os.path.join(ROOT, "resources", "blades", "uh60a_like.csv")
# The example blade's rotor at mu 0.3 (27 rad/s, R 8.18 m), the trimmed controls of
# tools/data/uh60a_like_mu030.csv rounded: forward flight with reverse flow and stall activity,
# so the comparison covers every code path a blade file switches on.
CASE = {"radius": 8.18, "Omega": 27.0, "V_inf": 0.3 * 27.0 * 8.18,
        "shaft_angle": np.radians(-6.0), "collective": np.radians(7.6),
        "cyclic_cos": np.radians(2.0), "cyclic_sin": np.radians(-5.5)}


@pytest.fixture(scope="module")
def packed(tmp_path_factory):
    out = str(tmp_path_factory.mktemp("blade") / "RotorAirloads_uh60a.fmu")
    subprocess.run(["cargo", "run", "--release", "-q", "-p", "fmu-pack", "--", "--blade", BLADE,
                    "--out", out], cwd=ROOT, check=True, capture_output=True)
    d = tempfile.mkdtemp(prefix="rotor_fmu_blade_")
    extract(out, d)
    yield out, read_model_description(out), d
    shutil.rmtree(d, ignore_errors=True)


def _tables(path):
    """The airfoil and stall-set file names the blade file's rows name."""
    rows = [l for l in open(path).read().splitlines() if l.strip() and not l.startswith("#")]
    cols = rows[0].split(",")
    names = set()
    for r in rows[1:]:
        cells = dict(zip(cols, r.split(",")))
        names |= {cells["airfoil"], cells["stall_params"]}
    return names


def test_packed_fmu_carries_the_blade_and_its_tables(packed):
    out, md, _ = packed
    with zipfile.ZipFile(out) as z:
        names = set(z.namelist())
        assert z.read("resources/blades/uh60a_like.csv") == open(BLADE, "rb").read()
        tables = _tables(BLADE)
        assert tables == {"naca0012.csv", "ls417_osu_re1e6.csv", "naca0012_stall.json"}
        for t in tables:
            assert f"resources/{t}" in names, t
            assert z.read(f"resources/{t}") == open(os.path.join(ROOT, "resources", t), "rb").read()
    start = {v.name: v.start for v in md.modelVariables}
    assert start["blade_file"] == "blades/uh60a_like.csv"


def _fly(md, unzipped, blade_file=None, steps=45):
    """Outputs after `steps` communication steps of 4 deg at CASE (in that order: radius first,
    as the offsets' slopes are checked against it), every Real output of the FMU."""
    s = Slave(md, unzipped, name="packed" if blade_file is None else "set")
    s.fmu.enterInitializationMode()
    s.set(**CASE)
    if blade_file is not None:
        s.fmu.setString([s.vr["blade_file"]], [blade_file])
    s.fmu.exitInitializationMode()
    h = np.radians(4.0) / CASE["Omega"]
    s.run(steps * h, h)
    names = [v.name for v in md.modelVariables if v.causality == "output" and v.type == "Real"]
    vals = s.get(*names)
    s.close()
    return dict(zip(names, vals))


def test_packed_blade_flies_as_the_in_repo_fmu_with_blade_file_set(packed, md, unzipped):
    """Half a revolution at mu 0.3: every output of the packed FMU equals, bit for bit, that of
    the in-repo FMU with blade_file set to the shipped copy of the same blade (the same library
    code, the same tables; only the start value differs)."""
    _, md_b, d_b = packed
    got = _fly(md_b, d_b)
    want = _fly(md, unzipped, blade_file="blades/uh60a_like.csv")
    assert got.keys() == want.keys()
    different = [n for n in got if np.float64(got[n]).tobytes() != np.float64(want[n]).tobytes()]
    assert not different, different[:10]
    assert got["thrust"] > 1e4  # the blade flies (UH-60A size: tens of kN)
