"""TrackedHull, the Integer-typed station and the vehicle as an SSP in libcosim and fmpy
(docs/vehicle.md). References: the fmpy master of `trackedstation.vehicle` (the project's own
coupling, which solves the inertial coupling at each communication point), closed forms,
and the SSP 1.0 schemas that fmpy ships."""

import io
import pathlib
import re
import subprocess
import tempfile
import zipfile

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

from trackedstation import engines
from trackedstation import ssp as sspgen
from trackedstation import vehicle as V

ROOT = pathlib.Path(__file__).resolve().parent.parent

HULL = ROOT / "dist" / "TrackedHull.fmu"
HULL3 = ROOT / "dist" / "TrackedHull-fmi3.fmu"
INTEGERS = ROOT / "dist" / "TrackedStation-integers.fmu"


def test_the_hull_and_the_integer_station_validate_clean(built):
    for fmu in (HULL, INTEGERS):
        assert validate_fmu(str(fmu)) == [], fmu
    out = subprocess.run([str(ROOT / ".venv" / "bin" / "fmpy"), "validate", str(HULL)], capture_output=True, text=True)
    assert "No problems found" in out.stdout, out.stdout + out.stderr


def test_the_fmi3_hull_validates_and_declares_the_fmi2_hulls_variables(built):
    out = subprocess.run([str(ROOT / ".venv" / "bin" / "fmpy"), "validate", str(HULL3)], capture_output=True, text=True)
    assert "No problems found" in out.stdout, out.stdout + out.stderr
    two = {v.name: v for v in read_model_description(str(HULL)).modelVariables}
    three = {v.name: v for v in read_model_description(str(HULL3)).modelVariables}
    assert three.pop("time").causality == "independent"
    assert two.keys() == three.keys()
    for n, v in two.items():
        w = three[n]
        assert (w.valueReference, w.causality, w.start) == (v.valueReference, v.causality, v.start), n
        assert w.type == {"Real": "Float64", "Integer": "Int32"}[v.type], n
    assert read_model_description(str(HULL3)).instantiationToken == read_model_description(str(HULL)).guid


def test_the_fmi3_hull_gives_the_fmi2_hulls_bits(built):
    """The same binary through either ABI: a hull carried by two stations' constant loads
    (their slopes giving added mass), pitched by their difference, 1 s at 1 ms."""
    start = {"stationCount": 2, "station1.force0": 3.2e4, "station2.force0": 2.6e4, "station1.forceSlope": -250.0, "station2.forceSlope": -250.0}
    names = ["hull.z", "hull.v", "hull.pitch", "hull.a", "energy.mechanical", "energy.stationWork"]
    a = simulate_fmu(str(HULL), stop_time=1.0, step_size=1e-3, output_interval=1e-3, start_values=start, output=names)
    b = simulate_fmu(str(HULL3), stop_time=1.0, step_size=1e-3, output_interval=1e-3, start_values=start, output=names)
    for n in names:
        assert np.array_equal(a[n], b[n]), n
    assert np.abs(a["hull.z"]).max() > 1e-2 and np.abs(a["hull.pitch"]).max() > 1e-4


def test_the_integer_station_declares_the_same_variables_as_integers(built):
    std = {v.name: v for v in read_model_description(built).modelVariables}
    ints = {v.name: v for v in read_model_description(str(INTEGERS)).modelVariables}
    assert std.keys() == ints.keys()
    changed = {n for n in std if std[n].type != ints[n].type}
    assert changed == {"model", "coupling", "road.profile", "solver.method"}
    for n in std:
        assert std[n].valueReference == ints[n].valueReference and std[n].causality == ints[n].causality
    for n in changed:
        assert std[n].type == "Enumeration" and ints[n].type == "Integer"
        items = [int(i.value) for i in std[n].declaredType.items]
        assert (int(ints[n].min), int(ints[n].max)) == (min(items), max(items))
    assert read_model_description(built).guid != read_model_description(str(INTEGERS)).guid


def test_the_integer_station_gives_the_standard_stations_bits(built):
    start = {"coupling": 1, "road.profile": 2, "model": 1, "road.speed": 8.0}
    names = ["hull.z", "arm.angle", "track.force", "ride.awRms"]
    a = simulate_fmu(built, stop_time=2.0, output_interval=0.01, start_values=start, output=names)
    b = simulate_fmu(str(INTEGERS), stop_time=2.0, output_interval=0.01, start_values=start, output=names)
    for n in names:
        assert np.array_equal(a[n], b[n]), n
    assert np.abs(a["hull.z"]).max() > 1e-3


