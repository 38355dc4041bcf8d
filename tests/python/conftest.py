"""Shared fixtures of the FMPy tests: the packaged FMU, the CLI, small-grid parameters.

Run through ``tests/python/run.sh`` (creates a venv, installs fmpy/pythonfmu/pytest, builds the
FMU and the CLI). Paths can be given with ``JB_FMU`` and ``JB_CLI``.
"""
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]

#: Small grid so that the whole suite runs in minutes on 2 cores (the physics defaults are heavy).
SMALL = {"grid.n_theta": 36, "grid.n_z": 8}

#: 0 -> 1000 rpm in 0.1 s (the paper's start-up), rad/s and rad/s^2.
W_END = 1000.0 * 3.141592653589793 / 30.0
RAMP_TIME = 0.1
LOAD = 1000.0


@pytest.fixture(scope="session")
def fmu() -> str:
    path = pathlib.Path(os.environ.get("JB_FMU", ROOT / "target/fmu/JournalBearing.fmu"))
    if not path.exists():
        subprocess.run(["bash", str(ROOT / "build/package.sh")], check=True, cwd=ROOT)
    assert path.exists(), f"{path} missing: run bash build/package.sh"
    return str(path)


@pytest.fixture(scope="session")
def cli() -> str:
    path = pathlib.Path(os.environ.get("JB_CLI", ROOT / "target/debug/journal-bearing"))
    if not path.exists():
        subprocess.run(["cargo", "build", "--bin", "journal-bearing"], check=True, cwd=ROOT)
    assert path.exists(), f"{path} missing: run cargo build --bin journal-bearing"
    return str(path)


def speed_ramp(stop_time: float, load: float = LOAD):
    """FMPy input signal: shaft speed ramped 0 -> 1000 rpm over 0.1 s, constant load."""
    import numpy as np

    # FMPy holds the first sample with a zero derivative at the table's first time, so the ramp
    # is extended backwards to -0.1 s (value -W_END): at t = 0 FMPy then interpolates exactly
    # 0.5*(-W_END) + 0.5*W_END = 0 with the ramp's slope, as the CLI's ramp starts.
    rows = [(-RAMP_TIME, -W_END, load), (0.0, 0.0, load)]
    rows = [rows[0]]  # (0, 0) lies on the line from (-0.1, -W_END) to (0.1, W_END)
    rows += [(RAMP_TIME, W_END, load)]
    if stop_time > RAMP_TIME:
        rows += [(stop_time, W_END, load)]
    return np.array(rows, dtype=[("time", float), ("shaft_speed", float), ("external_load", float)])


@pytest.fixture
def fmpy_input_derivatives_fix(monkeypatch):
    """Work around an FMPy bug: ``fmpy.simulation.Input`` allocates the input-derivative buffer
    with 9 entries (``derivatives=(value_type * 9)()`` in FMPy 0.3.32), so
    ``simulate_fmu(..., set_input_derivatives=True)`` raises "Can only assign sequence of same
    size" unless an FMU has exactly 9 continuous inputs. This resizes the buffer to the number
    of inputs; it does nothing where FMPy already gets it right."""
    import fmpy.simulation as sim

    original = sim.Input.__init__

    def init(self, *args, **kwargs):
        original(self, *args, **kwargs)
        fixed = []
        for c in getattr(self, "continuous", []):
            if len(c.derivatives) != len(c.vrs):
                c = c._replace(derivatives=(type(c.values)._type_ * len(c.vrs))())
            fixed.append(c)
        self.continuous = fixed

    monkeypatch.setattr(sim.Input, "__init__", init)


# pythonfmu 0.7.0's exporter library (the Drivetrain FMU of test_coupling.py, loaded into this
# process) registers `finalizePythonInterpreter` as a C exit handler. Inside a host that is
# itself Python, that handler runs after the host interpreter has been torn down and reads its
# freed memory (valgrind: "Invalid read ... finalizePythonInterpreter (Drivetrain.so) by
# __run_exit_handlers"); glibc then aborts now and then with "corrupted double-linked list",
# after every test has passed and been reported. The session therefore ends the process with
# os._exit and pytest's own exit status once pytest is done, so that the C exit handlers (that
# one among them) do not run. Nothing of the tests' outcome depends on it.
_EXIT_STATUS = None


def pytest_sessionfinish(session, exitstatus):
    global _EXIT_STATUS
    _EXIT_STATUS = int(exitstatus)


@pytest.hookimpl(trylast=True)
def pytest_unconfigure(config):
    if _EXIT_STATUS is not None:
        import sys

        sys.stdout.flush()
        sys.stderr.flush()
        os._exit(_EXIT_STATUS)
