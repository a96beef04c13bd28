"""The RotorAirloads FMU through fmpy, by variable name.

Value references are looked up by name in the FMU's own modelDescription.xml (they are not
stable across FMU versions); values are set with the FMI type the XML declares. The FMU's log
messages are captured per instance, so that a failing call reports the FMU's own message (which
names the variable) rather than fmpy's bare status code.
"""
from __future__ import annotations

import hashlib
import math
import os
import shutil
import tempfile
import threading
from ctypes import byref

import numpy as np

_EXTRACT_LOCK = threading.Lock()
_EXTRACTED: dict[str, tuple[str, object]] = {}


def file_sha256(path: str) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def _unpacked(fmu_path: str):
    """Unzipped folder and model description of an FMU. Extracted once per machine into
    TMPDIR/rotor_sweep_fmu_<hash> (keyed by the file's hash, so a rebuilt FMU at the same path
    is extracted again, and the workers of a sweep share one copy): each process extracts into
    its own folder and renames it into place, so concurrent workers never see a partial one."""
    from fmpy import extract, read_model_description
    key = file_sha256(fmu_path)
    with _EXTRACT_LOCK:
        if key not in _EXTRACTED:
            d = os.path.join(tempfile.gettempdir(), f"rotor_sweep_fmu_{key[:16]}")
            if not os.path.isdir(d):
                tmp = tempfile.mkdtemp(prefix=f"rotor_sweep_fmu_{key[:16]}.", suffix=".tmp")
                extract(fmu_path, tmp)
                try:
                    os.rename(tmp, d)
                except OSError:  # another process won the race: use its copy
                    shutil.rmtree(tmp, ignore_errors=True)
            _EXTRACTED[key] = (d, read_model_description(fmu_path))
        return _EXTRACTED[key]


class FMUError(RuntimeError):
    """An FMI call returned an error; the message carries the FMU's own log lines."""


