"""Measured terrain (docs/model.md §12, "Measured terrain"; docs/vehicle.md): a profile per
track from a CSV file, read by the station from its FMU's resources. Reference: the bump's
closed form, sampled every 2 cm into a file; the bad files are refused by the package and by
the FMU itself, with the file, the line and the rule."""

import zipfile

import numpy as np
import pytest
from fmpy import simulate_fmu

from trackedstation import Station, FMUError, engines
from trackedstation import ssp as sspgen
from trackedstation.terrain import Terrain, TerrainError, read
from trackedstation.vehicle import CASES, Vehicle, simulate


def _bump_file(path, height=0.1, spacing=0.02, lead=0.0, level=12.0, distance0=100.0):
    """The 1 m (1 − cos) bump of `height`, sampled every `spacing`, `lead` m into the file,
    on a level `level` m above sea level at `distance0` m of some survey."""
    s = np.arange(0.0, 3.0 + 1e-9, spacing)
    z = np.where((s >= lead) & (s <= lead + 1.0), 0.5 * height * (1 - np.cos(2 * np.pi * (s - lead))), 0.0) + level
    path.write_text("distance_m,elevation_m\n" + "".join(f"{float(a)!r},{float(b)!r}\n" for a, b in zip(s + distance0, z, strict=True)))
    return path


@pytest.mark.parametrize("kind", ["fmi2", "fmi3"])
def test_a_measured_bump_rides_as_the_bump(fmu_path, tmp_path, kind):
    """One station over the sampled bump against the same station over the bump's closed
    form, both standards. The shape-preserving cubic through samples 2 cm apart follows the
    cosine within 28 µm (its slopes are limited near the crest), and the bounce within 1e-5
    of its peak."""
    from trackedstation import fmu

    terrain = Terrain(_bump_file(tmp_path / "bump.csv"), start=2.0)
    measured = str(terrain.fmu(fmu(kind), tmp_path))
    names = ["hull.z", "road.z"]
    a = simulate_fmu(measured, stop_time=2.0, output_interval=1e-3, start_values={"road.profile": 5, "road.start": 2.0}, output=names)
    b = simulate_fmu(fmu(kind), stop_time=2.0, output_interval=1e-3, start_values={"road.profile": 2, "road.start": 2.0}, output=names)
    peak = np.abs(b["hull.z"]).max()
    assert peak > 0.02
    assert np.abs(a["hull.z"] - b["hull.z"]).max() < 1e-5 * peak
    assert np.abs(a["road.z"] - b["road.z"]).max() < 5e-5


BAD = [
    ("0,0\n0.1,0\n0.1,0.01\n", "line 3: distance 0.1 m does not increase"),
    ("0,0\n0.1,0\n0.05,0\n", "line 3: distance 0.05 m does not increase"),
    ("0,0\n0.1,nan\n", "line 2: distance 0.1 m, elevation nan m: every value must be a finite number"),
    ("x,y\n0,0\n0.1,inf\n", "line 3"),
    ("0,0\n0.3,0\n", "line 2: samples 0.3 m apart (from 0 m to 0.3 m): too coarse for the wheel; at most half its radius, 0.175 m"),
    ("0,0\nten,1\n", "line 2: 'ten,1' is not two numbers"),
    ("0,0\n0.1\n", "line 2: '0.1' has 1 column"),
    ("distance,elevation\n0,0\n", "1 sample: a profile needs at least two lines"),
]


@pytest.mark.parametrize("text, expected", BAD, ids=[e.split(":")[0] if "line" in e else e[:12] for _, e in BAD])
def test_a_bad_profile_is_refused_with_the_file_the_line_and_the_rule(tmp_path, text, expected):
    path = tmp_path / "track.csv"
    path.write_text(text)
    with pytest.raises(TerrainError) as e:
        read(path)
    assert str(e.value).startswith(f"{path}") and expected.replace("'", "") in str(e.value).replace("'", "").replace('"', ""), str(e.value)


