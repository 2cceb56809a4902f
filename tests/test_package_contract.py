"""The package and the command hold the FMU's contract (docs/reliability.md, the package's
guarantees): runs end at t_end; values are never rounded, truncated or wrapped; every
variable type can be set and read; every refusal is one message naming the argument, its
value and the rule, raised before anything runs; a closed Station is refused, not a crash;
the command prints one line, never a traceback. Property-based tests (hypothesis) over
`simulate`'s arguments and the command's options.

Also the FMUs' descriptions and documentation: each output's declared dependencies are the
same in FMI 2.0 and 3.0, the hull's outputs declared independent of a load do not change with
it, and the documentation pages show the description's start values."""

import html
import math
import pathlib
import re
import shutil
import subprocess
import sys
import zipfile

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import trackedstation as ts
from trackedstation import cli, ssp
from trackedstation.station import FMUError, Station
from trackedstation.station import _callbacks as station_callbacks

ROOT = pathlib.Path(__file__).resolve().parent.parent
PY = sys.executable


# ---- the API -------------------------------------------------------------------------------


@pytest.mark.parametrize("h", [0.3, 0.6, 3.0, 0.25])
def test_a_run_ends_at_t_end_whatever_the_step(fmu_path, h):
    r = ts.simulate(t_end=1.0, h=h, outputs=("hull.z",))
    assert r.time[-1] == 1.0 and r.time[0] == 0.0
    steps = np.diff(r.time)
    assert (steps > 0).all() and (steps <= h * (1 + 1e-12)).all()
    # every step is h but the last, the rest
    assert np.allclose(steps[:-1], h, rtol=0, atol=1e-12)


def test_a_multiple_of_the_step_lands_on_the_grid_as_before(fmu_path):
    r = ts.simulate(t_end=0.1, h=1e-3, outputs=("hull.z",))
    assert len(r.time) == 101 and r.time[-1] == 100 * 1e-3


@pytest.mark.parametrize(
    "params, message",
    [
        ({"road.isoClass": 3.7}, r"road.isoClass = 3.7: must be an integer"),
        ({"road.seed": 2**32 + 5}, r"road.seed = 4294967301: must lie in \[-2147483648, 2147483647\]"),
        ({"road.profile": float("nan")}, r"road.profile = nan: must be an integer"),
        ({"hsu.chargePressure": float("inf")}, r"hsu.chargePressure = inf: must be a finite number"),
        ({"wheel.envelope": 2}, r"wheel.envelope = 2: must be a Boolean"),
    ],
)
def test_values_are_never_rounded_truncated_or_wrapped(fmu_path, params, message):
    with pytest.raises((ValueError, TypeError), match=message):
        ts.simulate(params, t_end=0.01)


def test_integral_values_and_booleans_are_set(fmu_path):
    s = Station(fmu_path, params={"road.isoClass": 5.0, "road.seed": 7, "wheel.envelope": True})
    try:
        assert s.get(["road.isoClass", "road.seed", "wheel.envelope"]) == [5, 7, True]
    finally:
        s.close()
    # the envelope changes the contact over the bump: the two runs differ
    a = ts.simulate({"wheel.envelope": True}, t_end=1.5, outputs=("track.force",))
    b = ts.simulate({"wheel.envelope": False}, t_end=1.5, outputs=("track.force",))
    assert not np.array_equal(a["track.force"], b["track.force"])


def test_the_fmus_refusals_are_fmu_errors_with_its_message(fmu_path):
    s = Station(fmu_path)
    try:
        assert s.get(["track.inContact", "road.profile"]) == [True, 2]
        with pytest.raises(FMUError, match="hull.mass is a fixed parameter"):
            s.set({"hull.mass": 10.0})
        with pytest.raises(KeyError, match="no variable 'hull.weight'"):
            s.get(["hull.weight"])
    finally:
        s.close()


