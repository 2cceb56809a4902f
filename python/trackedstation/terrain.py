"""Measured terrain: a profile per track from a CSV file of distance (m) and elevation (m),
as a road for the station, the vehicle's fmpy master and its SSP (docs/model.md §12,
"Measured terrain"; docs/vehicle.md).

    t = Terrain("left.csv", "right.csv")           # or one file under both tracks
    rows = vehicle.simulate(v, t, speed=8.0, t_end=t.duration(8.0, v), h=1e-3)

The station reads its track's profile from its FMU's resources (`terrain/track1.csv`,
`terrain/track2.csv`, `road.profile = measured`): `Terrain.fmu` packs the files into a copy
of the FMU, so that every engine that gives the FMU its resources runs it unchanged.

A file is checked before anything runs, and refused with the file, the line and the rule:
a value that is not a finite number, a distance that does not increase, fewer than two
samples, or two samples further apart than half the wheel's radius (the shape the wheel
rolls over would be the interpolation's). An optional header line names the columns;
blank lines and lines starting with # are skipped; the columns may be separated by commas,
semicolons or tabs.
"""

from __future__ import annotations

import dataclasses
import hashlib
import math
import pathlib
import tempfile
import zipfile

import numpy as np

from trackedstation import _checks

#: the coarsest sampling, as a fraction of the wheel's radius (the FMU's own rule)
MAX_SPACING_PER_RADIUS = 0.5
#: road.profile = measured
MEASURED = 5


class TerrainError(ValueError):
    """A profile file that cannot be a road: the file, the line and the rule."""


def read(path, wheel_radius: float = 0.35) -> np.ndarray:
    """The samples of a profile file as an (n, 2) array of distance and elevation (m), as
    the file gives them; `TerrainError` names the file, the line and the rule."""
    p = pathlib.Path(path)
    text = _checks.text_file(p, "profile file", TerrainError)
    limit = MAX_SPACING_PER_RADIUS * wheel_radius
    rows: list[tuple[float, float]] = []
    header = False
    for number, raw in enumerate(text.splitlines(), start=1):
        line = raw.strip()
        if not line or line.startswith("#"):
            continue
        fields = [f.strip() for f in line.replace(";", ",").replace("\t", ",").split(",")]
        values = [_number(f) for f in fields]
        if not rows and not header and all(v is None for v in values):
            header = True
            continue
        if len(fields) < 2:
            raise TerrainError(f"{p}, line {number}: {line!r} has {len(fields)} column; a profile line is distance (m), elevation (m)")
        x, y = values[0], values[1]
        if x is None or y is None:
            raise TerrainError(f"{p}, line {number}: {line!r} is not two numbers, distance (m) and elevation (m)")
        if not (math.isfinite(x) and math.isfinite(y)):
            raise TerrainError(f"{p}, line {number}: distance {x:g} m, elevation {y:g} m: every value must be a finite number")
        if rows:
            before = rows[-1][0]
            if not x > before:
                raise TerrainError(f"{p}, line {number}: distance {x:g} m does not increase (the sample before is at {before:g} m): distances must increase strictly")
            if x - before > limit:
                raise TerrainError(f"{p}, line {number}: samples {x - before:g} m apart (from {before:g} m to {x:g} m): too coarse for the wheel; at most half its radius, {limit:g} m (wheel.radius = {wheel_radius:g} m)")
        rows.append((x, y))
    if len(rows) < 2:
        raise TerrainError(f"{p}: {len(rows)} sample{'' if len(rows) == 1 else 's'}: a profile needs at least two lines of distance (m), elevation (m)")
    return np.array(rows)


def _number(text: str) -> float | None:
    try:
        return float(text)
    except ValueError:
        return None


@dataclasses.dataclass(frozen=True)
class Terrain:
    """A measured profile under each track: `left` and `right` CSV files (one file: the
    same under both). The vehicle meets it `start` metres ahead of its CG (every station
    at its own distance from it, `road.offset`), level before it and at its last height
    after. `wheel_radius` (m) sets the coarsest sampling accepted."""

    left: pathlib.Path
    right: pathlib.Path | None = None
    start: float = 4.0
    wheel_radius: float = 0.35

    def __post_init__(self):
        object.__setattr__(self, "left", pathlib.Path(self.left))
        if self.right is not None:
            object.__setattr__(self, "right", pathlib.Path(self.right))
        if not (isinstance(self.start, (int, float)) and math.isfinite(self.start)):
            raise TerrainError(f"start = {self.start!r}: must be a finite distance (m)")
        self.samples()  # every file checked now

    @property
    def files(self) -> tuple[pathlib.Path, pathlib.Path]:
        return self.left, self.right or self.left

    @property
    def two_tracks(self) -> bool:
        """Whether the tracks have profiles of their own."""
        return self.right is not None and self.right.read_bytes() != self.left.read_bytes()

    def samples(self) -> tuple[np.ndarray, np.ndarray]:
        return tuple(read(f, self.wheel_radius) for f in self.files)

    def length(self) -> float:
        """The longer track's profile (m)."""
        return max(float(s[-1, 0] - s[0, 0]) for s in self.samples())

    def duration(self, speed: float, vehicle=None) -> float:
        """The time (s) for the whole vehicle to cross the profile at `speed` and 1 s more:
        its front station from `start` to the end, and its wheelbase."""
        base = 0.0
        if vehicle is not None:
            x = np.asarray(vehicle.station_x, dtype=float)
            base = float(x.max() - x.min())
        return (self.start + self.length() + base + 2.0) / speed

    def road(self, track: int = 1) -> dict:
        """The station parameters of a track's road."""
        return {"road.profile": MEASURED, "road.track": int(track), "road.start": float(self.start)}

    def roads(self):
        """The road under each track: a pair (left, right) where they differ, else one."""
        return (self.road(1), self.road(2)) if self.two_tracks else self.road(1)

    def digest(self) -> str:
        h = hashlib.sha1()
        for f in self.files:
            h.update(f.read_bytes())
            h.update(b"\0")
        return h.hexdigest()[:12]

    def fmu(self, fmu_path, out_dir=None) -> pathlib.Path:
        """A copy of the FMU at `fmu_path` with the profiles among its resources
        (terrain/track1.csv, terrain/track2.csv), written to `out_dir` (a temporary folder by
        default); its model description is the FMU's own."""
        fmu_path = pathlib.Path(fmu_path)
        folder = pathlib.Path(out_dir) if out_dir is not None else pathlib.Path(tempfile.gettempdir()) / "trackedstation-terrain"
        folder.mkdir(parents=True, exist_ok=True)
        out = folder / f"{fmu_path.stem}-{self.digest()}.fmu"
        if out.exists():
            return out
        partial = out.with_suffix(".partial")
        with zipfile.ZipFile(fmu_path) as src, zipfile.ZipFile(partial, "w", zipfile.ZIP_DEFLATED) as dst:
            for item in src.infolist():
                if not item.filename.startswith("resources/terrain/"):
                    dst.writestr(item, src.read(item.filename))
            for k, f in enumerate(self.files, start=1):
                dst.writestr(f"resources/terrain/track{k}.csv", f.read_bytes())
        partial.replace(out)
        return out