def test_the_fmu_refuses_a_bad_profile_itself(fmu_path, tmp_path):
    """The FMU does not rely on the package: a profile packed into its resources that breaks
    a rule is refused at initialisation, naming the file, the line and the limit; without any
    profile, road.profile = measured is refused naming what is missing."""
    good = Terrain(_bump_file(tmp_path / "bump.csv"), start=2.0)
    packed = good.fmu(fmu_path, tmp_path)
    coarse = tmp_path / "coarse.fmu"
    with zipfile.ZipFile(packed) as src, zipfile.ZipFile(coarse, "w") as dst:
        for item in src.namelist():
            data = b"d,e\n0,0\n0.1,0.01\n0.4,0.02\n" if item == "resources/terrain/track1.csv" else src.read(item)
            dst.writestr(item, data)
    with pytest.raises(FMUError, match=r"track1.csv, line 4: samples 0.3 m apart .* too coarse for the wheel; at most half its radius, 0.175 m"):
        Station(str(coarse), params={"road.profile": 5})
    with pytest.raises(FMUError, match=r"road.profile = 5 \(measured\): the profile .*track2.csv cannot be read"):
        Station(str(_without(packed, tmp_path, "resources/terrain/track2.csv")), params={"road.profile": 5, "road.track": 2})


def _without(fmu, tmp_path, name):
    out = tmp_path / "without.fmu"
    with zipfile.ZipFile(fmu) as src, zipfile.ZipFile(out, "w") as dst:
        for item in src.namelist():
            if item != name:
                dst.writestr(item, src.read(item))
    return out


def test_a_measured_state_is_saved_with_its_profile(fmu_path, tmp_path):
    """An FMU state serialized on a measured road and read into a fresh instance carries on
    bit for bit (the profile travels in the state)."""
    terrain = Terrain(_bump_file(tmp_path / "bump.csv"), start=2.0)
    packed = str(terrain.fmu(fmu_path, tmp_path))
    with Station(packed, params={"road.profile": 5, "road.start": 2.0, "road.speed": 5.0}) as a:
        a.run(["hull.z"], 0.5, 1e-3)
        state = a.fmu.serializeFMUstate(a.fmu.getFMUstate())
        ahead = a.run(["hull.z", "arm.angle"], 1.2, 1e-3)
    with Station(packed, params={"road.profile": 5, "road.start": 2.0, "road.speed": 5.0}) as b:
        b.fmu.setFMUstate(b.fmu.deSerializeFMUstate(state))
        b.t = 0.5
        again = b.run(["hull.z", "arm.angle"], 1.2, 1e-3)
    assert np.array_equal(ahead, again)


def test_the_vehicle_on_a_measured_bump_is_the_vehicle_on_the_bump(fmu_path, tmp_path):
    """The fmpy master on the sampled bump under both tracks against the bump case: one road,
    no roll, the bounce within 1e-5 of its peak. Two different profiles roll the hull, and the
    energy audit closes to the coupling's second-order residual (at tolerance 1e-9, where the
    stations' own error is negligible: measured 2.4e-6 of the exchange at 1 ms, 3.4e-7 at
    0.5 ms)."""
    terrain = Terrain(_bump_file(tmp_path / "bump.csv"), start=4.0)
    a = simulate(Vehicle(), terrain, 8.0, 1.6, 1e-3)
    b = simulate(Vehicle(), CASES["bump"][1], 8.0, 1.6, 1e-3)
    za, zb = np.array([r["z"] for r in a]), np.array([r["z"] for r in b])
    assert np.abs(za - zb).max() < 1e-5 * np.abs(zb).max()
    assert all(r["theta"] == 0.0 for r in a)
    two = Terrain(tmp_path / "bump.csv", _bump_file(tmp_path / "low.csv", height=0.05), start=4.0)
    rows = simulate(Vehicle(), two, 8.0, 1.6, 1e-3, tolerance=1e-9)
    assert max(r["theta"] for r in rows) > 1e-3, "the higher bump on the left lifts the left side"
    assert max(abs(r["energy"]) for r in rows) < 5e-6 * rows[-1]["exchanged"]


