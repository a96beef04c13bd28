"""Case sweeps: one case per row of a CSV, each case one task on Dask distributed (or serial).

A case sets any FMU input or parameter by its XML name (columns), optionally trims to
`CT_target`, settles `settle_revs` revolutions and records `revs` revolutions, and gives one
row of revolution averages and extremes (RESULT_COLUMNS). Each finished case is written
atomically to OUT/cases/<case>.<key>.json, where the key hashes the case row, the FMU file and
the options; a rerun skips every case whose file exists. OUT/results.csv is rebuilt from those
files in the order of the case file, so a case that ran twice (a worker died after finishing it,
and Dask ran it again) still appears once.
"""
from __future__ import annotations

import dataclasses
import hashlib
import json
import math
import os
import re
import tempfile
import time
import traceback
from dataclasses import dataclass

import numpy as np

from .fmu import FMUError, RotorFMU, file_sha256
from .trim import trim

#: Columns of a case file that are not FMU variables.
CASE_ID = "case"
CT_TARGET = "CT_target"

#: The result columns after the case columns (the CLI contract; add, do not rename).
RESULT_COLUMNS = [
    "collective", "cyclic_cos", "cyclic_sin",          # flown controls (rad)
    "CT", "CQ", "CP", "hub_roll_moment", "hub_pitch_moment", "inflow_mean",
    "CL_max", "CL_min", "CM_min",
    "alpha_max", "alpha_max_azimuth", "alpha_max_r",    # deg, deg, r/R
    "trim_iterations", "trim_converged", "wall_s",
    # added
    "mu", "sigma", "CT_sigma", "CMx", "CMy", "thrust", "power", "torque",
    "alpha_max_retreating", "CL_max_retreating", "beta_0", "beta_1c", "beta_1s",
    "trim_revolutions", "trim_jacobians", "revolutions", "error",
]


@dataclass(frozen=True)
class SweepOptions:
    revs: int = 4                 # recorded revolutions per case
    settle_revs: int = 4          # revolutions flown before recording
    samples_per_rev: int = 72     # communication points per revolution (5 deg)
    trim_tol_ct: float = 1e-6
    trim_tol_moment: float = 1e-7
    trim_tol_flap_deg: float = 1e-3
    trim_settle_revs: int = 2
    trim_avg_revs: int = 1
    trim_max_iter: int = 15
    history: bool = False         # also return the recorded time history

    def hashed(self) -> dict:
        return dataclasses.asdict(self)


def case_key(case: dict, fmu_sha: str, options: SweepOptions) -> str:
    blob = json.dumps({"case": case, "fmu": fmu_sha, "options": options.hashed()},
                      sort_keys=True)
    return hashlib.sha256(blob.encode()).hexdigest()[:20]


def safe_name(case_id: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.-]", "_", str(case_id))[:80] or "case"


def read_cases(path: str) -> list[dict]:
    """Case rows as strings, exactly as written (the hash keys on them); empty cells are left
    out (the FMU's start value applies)."""
    import pandas as pd
    df = pd.read_csv(path, dtype=str, keep_default_na=False)
    if CASE_ID not in df.columns:
        raise ValueError(f"{path}: no '{CASE_ID}' column")
    ids = df[CASE_ID].tolist()
    dup = sorted({i for i in ids if ids.count(i) > 1})
    if dup:
        raise ValueError(f"{path}: case ids not unique: {dup[:5]}")
    rows = []
    for rec in df.to_dict("records"):
        rows.append({k.strip(): v.strip() for k, v in rec.items() if str(v).strip() != ""})
    return rows


def check_columns(cases: list[dict], md_vars: dict):
    """Every column must be `case`, `CT_target` or an FMU input/parameter."""
    settable = {n for n, v in md_vars.items() if v.causality in ("input", "parameter")}
    unknown = sorted({k for c in cases for k in c} - settable - {CASE_ID, CT_TARGET})
    if unknown:
        raise ValueError(f"case columns that are not FMU inputs or parameters: {unknown}")


# --------------------------------------------------------------------------------------------
# one case
# --------------------------------------------------------------------------------------------

def _fmu_file(fmu) -> str:
    """A path to the FMU on this process: `fmu` is a path, or (sha, bytes) sent to a remote
    worker, written once to the temp folder."""
    if isinstance(fmu, str):
        return fmu
    sha, data = fmu
    path = os.path.join(tempfile.gettempdir(), f"rotor_sweep_{sha[:16]}.fmu")
    if not os.path.exists(path):
        tmp = f"{path}.{os.getpid()}.tmp"
        with open(tmp, "wb") as f:
            f.write(data)
        os.replace(tmp, path)
    return path


