"""A vehicle's description: its hull, its stations and their designs, its tracks and its seats,
from a TOML file (docs/vehicle.md, "The vehicle description", field by field).

    from trackedstation import description
    v = description.load("my_vehicle.toml")       # a Vehicle, checked
    v = description.load(description.EXAMPLES["ifv"])

The package ships two: `default.toml`, the demo main battle tank every command runs unless
told otherwise, and `ifv.toml`, an infantry fighting vehicle of about 25 t on 6 stations a
side. `Vehicle()` is the first.

Everything is checked before anything runs, and a refused description is one
`DescriptionError` (a ValueError) naming the file, each key at fault and its rule: unknown
keys (with the closest valid name), missing fields, wrong types, station parameters the FMU
does not have or whose value is outside its range, impossible geometry, and a vehicle that
cannot stand (a station resting on a stop, or refused by the FMU, at its share of the hull at
rest).

Frame: x forward, y to the left, z up. The stations' pivots are at `stations.x` (front first,
the same on both tracks) from any datum along the hull; the CG is at `hull.cg_x` in that
frame, `hull.cg_height` above the pivots. Seats are measured from the CG.
"""

from __future__ import annotations

import dataclasses
import difflib
import functools
import math
import numbers
import pathlib
import re

import numpy as np

from trackedstation import _checks, _fmus

try:
    import tomllib
except ModuleNotFoundError:  # Python 3.10
    import tomli as tomllib

_HERE = pathlib.Path(__file__).resolve().parent / "vehicles"
#: the descriptions the package ships, by name
EXAMPLES = {"default": _HERE / "default.toml", "ifv": _HERE / "ifv.toml"}

G = 9.80665

#: station parameters the vehicle itself sets, with the reason a description may not
OWNED = {
    "coupling": "the vehicle runs every station in hullDriven",
    "coupling.order": "the coupling's order is the command's --order",
    "hull.mass": "each station's share of [hull] mass follows from the CG (docs/vehicle.md)",
    "init.hullOffset": "the hull starts at rest on the stations",
    "init.hullVelocity": "the hull starts at rest on the stations",
}
OWNED_PREFIXES = {"road.": "the road is the command's (--road), not the vehicle's"}


class DescriptionError(ValueError):
    """A vehicle description that cannot be run: the file, and each key with its rule."""


@dataclasses.dataclass(frozen=True)
class Seat:
    """A point on the hull, from the CG (m): x forward, y to the left, z up."""

    x: float
    y: float = 0.0
    z: float = 0.0


#: the default tank's pivots from the CG (m), front first: 0.78 m apart, their centroid
#: 0.4741 m ahead of the CG, where the default stations' static loads balance in pitch
_TANK_X = (2.814108740274502, 2.0341087402745024, 1.2541087402745021, 0.47410874027450217, -0.30589125972549785, -1.085891259725498, -1.8658912597254977)


