"""The package's build: setuptools-rust builds the station's library (`trackedstation/_native`),
then the workspace's packager wraps the libraries into the FMUs carried as package data
(`trackedstation/fmus/`). With TRACKEDSTATION_FMUS=<folder> (the release's `dist/`) the
FMUs found there are carried instead, as they are.

An editable install (`pip install -e .`) carries no FMUs: `trackedstation.fmu()` then finds
them in the checkout's `dist/`, which `bash scripts/setup.sh` builds.
"""

import os
import pathlib
import shutil
import subprocess

from setuptools import setup
from setuptools_rust import Binding, RustExtension, build_rust

ROOT = pathlib.Path(__file__).resolve().parent
FMUS = ("TrackedStation.fmu", "TrackedStation-fmi3.fmu", "TrackedStation-integers.fmu", "TrackedHull.fmu", "TrackedHull-fmi3.fmu")


class build_rust_and_fmus(build_rust):
    """cargo builds the library, then the packager the FMUs, copied into the build."""

    def run(self):
        super().run()
        if self.inplace:
            return
        source = os.environ.get("TRACKEDSTATION_FMUS")
        if source:
            folder = pathlib.Path(source).resolve()
        else:
            # into the build's own folder: the checkout's dist/ (perhaps the release's) is left as it is
            folder = pathlib.Path(self.get_finalized_command("build").build_temp).resolve() / "fmus"
            subprocess.run(["cargo", "run", "--release", "--quiet", "--locked", "-p", "build_fmu", "--", "--out", str(folder)], cwd=ROOT, check=True)
        build_lib = pathlib.Path(self.get_finalized_command("build_py").build_lib)
        dest = build_lib / "trackedstation" / "fmus"
        dest.mkdir(parents=True, exist_ok=True)
        for name in FMUS:
            if not (folder / name).is_file():
                raise SystemExit(f"setup.py: {folder / name} is missing (TRACKEDSTATION_FMUS names a folder holding {', '.join(FMUS)})")
            shutil.copy2(folder / name, dest / name)


setup(
    rust_extensions=[RustExtension("trackedstation._native", path="Cargo.toml", binding=Binding.NoBinding, py_limited_api=False)],
    cmdclass={"build_rust": build_rust_and_fmus},
)
