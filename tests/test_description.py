"""Vehicle descriptions (docs/vehicle.md, "The vehicle description"): the default tank's file
gives the results of the parametric vehicle it replaces bit for bit; the example IFV stands and
runs; the CG and the shares balance the hull at rest; every bad description is refused before
anything runs, naming the file, the key and the rule, also under random mutation."""

import copy
import dataclasses
import hashlib
import json
import pathlib
import subprocess
import sys

import numpy as np
import pytest

from trackedstation import description, ride
from trackedstation.description import EXAMPLES, DescriptionError, Seat, Vehicle, layout
from trackedstation.vehicle import CASES, simulate

try:
    import tomllib
except ModuleNotFoundError:  # Python 3.10
    import tomli as tomllib

ROOT = pathlib.Path(__file__).resolve().parent.parent
RECORDED = json.loads((ROOT / "tests" / "reference" / "vehicle_default.json").read_text())


def _digests(rows):
    columns = {k: [float(r[k]) for r in rows] for k in ("z", "phi", "acc_z", "acc_phi", "driver_acc")}
    columns["loads"] = [float(x) for r in rows for x in np.ravel(r["loads"])]
    columns["hullz"] = [float(x) for r in rows for x in np.ravel(r["stations"])]
    return {k: hashlib.sha256(np.asarray(v, dtype="<f8").tobytes()).hexdigest() for k, v in columns.items()}


def test_the_default_file_is_the_default_vehicle():
    loaded = description.load(EXAMPLES["default"])
    assert dataclasses.replace(loaded, source=Vehicle().source) == Vehicle()


@pytest.mark.parametrize("road", ["bump", "random"])
def test_the_default_file_gives_the_recorded_results_bit_for_bit(fmu_path, road):
    """Recorded from the parametric vehicle (7 stations a side at 0.78 m, the CG at their
    balance point) before it became a description file: every column's SHA-256."""
    _, params, speed, _ = CASES[road]
    rows = simulate(str(EXAMPLES["default"]), params, speed, 1.2 if road == "bump" else 0.8, 2e-3)
    got = _digests(rows)
    want = {k: v for k, v in RECORDED["runs"][road].items() if k in got}
    assert got == want, [float(r["z"]) for r in rows][::100]


def test_the_default_cg_is_where_its_stations_balance(fmu_path):
    """The default file's pivots are given from the CG; placed by the balance instead
    (cg_x = "balanced"), they land on the same x to rounding."""
    v = Vehicle()
    balanced = layout(dataclasses.replace(v, cg_x="balanced"))
    np.testing.assert_allclose(balanced.x, layout(v).x, rtol=0, atol=1e-12)


def test_the_ifv_stands_balances_and_runs(fmu_path):
    """The IFV (6 stations a side, end stations with more rebound damping): each station
    carries its equal share, the CG is where their static loads balance in pitch, the hull
    starts at rest and stays there until the road moves it, and the energy audit closes."""
    v = description.load(EXAMPLES["ifv"])
    rest = layout(v)
    assert v.stations_per_side == 6 and len(rest.x) == 12
    np.testing.assert_allclose(rest.shares, 20600.0 / 12, rtol=1e-15)
    assert rest.designs[0]["hsu.dampingRebound"] == 1.2e5 and rest.designs[1]["hsu.dampingRebound"] == 8e4
    # a flat road for the first 2 m: at rest, in bounce and pitch
    rows = simulate(v, {"road.profile": 2, "road.start": 6.0}, 8.0, 0.3, 1e-3)
    assert max(abs(r["z"]) for r in rows) < 1e-9 and max(abs(r["phi"]) for r in rows) < 1e-9
    rows = simulate(v, {"road.profile": 3, "road.isoClass": 4, "road.start": 2.0}, 8.0, 1.5, 1e-3)
    assert max(abs(r["energy"]) for r in rows) < 1e-5 * rows[-1]["exchanged"]
    assert set(rows[0]["seats"]) == set(v.seats)
    # a seat's acceleration is the hull's at its x: bounce plus x times the pitch acceleration
    r = rows[-1]
    assert r["seats"]["rear_left"] == pytest.approx(r["acc_z"] + v.seats["rear_left"].x * r["acc_phi"], rel=1e-15)


def test_a_given_cg_shares_the_hull_so_that_it_starts_at_rest(fmu_path):
    """With the CG given 0.3 m behind the default tank's, equal shares would tip the hull
    backwards; the shares that balance it are found (the rear stations carry more), and the
    hull stays at rest on a flat stretch."""
    v = dataclasses.replace(Vehicle(), cg_x=-0.3)
    rest = layout(v)
    assert rest.shares[6] > rest.shares[0] and rest.shares.sum() == pytest.approx(v.hull_mass, rel=1e-12)
    rows = simulate(v, {"road.profile": 2, "road.start": 8.0}, 8.0, 0.3, 1e-3)
    assert max(abs(r["phi"]) for r in rows) < 1e-7, max(abs(r["phi"]) for r in rows)