@dataclasses.dataclass
class Vehicle:
    """A tracked vehicle: a rigid hull on two tracks of stations. The defaults are the demo
    main battle tank of `EXAMPLES["default"]`: 51.8 t of hull on 2 × 7 stations.

    hull_mass (kg), pitch_inertia and roll_inertia (kg·m², about the CG), cg_height (m, the CG
    above the pivots), cg_x (m, in the frame of station_x, or "balanced": where the stations'
    static loads balance in pitch), station_x (m, the pivots front first, the same on both
    tracks), track_spacing (m, between the tracks' centre lines), parameters (every
    station's, by the FMU's variable names), overrides (per station, "left1" … "rightN", 1
    at the front), seats (name → Seat, from the CG), lock_pitch (the hull in bounce only)."""

    name: str = "demo main battle tank"
    hull_mass: float = 51800.0
    pitch_inertia: float = 229998.9066666667
    roll_inertia: float = 79988.0
    cg_height: float = 0.6
    cg_x: float | str = 0.0
    station_x: tuple = _TANK_X
    track_spacing: float = 2.9
    parameters: dict = dataclasses.field(default_factory=dict)
    overrides: dict = dataclasses.field(default_factory=dict)
    seats: dict = dataclasses.field(default_factory=lambda: {"driver": Seat(2.6, 0.0, 0.4)})
    lock_pitch: bool = False
    source: str = "trackedstation.vehicle.Vehicle"

    def __post_init__(self):
        errors = _check_vehicle(self)
        if errors:
            raise DescriptionError(_message(self.source, errors))

    @property
    def stations_per_side(self) -> int:
        return len(self.station_x)

    @property
    def mass(self) -> float:
        return self.hull_mass

    @property
    def inertia(self) -> float:
        return self.pitch_inertia

    @property
    def pivot_below_cg(self) -> float:
        return self.cg_height

    @property
    def names(self) -> list[str]:
        """The stations' names, in the order of every per-station array: the left track
        front first, then the right."""
        n = self.stations_per_side
        return [f"left{k}" for k in range(1, n + 1)] + [f"right{k}" for k in range(1, n + 1)]

    def design(self, k: int) -> dict:
        """Station k's parameters: every station's, then its own overrides."""
        return {**self.parameters, **self.overrides.get(self.names[k], {})}

    def seat(self, name: str | None = None) -> tuple[str, Seat]:
        """A seat by name (the driver's, else the first, when None)."""
        if name is None:
            name = "driver" if "driver" in self.seats else next(iter(self.seats))
        if name not in self.seats:
            raise ValueError(f"seat = {name!r}: the vehicle {self.name!r} has the seats {', '.join(map(repr, self.seats))}")
        return name, self.seats[name]

    @property
    def driver_x(self) -> float:
        return self.seat()[1].x


# ---- the file --------------------------------------------------------------------------


def load(path) -> Vehicle:
    """The vehicle a TOML description file describes, checked (`DescriptionError` names the
    file, the key and the rule; the FMU's ranges and the vehicle at rest included)."""
    p = pathlib.Path(path)
    text = _checks.text_file(p, "vehicle description file", DescriptionError)
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        raise DescriptionError(f"{p}: not valid TOML: {e}") from None
    v = from_dict(data, str(p))
    layout(v)  # the vehicle at rest: refused here if it cannot stand
    return v


def resolve(vehicle) -> Vehicle:
    """A Vehicle from a Vehicle, a description file's path or the name of an example."""
    if isinstance(vehicle, Vehicle):
        return vehicle
    if vehicle is None:
        return Vehicle()
    if isinstance(vehicle, str) and vehicle in EXAMPLES:
        return load(EXAMPLES[vehicle])
    if isinstance(vehicle, (str, pathlib.Path)):
        return load(vehicle)
    raise TypeError(f"vehicle = {vehicle!r}: a trackedstation.vehicle.Vehicle, the path of a description file, or one of {', '.join(EXAMPLES)}")


def argument(text: str) -> Vehicle:
    """The command's `--vehicle FILE`: an example's name or a file, checked."""
    return resolve(text)


_TOP = {"name": "a text", "hull": "a table", "tracks": "a table", "stations": "a table", "seats": "a table"}
_HULL = {
    "mass": ("kg", "positive"),
    "pitch_inertia": ("kg·m²", "positive"),
    "roll_inertia": ("kg·m²", "positive"),
    "cg_height": ("m", "finite"),
    "cg_x": ("m", "balanced"),
}
_TRACKS = {"spacing": ("m", "positive")}
_SEAT = {"x": ("m", "finite"), "y": ("m", "finite"), "z": ("m", "finite")}
_STATION_NAME = re.compile(r"^(left|right)([1-9][0-9]*)$")


