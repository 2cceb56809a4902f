"""The FMU end to end through fmpy.

References: the default station's static values (docs/model.md §4–5); the FMU's own runs at other communication
steps (independence of the communication step); a closed-form ramp for input derivatives.
"""

import pathlib
import re
import subprocess
import sys

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

from trackedstation import Station

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent


def test_validate_fmu_finds_no_problem(fmu_path):
    assert validate_fmu(fmu_path) == []


def test_every_required_variable_is_declared_with_its_causality(fmu_path):
    md = read_model_description(fmu_path)
    declared = {v.name: v.causality for v in md.modelVariables}
    expected = []
    for line in (HERE / "required-variables.txt").read_text().splitlines():
        if line.strip() and not line.startswith("#"):
            name, causality = line.split()
            expected.append((name, causality))
    # beyond the documented variables, only Model Exchange's continuous states and their derivatives
    # (locals, docs/model.md §10)
    states = [n for n in declared if n.startswith("state.")]
    derivatives = [n for n in declared if n.startswith("der(state.")]
    assert len(states) == len(derivatives) == md.numberOfContinuousStates == 22
    assert all(declared[n] == "local" for n in states + derivatives)
    assert sorted(derivatives) == sorted(f"der({n})" for n in states)
    # and the hull loads as affine functions of the pivot acceleration (docs/vehicle.md)
    affine = ["hull.force0", "hull.forceX0", "hull.moment0", "hull.forceSlope", "hull.forceXSlope", "hull.momentSlope"]
    assert all(declared[n] == "output" for n in affine)
    # and the order of the hullDriven coupling (docs/model.md §9.3), and the random road's two
    # tracks (docs/model.md §12)
    extra = ["coupling.order", "road.track", "road.trackSpacing"]
    assert all(declared[n] == "parameter" for n in extra)
    assert len(expected) > 80 and len(declared) - 2 * len(states) - len(affine) - len(extra) == len(expected), "the FMU declares exactly the variables of docs/variables.md"
    for name, causality in expected:
        assert name in declared, f"{name} missing"
        assert declared[name] == causality, f"{name}: {declared[name]} != {causality}"
    assert md.coSimulation.canHandleVariableCommunicationStepSize
    assert md.coSimulation.canInterpolateInputs
    assert md.coSimulation.canGetAndSetFMUstate and md.coSimulation.canSerializeFMUstate
    de = md.defaultExperiment
    assert (float(de.startTime), float(de.stopTime), float(de.stepSize), float(de.tolerance)) == (0.0, 10.0, 0.001, 1e-6)
    units = {u.name: u for u in md.unitDefinitions}
    assert [d.name for d in units["rad"].displayUnits] == ["deg"]
    assert [d.name for d in units["Pa"].displayUnits] == ["bar"]
    types = {t.name: [(i.name, int(i.value)) for i in t.items] for t in md.typeDefinitions}
    assert types["RoadProfile"] == [("input", 0), ("sine", 1), ("bump", 2), ("random", 3), ("halfRound", 4), ("measured", 5)]
    assert types["Model"] == [("trailingArm", 1), ("equivalentVertical", 2)]


def test_binary_exports_exactly_the_fmi2_functions(fmu_path, tmp_path):
    """nm -D --defined-only: all 44 FMI 2.0 functions (common, co-simulation and model
    exchange), nothing else of the fmi2 namespace."""
    import zipfile

    with zipfile.ZipFile(fmu_path) as z:
        # the quick-start FMU carries linux64; the release FMU win64 too (test_platforms.py)
        names = set(z.namelist()) - {"binaries/win64/TrackedStation.dll"}
        assert names == {"modelDescription.xml", "binaries/linux64/TrackedStation.so", "documentation/_main.html", "documentation/default_experiment.png", "documentation/fig3_fmu_vs_mbd.png"}
        so = tmp_path / "TrackedStation.so"
        so.write_bytes(z.read("binaries/linux64/TrackedStation.so"))
        html = z.read("documentation/_main.html").decode()
    out = subprocess.run(["nm", "-D", "--defined-only", str(so)], capture_output=True, text=True, check=True).stdout
    exported = {line.split()[-1] for line in out.splitlines() if line.split()[-1].startswith("fmi2")}
    expected = set(
        "GetTypesPlatform GetVersion SetDebugLogging Instantiate FreeInstance SetupExperiment EnterInitializationMode "
        "ExitInitializationMode Terminate Reset GetReal GetInteger GetBoolean GetString SetReal SetInteger SetBoolean "
        "SetString GetFMUstate SetFMUstate FreeFMUstate SerializedFMUstateSize SerializeFMUstate DeSerializeFMUstate "
        "GetDirectionalDerivative SetRealInputDerivatives GetRealOutputDerivatives DoStep CancelStep GetStatus "
        "GetRealStatus GetIntegerStatus GetBooleanStatus GetStringStatus "
        "EnterEventMode NewDiscreteStates EnterContinuousTimeMode CompletedIntegratorStep SetTime SetContinuousStates "
        "GetDerivatives GetEventIndicators GetContinuousStates GetNominalsOfContinuousStates".split()
    )
    assert len(expected) == 44 and exported == {"fmi2" + f for f in expected}
    for name in ["hsu.chargePressure", "ride.absorbedPower", "bar", "deg"]:
        assert name in html