def test_seat_metrics_equal_the_fmus_own_ride_outputs(fmu_path):
    """trackedstation.ride (scipy's lsim of the analog filters) against the station FMU's
    ride.awRms, ride.vdv and ride.absorbedPower (its own exact modal integration), on one
    station's hull acceleration over class E: two implementations of docs/model.md §7."""
    from trackedstation import simulate as station

    r = station({"road.profile": 3, "road.isoClass": 5, "road.speed": 10.0}, road={}, t_end=6.0, h=1e-3, outputs=["hull.a", "ride.awRms", "ride.vdv", "ride.absorbedPower"])
    m = ride.metrics(r["hull.a"], 1e-3)
    assert m["aw_rms"] == pytest.approx(r["ride.awRms"][-1], rel=2e-3)
    assert m["vdv"] == pytest.approx(r["ride.vdv"][-1], rel=2e-3)
    assert m["absorbed_power"] == pytest.approx(r["ride.absorbedPower"][-1], rel=2e-3)


# ---- bad descriptions --------------------------------------------------------------------

DEFAULT = tomllib.loads(EXAMPLES["default"].read_text())


def _edit(change):
    d = copy.deepcopy(DEFAULT)
    change(d)
    return d


BAD = [
    ("unknown top key", lambda d: d.update(hul=d["hull"]), ["hul", "did you mean 'hull'"]),
    ("unknown hull key", lambda d: d["hull"].update(pitch_inertial=1.0), ["hull.pitch_inertial", "did you mean 'pitch_inertia'"]),
    ("missing field", lambda d: d["hull"].pop("mass"), ["hull.mass", "missing", "kg"]),
    ("missing table", lambda d: d.pop("tracks"), ["[tracks]", "missing"]),
    ("wrong type", lambda d: d["hull"].update(mass="heavy"), ["hull.mass", "'heavy'", "number > 0 (kg)"]),
    ("negative", lambda d: d["tracks"].update(spacing=-2.9), ["tracks.spacing", "-2.9", "> 0"]),
    ("a list of text", lambda d: d["stations"].update(x=["front", "rear"]), ["stations.x", "list of numbers"]),
    ("out of the FMU's range", lambda d: d["stations"]["parameters"].update({"hsu.polytropicIndex": 2.5}), ['"hsu.polytropicIndex"', "2.5", "range [1, 2]"]),
    ("unknown parameter", lambda d: d["stations"]["parameters"].update({"hsu.chargePresure": 1e7}), ['"hsu.chargePresure"', "did you mean 'hsu.chargePressure'"]),
    ("a parameter the vehicle sets", lambda d: d["stations"]["parameters"].update({"hull.mass": 3000.0}), ['"hull.mass"', "set by the vehicle"]),
    ("a road parameter", lambda d: d["stations"]["parameters"].update({"road.speed": 3.0}), ['"road.speed"', "--road"]),
    ("an enumeration's value", lambda d: d["stations"]["parameters"].update({"model": 7}), ['"model"', "one of"]),
    ("no such station", lambda d: d["stations"].update(left9={"hsu.dampingBump": 1e5}), ["stations.left9", "each track has 7"]),
    ("a station's name", lambda d: d["stations"].update(lfet1={}), ["stations.lfet1", "unknown key", "did you mean 'left1'"]),
    ("stations out of order", lambda d: d["stations"].update(x=[0.0, 1.0, 2.0]), ["stations.x", "front first"]),
    ("stations on top of each other", lambda d: d["stations"].update(x=[1.0, 0.5, 0.0, -1.0]), ["stations.x", "overlap", "at least 0.7 m"]),
    ("the CG outside the wheelbase", lambda d: d["hull"].update(cg_x=3.5), ["hull.cg_x", "outside the wheelbase"]),
    ("no seat", lambda d: d.update(seats={}), ["[seats]", "empty"]),
    ("a seat without y", lambda d: d["seats"]["driver"].pop("y"), ["seats.driver.y", "missing"]),
    ("a non-finite value", lambda d: d["hull"].update(cg_height=float("nan")), ["hull.cg_height", "finite"]),
    ("a Boolean for a number", lambda d: d["hull"].update(mass=True), ["hull.mass", "True"]),
]


@pytest.mark.parametrize("change, expected", [(c, e) for _, c, e in BAD], ids=[n for n, _, _ in BAD])
def test_a_bad_description_is_refused_naming_file_key_and_rule(fmu_path, tmp_path, change, expected):
    path = tmp_path / "my_vehicle.toml"
    _write(path, _edit(change))
    with pytest.raises(DescriptionError) as e:
        description.load(path)
    message = str(e.value)
    assert message.startswith(f"{path}: "), message
    for part in expected:
        assert part in message, (part, message)