def run_case(case: dict, fmu, options: SweepOptions) -> dict:
    """Fly one case; never raises for a case's own failure: the row carries `error` (the FMU's
    message for a rejected input) and `trim_converged` False for a trim that did not converge."""
    t0 = time.perf_counter()
    row: dict = dict(case)
    for c in RESULT_COLUMNS:
        row.setdefault(c, math.nan)
    row.update(trim_iterations=0, trim_converged=False, trim_revolutions=0, trim_jacobians=0,
               revolutions=0, error="")
    history = None
    rotor = None
    try:
        values = {k: v for k, v in case.items() if k not in (CASE_ID, CT_TARGET)}
        rotor = RotorFMU(_fmu_file(fmu), values, samples_per_rev=options.samples_per_rev,
                         name=f"case_{safe_name(case.get(CASE_ID, ''))}")
        revs = 0
        if CT_TARGET in case:
            start = {k: float(values[k]) for k in RotorFMU.CONTROLS if k in values}
            res = trim(rotor, float(case[CT_TARGET]), start=start or None,
                       tol_ct=options.trim_tol_ct, tol_moment=options.trim_tol_moment,
                       tol_flap=math.radians(options.trim_tol_flap_deg),
                       settle_revs=options.trim_settle_revs, avg_revs=options.trim_avg_revs,
                       max_iter=options.trim_max_iter, raise_on_failure=False)
            row.update(trim_iterations=res.iterations, trim_converged=res.converged,
                       trim_revolutions=res.revolutions, trim_jacobians=res.jacobians)
            revs += res.revolutions
            if not res.converged:
                row["error"] = res.message
        else:
            row["trim_converged"] = ""  # no trim asked: neither converged nor failed
        rotor.run(options.settle_revs)
        stats, history = record(rotor, options.revs, options.history)
        revs += options.settle_revs + options.revs
        row.update(stats)
        row["revolutions"] = revs
    except FMUError as e:
        row["error"] = str(e)
    except Exception as e:  # a bug or bad cell: report it in the row, keep the sweep going
        row["error"] = f"{type(e).__name__}: {e} | " + traceback.format_exc(limit=2).replace("\n", " ")
    finally:
        if rotor is not None:
            rotor.close()
    row["wall_s"] = time.perf_counter() - t0
    if options.history:
        row["_history"] = history
    return row


