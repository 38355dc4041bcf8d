"""The paper sweep of examples/paper on Dask (smoke subset, cache, failures).

Costs (2 cores): a LocalCluster of 2 workers, coarse grid (36 x 8), a few ms of simulated time
per run; about a minute in all.
"""
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "examples/paper"))

from paperstudies import studies, sweep, runner  # noqa: E402

SMOKE = ["--grid", "coarse", "--only", "fig8,fig9,fig12", "--max-time", "0.004", "--workers", "2",
         "--no-progress"]


def reproduce(fmu, out, *args):
    cmd = [sys.executable, str(ROOT / "examples/paper/reproduce.py"), "--fmu", fmu, "--out", str(out), *args]
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=900)
    assert p.returncode == 0, p.stdout + p.stderr
    return json.loads(p.stdout.strip().splitlines()[-1])


def test_smoke_sweep_runs_on_two_workers_then_reruns_from_the_cache(fmu, tmp_path):
    import pandas as pd

    out = tmp_path / "paper"
    first = reproduce(fmu, out, *SMOKE)
    table = pd.read_csv(out / "results.csv")
    assert len(table) >= 4, table
    assert (table["status"] == "ok").all(), table[["key", "status", "error"]]
    # Runs were executed by more than one worker process of the LocalCluster.
    assert table["worker_pid"].nunique() >= 2, table["worker_pid"]
    assert len(first["worker_pids"]) >= 2
    assert (table["param:grid.n_theta"] == 36).all()
    assert {"lift_off_contact_s", "lift_off_lambda3_s", "peak_temperature_C"} <= set(table.columns)
    for f in ("fig8", "fig9", "fig12"):
        png = out / "figures" / f"{f}.png"
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", f
    report = (out / "REPORT.md").read_text()
    for needle in ("### Fig. 8", "### Fig. 12", "h_min >= 3 sigma", "Truncated sweep", "4-(1)"):
        assert needle in report, needle
    # The profiles of the base run at 1 ms are the FMU's profile outputs.
    base = table[table["figures"].str.contains("fig9")].iloc[0]["key"]
    prof = pd.read_csv(out / "runs" / base / "profiles.csv")
    assert list(prof["time"]) == [0.001]
    assert "profile.theta.temperature[54]" in prof.columns
    stamps = {p: p.stat().st_mtime_ns for p in (out / "runs").glob("*/meta.json")}
    second = reproduce(fmu, out, *SMOKE)
    assert second["cached"] == second["runs"] == first["runs"]
    assert second["worker_pids"] == []
    assert {p: p.stat().st_mtime_ns for p in (out / "runs").glob("*/meta.json")} == stamps


def test_a_dead_worker_or_a_failed_run_is_reported_per_run_not_fatal(fmu, tmp_path):
    sha = runner.fmu_sha(Path(fmu).read_bytes())
    t5 = lambda **kw: studies.table5("coarse", 0.002, **kw)  # noqa: E731
    marker = tmp_path / "crashed-once"
    specs = {
        "ok": t5(),
        "retried": dict(t5(clearance=30e-6), fault=f"exit-once:{marker}"),
        "killer": dict(t5(clearance=20e-6), fault="exit"),
        "refused": t5(clearance=-1e-6),
    }
    keyed = {studies.key(s, sha): s for s in specs.values()}
    metas = sweep.run_all(keyed, fmu, tmp_path / "out", workers=2, progress=False, log=lambda *_: None)
    m = {name: metas[studies.key(s, sha)] for name, s in specs.items()}
    assert m["ok"]["status"] == "ok", m["ok"]
    # The worker died once; Dask ran the task again on a live worker.
    assert marker.exists() and m["retried"]["status"] == "ok", m["retried"]
    assert m["retried"]["worker_pid"] != int(marker.read_text())
    # A task that kills every worker it runs on is given up after ALLOWED_FAILURES + 1 deaths,
    # and the other runs are not taken down with it.
    assert m["killer"]["status"] == "failed" and "KilledWorker" in m["killer"]["error"], m["killer"]
    # A parameter the FMU refuses fails that run with the FMU's reason.
    assert m["refused"]["status"] == "failed" and "bearing.clearance" in m["refused"]["error"], m["refused"]
    # Failed runs are not cached: a re-run tries them again.
    assert sweep.load_cached(tmp_path / "out", studies.key(specs["refused"], sha)) is None
    assert sweep.load_cached(tmp_path / "out", studies.key(specs["ok"], sha)) is not None


def test_step_grid_hits_profile_times_and_the_ramp_end():
    g = runner.step_times(0.01, 3e-3, [0.001, 0.0045, 0.02])
    assert g[0] == 0.0 and g[-1] == 0.01
    for t in (0.001, 0.003, 0.0045, 0.006, 0.009):
        assert any(abs(x - t) < 1e-12 for x in g), t
    assert all(b > a for a, b in zip(g, g[1:]))