def from_dict(data: dict, source: str = "<dict>") -> Vehicle:
    """The vehicle of a description already parsed (the TOML file's tables as dicts)."""
    errors: list[tuple[str, str]] = []
    if not isinstance(data, dict):
        raise DescriptionError(f"{source}: a vehicle description is a table of tables ([hull], [tracks], [stations], [seats])")
    _unknown(data, _TOP, "", errors)
    for key in ("hull", "tracks", "stations", "seats"):
        if key not in data:
            errors.append((f"[{key}]", "missing: a description has [hull], [tracks], [stations] and [seats] (docs/vehicle.md)"))
        elif not isinstance(data[key], dict):
            errors.append((key, f"= {data[key]!r}: must be a table ([{key}])"))
    name = data.get("name", pathlib.Path(source).stem)
    if not isinstance(name, str):
        errors.append(("name", f"= {name!r}: must be a text"))
    if any(not isinstance(data.get(key), dict) for key in ("hull", "tracks", "stations", "seats")):
        raise DescriptionError(_message(source, errors))
    hull, tracks, stations, seats = data["hull"], data["tracks"], data["stations"], data["seats"]
    h = _table(hull, "hull", _HULL, errors)
    t = _table(tracks, "tracks", _TRACKS, errors)
    x = stations.get("x")
    station_x: tuple = ()
    if x is None:
        errors.append(("stations.x", "missing: the pivots' x (m), front first, one per station on each track"))
    elif not isinstance(x, list) or not x or not all(_is_number(a) for a in x):
        errors.append(("stations.x", f"= {x!r}: must be a non-empty list of numbers (m)"))
    else:
        station_x = tuple(float(a) for a in x)
    n = len(station_x)
    valid = ["x", "parameters"] + [f"{side}{k}" for side in ("left", "right") for k in range(1, n + 1)]
    parameters: dict = {}
    overrides: dict = {}
    for key, value in stations.items():
        if key == "x":
            continue
        if key == "parameters":
            if not isinstance(value, dict):
                errors.append(("stations.parameters", f"= {value!r}: must be a table of the FMU's parameters"))
            else:
                parameters = value
            continue
        m = _STATION_NAME.match(key)
        if m and n and int(m.group(2)) > n:
            errors.append((f"stations.{key}", f"no such station: each track has {n} (left1 … left{n}, right1 … right{n}; 1 at the front)"))
        elif not m:
            errors.append((f"stations.{key}", f"unknown key{_closest(key, valid)}; [stations] has x, parameters and one table per station (left1 … right{max(n, 1)})"))
        elif not isinstance(value, dict):
            errors.append((f"stations.{key}", f"= {value!r}: must be a table of the FMU's parameters"))
        else:
            overrides[key] = value
    seat_map: dict = {}
    if not seats:
        errors.append(("[seats]", "empty: name at least one seat ([seats.driver] with x, y, z in m from the CG)"))
    for sname, seat in seats.items():
        if not isinstance(seat, dict):
            errors.append((f"seats.{sname}", f"= {seat!r}: must be a table with x, y, z (m from the CG)"))
            continue
        s = _table(seat, f"seats.{sname}", _SEAT, errors)
        if len(s) == 3:
            seat_map[sname] = Seat(s["x"], s["y"], s["z"])
    if errors:
        raise DescriptionError(_message(source, errors))
    return Vehicle(
        name=name,
        hull_mass=h["mass"],
        pitch_inertia=h["pitch_inertia"],
        roll_inertia=h["roll_inertia"],
        cg_height=h["cg_height"],
        cg_x=h["cg_x"],
        station_x=station_x,
        track_spacing=t["spacing"],
        parameters=dict(parameters),
        overrides={k: dict(v) for k, v in overrides.items()},
        seats=seat_map,
        source=source,
    )


def _is_number(value) -> bool:
    return isinstance(value, numbers.Real) and not isinstance(value, bool)


def _closest(key: str, valid) -> str:
    near = difflib.get_close_matches(key, list(valid), n=1, cutoff=0.6)
    return f" (did you mean {near[0]!r}?)" if near else ""


def _unknown(table: dict, fields, where: str, errors):
    for key in table:
        if key not in fields:
            errors.append((f"{where}{key}", f"unknown key{_closest(key, fields)}; {'the top level' if not where else '[' + where[:-1] + ']'} has {', '.join(fields)}"))