def record(rotor: RotorFMU, revs: int, keep_history: bool = False):
    """Fly `revs` revolutions sampling every section; revolution averages and extremes."""
    q_n, j_n = rotor.n_blades, rotor.n_segments
    ref = rotor.reference()
    scalars = ["CT", "thrust", "torque", "power", "hub_roll_moment", "hub_pitch_moment",
               "inflow_mean", "azimuth"]
    flap = [f"flap_angle[{q}]" for q in range(1, q_n + 1)]
    cl, cm, al = rotor.names("CL"), rotor.names("CM"), rotor.names("alpha")
    names = scalars + flap + cl + cm + al
    x = rotor.run(revs, rotor.vrs(names))
    col = {n: i for i, n in enumerate(names)}
    ns = len(scalars) + len(flap)
    n_sec = q_n * j_n
    CL = x[:, ns:ns + n_sec].reshape(-1, q_n, j_n)
    CM = x[:, ns + n_sec:ns + 2 * n_sec].reshape(-1, q_n, j_n)
    AL = x[:, ns + 2 * n_sec:].reshape(-1, q_n, j_n)
    AL = (AL + math.pi) % (2 * math.pi) - math.pi
    psi = x[:, col["azimuth"]]
    blade_psi = (psi[:, None] + 2 * math.pi * np.arange(q_n)[None, :] / q_n) % (2 * math.pi)
    r_over_R = np.array([rotor.get(f"r[{j}]") for j in range(1, j_n + 1)]) / ref["radius"]
    mean = {n: float(x[:, col[n]].mean()) for n in scalars[:-1]}

    # alpha_max over sections in forward flow (|alpha| < 90 deg: reverse-flow sections sit
    # near 180 deg and are not stall)
    forward = np.abs(AL) < math.pi / 2
    a_fwd = np.where(forward, AL, -np.inf)
    k, q, j = np.unravel_index(int(np.argmax(a_fwd)), a_fwd.shape)
    retreating = (blade_psi > math.pi)[:, :, None] & forward
    a_ret = np.where(retreating, AL, -np.inf)
    cl_ret = np.where(retreating, CL, -np.inf)
    b = x[:, col["flap_angle[1]"]]
    p1 = psi
    out = {
        "CT": mean["CT"], "CQ": mean["torque"] / ref["moment_ref"],
        "CP": mean["power"] / ref["power_ref"],
        "hub_roll_moment": mean["hub_roll_moment"], "hub_pitch_moment": mean["hub_pitch_moment"],
        "inflow_mean": mean["inflow_mean"],
        "CL_max": float(CL.max()), "CL_min": float(CL.min()), "CM_min": float(CM.min()),
        "alpha_max": math.degrees(float(AL[k, q, j])),
        "alpha_max_azimuth": math.degrees(float(blade_psi[k, q])),
        "alpha_max_r": float(r_over_R[j]),
        "mu": ref["mu"], "sigma": ref["sigma"], "CT_sigma": mean["CT"] / ref["sigma"],
        "CMx": mean["hub_roll_moment"] / ref["moment_ref"],
        "CMy": mean["hub_pitch_moment"] / ref["moment_ref"],
        "thrust": mean["thrust"], "power": mean["power"], "torque": mean["torque"],
        "alpha_max_retreating": math.degrees(float(a_ret.max())) if np.isfinite(a_ret.max()) else math.nan,
        "CL_max_retreating": float(cl_ret.max()) if np.isfinite(cl_ret.max()) else math.nan,
        "beta_0": math.degrees(float(b.mean())),
        "beta_1c": math.degrees(float(2 * np.mean(b * np.cos(p1)))),
        "beta_1s": math.degrees(float(2 * np.mean(b * np.sin(p1)))),
    }
    for c in RotorFMU.CONTROLS:
        out[c] = float(rotor.get(c))
    hist = None
    if keep_history:
        h = rotor.samples_per_rev
        om = ref["Omega"]
        t_end = rotor.t
        hist = {"time": t_end - (len(x) - 1 - np.arange(len(x))) * (2 * math.pi / om / h)}
        for n, i in col.items():
            hist[n] = x[:, i]
    return out, hist


# --------------------------------------------------------------------------------------------
# many cases
# --------------------------------------------------------------------------------------------