def test_a_closed_station_is_refused_not_a_crash(fmu_path):
    # in a child process: before, the interpreter died of SIGSEGV
    code = f"""
import trackedstation as ts
s = ts.Station({fmu_path!r})
s.close()
s.close()
for call in (lambda: s.step(0.01), lambda: s.get(["hull.z"]), lambda: s.set({{"road.zIn": 0.0}}), lambda: s.run(["hull.z"], 1.0, 0.1)):
    try:
        call()
    except ValueError as e:
        assert "is closed" in str(e), e
    else:
        raise SystemExit("not refused")
with ts.Station({fmu_path!r}) as t:
    t.step(0.01)
print("ok")
"""
    r = subprocess.run([PY, "-c", code], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0 and r.stdout.strip() == "ok", (r.returncode, r.stdout, r.stderr)


def test_an_ssp_every_fmu_would_refuse_is_not_written(built, tmp_path):
    out = tmp_path / "v.ssp"
    with pytest.raises(ValueError, match="order = 3: must be one of 1, 2"):
        ssp.build(out, order=3)
    with pytest.raises(ValueError, match="unknown road 'gravel'"):
        ssp.build(out, road="gravel")
    assert not out.exists()


def test_work_beyond_the_budget_is_refused_before_it_starts(fmu_path):
    with pytest.raises(ValueError, match=r"1e\+12 communication points: at most 10,000,000"):
        ts.simulate(t_end=1e3, h=1e-9)
    s = Station(fmu_path)
    try:
        with pytest.raises(ValueError, match="at most 10,000,000"):
            s.run(["hull.z"], 1e3, 1e-9)
        assert s.t == 0.0
    finally:
        s.close()


def test_an_fmu_path_that_is_not_the_station_is_named(fmu_path, tmp_path):
    text = tmp_path / "notes.txt"
    text.write_text("not an FMU")
    with pytest.raises(ValueError, match="notes.txt'.*not an FMU"):
        ts.simulate(fmu_path=str(text))
    with pytest.raises(ValueError, match="an FMI 3.0 FMU"):
        ts.simulate(fmu_path=ts.fmu("fmi3"))
    with pytest.raises(FileNotFoundError, match="no such file"):
        ts.simulate(fmu_path=str(tmp_path / "missing.fmu"))


ACCEPTED = (ValueError, TypeError, KeyError, FMUError)
numbers = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from([0.0, -0.0, 1e-300, 1e300, 0.05, 0.1, 0.25, 0.3, 1.0, -1.0]),
    st.integers(min_value=-(2**70), max_value=2**70),
    st.sampled_from([None, "1", True, [1.0]]),
)
small_run = st.tuples(st.floats(min_value=0.01, max_value=0.5), st.floats(min_value=1e-3, max_value=0.6))


def _named(error: BaseException, *names: str) -> bool:
    text = str(error.args[0] if isinstance(error, KeyError) else error)
    return any(n in text for n in names)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(
    t_end=st.one_of(numbers, small_run.map(lambda r: r[0])),
    h=st.one_of(numbers, small_run.map(lambda r: r[1])),
    value=numbers,
    name=st.sampled_from(["hsu.chargePressure", "road.isoClass", "road.seed", "wheel.envelope", "road.profile", "hull.mass", "no.suchVariable"]),
)
def test_simulate_checks_every_argument(fmu_path, t_end, h, value, name):
    """Any combination of arguments: a Result that ends at t_end, or one of the package's
    refusals that names the argument at fault; never another exception or a crash."""
    # keep accepted runs short: a long run is a valid run, not what this property is about
    # (None: the default experiment's 10 s and 1 ms)
    t, dt = 10.0 if t_end is None else t_end, 1e-3 if h is None else h
    if isinstance(t, (int, float)) and not isinstance(t, bool) and isinstance(dt, (int, float)) and not isinstance(dt, bool):
        if math.isfinite(t) and math.isfinite(dt) and dt > 0 and 0 < t and t / dt > 2000:
            return
    try:
        r = ts.simulate({name: value}, t_end=t_end, h=h, outputs=("hull.z",))
    except ACCEPTED as e:
        assert _named(e, "t_end", "h =", name, "FMU", "fmi2"), repr(e)
    else:
        assert r.time[-1] == float(t) and np.isfinite(r["hull.z"]).all()


