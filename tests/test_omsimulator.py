"""The vehicle's SSP in OpenModelica's OMSimulator, through its command line and its Python
binding, as shipped: the results of the fmpy master at the same step, for both example
vehicles, and nothing printed that the file could avoid. OMSimulator is built from its sources
by `bash scripts/build_omsimulator.sh`; where it is not installed, these tests say so and
skip."""

import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest

from trackedstation import description, engines
from trackedstation import ssp as sspgen
from trackedstation.vehicle import CASES

COMMAND = engines.omsimulator_command()
pytestmark = pytest.mark.skipif(COMMAND is None, reason="OMSimulator is not installed here: bash scripts/build_omsimulator.sh builds it (or set OMSIMULATOR)")

STEP = 5e-3


def _agreement(run, ref):
    """The largest difference of each signal from the master's at its communication points,
    relative to the master's peak."""
    assert np.allclose(run.t, ref.t, rtol=0, atol=1e-9), (run.t[:3], ref.t[:3], len(run.t), len(ref.t))
    return {s: float(np.abs(getattr(run, s) - getattr(ref, s)).max() / np.abs(getattr(ref, s)).max()) for s in engines.SIGNALS}


@pytest.mark.parametrize("vehicle, road", [("default", "bump"), ("ifv", "random")])
def test_the_command_line_runs_the_ssp_as_the_fmpy_master_does(built, tmp_path, vehicle, road):
    """At the step the SSD proposes (5 ms), with the SSD's stop time and the master's
    tolerance on the command line (OMSimulator's own defaults, 1 s and 1e-4, override the
    file's). The hull FMU's second-order coupling and the master's differ by O(h²).
    Measured, as fractions of the master's peak, for the bounce, the pitch and the driver's
    acceleration:
    - the default tank on the bump: 1.9e-5, 3.2e-5 and 8e-6;
    - the IFV on class D: 2.6e-5, 1.1e-4 and 7.2e-4, a tenth to a quarter of the error both
      have against the fine-step reference at this step (2.3e-3, 5.3e-3 and 2.9e-3, the
      same for both to 2 %)."""
    v = description.resolve(vehicle)
    t_end = CASES[road][3]
    path = sspgen.build(tmp_path / "v.ssp", v, road, step=STEP)
    run = engines.omsimulator(path, t_end, tolerance=1e-6, workdir=tmp_path)
    assert not run.failed, run.failed
    lines = [line for line in run.log.splitlines() if line.startswith(("warning", "error"))]
    assert lines == [], lines
    e = _agreement(run, engines.master(v, road, STEP))
    assert max(e.values()) < 1e-3, e


def test_the_python_binding_runs_the_ssp_as_the_command_line_does(built, tmp_path):
    """OMSimulator's Python binding (in its own process: a crash there cannot take the test
    run with it) on the default vehicle: it reads no step from the file, so it is set, with
    the stop time and the tolerance; its results are the fmpy master's at the same step, as
    the command line's are, within 1e-3 of the peak. Measured: 2e-4 in the driver's
    acceleration, the stations' own error at OMSimulator's default tolerance of 1e-4. The
    binding sets a tolerance only once the FMUs are instantiated, too late for them: its
    results are the same bits with and without `setTolerance`."""
    path = sspgen.build(tmp_path / "v.ssp", step=STEP)
    result = tmp_path / "binding.csv"
    script = f"""
from OMSimulator import SSP
model = SSP({str(path)!r}, temp_dir={str(tmp_path / "tmp")!r}).instantiate()
model.setResultFile({str(result)!r})
model.setFixedStepSize({STEP!r})
model.setStopTime(4.0)
model.setTolerance(1e-6)
model.initialize()
model.simulate()
model.terminate()
model.delete()
"""
    env = {**os.environ, "PYTHONPATH": engines.omsimulator_pythonpath() or ""}
    p = subprocess.run([sys.executable, "-c", script], cwd=tmp_path, env=env, capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, (p.returncode, p.stderr[-3000:])
    assert not [line for line in (p.stdout + p.stderr).splitlines() if line.startswith(("warning", "error"))], p.stdout + p.stderr
    import csv

    with result.open() as fh:
        reader = csv.reader(fh)
        head = next(reader)
        cols = [next(i for i, h in enumerate(head) if h == w or h.endswith("." + w)) for w in ("time", "body.hull.z", "body.hull.pitch", "body.driver.a")]
        rows = np.array([[float(r[c]) for c in cols] for r in reader])
    t = rows[:, 0]
    last = np.r_[t[1:] != t[:-1], True] & (t > 0)
    binding = engines.Run(t[last], rows[last, 1], rows[last, 2], rows[last, 3], 0.0)
    e = _agreement(binding, engines.master(description.Vehicle(), "bump", STEP))
    assert max(e.values()) < 1e-3, e


def test_the_build_script_pins_the_tested_sources():
    text = (pathlib.Path(__file__).resolve().parent.parent / "scripts" / "build_omsimulator.sh").read_text()
    assert "acb56d9d9c8ecbe4408fcee0f2a548daf3d7573b" in text and "1168b8e255c1d57563a5f90ae31df2ba62f3c676" in text