def _write_atomic(path: str, text: str):
    d = os.path.dirname(path)
    fd, tmp = tempfile.mkstemp(dir=d, prefix=".tmp_")
    with os.fdopen(fd, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def _jsonable(v):
    if isinstance(v, (np.floating, np.integer, np.bool_)):
        v = v.item()
    if isinstance(v, float) and not math.isfinite(v):
        return None if math.isnan(v) else repr(v)
    return v


def _store(out_dir: str, key: str, row: dict):
    hist = row.pop("_history", None)
    if hist is not None:
        import pandas as pd
        hdir = os.path.join(out_dir, "history")
        os.makedirs(hdir, exist_ok=True)
        path = os.path.join(hdir, f"{safe_name(row.get(CASE_ID, key))}.parquet")
        tmp = path + ".tmp"
        pd.DataFrame(hist).to_parquet(tmp)
        os.replace(tmp, path)
    # repr-exact floats in JSON (Python writes the shortest round-trip decimal)
    _write_atomic(_case_path(out_dir, row.get(CASE_ID, key), key),
                  json.dumps({k: _jsonable(v) for k, v in row.items()}, sort_keys=True))


def _finished(out_dir: str, case_id: str, key: str, retry_failed: bool) -> bool:
    path = _case_path(out_dir, case_id, key)
    if not os.path.exists(path):
        return False
    if retry_failed:
        with open(path) as f:
            return not json.load(f).get("error")
    return True


def _case_path(out_dir: str, case_id: str, key: str) -> str:
    return os.path.join(out_dir, "cases", f"{safe_name(case_id)}.{key}.json")


@dataclass
class SweepReport:
    results_csv: str
    total: int
    skipped: int
    computed: int
    failed: int
    wall_s: float


def sweep(cases, out_dir: str, fmu_path: str, options: SweepOptions = SweepOptions(), *,
          workers: int = 2, scheduler: str | None = None, client=None, progress: bool = True,
          on_result=None, retry_failed: bool = False) -> SweepReport:
    """Run `cases` (a CSV path or a list of dicts of strings) into `out_dir`.

    workers = 0: serially in this process (no Dask). Otherwise on Dask distributed: `client`
    (an existing distributed.Client), else `scheduler` (address of a running scheduler), else a
    LocalCluster of `workers` single-threaded worker processes made here and closed after.
    `on_result(row, client)` is called in this process after each finished case is written.
    A case whose stored row has an error is finished too (its failure is deterministic: an
    input out of range, a trim past the stall limit); `retry_failed` runs those again."""
    t_start = time.perf_counter()
    if isinstance(cases, str):
        cases = read_cases(cases)
    fmu_path = os.path.abspath(fmu_path)
    fmu_sha = file_sha256(fmu_path)
    probe = RotorFMU(fmu_path)  # the variable table for the column check
    check_columns(cases, probe.vars)
    probe.close()
    os.makedirs(os.path.join(out_dir, "cases"), exist_ok=True)
    keys = [case_key(c, fmu_sha, options) for c in cases]
    todo = [(c, k) for c, k in zip(cases, keys)
            if not _finished(out_dir, c[CASE_ID], k, retry_failed)]
    skipped = len(cases) - len(todo)
    failed = 0
    bar = None
    if progress:
        from tqdm import tqdm
        bar = tqdm(total=len(cases), initial=skipped, unit="case", desc="sweep", smoothing=0.1)

    def done(row, key, cl):
        nonlocal failed
        failed += bool(row.get("error"))
        _store(out_dir, key, row)
        if bar is not None:
            bar.update(1)
        if on_result is not None:
            on_result(row, cl)

    if todo and workers == 0 and client is None and scheduler is None:
        for c, k in todo:
            done(run_case(c, fmu_path, options), k, None)
    elif todo:
        from distributed import Client, LocalCluster, as_completed
        own_cluster = own_client = None
        if client is None:
            if scheduler:
                client = own_client = Client(scheduler)
            else:
                own_cluster = LocalCluster(n_workers=workers, threads_per_worker=1,
                                           processes=True, dashboard_address=None)
                client = own_client = Client(own_cluster)
        try:
            local = scheduler is None and own_cluster is not None
            fmu_arg = fmu_path
            if not local:
                # a remote cluster may not see this file system: send the FMU bytes once
                with open(fmu_path, "rb") as f:
                    fmu_arg = client.scatter((fmu_sha, f.read()), broadcast=True)
            futures = {client.submit(run_case, c, fmu_arg, options, key=f"case-{k}",
                                     pure=False): k for c, k in todo}
            by_key = {k: c for c, k in todo}
            for fut in as_completed(futures):
                key = futures[fut]
                try:
                    row = fut.result()
                except Exception as e:
                    # run_case reports a case's own failures in its row; what arrives here is
                    # the task itself lost, e.g. KilledWorker after the case took down
                    # distributed.scheduler.allowed-failures workers (a crash in the FMU)
                    row = dict(by_key[key])
                    for c in RESULT_COLUMNS:
                        row.setdefault(c, math.nan)
                    row.update(trim_converged=False, error=f"{type(e).__name__}: {e}")
                done(row, key, client)
        finally:
            if own_client is not None:
                own_client.close()
            if own_cluster is not None:
                own_cluster.close()
    if bar is not None:
        bar.close()
    path = write_results(cases, keys, out_dir)
    return SweepReport(path, len(cases), skipped, len(todo), failed,
                       time.perf_counter() - t_start)


def write_results(cases, keys, out_dir: str) -> str:
    """OUT/results.csv: one row per case of the case file (in its order), from the per-case
    files; written atomically."""
    import pandas as pd
    rows = []
    for c, k in zip(cases, keys):
        with open(_case_path(out_dir, c[CASE_ID], k)) as f:
            rows.append(json.load(f))
    case_cols = []
    for c in cases:
        case_cols += [k for k in c if k not in case_cols and k not in RESULT_COLUMNS]
    df = pd.DataFrame(rows)
    cols = case_cols + [c for c in RESULT_COLUMNS if c not in case_cols]
    df = df.reindex(columns=cols)
    path = os.path.join(out_dir, "results.csv")
    tmp = path + ".tmp"
    df.to_csv(tmp, index=False)
    os.replace(tmp, path)
    return path