def _cli(argv, capsys):
    try:
        rc = cli.main(argv)
    except SystemExit as e:  # argparse's own refusal: usage and one line
        rc = e.code
    captured = capsys.readouterr()
    return rc, captured.err


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(
    t_end=st.one_of(st.sampled_from(["inf", "nan", "-1", "0", "1e400", "x", "0.05", "0.2"]), st.floats(min_value=0.01, max_value=0.3).map(repr)),
    h=st.one_of(st.sampled_from(["inf", "0", "-0.001", "1e-12", "10", "x", "0.01"]), st.floats(min_value=1e-3, max_value=1.0).map(repr)),
    setting=st.sampled_from(["", "hsu.chargePressure=9e6", "road.isoClass=3.7", "road.seed=4294967301", "hull.mass=-1", "nope=1", "hsu.chargePressure=inf", "road.profile", "wheel.envelope=1"]),
)
def test_the_command_prints_one_line_never_a_traceback(fmu_path, tmp_path, capsys, t_end, h, setting):
    argv = ["run", "--t-end", t_end, "--h", h, "--out", str(tmp_path), "--name", "p"]
    if setting:
        argv += ["--set", setting]
    rc, err = _cli(argv, capsys)
    assert "Traceback" not in err
    if rc == 0:
        assert (tmp_path / "p.csv").is_file()
    elif rc == 1:
        assert len(err.strip().splitlines()) == 1 and err.startswith("trackedstation run: "), err
    else:
        assert rc == 2 and err.strip().splitlines()[-1].startswith("trackedstation run: error: argument"), err


@pytest.mark.parametrize(
    "argv, says",
    [
        (["run", "--t-end", "inf"], "argument --t-end: inf: must be a finite number > 0"),
        (["vehicle", "--h", "inf"], "argument --h: inf: must be a finite number > 0"),
        (["cosim", "--h", "inf"], "argument --h: inf: must be a finite number > 0"),
        (["run", "--fmu", "README.md"], "--fmu = 'README.md': not an FMU"),
        (["run", "--fmu", "dist/TrackedStation-fmi3.fmu"], "an FMI 3.0 FMU"),
        (["run", "--out", "README.md/sub"], "'README.md' is a file, not a folder"),
        (["ssp", "--out", "README.md/v.ssp"], "'README.md' is a file, not a folder"),
        (["vehicle", "--h", "1e-12"], "at most 10,000,000"),
        (["cosim", "--h", "1e-10"], "whole number of nanoseconds"),
        (["sweep", "--distance", "inf"], "--distance inf: must be > 0 m and finite"),
        (["sweep", "--fmu", "README.md"], "--fmu = 'README.md': not an FMU"),
        (["mobility", "--quick", "--fmu", "README.md"], "--fmu = 'README.md': not an FMU"),
        (["mobility", "--quick", "--out", "README.md"], "'README.md' is a file, not a folder"),
    ],
)
def test_the_command_refuses_bad_numbers_and_paths_in_one_line(built, capsys, monkeypatch, argv, says):
    monkeypatch.chdir(ROOT)
    rc, err = _cli(argv, capsys)
    assert rc in (1, 2) and "Traceback" not in err
    assert says in err.strip().splitlines()[-1], err


def test_a_command_that_needs_an_extra_names_it(built, tmp_path):
    # libcosimpy hidden, as after `pip install .` without the extra
    code = f"""
import sys
sys.modules["libcosimpy"] = None
from trackedstation import cli
sys.exit(cli.main(["cosim", "--out", {str(tmp_path)!r}]))
"""
    r = subprocess.run([PY, "-c", code], capture_output=True, text=True, timeout=120)
    assert r.returncode == 1 and "Traceback" not in r.stderr, r.stderr
    assert r.stderr.strip() == "trackedstation cosim: trackedstation cosim needs the Python package libcosimpy, which is not installed: pip install 'trackedstation[cosim]'", r.stderr
    assert not list(tmp_path.iterdir()), "nothing written"


# ---- the descriptions and the documentation ------------------------------------------------


def _dependencies(path):
    md = read_model_description(str(path))
    return {o.variable.name: sorted(d.name for d in o.dependencies) if o.dependencies is not None else None for o in md.outputs}


