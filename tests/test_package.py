"""The Python package `trackedstation` (docs/python.md): its API against fmpy's own driver,
its command and refusals, the notebook, and, in fresh virtual environments, `pip install .`
and the wheel, working without the repository.

References: fmpy's `simulate_fmu` (an independent driver of the same FMU) for the API's
trajectories; the FMU's own refusal texts for the errors."""

import json
import os
import pathlib
import shutil
import subprocess
import sys
import venv
import zipfile

import numpy as np
import pytest
from fmpy import simulate_fmu

import trackedstation as ts
from trackedstation import mobility

ROOT = pathlib.Path(__file__).resolve().parent.parent
PY = sys.executable


def command(*args, cwd=ROOT, python=PY, timeout=600):
    return subprocess.run([python, "-m", "trackedstation", *args], cwd=cwd, capture_output=True, text=True, timeout=timeout)


def test_fmu_paths(fmu_path):
    for kind, name in ts.KINDS.items():
        path = pathlib.Path(ts.fmu(kind))
        assert path.name == name and path.is_file()
    with pytest.raises(ValueError, match="unknown FMU kind 'fmi4'"):
        ts.fmu("fmi4")


def test_simulate_agrees_with_fmpy_and_carries_units(fmu_path):
    """A sine road with a softer charge: the API's arrays equal fmpy simulate_fmu's, at the
    same communication points, to rounding."""
    params = {"hsu.chargePressure": 9e6, "road.amplitude": 0.03}
    r = ts.simulate(params, road="sine", t_end=2.0, h=1e-3, outputs=("hull.z", "hull.a", "hsu.gasPressure"))
    ref = simulate_fmu(fmu_path, stop_time=2.0, step_size=1e-3, output_interval=1e-3, start_values={"road.profile": 1, **params}, output=["hull.z", "hull.a"])
    assert len(r.time) == len(ref) == 2001
    np.testing.assert_allclose(r.time, ref["time"], rtol=0, atol=1e-12)
    for name in ("hull.z", "hull.a"):
        np.testing.assert_allclose(r[name], ref[name], rtol=0, atol=1e-9 * np.abs(ref[name]).max())
    assert r.units == {"time": "s", "hull.z": "m", "hull.a": "m/s2", "hsu.gasPressure": "Pa"}
    assert np.ptp(r["hull.z"]) > 1e-3, "the sine road moves the hull"


def test_the_readme_package_example_runs(fmu_path):
    """The README's package example, executed as written."""
    import re

    text = (ROOT / "README.md").read_text()
    code = next(block for block in re.findall(r"```python\n(.*?)```", text, re.S) if "import trackedstation" in block)
    namespace = {}
    exec(compile(code, "README.md", "exec"), namespace)
    r = namespace["r"]
    assert r.units["ride.awRms"] == "m/s2" and 0.1 < r["ride.awRms"][-1] < 5.0
    assert r.time[-1] == pytest.approx(10.0)


def test_refusals_name_the_parameter(fmu_path):
    with pytest.raises(ts.FMUError, match=r"hull.mass = -1 is refused: a mass must be > 0 kg"):
        ts.simulate({"hull.mass": -1.0}, t_end=0.1)
    with pytest.raises(KeyError, match="no variable 'hull.weight'"):
        ts.simulate({"hull.weight": 1.0}, t_end=0.1)
    with pytest.raises(ValueError, match="unknown road 'gravel'"):
        ts.simulate(road="gravel")
    with pytest.raises(ValueError, match="must be > 0"):
        ts.simulate(t_end=1.0, h=0.0)
    with pytest.raises(ValueError, match="criterion 'comfort'"):
        mobility.limit(criterion="comfort")


