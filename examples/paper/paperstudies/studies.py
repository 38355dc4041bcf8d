"""Run specs and the studies of the paper, figure by figure.

A *spec* is a plain dict: case name, grid name, parameters by FMI name (SI), the speed ramp,
load, simulated time, communication step and profile times. Its hash (with the FMU's sha256)
names its cached result, so a run shared by several figures is simulated once.

Values the paper does not state (which three acceleration times, clearances, profile times)
are chosen here and listed in ``ASSUMED``; the report repeats them.
"""
from __future__ import annotations

import hashlib
import json
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[3]
CASES = ROOT / "examples/paper/cases"
G = 9.80665  # standard gravity: the paper's equivalent journal mass W/g

#: Grids of the switch --grid. "default" is the model's own (144 x 24, chosen by its
#: convergence study); coarse is for tests and quick looks.
GRIDS = {
    "coarse": {"grid.n_theta": 36, "grid.n_z": 8},
    "default": {},
    "fine": {"grid.n_theta": 288, "grid.n_z": 48},
}

#: Simulated time of the verification runs (None: the preset's whole duration, 0.3 s to 600 s).
#: On the coarse and the default grid they run whole (their measured cost: README, "The paper's
#: studies through the FMU"); on the fine grid (four times the default grid's cells) they are
#: cut at 0.05 s unless --full-verification is given.
VERIFY_TIME = {"coarse": None, "default": None, "fine": 0.05}

#: Profile times of every Table 5 run [s]: Figs. 9-11 (1, 6, 12, 24, 36, 48, 70, 73 ms) and
#: Fig. 17 (10, 20, 30 ms).
TABLE5_PROFILES = [0.001, 0.006, 0.010, 0.012, 0.020, 0.024, 0.030, 0.036, 0.048, 0.070, 0.073]
FIG9_TIMES = [0.001, 0.006, 0.012, 0.024, 0.048, 0.073]
FIG10_TIMES = [0.001, 0.012, 0.024, 0.036, 0.048, 0.070]
FIG17_TIMES = [0.010, 0.020, 0.030]

ACCEL_TIMES = [0.05, 0.1, 0.2]                    # s
CLEARANCES = [10e-6, 20e-6, 30e-6, 40e-6, 50e-6]  # m (Figs. 13, 16, 18 axes: 0.01-0.05 mm)
FIG14_CLEARANCES = [20e-6, 30e-6, 40e-6]          # m
LOADS = [600.0, 800.0, 1000.0, 1200.0, 1400.0]    # N (Fig. 16 legend)
SHELLS = [1.5e-3, 2.0e-3, 2.5e-3]                 # m (Fig. 17 legend)

ASSUMED = {
    "fig9 times": "1, 6, 24 (peak) and 73 ms (lift-off) are named in the text; 12 and 48 ms "
                  "(times of Fig. 10) are assumed for the other two of the six",
    "fig12 acceleration times": "0.05, 0.1, 0.2 s (the values are in the figure legend only)",
    "fig13 grid": "acceleration times 0.05, 0.1, 0.2 s x clearances 10-50 um",
    "fig14 clearances": "20, 30, 40 um (the values are in the figure legend only)",
    "fig15 time": "profiles at 24 ms (the figure's time is not stated)",
    "fig16 mass": "journal mass W/g for each load (the paper's equivalent mass)",
    "fig18 grid": "shell thicknesses 1.5, 2.0, 2.5 mm x clearances 10-50 um",
    "run length": "Table 5 runs last max(0.1 s, acceleration time); lift-off is sought within",
}

FIGURES = ["fig5", "fig6", "fig7", "fig8", "fig9", "fig10", "fig11", "fig12", "fig13",
           "fig14", "fig15", "fig16", "fig17", "fig18"]


def load_case(name: str) -> dict:
    """A preset of examples/paper/cases (also read by the CLI's --preset)."""
    path = CASES / (name.replace("-", "_") + ".toml")
    with open(path, "rb") as f:
        return tomllib.load(f)


