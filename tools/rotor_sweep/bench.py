"""Benchmark (not a test): cases per minute of a 40-case trimmed sweep (mu 0..0.35 in 8 steps x
C_T/sigma 0.04..0.09 in 5 steps on the default rotor, the example's propulsive shaft angle),
serial, on a 2-worker LocalCluster started by sweep() (its start and close included) and on one
already running, in one run; revolutions per trim and the worst trim residuals.

    .venv/bin/python tools/rotor_sweep/bench.py [--fmu PATH] [--workers 2]
"""
import argparse
import os
import shutil
import statistics
import tempfile
import time

import pandas as pd

from rotor_sweep import SweepOptions, sweep
from rotor_sweep.cli import default_fmu, example_cases


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--fmu", default=default_fmu())
    ap.add_argument("--workers", type=int, default=2)
    a = ap.parse_args()
    tmp = tempfile.mkdtemp(prefix="rotor_sweep_bench_")
    try:
        cases = example_cases(os.path.join(tmp, "cases.csv"), a.fmu,
                              mus=(0.0, 0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35),
                              levels=(0.04, 0.0525, 0.065, 0.0775, 0.09))
        opts = SweepOptions()
        load = os.getloadavg()
        runs = {}
        for label, workers in (("serial", 0), (f"{a.workers} workers", a.workers)):
            t0 = time.perf_counter()
            rep = sweep(cases, os.path.join(tmp, label.replace(" ", "_")), a.fmu, opts,
                        workers=workers, progress=False)
            wall = time.perf_counter() - t0  # includes the LocalCluster start and close
            runs[label] = (rep, wall)
        # the same on a cluster that is already up (what a long survey sees)
        from distributed import Client, LocalCluster
        with LocalCluster(n_workers=a.workers, threads_per_worker=1, processes=True,
                          dashboard_address=None) as lc, Client(lc) as client:
            client.run(lambda: __import__("rotor_sweep"))
            label = f"{a.workers} workers, cluster up"
            t0 = time.perf_counter()
            rep = sweep(cases, os.path.join(tmp, "warm"), a.fmu, opts, client=client,
                        progress=False)
            runs[label] = (rep, time.perf_counter() - t0)
        df = pd.read_csv(runs["serial"][0].results_csv)
        print(f"FMU {a.fmu}; {len(df)} trimmed cases, {opts.settle_revs} settle + {opts.revs} "
              f"recorded revolutions each, {opts.samples_per_rev} samples per revolution; "
              f"{os.cpu_count()} cores, load average before {load[0]:.1f}")
        for label, (rep, wall) in runs.items():
            print(f"{label:>24}: {wall:6.2f} s wall ({rep.wall_s:6.2f} s in sweep()), "
                  f"{60 * rep.total / wall:7.1f} cases/min")
        conv = df[df["trim_converged"] == True]  # noqa: E712
        print(f"converged {len(conv)} / {len(df)}; revolutions per trim: median "
              f"{statistics.median(conv['trim_revolutions']):.0f}, max "
              f"{conv['trim_revolutions'].max()}; iterations median "
              f"{statistics.median(conv['trim_iterations']):.0f}, max {conv['trim_iterations'].max()}; "
              f"Jacobians max {conv['trim_jacobians'].max()}")
        print(f"worst residuals: |CT - target| {abs(conv['CT'] - conv['CT_target']).max():.2e}, "
              f"|CMx| {conv['CMx'].abs().max():.2e}, |CMy| {conv['CMy'].abs().max():.2e}")
        print(f"case wall time (serial): median {1e3 * df['wall_s'].median():.0f} ms, "
              f"max {1e3 * df['wall_s'].max():.0f} ms")
        a_ = pd.read_csv(runs["serial"][0].results_csv).drop(columns="wall_s")
        b_ = pd.read_csv(runs[f"{a.workers} workers"][0].results_csv).drop(columns="wall_s")
        print("serial and parallel results identical:", a_.equals(b_))
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