def _table(table: dict, where: str, fields: dict, errors) -> dict:
    """The fields of one table, each a number with its rule."""
    _unknown(table, fields, f"{where}.", errors)
    out = {}
    for key, (unit, rule) in fields.items():
        if key not in table:
            errors.append((f"{where}.{key}", f"missing: {_what(unit, rule)}"))
            continue
        value = table[key]
        if rule == "balanced" and value == "balanced":
            out[key] = value
            continue
        if not _is_number(value):
            errors.append((f"{where}.{key}", f"= {value!r}: must be {_what(unit, rule)}"))
            continue
        x = float(value)
        if not math.isfinite(x):
            errors.append((f"{where}.{key}", f"= {x!r}: must be a finite number ({unit})"))
        elif rule == "positive" and not x > 0:
            errors.append((f"{where}.{key}", f"= {x:g} {unit}: must be > 0"))
        else:
            out[key] = x
    return out


def _what(unit, rule):
    if rule == "positive":
        return f"a number > 0 ({unit})"
    if rule == "balanced":
        return f'a number ({unit}) or "balanced"'
    return f"a number ({unit})"


def _message(source: str, errors) -> str:
    if len(errors) == 1:
        key, rule = errors[0]
        return f"{source}: {key} {rule}"
    return f"{source}: {len(errors)} problems:\n" + "\n".join(f"  {key} {rule}" for key, rule in errors)


# ---- the checks against the FMU and the geometry ---------------------------------------


@functools.lru_cache(maxsize=4)
def _station_variables(fmu_path: str):
    from fmpy import read_model_description

    md = read_model_description(fmu_path)
    out = {}
    for v in md.modelVariables:
        if v.causality != "parameter":
            continue
        lo = v.min if v.min is not None else (v.declaredType.min if v.declaredType is not None else None)
        hi = v.max if v.max is not None else (v.declaredType.max if v.declaredType is not None else None)
        items = [int(i.value) for i in v.declaredType.items] if v.type == "Enumeration" and v.declaredType is not None else None
        unit = v.unit or (v.declaredType.unit if v.declaredType is not None else None) or ""
        out[v.name] = (v.type, None if lo is None else float(lo), None if hi is None else float(hi), items, unit, v.start)
    return out


def _check_parameter(name: str, value, where: str, variables) -> str | None:
    if name in OWNED:
        return f"is set by the vehicle ({OWNED[name]})"
    for prefix, why in OWNED_PREFIXES.items():
        if name.startswith(prefix):
            return f"is set by the command ({why})"
    if name not in variables:
        return f"unknown station parameter{_closest(name, variables)} (docs/variables.md lists them)"
    kind, lo, hi, items, unit, _ = variables[name]
    if kind == "Real":
        if not _is_number(value):
            return f"= {value!r}: must be a number ({unit})" if unit else f"= {value!r}: must be a number"
        x = float(value)
        if not math.isfinite(x):
            return f"= {x!r}: must be finite"
        if (lo is not None and x < lo) or (hi is not None and x > hi):
            return f"= {x:g}{' ' + unit if unit else ''}: outside the FMU's range [{lo:g}, {hi:g}]"
    elif kind in ("Integer", "Enumeration"):
        if not isinstance(value, int) or isinstance(value, bool):
            return f"= {value!r}: must be an integer"
        if items is not None and value not in items:
            return f"= {value}: must be one of {', '.join(map(str, items))}"
        if (lo is not None and value < lo) or (hi is not None and value > hi):
            return f"= {value}: outside the FMU's range [{lo:g}, {hi:g}]"
    elif kind == "Boolean":
        if not isinstance(value, bool):
            return f"= {value!r}: must be true or false"
    return None