def test_the_ssp_carries_the_terrain_to_libcosim(built, tmp_path):
    """The SSP's stations are the FMU with the profile among its resources: libcosim runs it
    as shipped and gives the bump's SSP's bounce (measured 2e-5 of the peak). On two
    profiles the hull rolls as the fmpy master's does at the same step."""
    terrain = Terrain(_bump_file(tmp_path / "bump.csv"), start=4.0)
    path = sspgen.build(tmp_path / "t.ssp", road=terrain, speed=8.0)
    with zipfile.ZipFile(path) as z:
        with zipfile.ZipFile(z.open("resources/TrackedStation-integers.fmu")) as inner:
            assert "resources/terrain/track1.csv" in inner.namelist()
    t_end = sspgen.case(Vehicle(), terrain, 8.0)[3]
    run = engines.libcosim(path, 5e-3, round(t_end / 5e-3) * 5e-3)
    bump = engines.libcosim(sspgen.build(tmp_path / "b.ssp"), 5e-3, 4.0)
    n = min(len(run.t), len(bump.t))
    assert not run.failed and np.abs(run.z[:n] - bump.z[:n]).max() < 1e-4 * np.abs(bump.z).max()
    # two profiles: each track's stations read their own, and the hull rolls as the master's
    two = Terrain(tmp_path / "bump.csv", _bump_file(tmp_path / "low.csv", height=0.05), start=4.0)
    t_end = round(sspgen.case(Vehicle(), two, 8.0)[3] / 5e-3) * 5e-3
    run = engines.libcosim(sspgen.build(tmp_path / "two.ssp", road=two, speed=8.0), 5e-3, t_end)
    rows = simulate(Vehicle(), two, 8.0, t_end, 5e-3)
    roll = np.array([r["theta"] for r in rows])
    assert np.abs(roll).max() > 1e-3 and np.abs(run.roll - roll).max() < 1e-3 * np.abs(roll).max()


@pytest.mark.skipif(engines.omsimulator_command() is None, reason="OMSimulator is not installed here: bash scripts/build_omsimulator.sh builds it")
def test_the_ssp_carries_the_terrain_to_omsimulator(built, tmp_path):
    """OMSimulator gives the stations their resources folder too: on the sampled bump it
    gives the fmpy master's bump results at the same step (within 1e-3 of the peak)."""
    terrain = Terrain(_bump_file(tmp_path / "bump.csv"), start=4.0)
    path = sspgen.build(tmp_path / "t.ssp", road=terrain, speed=8.0)
    run = engines.omsimulator(path, 2.0, workdir=tmp_path)
    assert not run.failed, run.failed
    ref = engines.master(Vehicle(), "bump", 5e-3, t_end=2.0)
    assert np.abs(run.z - ref.z).max() < 1e-3 * np.abs(ref.z).max()


def test_the_resources_folder_outlives_a_reset(fmu_path, tmp_path):
    """The FMU keeps the resources folder the importer gave at instantiation: after
    fmi2Reset the station finds its profile again."""
    terrain = Terrain(_bump_file(tmp_path / "bump.csv"), start=2.0)
    with Station(str(terrain.fmu(fmu_path, tmp_path)), params={"road.profile": 5, "road.start": 2.0}) as s:
        first = s.run(["hull.z"], 1.5, 1e-3)
        s.fmu.reset()
        s.fmu.setupExperiment(startTime=0.0)
        s.set({"road.profile": 5, "road.start": 2.0})
        s.fmu.enterInitializationMode()
        s.fmu.exitInitializationMode()
        s.t = 0.0
        again = s.run(["hull.z"], 1.5, 1e-3)
    assert np.array_equal(first, again) and np.abs(first[:, 1]).max() > 0.02