def test_the_default_hull_balances_the_default_stations_in_pitch(built):
    """hull.cgX's default is where 14 default stations' static loads (read from the station
    FMU) balance: Σ(x_i·F + z_P·F_x... ) = 0, i.e. the CG lies −(M + 0.6·F_x)/F behind the
    pivots' centroid (the hull's datum)."""
    fz, fx, mom = sspgen.static_loads(V.Vehicle(), {}, 8.0, fmu=built)
    md = {v.name: v for v in read_model_description(str(HULL)).modelVariables}
    cg = float(md["hull.cgX"].start)
    assert cg == pytest.approx((mom + 0.6 * fx) / fz, abs=1e-9)
    assert float(md["hull.mass"].start) == pytest.approx(14 * fz / 9.80665, rel=1e-9)


def test_the_ssp_validates_and_connects_every_station_both_ways(built, tmp_path):
    path = sspgen.build(tmp_path / "v.ssp")
    with zipfile.ZipFile(path) as z:
        names = set(z.namelist())
        text = z.read("SystemStructure.ssd").decode()
    assert names == {"SystemStructure.ssd", "resources/TrackedStation-integers.fmu", "resources/TrackedHull.fmu"}
    assert sspgen.validate(text) == []
    from fmpy.ssp.ssd import read_ssd

    ssd = read_ssd(str(path))
    comps = {c.name: c for c in ssd.system.elements}
    assert len(comps) == 15 and sspgen.HULL in comps
    variables = {
        "resources/TrackedStation-integers.fmu": {v.name: v.causality for v in read_model_description(str(INTEGERS)).modelVariables},
        "resources/TrackedHull.fmu": {v.name: v.causality for v in read_model_description(str(HULL)).modelVariables},
    }
    # every connector is a variable of its FMU, with its causality
    for c in comps.values():
        for con in c.connectors:
            assert variables[c.source].get(con.name) == con.kind, (c.name, con.name)
    pairs = {(c.startElement, c.startConnector, c.endElement, c.endConnector) for c in ssd.system.connections}
    assert len(pairs) == 14 * 9
    for k in range(1, 15):
        s = f"station{k:02d}"
        for n in sspgen.LOADS:
            assert (s, f"hull.{n}", sspgen.HULL, f"station{k}.{n}") in pairs
        for out, inp in sspgen.MOTION:
            assert (sspgen.HULL, f"station{k}.{out}", s, inp) in pairs
    # the parameters: hullDriven, the road delayed by each pivot's x, the hull's pivots
    params = {c.name: {p.name: p.value for ps in c.parameterBindings[0].parameterValues for p in ps.parameters} for c in comps.values()}
    assert all(int(params[f"station{k:02d}"]["coupling"]) == 2 for k in range(1, 15))
    for k in range(1, 15):
        assert float(params[f"station{k:02d}"]["road.offset"]) == pytest.approx(float(params[sspgen.HULL][f"station{k}.pivotX"]))


@pytest.fixture(scope="module")
def bump_reference(built):
    """The fmpy master's 1 s of the bump run, at 0.25 and 0.125 ms extrapolated."""
    return engines.reference(V.Vehicle(), "bump", 1.0)


def test_libcosim_runs_the_vehicle_as_the_fmpy_master_does(built, bump_reference, tmp_path):
    """1 s of the bump (the front stations meet it at 0.15 s) in libcosim from the SSP at 1 ms,
    against the reference. The bounce and pitch errors are the second-order coupling's, as in
    the fmpy master at the same step: both are asserted within 1.5× the master's own error
    (+ 1e-4 of the peak), and the master's within 3 % of the peak (measured 0.006 %). The
    driver's acceleration, read right after each step, is the hull's extrapolation to the new
    time: within 2 % of the peak (measured 0.4 %); held instead, it would lag a step (7 %)."""
    ssp_path = sspgen.build(tmp_path / "v.ssp")
    cosim = engines.libcosim(ssp_path, 1e-3, 1.0)
    master = engines.master(V.Vehicle(), "bump", 1e-3, 1.0)
    e_cosim, e_master = engines.errors(cosim, bump_reference), engines.errors(master, bump_reference)
    assert e_cosim["stable"] and len(cosim.t) == 1000
    assert np.abs(cosim.z).max() > 5e-3, "the bump has moved the hull"
    for s in ("z", "pitch"):
        assert e_master[s] < 0.03, (s, e_master)
        assert e_cosim[s] < 1.5 * e_master[s] + 1e-4, (s, e_cosim, e_master)
    assert e_cosim["acc"] < 0.02, e_cosim