def test_defaults_reproduce_the_spec_static_values(fmu_path):
    s = Station(fmu_path)
    theta, p, w, k, f = s.get(["static.armAngle", "static.gasPressure", "static.wheelLoad", "equiv.stiffness", "equiv.naturalFrequency"])
    s.close()
    # docs/model.md §4–5, each to four significant digits
    assert np.degrees(theta) == pytest.approx(20.475, abs=5e-4)
    assert p / 1e5 == pytest.approx(194.7, abs=0.05)
    assert w == pytest.approx(38932, abs=0.5)
    assert k / 1e3 == pytest.approx(121.5, abs=0.05)
    assert f == pytest.approx(0.912, abs=5e-4)


def test_default_experiment_runs_and_the_hull_settles_after_the_bump(fmu_path):
    r = simulate_fmu(fmu_path, step_size=1e-3, output_interval=1e-3, output=["hull.z", "hull.a", "road.z", "track.force"])
    t = r["time"]
    assert t[-1] == pytest.approx(10.0)
    during = (t > 0.4) & (t < 1.5)
    assert r["road.z"].max() == pytest.approx(0.1, abs=1e-6)
    assert r["hull.z"][during].max() > 0.03, "the bump moves the hull"
    late = t > 8.0
    assert np.abs(r["hull.z"][late]).max() < 1e-5
    assert np.abs(r["hull.a"][late]).max() < 1e-3
    assert r["track.force"][-1] == pytest.approx(38932.4, rel=1e-4)


@pytest.mark.parametrize("tolerance", [1e-6, 1e-8])
def test_results_do_not_depend_on_the_communication_step(fmu_path, tolerance):
    names = ["hull.z", "hull.a", "arm.angle", "track.force"]
    fine = Station(fmu_path, tolerance=tolerance).run(names, 3.0, 1e-4)[::100]
    coarse = Station(fmu_path, tolerance=tolerance).run(names, 3.0, 1e-2)
    assert np.allclose(fine[:, 0], coarse[:, 0], atol=1e-12)
    for k, name in enumerate(names, start=1):
        scale = np.abs(fine[:, k]).max()
        diff = np.abs(fine[:, k] - coarse[:, k]).max()
        # both runs carry the solver's error, which the tolerance bounds relative to the signal
        assert diff <= tolerance * scale, f"{name}: {diff} vs {tolerance} × {scale}"


def test_variable_communication_steps(fmu_path):
    names = ["hull.z", "arm.angle"]
    reference = Station(fmu_path, tolerance=1e-8).run(names, 2.0, 1e-3)
    rng = np.random.default_rng(7)
    s = Station(fmu_path, tolerance=1e-8)
    targets = np.unique(np.round(np.concatenate([np.cumsum(rng.uniform(1e-4, 0.05, 200)), [2.0]]), 3))
    targets = targets[targets <= 2.0]
    rows = []
    for t in targets:
        s.fmu.doStep(currentCommunicationPoint=s.t, communicationStepSize=t - s.t)
        s.t = t
        rows.append([t, *s.get(names)])
    s.close()
    rows = np.array(rows)
    idx = np.round(rows[:, 0] / 1e-3).astype(int)
    for k in (1, 2):
        scale = np.abs(reference[:, k]).max()
        assert np.abs(reference[idx, k] - rows[:, k]).max() <= 1e-8 * scale