def spec(case: str, grid: str, *, params=None, run=None, max_time=None, extra_profile_end=False):
    """The run of preset ``case`` on ``grid`` with parameter changes ``params`` and run changes
    ``run``; ``max_time`` truncates the simulated time (recorded in the spec)."""
    c = load_case(case)
    p = dict(c["params"])
    p.update(GRIDS[grid])
    p.update(params or {})
    r = dict(c["run"])
    r.update(run or {})
    truncated = max_time is not None and max_time < r["duration"]
    if truncated:
        r["duration"] = float(max_time)
    times = sorted({round(t, 12) for t in r.get("profiles_at", []) if t <= r["duration"] + 1e-12})
    if extra_profile_end and r["duration"] not in times:
        times.append(r["duration"])
    return {
        "case": case,
        "grid": grid,
        "params": {k: p[k] for k in sorted(p)},
        "rpm": float(r["rpm"]),
        "ramp": float(r["ramp"]),
        "duration": float(r["duration"]),
        "load": float(r["load"]),
        "step": float(r["step"]),
        "profiles_at": times,
        "truncated": truncated,
    }


def key(s: dict, fmu_sha: str) -> str:
    """Cache key: hash of the whole spec and of the FMU."""
    text = json.dumps(s, sort_keys=True) + fmu_sha
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def table5(grid, max_time=None, *, ta=0.1, clearance=None, load=None, shell=None, thermal=None):
    """A Table 5 start-up with the paper's study parameters changed."""
    params, run = {}, {"profiles_at": TABLE5_PROFILES}
    if ta != 0.1:
        run.update(ramp=ta, duration=max(ta, 0.1))
    if clearance is not None:
        params["bearing.clearance"] = clearance
    if load is not None:
        run["load"] = load
        params["journal.mass"] = load / G
    if shell is not None:
        params["bearing.shell_thickness"] = shell
    if thermal is not None:
        params["model.thermal"] = thermal
    return spec("table5", grid, params=params, run=run, max_time=max_time)


def um(x):
    return f"{x * 1e6:g} um"


def studies(grid: str, max_time=None, full_verification=False) -> dict:
    """Figure name -> list of (label, spec)."""
    t5 = lambda **kw: table5(grid, max_time, **kw)  # noqa: E731
    vt = None if full_verification else VERIFY_TIME[grid]
    if max_time is not None:
        vt = max_time if vt is None else min(vt, max_time)
    verify = lambda case: spec(case, grid, max_time=vt, extra_profile_end=True)  # noqa: E731
    base = t5()
    return {
        "fig5": [("Proelss case A (4 kN)", verify("prolss-a")),
                 ("Proelss case B (17.5 kN)", verify("prolss-b"))],
        "fig6": [("Kucinschi et al.", verify("kucinschi"))],
        "fig7": [("Mokhtar et al.", verify("mokhtar"))],
        "fig8": [("thermal", base), ("isothermal", t5(thermal=False))],
        "fig9": [("Table 5", base)],
        "fig10": [("Table 5", base)],
        "fig11": [("Table 5", base)],
        "fig12": [(f"t_a = {ta:g} s", t5(ta=ta)) for ta in ACCEL_TIMES],
        "fig13": [(f"t_a = {ta:g} s, C = {um(c)}", t5(ta=ta, clearance=c))
                  for ta in ACCEL_TIMES for c in CLEARANCES],
        "fig14": [(f"C = {um(c)}", t5(clearance=c)) for c in FIG14_CLEARANCES],
        "fig15": [(f"C = {um(c)}", t5(clearance=c)) for c in FIG14_CLEARANCES],
        "fig16": [(f"F = {w:g} N, C = {um(c)}", t5(load=w, clearance=c))
                  for w in LOADS for c in CLEARANCES],
        "fig17": [(f"T_shell = {s * 1e3:g} mm", t5(shell=s)) for s in SHELLS],
        "fig18": [(f"T_shell = {s * 1e3:g} mm, C = {um(c)}", t5(shell=s, clearance=c))
                  for s in SHELLS for c in CLEARANCES],
    }