def test_command_run_writes_csv_and_png(fmu_path, tmp_path):
    r = command("run", "--road", "bump", "--set", "road.speed=8", "--t-end", "2", "--out", str(tmp_path), "--name", "b")
    assert r.returncode == 0, r.stderr
    rows = np.loadtxt(tmp_path / "b.csv", delimiter=",", skiprows=1)
    header = (tmp_path / "b.csv").read_text().splitlines()[0].split(",")
    assert header[:3] == ["time", "road.z", "hull.z"] and rows.shape == (2001, len(header))
    assert rows[:, 1].max() == pytest.approx(0.1, rel=1e-3), "the 0.1 m bump is met (its crest between two samples)"
    assert (tmp_path / "b.png").stat().st_size > 20_000


def test_command_refuses_bad_arguments_with_a_message(fmu_path, tmp_path):
    cases = [
        (["run", "--set", "hull.mass=-1", "--out", str(tmp_path)], 1, "hull.mass = -1 is refused: a mass must be > 0 kg"),
        (["run", "--set", "hull.mass", "--out", str(tmp_path)], 2, "expected NAME=VALUE"),
        (["run", "--set", "nothing=1", "--out", str(tmp_path)], 1, "the FMU has no variable 'nothing'"),
        (["run", "--h", "-1", "--out", str(tmp_path)], 2, "argument --h: -1: must be a finite number > 0 (s)"),
        (["vehicle", "--road", "gravel"], 2, "invalid choice: 'gravel'"),
        (["mobility", "--workers", "0", "--out", str(tmp_path)], 1, "--workers 0: at least 1"),
        (["sweep", "--distance", "-5", "--out", str(tmp_path)], 1, "--distance -5.0: must be > 0 m"),
        (["fly"], 2, "invalid choice: 'fly'"),
    ]
    for args, code, text in cases:
        r = command(*args)
        assert r.returncode == code and text in r.stderr, f"{args}: {r.returncode} {r.stderr[-500:]}"
        assert "Traceback" not in r.stderr, f"{args}: {r.stderr[-500:]}"


def test_every_subcommand_has_help_with_defaults():
    r = command("--help")
    assert r.returncode == 0
    for name in ("run", "vehicle", "cosim", "ssp", "mobility", "sweep"):
        assert name in r.stdout
        h = command(name, "--help")
        assert h.returncode == 0 and "(default:" in h.stdout, f"{name}: {h.stdout}"


def test_mobility_limit_in_process(fmu_path):
    """One shock limit of one station: the root search brackets and converges, and the
    criterion rises with speed across the bracket."""
    r = mobility.limit("station", "shock", 10.0)
    assert r["status"] == "found" and 2.0 < r["speed"] < 25.0
    values = dict(r["evaluations"])
    below = max(v for v in values if v < r["speed"])
    assert values[below] < mobility.SHOCK_LIMIT_G


def test_the_notebook_runs_and_carries_no_outputs(fmu_path, tmp_path):
    nbformat = pytest.importorskip("nbformat")
    from nbclient import NotebookClient

    path = ROOT / "examples" / "getting_started.ipynb"
    nb = nbformat.read(path, as_version=4)
    code = [c for c in nb.cells if c.cell_type == "code"]
    assert code and all(not c.outputs and c.execution_count is None for c in code), "commit the notebook without outputs"
    NotebookClient(nb, timeout=600, kernel_name="python3", resources={"metadata": {"path": str(tmp_path)}}).execute()
    images = sum("image/png" in o.get("data", {}) for c in code for o in c.outputs)
    assert images >= 2, "the parameter study and the vehicle are plotted"


def _fresh_venv(path: pathlib.Path) -> str:
    venv.EnvBuilder(with_pip=True, clear=True).create(path)
    return str(path / "bin" / "python")


def _pip(python, *args):
    r = subprocess.run([python, "-m", "pip", "install", "--quiet", "--disable-pip-version-check", *args], capture_output=True, text=True, timeout=1800)
    assert r.returncode == 0, r.stderr[-3000:]