def _write(path: pathlib.Path, data: dict):
    """A dict as TOML (the subset the descriptions use: tables, numbers, text, lists)."""

    def value(v):
        if isinstance(v, bool):
            return "true" if v else "false"
        if isinstance(v, str):
            return json.dumps(v)
        if isinstance(v, float):
            return {float("inf"): "inf", float("-inf"): "-inf"}.get(v, "nan" if v != v else repr(v))
        if isinstance(v, list):
            return "[" + ", ".join(value(x) for x in v) + "]"
        return repr(v)

    lines = []

    def table(prefix, t):
        scalars = {k: v for k, v in t.items() if not isinstance(v, dict)}
        if prefix:
            lines.append(f"[{prefix}]")
        for k, v in scalars.items():
            lines.append(f"{json.dumps(k)} = {value(v)}")
        for k, v in t.items():
            if isinstance(v, dict):
                table(f"{prefix}.{json.dumps(k)}" if prefix else json.dumps(k), v)

    table("", data)
    path.write_text("\n".join(lines) + "\n")


def test_the_writer_of_these_tests_round_trips_the_default(tmp_path):
    _write(tmp_path / "v.toml", DEFAULT)
    assert tomllib.loads((tmp_path / "v.toml").read_text()) == DEFAULT


def test_a_vehicle_that_cannot_stand_is_refused_naming_its_station(fmu_path, tmp_path):
    """The front stations on a charge too low for their load: at rest they sit on the bump
    stop (the FMU says so at initialisation); the description is refused naming the station
    and the FMU's reason."""
    d = _edit(lambda d: d["stations"].update(left1={"hsu.chargePressure": 2e6}))
    path = tmp_path / "soft.toml"
    _write(path, d)
    with pytest.raises(DescriptionError, match=r"cannot stand: station left1 \(stations.left1\).*bump stop"):
        description.load(path)


def test_files_that_are_not_descriptions_are_refused(tmp_path):
    with pytest.raises(DescriptionError, match="no such vehicle description file"):
        description.load(tmp_path / "none.toml")
    (tmp_path / "bad.toml").write_text("[hull\nmass = 1\n")
    with pytest.raises(DescriptionError, match=r"bad.toml: not valid TOML: .*line 1"):
        description.load(tmp_path / "bad.toml")
    (tmp_path / "bin.toml").write_bytes(b"\xff\xfe")
    with pytest.raises(DescriptionError, match="not UTF-8"):
        description.load(tmp_path / "bin.toml")


def test_a_vehicle_made_in_python_is_checked_as_a_file_is(fmu_path):
    with pytest.raises(DescriptionError, match="hull.mass = -1"):
        Vehicle(hull_mass=-1)
    with pytest.raises(DescriptionError, match='stations.parameters."hsu.chargePressure" = 1e\\+20 Pa: outside'):
        Vehicle(parameters={"hsu.chargePressure": 1e20})
    with pytest.raises(DescriptionError, match="seats.driver"):
        Vehicle(seats={"driver": (1.0, 2.0, 3.0)})
    with pytest.raises(ValueError, match="seat = 'gunner'"):
        Vehicle().seat("gunner")
    assert Vehicle(seats={"a": Seat(1.0), "b": Seat(-1.0)}).driver_x == 1.0


def test_the_command_refuses_a_bad_description_in_one_message(fmu_path, tmp_path):
    """No traceback: argparse's usage and the description's problems, exit status 2; a
    vehicle that cannot stand likewise."""
    path = tmp_path / "v.toml"
    _write(path, _edit(lambda d: (d["hull"].update(mass=-5.0), d.update(sets={}))))
    for command in ("vehicle", "cosim", "ssp", "mobility", "sweep"):
        r = subprocess.run([sys.executable, "-m", "trackedstation", command, "--vehicle", str(path)], capture_output=True, text=True, timeout=120)
        assert r.returncode == 2 and "Traceback" not in r.stderr, (command, r.stderr)
        assert f"{path}: 2 problems" in r.stderr and "hull.mass = -5" in r.stderr and "did you mean 'seats'" in r.stderr, r.stderr