@pytest.mark.parametrize("fmi2, fmi3", [("TrackedStation.fmu", "TrackedStation-fmi3.fmu"), ("TrackedHull.fmu", "TrackedHull-fmi3.fmu")])
def test_each_output_declares_the_same_dependencies_in_both_standards(built, fmi2, fmi3):
    a, b = _dependencies(ROOT / "dist" / fmi2), _dependencies(ROOT / "dist" / fmi3)
    # FMI 3.0 declares its event indicators as outputs too; the FMI 2.0 outputs are all there
    assert {n: b.get(n) for n in a} == a


def test_the_hulls_outputs_declared_independent_of_a_load_do_not_change_with_it(built):
    path = ROOT / "dist" / "TrackedHull.fmu"
    md = read_model_description(str(path))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    deps = _dependencies(path)
    loads = [v.name for v in md.modelVariables if v.causality == "input" and v.name.startswith(("station1.", "station5."))]
    d = extract(str(path))
    checked = 0
    try:
        for load in loads:
            for value in (100.0, -3.7e4, 1e300):
                # a new slave each time: fmpy's freeInstance unloads the library
                fmu = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier, instanceName="deps")
                # the package's callbacks, which live as long as the process (fmpy's native
                # logger proxy has one target per process)
                fmu.instantiate(callbacks=station_callbacks())
                fmu.setupExperiment(startTime=0.0)
                fmu.enterInitializationMode()
                fmu.exitInitializationMode()
                for k in range(3):
                    fmu.setReal([vr["station1.force0"]], [5000.0 + 100 * k])
                    fmu.doStep(k * 0.01, 0.01)
                outs = [n for n, dep in deps.items() if dep is not None and load not in dep]
                before = fmu.getReal([vr[n] for n in outs])
                fmu.setReal([vr[load]], [value])
                after = fmu.getReal([vr[n] for n in outs])
                for n, x0, x in zip(outs, before, after, strict=False):
                    assert np.float64(x).tobytes() == np.float64(x0).tobytes(), f"{n} after {load} = {value}: {x} against {x0}"
                    checked += 1
                fmu.terminate()
                fmu.freeInstance()
    finally:
        shutil.rmtree(d, ignore_errors=True)
    assert checked > 100


def _page_starts(path):
    """name → the start column's text, from every table of the page with a start column."""
    with zipfile.ZipFile(path) as z:
        page = z.read("documentation/_main.html").decode()
    rows, k = {}, None
    for row in re.findall(r"<tr>(.*?)</tr>", page):
        heads = re.findall(r"<th>([^<]*)</th>", row)
        if heads:
            k = heads.index("start") if "start" in heads else None
            continue
        cells = [html.unescape(re.sub(r"<[^>]+>", "", c)) for c in re.findall(r"<td>(.*?)</td>", row)]
        if k is not None and len(cells) > k:
            rows[cells[0]] = cells[k]
    return rows


@pytest.mark.parametrize("name", ["TrackedStation.fmu", "TrackedStation-fmi3.fmu", "TrackedHull.fmu", "TrackedHull-fmi3.fmu"])
def test_the_documentation_page_shows_the_descriptions_start_values(built, name):
    path = ROOT / "dist" / name
    md = read_model_description(str(path))
    starts = {v.name: v.start for v in md.modelVariables}
    display = {d.name: (d.factor, d.offset) for u in md.unitDefinitions for d in u.displayUnits}
    rows = _page_starts(path)
    assert len(rows) > 10
    shown = 0
    for var, text in rows.items():
        assert "NaN" not in text and "nan" not in text.lower().split(), f"{var}: {text}"
        start = starts.get(var)
        if start is None or not text:
            continue
        # the page writes the number in the variable's display unit, after it
        number, _, unit = text.partition(" ")
        try:
            factor, offset = display.get(unit.strip(), (1.0, 0.0))
            same = math.isclose(float(number), factor * float(start) + offset, rel_tol=5e-6, abs_tol=1e-12)  # six digits
        except ValueError:
            # an enumeration's or a Boolean's start, as a name or a word
            same = text.strip().lower() in (str(start).strip().lower(), "true" if str(start) in ("1", "true") else "false")
            if not same:
                continue
        assert same, f"{name}: {var} shows {text!r}, the description says {start!r}"
        shown += 1
    assert shown > 5