def _check_vehicle(v: Vehicle) -> list[tuple[str, str]]:
    """What a Vehicle made in Python or from a file must satisfy, FMU ranges included."""
    errors = []
    for key, value, unit, positive in (
        ("hull.mass", v.hull_mass, "kg", True),
        ("hull.pitch_inertia", v.pitch_inertia, "kg·m²", True),
        ("hull.roll_inertia", v.roll_inertia, "kg·m²", True),
        ("hull.cg_height", v.cg_height, "m", False),
        ("tracks.spacing", v.track_spacing, "m", True),
    ):
        if not _is_number(value) or not math.isfinite(value) or (positive and not value > 0):
            errors.append((key, f"= {value!r}: must be a finite number{' > 0' if positive else ''} ({unit})"))
    if not (v.cg_x == "balanced" or (_is_number(v.cg_x) and math.isfinite(v.cg_x))):
        errors.append(("hull.cg_x", f'= {v.cg_x!r}: must be a finite number (m) or "balanced"'))
    xs = list(v.station_x)
    if not xs or not all(_is_number(a) and math.isfinite(a) for a in xs):
        errors.append(("stations.x", f"= {xs!r}: must be a non-empty list of finite numbers (m)"))
        return errors
    if not isinstance(v.parameters, dict) or not isinstance(v.overrides, dict) or not isinstance(v.seats, dict):
        errors.append(("stations", "parameters and overrides must be dicts of the FMU's variable names, seats a dict of Seat"))
        return errors
    try:
        variables = _station_variables(_fmus.fmu("fmi2"))
    except FileNotFoundError as e:
        errors.append(("stations", f"cannot be checked: {e}"))
        return errors
    names = v.names
    for k, (a, b) in enumerate(zip(xs, xs[1:], strict=False)):
        if not a > b:
            errors.append(("stations.x", f"= {xs!r}: the pivots must be listed front first, each behind the one before (x[{k + 1}] = {b:g} m is not behind x[{k}] = {a:g} m)"))
            break
    for key, table in [("stations.parameters", v.parameters), *((f"stations.{n}", t) for n, t in v.overrides.items())]:
        if key != "stations.parameters" and key[len("stations.") :] not in names:
            errors.append((key, f"no such station: each track has {len(xs)} (left1 … left{len(xs)}, right1 … right{len(xs)}; 1 at the front)"))
            continue
        if not isinstance(table, dict):
            errors.append((key, f"= {table!r}: must be a table of the FMU's parameters"))
            continue
        for name, value in table.items():
            problem = _check_parameter(name, value, key, variables)
            if problem:
                errors.append((f'{key}."{name}"', problem))
    if errors:
        return errors
    # wheels that would overlap: adjacent pivots closer than a wheel's diameter
    default_radius = float(variables["wheel.radius"][5])
    for k in range(len(xs) - 1):
        for side in ("left", "right"):
            r1 = float(v.design(names.index(f"{side}{k + 1}")).get("wheel.radius", default_radius))
            r2 = float(v.design(names.index(f"{side}{k + 2}")).get("wheel.radius", default_radius))
            if xs[k] - xs[k + 1] < r1 + r2:
                errors.append(
                    (
                        "stations.x",
                        f"the pivots {side}{k + 1} and {side}{k + 2} are {xs[k] - xs[k + 1]:.4g} m apart: their road wheels (wheel.radius {r1:g} and {r2:g} m) overlap; at least {r1 + r2:g} m",
                    )
                )
                break
    if v.cg_x != "balanced" and not (xs[-1] < v.cg_x < xs[0]):
        errors.append(("hull.cg_x", f"= {v.cg_x:g} m: outside the wheelbase, between the rear pivot ({xs[-1]:g} m) and the front one ({xs[0]:g} m); the hull would tip"))
    for sname, seat in v.seats.items():
        if not isinstance(seat, Seat) or not all(_is_number(c) and math.isfinite(c) for c in (seat.x, seat.y, seat.z)):
            errors.append((f"seats.{sname}", f"= {seat!r}: must be a Seat of finite x, y, z (m from the CG)"))
    if not v.seats:
        errors.append(("[seats]", "empty: name at least one seat"))
    if not isinstance(v.lock_pitch, bool):
        errors.append(("lock_pitch", f"= {v.lock_pitch!r}: must be True or False"))
    return errors


