#!/usr/bin/env python3
"""Reproduce the studies of Xiang et al. (Tribology International 2020) through the packaged
JournalBearing FMU, in parallel on Dask, and compare with the paper.

    bash build/reproduce.sh [--grid coarse|default|fine] [--only fig8,fig12,...] [--out DIR]
                            [--scheduler ADDRESS] [--workers N]

(build/reproduce.sh builds the FMU and the virtual environment, then runs this script.) Writes
into DIR (default out/paper): results.csv (one row per run with its parameters and summary
numbers), figures/figN.png (one per paper figure), REPORT.md, runs/KEY/ (the cached runs).
A re-run simulates only the runs not yet finished.
"""
from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from paperstudies import analysis, studies  # noqa: E402

ROOT = HERE.parents[1]


def parse(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--grid", choices=list(studies.GRIDS), default="default")
    ap.add_argument("--only", default="", help="comma-separated figures (default: all): " + ",".join(studies.FIGURES))
    ap.add_argument("--out", default=str(ROOT / "out/paper"))
    ap.add_argument("--scheduler", default=None, help="address of a running Dask scheduler (default: a LocalCluster)")
    ap.add_argument("--workers", type=int, default=None, help="LocalCluster workers (default: number of cores)")
    ap.add_argument("--fmu", default=str(ROOT / "target/fmu/JournalBearing.fmu"))
    ap.add_argument("--max-time", type=float, default=None,
                    help="cut every run at this simulated time [s] (smoke runs)")
    ap.add_argument("--full-verification", action="store_true",
                    help="on the fine grid, run the verification cases (Figs. 5-7) for their whole preset "
                         "duration too (hours; the coarse and default grids always do)")
    ap.add_argument("--no-progress", action="store_true")
    a = ap.parse_args(argv)
    figs = [f.strip() for f in a.only.split(",") if f.strip()] or list(studies.FIGURES)
    bad = [f for f in figs if f not in studies.FIGURES]
    if bad:
        ap.error(f"unknown figure(s) {', '.join(bad)}; known: {', '.join(studies.FIGURES)}")
    a.figs = figs
    return a


def user_args(args):
    """The arguments as a user gives them to build/reproduce.sh, which adds `--fmu PATH` itself."""
    out, skip = [], False
    for x in args:
        if skip:
            skip = False
        elif x == "--fmu":
            skip = True
        elif not x.startswith("--fmu="):
            out.append(x)
    return out


def main(argv=None) -> int:
    a = parse(argv)
    import pandas as pd

    from paperstudies import figures, report, runner, sweep

    out = Path(a.out)
    fmu = Path(a.fmu)
    if not fmu.exists():
        print(f"reproduce: {fmu} missing (bash build/package.sh builds it)", file=sys.stderr)
        return 2
    sha = runner.fmu_sha(fmu.read_bytes())
    all_studies = studies.studies(a.grid, a.max_time, a.full_verification)
    chosen = {f: all_studies[f] for f in a.figs}
    specs = {}
    for entries in chosen.values():
        for _, s in entries:
            specs[studies.key(s, sha)] = s
    t0 = time.monotonic()
    metas = sweep.run_all(specs, fmu, out, a.scheduler, a.workers, progress=not a.no_progress)
    wall = time.monotonic() - t0

    # Gather every entry with its series, profiles and summary.
    data, rows = {}, {}
    for f, entries in chosen.items():
        data[f] = []
        for label, s in entries:
            k = studies.key(s, sha)
            got = sweep.load_any(out, k)
            meta, series, profiles = got if got else ({"status": "failed", "error": "not run"}, None, None)
            ok = meta.get("status") == "ok"
            summ = analysis.summarize(s, series) if ok else {}
            data[f].append({"label": label, "key": k, "spec": s, "meta": meta,
                            "series": series if ok else None, "profiles": profiles, "summary": summ})
            r = rows.setdefault(k, {"key": k, "figures": [], "labels": []})
            r["figures"].append(f)
            r["labels"].append(label)
            r.update(case=s["case"], grid=s["grid"], rpm=s["rpm"], ramp=s["ramp"], duration=s["duration"],
                     load=s["load"], step=s["step"], truncated=s["truncated"])
            r.update({f"param:{n}": v for n, v in s["params"].items()})
            r.update(status=meta.get("status"), error=meta.get("error", ""), worker_pid=meta.get("worker_pid"),
                     worker_host=meta.get("worker_host"), wall_time_s=meta.get("wall_time_s"),
                     cached=metas.get(k, {}).get("cached", True))
            r.update(summ)
    out.mkdir(parents=True, exist_ok=True)
    table = pd.DataFrame([dict(r, figures=" ".join(r["figures"]), labels="; ".join(r["labels"])) for r in rows.values()])
    table.to_csv(out / "results.csv", index=False)

    (out / "figures").mkdir(exist_ok=True)
    for f in a.figs:
        figures.draw(f, data[f], out / "figures" / f"{f}.png")
    workers = "scheduler " + a.scheduler if a.scheduler else f"a LocalCluster of {a.workers or 'all'} workers"
    pids = sorted({m.get("worker_pid") for m in metas.values() if m.get("worker_pid") and not m.get("cached")})
    report.write(out / "REPORT.md", data, {
        "command": "bash build/reproduce.sh " + " ".join(user_args(sys.argv[1:] if argv is None else argv)),
        "grid": a.grid, "n_runs": len(specs), "n_cached": sum(1 for m in metas.values() if m.get("cached")),
        "workers": workers, "fmu_sha": sha, "max_time": a.max_time})
    n_failed = int((table["status"] != "ok").sum())
    print(json.dumps({"runs": len(specs), "failed": n_failed, "cached": int(table["cached"].sum()),
                      "worker_pids": pids, "wall_time_s": round(wall, 1), "results": str(out / "results.csv"),
                      "report": str(out / "REPORT.md"), "figures": [str(out / "figures" / f"{f}.png") for f in a.figs]}))
    return 1 if n_failed else 0


if __name__ == "__main__":
    sys.exit(main())