def test_input_derivatives_take_effect(fmu_path):
    """A road ramp given at 50 ms steps as value + first derivative drives the contact as
    the continuous ramp: the wheel response matches a 0.1 ms zero-order-hold run, while the
    50 ms zero-order hold does not."""
    names = ["hull.z", "wheel.z", "track.force", "road.z"]
    rate = 0.1  # m/s of road rise

    def run(h, derivatives):
        s = Station(fmu_path, params={"road.profile": 0}, tolerance=1e-8)
        vz = s.vr["road.zIn"]
        rows = []
        n = int(round(1.0 / h))
        for k in range(n):
            t = k * h
            s.fmu.setReal([vz], [rate * t])
            s.fmu.setReal([s.vr["road.dzIn"]], [rate])
            if derivatives:
                s.fmu.setRealInputDerivatives([vz], [1], [rate])
            s.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            s.t = (k + 1) * h
            if (k + 1) % int(round(0.05 / h)) == 0:
                rows.append(s.get(names))
        s.close()
        return np.array(rows)

    smooth = run(1e-4, False)
    with_derivative = run(0.05, True)
    held = run(0.05, False)
    assert with_derivative[-1, 3] == pytest.approx(rate * 1.0, abs=1e-12)
    assert held[-1, 3] == pytest.approx(rate * 0.95, abs=1e-12)
    err_derivative = np.abs(with_derivative[:, 1] - smooth[:, 1]).max()
    err_held = np.abs(held[:, 1] - smooth[:, 1]).max()
    assert err_derivative < 1e-5
    assert err_held > 20 * err_derivative


def test_fmpy_command_line_simulates_the_fmu(fmu_path, tmp_path):
    fmpy = pathlib.Path(sys.executable).parent / "fmpy"
    out = tmp_path / "cli.csv"
    p = subprocess.run([str(fmpy), "simulate", fmu_path, "--output-file", str(out)], capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    import csv

    with out.open() as fh:
        rows = list(csv.reader(fh))
    header, body = rows[0], rows[1:]
    assert "ride.awRms" in header and "track.inContact" in header
    column = {name: [r[k] for r in body] for k, name in enumerate(header)}
    assert float(column["time"][-1]) == pytest.approx(10.0)
    assert max(abs(float(x)) for x in column["hull.z"]) > 0.03
    assert set(column["track.inContact"]) == {"True"}


def test_libcosim_steps_the_fmu_to_the_same_answer(fmu_path):
    """DNV's libcosim (a second, independent importer) against fmpy's low-level API, with a
    parameter set through libcosim (a 90 bar charge)."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    log_output_level(CosimLogLevel.WARNING)
    h = 1e-3
    n = 3000
    execution = CosimExecution.from_step_size(step_size=int(round(h * 1e9)))
    slave = execution.add_local_slave(CosimLocalSlave(fmu_path=fmu_path, instance_name="station"))
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)
    refs = {v.name.decode(): v.reference for v in execution.slave_variables(slave)}
    execution.real_initial_value(slave, refs["hsu.chargePressure"], 90e5)
    assert execution.step(step_count=n)
    names = ["hull.z", "arm.angle", "track.force", "static.gasPressure"]
    cosim = observer.last_real_values(slave_index=slave, variable_references=[refs[k] for k in names])
    station = Station(fmu_path, params={"hsu.chargePressure": 90e5})
    ours = station.run(names, n * h, h)[-1, 1:]
    station.close()
    assert abs(ours[0]) > 1e-4, "the bump has moved the hull"
    assert np.allclose(cosim, ours, rtol=1e-12, atol=1e-15), (cosim, ours)


def test_readme_example_runs(fmu_path, monkeypatch):
    """The fmpy example of the README, executed as written."""
    text = (ROOT / "README.md").read_text()
    code = next(block for block in re.findall(r"```python\n(.*?)```", text, re.S) if "simulate_fmu" in block)
    monkeypatch.chdir(ROOT)
    namespace = {}
    exec(compile(code, "README.md", "exec"), namespace)
    r = namespace["result"]
    assert r["time"][-1] == pytest.approx(6.0)
    assert 0.01 < r["ride.awRms"][-1] < 5.0
    # 1 Hz is just above the 0.9 Hz hull resonance: the hull moves more than the road
    settled = r["time"] > 3.0
    assert np.abs(r["hull.z"][settled]).max() > 0.03


def test_the_setup_experiment_tolerance_drives_the_solver(fmu_path):
    """Tighter tolerances in fmi2SetupExperiment give smaller errors against a 1e-11 run."""
    names = ["hull.z", "arm.angle"]
    ref = Station(fmu_path, tolerance=1e-11).run(names, 2.0, 1e-3)
    errors = []
    for tol in [1e-3, 1e-5, 1e-7, 1e-9]:
        r = Station(fmu_path, tolerance=tol).run(names, 2.0, 1e-3)
        errors.append(np.abs(r[:, 1] - ref[:, 1]).max())
    # an error-controlled integrator's error is proportional to its tolerance: each 100×
    # tighter tolerance divides it by about 100 (measured 73–192×, 3.9e-6 → 1.6e-12 m
    # overall); asserted: by more than 20 each time
    assert all(a > 20 * b for a, b in zip(errors, errors[1:], strict=False)), errors