def test_without_the_interface_a_light_hull_diverges_in_libcosim(built, tmp_path):
    """A hull lighter than the mass the stations' arms and wheels add (40 kg per station
    against 171 kg, hull.forceSlope at that static state): fed the plain loads, the hull's
    acceleration and the stations' loads form an algebraic loop with a gain of 14·171/560 > 1,
    which libcosim's initial value iteration and then its once-per-step exchange amplify, and
    the run fails within a few steps; with the affine interface the hull's equations include
    that mass, there is no loop, and the run stays bounded."""
    light = V.Vehicle(hull_mass=14 * 40.0, cg_x="balanced")
    plain = engines.libcosim(sspgen.build(tmp_path / "p.ssp", light, "bump", False), 1e-3, 0.5)
    affine = engines.libcosim(sspgen.build(tmp_path / "a.ssp", light, "bump", True), 1e-3, 0.5)
    assert plain.failed or not np.isfinite(plain.z).all() or np.abs(plain.z).max() > 1.0
    assert not affine.failed and np.isfinite(affine.z).all() and np.abs(affine.z).max() < 0.2


def _initialisation_loops(path):
    """The components of the SSP whose variables lie on a cycle of the initialisation graph an
    importer builds from the connections and each FMU's InitialUnknowns (an unknown without
    `dependencies` depends on every input, as the standard says): an algebraic loop it would
    have to solve at initialisation."""
    from fmpy.ssp.ssd import read_ssd

    ssd = read_ssd(str(path))
    with zipfile.ZipFile(path) as z, tempfile.TemporaryDirectory() as tmp:
        z.extractall(tmp)
        structure = {}
        for c in ssd.system.elements:
            if c.source not in structure:
                md = read_model_description(str(pathlib.Path(tmp) / c.source))
                inputs = [v.name for v in md.modelVariables if v.causality == "input"]
                structure[c.source] = {
                    u.variable.name: inputs if u.dependencies is None else [d.name for d in u.dependencies if d.causality == "input"]
                    for u in md.initialUnknowns
                    if u.variable.causality == "output"
                }
    edges = {}
    for c in ssd.system.elements:
        for out, deps in structure[c.source].items():
            for i in deps:
                edges.setdefault((c.name, i), []).append((c.name, out))
    for k in ssd.system.connections:
        edges.setdefault((k.startElement, k.startConnector), []).append((k.endElement, k.endConnector))
    # Tarjan's strongly connected components, iteratively
    index, low, on, stack, loops, counter = {}, {}, set(), [], [], [0]
    for root in list(edges):
        if root in index:
            continue
        work = [(root, iter(edges.get(root, [])))]
        index[root] = low[root] = counter[0]
        counter[0] += 1
        stack.append(root)
        on.add(root)
        while work:
            node, it = work[-1]
            nxt = next(it, None)
            if nxt is not None:
                if nxt not in index:
                    index[nxt] = low[nxt] = counter[0]
                    counter[0] += 1
                    stack.append(nxt)
                    on.add(nxt)
                    work.append((nxt, iter(edges.get(nxt, []))))
                elif nxt in on:
                    low[node] = min(low[node], index[nxt])
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[node])
            if low[node] == index[node]:
                component = []
                while True:
                    w = stack.pop()
                    on.discard(w)
                    component.append(w)
                    if w == node:
                        break
                if len(component) > 1:
                    loops.append(component)
    return sorted({name for loop in loops for name, _ in loop})


def test_the_ssp_has_no_algebraic_loop_at_initialisation(built, tmp_path):
    """An importer that orders initialisation by the FMUs' InitialUnknowns (OMSimulator does)
    finds no loop in the vehicle with the affine interface: the stations' loads at zero
    pivot acceleration and their slopes depend on the pivots' position and velocity, which
    the hull reports from its state, and not on its acceleration. With the plain loads the
    loop through the hull's acceleration is real, and every component is on it; so is it
    where the dependencies are not declared (as an importer must then assume)."""
    affine = sspgen.build(tmp_path / "a.ssp")
    assert _initialisation_loops(affine) == []
    plain = _initialisation_loops(sspgen.build(tmp_path / "p.ssp", interface=False))
    assert len(plain) == 15 and sspgen.HULL in plain
    undeclared = tmp_path / "undeclared.ssp"
    with zipfile.ZipFile(affine) as src, zipfile.ZipFile(undeclared, "w") as dst:
        for item in src.namelist():
            data = src.read(item)
            if item.endswith(".fmu"):
                inner = io.BytesIO()
                with zipfile.ZipFile(io.BytesIO(data)) as f, zipfile.ZipFile(inner, "w") as g:
                    for n in f.namelist():
                        content = f.read(n)
                        if n == "modelDescription.xml":
                            content = _without_initial_dependencies(content)
                        g.writestr(n, content)
                data = inner.getvalue()
            dst.writestr(item, data)
    assert len(_initialisation_loops(undeclared)) == 15


def _without_initial_dependencies(xml: bytes) -> bytes:
    head, sep, tail = xml.partition(b"<InitialUnknowns>")
    return head + sep + re.sub(rb' dependencies="[^"]*"', b"", tail)
