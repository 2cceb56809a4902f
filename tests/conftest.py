"""Shared fixtures for the end-to-end tests. `scripts/test.sh` builds the FMU first; when
pytest runs on its own, the FMU is built here."""

import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parent.parent
FMU = ROOT / "dist" / "TrackedStation.fmu"


@pytest.fixture(scope="session")
def fmu_path() -> str:
    if not FMU.exists():
        subprocess.run(["cargo", "run", "--release", "--quiet", "-p", "build_fmu"], cwd=ROOT, check=True)
    return str(FMU)