@pytest.mark.skipif(os.environ.get("TRACKEDSTATION_SKIP_INSTALL") == "1", reason="TRACKEDSTATION_SKIP_INSTALL=1")
def test_pip_install_in_a_fresh_venv_then_mobility_quick(fmu_path, tmp_path):
    """`pip install .` into a fresh virtual environment, then, outside the repository, the
    package finds its own FMUs and `trackedstation mobility --quick` runs. The build packages
    its FMUs in its own folder, not in the checkout's dist/."""
    python = _fresh_venv(tmp_path / "venv")
    dist = {name: (ROOT / "dist" / name).stat().st_mtime_ns for name in ts.KINDS.values()}
    _pip(python, str(ROOT))
    shutil.rmtree(ROOT / "build", ignore_errors=True)
    assert {name: (ROOT / "dist" / name).stat().st_mtime_ns for name in ts.KINDS.values()} == dist, "the build leaves the checkout's dist/ (perhaps the release's FMUs) as it is"
    work = tmp_path / "work"
    work.mkdir()
    where = subprocess.run([python, "-c", "import json, trackedstation as t; print(json.dumps({k: t.fmu(k) for k in t.KINDS}))"], cwd=work, capture_output=True, text=True)
    assert where.returncode == 0, where.stderr
    for kind, path in json.loads(where.stdout).items():
        assert "site-packages" in path and str(ROOT) not in path, (kind, path)
    r = subprocess.run([str(tmp_path / "venv" / "bin" / "trackedstation"), "mobility", "--quick", "--workers", "1"], cwd=work, capture_output=True, text=True, timeout=1200)
    assert r.returncode == 0, r.stderr[-3000:]
    limits = (work / "out" / "mobility" / "limits.csv").read_text().splitlines()
    assert len(limits) == 1 + 4 and all(",found," in row for row in limits[1:]), limits
    assert (work / "out" / "mobility" / "limits.png").stat().st_size > 20_000
    # without the cosim extra, the command that needs it says which, in one line
    r = subprocess.run([str(tmp_path / "venv" / "bin" / "trackedstation"), "cosim"], cwd=work, capture_output=True, text=True, timeout=600)
    assert r.returncode == 1 and "Traceback" not in r.stderr, r.stderr[-3000:]
    assert r.stderr.strip().endswith("pip install 'trackedstation[cosim]'") and len(r.stderr.strip().splitlines()) == 1, r.stderr


@pytest.mark.skipif(os.environ.get("TRACKEDSTATION_SKIP_INSTALL") == "1", reason="TRACKEDSTATION_SKIP_INSTALL=1")
def test_the_wheel_builds_and_carries_the_release_fmus(fmu_path, tmp_path):
    """The wheel is tagged for this platform and carries the library and the four FMUs. Built
    with TRACKEDSTATION_FMUS (the release's FMUs), it carries those files as they are: here
    copies of dist/, one of them marked with a zip comment to tell it from a fresh build."""
    release = tmp_path / "release"
    release.mkdir()
    for fmu in ts.KINDS.values():
        shutil.copy2(ROOT / "dist" / fmu, release / fmu)
    with zipfile.ZipFile(release / "TrackedHull.fmu", "a") as z:
        z.comment = b"release build"
    env = {**os.environ, "TRACKEDSTATION_FMUS": str(release)}
    r = subprocess.run([PY, "-m", "pip", "wheel", "--quiet", "--no-deps", "--wheel-dir", str(tmp_path), str(ROOT)], capture_output=True, text=True, timeout=1800, env=env)
    assert r.returncode == 0, r.stderr[-3000:]
    (wheel,) = tmp_path.glob("trackedstation-*.whl")
    assert "linux_x86_64" in wheel.name or "manylinux" in wheel.name, wheel.name
    with zipfile.ZipFile(wheel) as z:
        names = z.namelist()
        assert any(n.startswith("trackedstation/_native") and n.endswith(".so") for n in names), names
        for fmu in ts.KINDS.values():
            assert z.read(f"trackedstation/fmus/{fmu}") == (release / fmu).read_bytes(), fmu
        assert {"trackedstation/vehicles/default.toml", "trackedstation/vehicles/ifv.toml"} <= set(names), "the example vehicles"
        assert "trackedstation/cli.py" in names and not any(n.startswith(("tests/", "mbd/")) for n in names)
    shutil.rmtree(ROOT / "build", ignore_errors=True)