# ---- the vehicle at rest ---------------------------------------------------------------


@dataclasses.dataclass
class Layout:
    """The vehicle at rest: each station's pivot x from the CG (m), its share of the hull
    (kg) and its design, in the order of `Vehicle.names`."""

    x: np.ndarray
    shares: np.ndarray
    designs: list


def _probe(design: dict, share: float):
    """One station at rest under `share` kg of hull: (hull.force, hull.forceX, hull.moment),
    or the reason it cannot stand."""
    from trackedstation.station import FMUError, Station

    try:
        with Station(params={"coupling": 2, **design, "hull.mass": share}, name="probe") as s:
            loads = s.get(["hull.force", "hull.forceX", "hull.moment"])
            stops = [m for m in s.messages if "rests on the bump stop" in m]
    except FMUError as e:
        return None, str(e)
    if stops:
        return None, stops[0]
    return loads, None


def layout(v: Vehicle) -> Layout:
    """Where the stations sit from the CG and what each carries, for the vehicle at rest.

    Each station's static loads on the hull are F_z,i = m_i·g at its pivot and a pitch
    moment about it, M_i − z_P·F_x,i = −F_z,i·r_i: its load acts as if r_i behind the pivot
    (its wheel trails the pivot), r_i from a probe of its design at its share m_i. The hull
    balances in pitch where Σ m_i (X_i − r_i − x_cg) = 0. With cg_x = "balanced" every
    station carries M/n and x_cg = Σ m_i (X_i − r_i) / M. With a given CG the shares are the
    least change from M/n that balances the hull about it (the minimum-norm solution of
    Σ m_i = M and the balance, repeated with r_i refreshed until the moment is below 1e-9 of
    M·wheelbase: equal shares where the CG is already the balance point). Raises
    DescriptionError for a station that cannot stand.
    """
    n = len(v.station_x)
    X = np.array(list(v.station_x) * 2, dtype=float)
    designs = [v.design(k) for k in range(2 * n)]
    shares = np.full(2 * n, v.hull_mass / (2 * n))
    cache: dict = {}

    def levers(shares):
        r = np.empty(2 * n)
        for k in range(2 * n):
            key = (tuple(sorted(designs[k].items())), float(shares[k]))
            if key not in cache:
                loads, why = _probe(designs[k], float(shares[k]))
                if loads is None:
                    where = "stations.parameters" if not v.overrides.get(v.names[k]) else f"stations.{v.names[k]}"
                    raise DescriptionError(f"{v.source}: the vehicle cannot stand: station {v.names[k]} ({where}) at rest under its share of the hull, {shares[k]:.1f} kg: {why}")
                fz, fx, moment = loads
                cache[key] = -(moment + v.cg_height * fx) / fz
            r[k] = cache[key]
        return r

    r = levers(shares)
    if v.cg_x == "balanced":
        cg = float((shares * (X - r)).sum() / shares.sum())
        return Layout(X - cg, shares, designs)
    cg = float(v.cg_x)
    for _ in range(20):
        u = X - r - cg  # where each station's load acts, from the CG
        imbalance = float((shares * u).sum())
        if abs(imbalance) <= 1e-9 * v.hull_mass * (X.max() - X.min()):
            break
        du = u - u.mean()
        shares = shares - imbalance / float((du * u).sum()) * du
        if (shares <= 0).any():
            k = int(np.argmin(shares))
            raise DescriptionError(
                f"{v.source}: hull.cg_x = {cg:g} m: the hull cannot be balanced about it with every station carrying part of it (station {v.names[k]} would carry {shares[k]:.0f} kg); move the CG towards the middle of the wheelbase"
            )
        r = levers(shares)
    return Layout(X - cg, shares, designs)