class RotorFMU:
    """One co-simulation instance of the FMU.

    `values` (name -> value) are set in initialisation mode: any input or parameter by its XML
    name (e.g. V_inf, Omega, shaft_angle, collective, inflow_model, hinged_flap, radius). Time
    advances in revolutions of the current rotor speed, sampled `samples_per_rev` times per
    revolution (the FMU sub-steps internally; the samples are the communication points)."""

    CONTROLS = ("collective", "cyclic_cos", "cyclic_sin")

    def __init__(self, fmu_path: str, values: dict | None = None, samples_per_rev: int = 72,
                 name: str = "rotor_sweep"):
        from fmpy import calloc, free
        from fmpy.fmi2 import (FMU2Slave, fmi2CallbackAllocateMemoryTYPE,
                               fmi2CallbackFreeMemoryTYPE, fmi2CallbackFunctions,
                               fmi2CallbackLoggerTYPE)
        self.fmu_path = os.path.abspath(fmu_path)
        self.unzipped, self.md = _unpacked(self.fmu_path)
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.samples_per_rev = int(samples_per_rev)
        self.messages: list[str] = []

        def logger(_env, _instance, status, _category, message):
            text = message.decode("utf-8", "replace") if message else ""
            self.messages.append(text)

        cb = fmi2CallbackFunctions()
        cb.logger = fmi2CallbackLoggerTYPE(logger)
        cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        try:  # formats the FMU's printf-style messages (fmpy does the same for its default)
            from fmpy.logging import addLoggerProxy
            addLoggerProxy(byref(cb))
        except Exception:  # pragma: no cover - older fmpy
            pass
        self._callbacks = cb  # keep the ctypes objects alive as long as the instance
        self._logger = logger
        self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=self.unzipped,
                             modelIdentifier=self.md.coSimulation.modelIdentifier,
                             instanceName=name)
        self._freed = False
        self.t = 0.0
        self._call(self.fmu.instantiate, callbacks=cb, loggingOn=False)
        self._call(self.fmu.setupExperiment, startTime=0.0)
        self._call(self.fmu.enterInitializationMode)
        if values:
            self.set(**values)
        self._call(self.fmu.exitInitializationMode)

    # -- errors --------------------------------------------------------------------------------
    def _call(self, fn, *args, **kw):
        from fmpy.fmi1 import FMICallException
        n = len(self.messages)
        try:
            return fn(*args, **kw)
        except FMICallException as e:
            log = "; ".join(m for m in self.messages[n:] if m) or "(no log message)"
            raise FMUError(f"{e.function}: {log}") from None

    # -- values --------------------------------------------------------------------------------
    def var(self, name: str):
        try:
            return self.vars[name]
        except KeyError:
            raise FMUError(f"the FMU has no variable named {name!r}") from None

    def set(self, **values):
        """Set variables by name with the XML type (Real, Integer/Enumeration, Boolean, String);
        strings from a CSV are converted ('true'/'false'/'1'/'0' for Booleans)."""
        groups: dict[str, tuple[list, list]] = {}
        for name, value in values.items():
            v = self.var(name)
            t = v.type
            if t == "Real":
                x = float(value)
            elif t in ("Integer", "Enumeration"):
                f = float(value)
                if f != int(f):
                    raise FMUError(f"{name}: integer expected, got {value!r}")
                x = int(f)
                t = "Integer"
            elif t == "Boolean":
                x = parse_bool(name, value)
            else:
                x = str(value)
            groups.setdefault(t, ([], []))
            groups[t][0].append(v.valueReference)
            groups[t][1].append(x)
        setters = {"Real": self.fmu.setReal, "Integer": self.fmu.setInteger,
                   "Boolean": self.fmu.setBoolean, "String": self.fmu.setString}
        for t, (vrs, xs) in groups.items():
            self._call(setters[t], vrs, xs)

    def get(self, name: str):
        v = self.var(name)
        getters = {"Real": self.fmu.getReal, "Integer": self.fmu.getInteger,
                   "Enumeration": self.fmu.getInteger, "Boolean": self.fmu.getBoolean,
                   "String": self.fmu.getString}
        return self._call(getters[v.type], [v.valueReference])[0]

    def vrs(self, names) -> list[int]:
        return [self.var(n).valueReference for n in names]

    def get_reals(self, vrs: list[int]) -> np.ndarray:
        return np.asarray(self._call(self.fmu.getReal, vrs))

    def names(self, prefix: str) -> list[str]:
        """Structured names `prefix[...]` in XML order (e.g. CL[q,j])."""
        return [v.name for v in self.md.modelVariables if v.name.startswith(prefix + "[")]

    # -- geometry and normalisation ------------------------------------------------------------
    @property
    def n_blades(self) -> int:
        return int(self.get("n_blades"))

    @property
    def n_segments(self) -> int:
        return int(self.get("n_segments"))

    def reference(self) -> dict:
        """Normalisation of the current condition: rho, R, Omega, tip speed, disk area, solidity
        sigma = Q c / (pi R), advance ratio mu = V cos(alpha_s)/(Omega R). With a blade file, c
        is its thrust-weighted chord sum(c_j r_j^2 dr_j) / sum(r_j^2 dr_j) over the segments
        (the chord itself for a rectangular blade)."""
        rho, R, om, c = (self.get(n) for n in ("rho", "radius", "Omega", "chord"))
        if "blade_file" in self.vars and self.get("blade_file"):
            k = range(1, self.n_segments + 1)
            cj, rj, dj = (np.array([self.get(f"{q}[{j}]") for j in k]) for q in ("chord", "r", "dr"))
            c = float(np.sum(cj * rj ** 2 * dj) / np.sum(rj ** 2 * dj))
        v, a_s = self.get("V_inf"), self.get("shaft_angle")
        tip = om * R
        area = math.pi * R * R
        return {"rho": rho, "radius": R, "Omega": om, "tip_speed": tip,
                "thrust_ref": rho * area * tip * tip, "moment_ref": rho * area * tip * tip * R,
                "power_ref": rho * area * tip ** 3,
                "sigma": self.n_blades * c / (math.pi * R),
                "mu": v * math.cos(a_s) / tip, "lambda_f": -v * math.sin(a_s) / tip}

    # -- time ----------------------------------------------------------------------------------
    def run(self, revs: int, record: list[int] | None = None) -> np.ndarray | None:
        """Advance `revs` revolutions of the current Omega in `samples_per_rev` communication
        steps each; with `record` (value references) returns the samples (rows: steps)."""
        om = float(self.get("Omega"))
        h = 2 * math.pi / om / self.samples_per_rev
        n = int(revs) * self.samples_per_rev
        out = np.empty((n, len(record))) if record is not None else None
        step = self.fmu.doStep
        for k in range(n):
            self._call(step, currentCommunicationPoint=self.t, communicationStepSize=h)
            self.t += h
            if out is not None:
                out[k] = self.get_reals(record)
        return out

    def save(self):
        """The whole FMU state (fmi2GetFMUstate) and the master's clock."""
        return (self._call(self.fmu.getFMUstate), self.t)

    def restore(self, saved):
        state, t = saved
        self._call(self.fmu.setFMUstate, state)
        self.t = t

    def release(self, saved):
        self._call(self.fmu.freeFMUstate, saved[0])

    def close(self):
        if not self._freed:
            self._freed = True
            try:
                self.fmu.terminate()
            except Exception:
                pass  # an instance in the Error state may refuse terminate; free it anyway
            self.fmu.freeInstance()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def parse_bool(name, value) -> bool:
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    s = str(value).strip().lower()
    if s in ("1", "1.0", "true", "yes", "on"):
        return True
    if s in ("0", "0.0", "false", "no", "off"):
        return False
    raise FMUError(f"{name}: Boolean expected (true/false/1/0), got {value!r}")
