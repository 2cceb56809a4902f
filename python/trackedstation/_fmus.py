"""Where the FMUs are: in the installed package (`trackedstation/fmus/`), or, for an
editable install or a checkout, in the repository's `dist/` (built by `bash scripts/setup.sh`).
`TRACKEDSTATION_FMU_DIR` overrides both."""

import os
import pathlib

#: the FMUs by kind: the station in FMI 2.0 and 3.0, the station with its enumerations
#: declared as Integer (for engines that ignore FMI 2.0 enumerations), and the hull in FMI
#: 2.0 and 3.0
KINDS = {
    "fmi2": "TrackedStation.fmu",
    "fmi3": "TrackedStation-fmi3.fmu",
    "integers": "TrackedStation-integers.fmu",
    "hull": "TrackedHull.fmu",
    "hull3": "TrackedHull-fmi3.fmu",
}

_HERE = pathlib.Path(__file__).resolve().parent
#: the checkout this package lives in, when it does (python/trackedstation → the root)
CHECKOUT = _HERE.parent.parent if (_HERE.parent.parent / "build_fmu").is_dir() else None


def folders() -> list[pathlib.Path]:
    """The folders searched for the FMUs, in order."""
    found = []
    if os.environ.get("TRACKEDSTATION_FMU_DIR"):
        found.append(pathlib.Path(os.environ["TRACKEDSTATION_FMU_DIR"]))
    found.append(_HERE / "fmus")
    if CHECKOUT is not None:
        found.append(CHECKOUT / "dist")
    return found


def fmu(kind: str = "fmi2") -> str:
    """The path of an FMU: `kind` is "fmi2", "fmi3", "integers", "hull" or "hull3".

    Raises ValueError for another kind, FileNotFoundError when the FMU is nowhere (a
    checkout without `bash scripts/setup.sh`)."""
    if kind not in KINDS:
        raise ValueError(f"unknown FMU kind {kind!r}: one of {', '.join(KINDS)}")
    for folder in folders():
        path = folder / KINDS[kind]
        if path.is_file():
            return str(path)
    raise FileNotFoundError(f"{KINDS[kind]} is in none of {', '.join(str(f) for f in folders())}; in a checkout, run bash scripts/setup.sh")


def docs_folder() -> pathlib.Path:
    """The checkout's `docs/` (the `--docs` options write the tracked figures and tables)."""
    if CHECKOUT is None:
        raise SystemExit("--docs writes the repository's docs/: run it from a checkout (an editable install)")
    return CHECKOUT / "docs"