def test_the_examples_run_in_the_ssp_command(built, tmp_path):
    """`trackedstation ssp --vehicle ifv`: 12 stations and the hull, the stations' own
    designs and shares among their parameters."""
    import zipfile

    r = subprocess.run([sys.executable, "-m", "trackedstation", "ssp", "--vehicle", "ifv", "--out", str(tmp_path / "ifv.ssp")], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    text = zipfile.ZipFile(tmp_path / "ifv.ssp").read("SystemStructure.ssd").decode()
    assert text.count('source="resources/TrackedStation-integers.fmu"') == 12
    assert text.count('name="hsu.dampingRebound"') == 12 and text.count('value="120000.0"') == 4
    assert 'name="stationCount"' in text and '<ssv:Integer value="12"' in text


# ---- the loader under random descriptions ------------------------------------------------

from hypothesis import HealthCheck, event, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

VALUES = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.integers(min_value=-(2**63), max_value=2**63 - 1),
    st.booleans(),
    st.text(max_size=8),
    st.lists(st.floats(min_value=-10, max_value=10), max_size=8),
    st.dictionaries(st.text(max_size=6), st.floats(), max_size=2),
)
KEYS = st.one_of(st.sampled_from(["hull", "mass", "x", "y", "z", "left1", "right7", "parameters", "hsu.chargePressure", "wheel.radius", "cg_x", "seats"]), st.text(max_size=10))


def _paths(d, prefix=()):
    out = [prefix] if prefix else []
    if isinstance(d, dict):
        for k, v in d.items():
            out += _paths(v, (*prefix, k))
    return out


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(data=st.data(), base=st.sampled_from(["default", "ifv"]))
def test_the_loader_refuses_or_accepts_any_mutation_without_another_error(fmu_path, data, base):
    """Random edits of the example descriptions (a field removed, replaced by a value of any
    type, or a key added anywhere): the loader either returns a vehicle that stands, or
    refuses with a DescriptionError that names the file; never another exception."""
    d = tomllib.loads(EXAMPLES[base].read_text())
    for _ in range(data.draw(st.integers(1, 3), label="edits")):
        paths = _paths(d)
        path = data.draw(st.sampled_from(paths), label="path") if paths else ()
        parent = d
        for k in path[:-1]:
            parent = parent[k]
        action = data.draw(st.sampled_from(["delete", "replace", "add"]), label="action")
        if action == "delete" and path:
            del parent[path[-1]]
        elif action == "replace" and path:
            parent[path[-1]] = data.draw(VALUES, label="value")
        else:
            target = parent[path[-1]] if path and isinstance(parent.get(path[-1]), dict) else d
            target[data.draw(KEYS, label="key")] = data.draw(VALUES, label="value")
    try:
        v = description.from_dict(d, "mutated.toml")
        rest = layout(v)
    except DescriptionError as e:
        assert str(e).startswith("mutated.toml: "), str(e)
        event("refused")
        return
    event("accepted")
    assert np.isfinite(rest.x).all() and (rest.shares > 0).all()
    assert rest.shares.sum() == pytest.approx(v.hull_mass, rel=1e-9)


@pytest.mark.parametrize("example", ["default", "ifv"])
def test_both_examples_run_in_every_command(built, tmp_path, example):
    """Each example vehicle through the commands that take --vehicle, briefly: the fmpy
    master (a CSV and its seats' ride table), libcosim from its SSP, the SSP alone, a
    design sweep of its station, and a mobility limit of the whole vehicle."""
    run = lambda *a: subprocess.run([sys.executable, "-m", "trackedstation", *a, "--vehicle", example], capture_output=True, text=True, timeout=900)  # noqa: E731
    v = description.resolve(example)
    r = run("vehicle", "--road", "bump", "--h", "0.005", "--out", str(tmp_path / "v"))
    assert r.returncode == 0, r.stderr[-2000:]
    seats = (tmp_path / "v" / "ride_bump.csv").read_text().splitlines()
    assert [line.split(",")[0] for line in seats[1:]] == list(v.seats)
    r = run("cosim", "--road", "random", "--out", str(tmp_path / "c"))
    assert r.returncode == 0, r.stderr[-2000:]
    rows = np.loadtxt(tmp_path / "c" / "cosim_random.csv", delimiter=",", skiprows=1)
    assert np.isfinite(rows).all() and np.abs(rows[:, 3]).max() > 1e-3, "the hull rolls on two tracks"
    r = run("ssp", "--out", str(tmp_path / "v.ssp"))
    assert r.returncode == 0 and (tmp_path / "v.ssp").is_file(), r.stderr[-2000:]
    r = run("sweep", "--grid", "small", "--distance", "20", "--workers", "1", "--out", str(tmp_path / "s"))
    assert r.returncode == 0, r.stderr[-2000:]
    results = (tmp_path / "s" / "results.csv").read_text().splitlines()
    assert len(results) == 5 and all(",ok," in line for line in results[1:]), results
    from trackedstation import mobility

    task = mobility.tasks_for(["vehicle"], rms=[], heights=[10.0], vehicle=v if example != "default" else None)[0]
    limit = mobility.limit_task(task)
    assert limit["status"] in ("found", "above range") and limit["evaluations"], limit
