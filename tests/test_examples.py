"""Every example and script a user runs leaves the repository as it was: they write under
out/ (ignored by git) unless asked, with --docs, to regenerate the docs' figures."""

import pathlib
import shutil
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parent.parent
PY = sys.executable

TS = ["-m", "trackedstation"]
RUNS = [
    [*TS, "run"],
    ["examples/misuse_messages.py"],
    ["examples/paper_figures.py"],
    ["examples/ride_limits.py", "--distance", "20"],
    [*TS, "vehicle", "--road", "both", "--h", "0.005"],
    [*TS, "cosim", "--h", "0.005"],
    [*TS, "ssp"],
    [*TS, "mobility", "--quick", "--workers", "1"],
    # its own folder: a sweep refuses to resume into results made by another FMU build
    [*TS, "sweep", "--grid", "small", "--workers", "1", "--distance", "10", "--out", "out/test_examples/sweep"],
]


def status():
    return subprocess.run(["git", "status", "--porcelain", "--untracked-files=all"], cwd=ROOT, capture_output=True, text=True, check=True).stdout


@pytest.mark.skipif(shutil.which("git") is None or not (ROOT / ".git").exists(), reason="not a git checkout")
def test_the_examples_leave_git_status_as_it_was(fmu_path):
    before = status()
    shutil.rmtree(ROOT / "out" / "test_examples", ignore_errors=True)
    for args in RUNS:
        r = subprocess.run([PY, *args], cwd=ROOT, capture_output=True, text=True, timeout=600)
        assert r.returncode == 0, f"{args}: {r.stderr[-2000:]}"
        assert status() == before, f"{args} changed the repository:\n{status()}"