def test_presets_are_the_files_the_cli_reads():
    """The sweep reads examples/paper/cases/*.toml, the same files the CLI embeds."""
    for name in ("table5", "prolss-a", "prolss-b", "kucinschi", "mokhtar"):
        c = studies.load_case(name)
        assert c["case"]["name"] == name
    assert studies.table5("coarse")["params"]["grid.n_theta"] == 36


def test_sweep_on_an_existing_cluster_that_shares_no_code_with_the_client(fmu, tmp_path):
    """--scheduler: a scheduler and workers started apart (another directory, without this
    package on their path) run the sweep; the FMU and the task function travel to them."""
    import time

    bin_dir = Path(sys.executable).parent
    cwd = tmp_path / "cluster"
    cwd.mkdir()
    sched_file = cwd / "scheduler.json"
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    sched = subprocess.Popen([str(bin_dir / "dask"), "scheduler", "--host", "127.0.0.1", "--port", "0",
                              "--dashboard-address", ":0", "--scheduler-file", str(sched_file)],
                             cwd=cwd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    workers = None
    try:
        for _ in range(100):
            if sched_file.exists() and sched_file.stat().st_size > 0:
                break
            time.sleep(0.2)
        address = json.loads(sched_file.read_text())["address"]
        workers = subprocess.Popen([str(bin_dir / "dask"), "worker", address, "--nworkers", "2", "--nthreads", "1",
                                    "--local-directory", str(cwd / "w")],
                                   cwd=cwd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        from dask.distributed import Client

        with Client(address) as c:
            c.wait_for_workers(2, timeout=60)
        out = tmp_path / "paper"
        res = reproduce(fmu, out, "--grid", "coarse", "--only", "fig8", "--max-time", "0.002",
                        "--scheduler", address, "--no-progress")
        assert res["runs"] == 2 and res["failed"] == 0, res
    finally:
        for p in (workers, sched):
            if p is not None:
                p.terminate()
                p.wait(timeout=30)


def test_the_kucinschi_row_reads_the_papers_times_from_a_whole_run():
    """Fig. 6's paper numbers are the maxima at 30 s and 600 s: a run that reached both is read at
    those communication points (not its overall peak), a shorter run gives its peak and length."""
    import numpy as np
    import pandas as pd
    from paperstudies import report

    t = np.linspace(0.0, 600.0, 601)
    whole = {"label": "Kucinschi et al.", "spec": {"duration": 600.0},
             "summary": {"peak_temperature_C": 99.0},
             "series": pd.DataFrame({"time": t, "max_temperature": 273.15 + 30.0 + t / 100.0})}
    data = {"fig6": [whole]}
    assert report.ours("T_kucinschi", data, report.Ctx(data)) == "30.3 degC / 36 degC at 30 s / 600 s"
    short = {"label": "Kucinschi et al.", "spec": {"duration": 1.0},
             "summary": {"peak_temperature_C": 30.12},
             "series": pd.DataFrame({"time": t[:2], "max_temperature": [303.15, 303.27]})}
    data = {"fig6": [short]}
    assert report.ours("T_kucinschi", data, report.Ctx(data)) == "30.12 degC after 1 s"


def test_the_reports_command_is_the_users_without_the_fmu_path():
    """build/reproduce.sh passes --fmu itself; the report's command line leaves it out."""
    import reproduce

    assert reproduce.user_args(["--fmu", "/x/J.fmu", "--grid", "coarse", "--fmu=/y.fmu", "--only", "fig5"]) \
        == ["--grid", "coarse", "--only", "fig5"]


def test_the_verification_cases_run_whole_on_the_coarse_and_default_grids():
    """Figs. 5-7 run their presets' whole durations (5 s, 600 s, 0.3 s) on the coarse and the
    default grid; the fine grid cuts them at 0.05 s unless --full-verification is given."""
    for grid in ("coarse", "default"):
        s = studies.studies(grid)
        for fig, case, duration in (("fig5", "prolss-a", 5.0), ("fig6", "kucinschi", 600.0),
                                    ("fig7", "mokhtar", 0.3)):
            spec = next(sp for _, sp in s[fig] if sp["case"] == case)
            assert (spec["duration"], spec["truncated"]) == (duration, False), (grid, spec)
    fine = studies.studies("fine")["fig6"][0][1]
    assert (fine["duration"], fine["truncated"]) == (0.05, True)
    whole = studies.studies("fine", full_verification=True)["fig6"][0][1]
    assert (whole["duration"], whole["truncated"]) == (600.0, False)
    smoke = studies.studies("default", max_time=0.004)["fig6"][0][1]
    assert (smoke["duration"], smoke["truncated"]) == (0.004, True)


def test_end_rate_is_the_mean_rise_over_the_last_tenth_of_a_run():
    import numpy as np
    import pandas as pd
    from paperstudies import report

    t = np.linspace(0.0, 10.0, 101)
    e = {"series": pd.DataFrame({"time": t, "max_temperature": 300.0 + np.where(t < 9.0, 0.0, 2.0 * (t - 9.0))})}
    assert abs(report.end_rate(e) - 2.0) < 1e-9
    assert report.end_rate({"series": pd.DataFrame({"time": [0.0], "max_temperature": [300.0]})}) is None
