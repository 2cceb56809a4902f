"""Shared fixtures for the end-to-end tests. `scripts/test.sh` builds the FMU first; when
pytest runs on its own, the FMU is built here."""

import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parent.parent
FMU = ROOT / "dist" / "TrackedStation.fmu"
HULL = ROOT / "dist" / "TrackedHull.fmu"
INTEGERS = ROOT / "dist" / "TrackedStation-integers.fmu"


@pytest.fixture(scope="session")
def fmu_path() -> str:
    if not FMU.exists():
        subprocess.run(["cargo", "run", "--release", "--quiet", "-p", "build_fmu"], cwd=ROOT, check=True)
    return str(FMU)


@pytest.fixture(scope="session")
def built(fmu_path):
    """The station, the hull and the Integer-typed station in dist/ (the SSP's components)."""
    if not (HULL.exists() and INTEGERS.exists()):
        subprocess.run(["cargo", "run", "--release", "--quiet", "-p", "build_fmu"], cwd=ROOT, check=True)
    return fmu_path
