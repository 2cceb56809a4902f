"""QuarterCar, the FMI core's test fixture (fixtures/quarter_car), as an FMU in fmpy, through
FMI 2.0 and FMI 3.0: its model descriptions validate, and co-simulation and model exchange
follow the closed-form
free response of the linear quarter car, x(t) = expm(A·t)·x0 (scipy's matrix exponential,
independent of the FMU's RK4 and of fmpy's CVode).
"""

import json
import pathlib
import shutil
import subprocess
import zipfile

import numpy as np
import pytest
import scipy.linalg
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

ROOT = pathlib.Path(__file__).resolve().parent.parent


@pytest.fixture(scope="module", params=["2.0", "3.0"])
def quarter_car(request, tmp_path_factory) -> pathlib.Path:
    """The fixture built and packaged for one FMI version: the library (it exports both
    versions' functions) and the description it prints."""
    version = request.param
    subprocess.run(["cargo", "build", "--release", "--quiet", "-p", "quarter_car"], cwd=ROOT, check=True)
    flag = ["--fmi3"] if version == "3.0" else []
    xml = subprocess.run(
        ["cargo", "run", "--release", "--quiet", "-p", "quarter_car", "--bin", "quarter_car_description", "--", *flag], cwd=ROOT, check=True, capture_output=True, text=True
    ).stdout
    meta = json.loads(subprocess.run(["cargo", "metadata", "--format-version", "1", "--no-deps"], cwd=ROOT, check=True, capture_output=True, text=True).stdout)
    library = pathlib.Path(meta["target_directory"]) / "release" / "libquarter_car.so"
    out = tmp_path_factory.mktemp("quarter_car")
    shutil.copy(library, out / "QuarterCar.so")
    fmu = out / "QuarterCar.fmu"
    platform = "x86_64-linux" if version == "3.0" else "linux64"
    with zipfile.ZipFile(fmu, "w") as z:
        z.writestr("modelDescription.xml", xml)
        z.write(out / "QuarterCar.so", f"binaries/{platform}/QuarterCar.so")
    return fmu


def closed_form(t: np.ndarray, ms=400.0, mu=40.0, ks=20e3, cs=1.5e3, kt=200e3, z0=0.05) -> np.ndarray:
    """x(t) = expm(A t) x0 for x = (z_s, v_s, z_u, v_u) on a flat road."""
    a = np.array(
        [
            [0, 1, 0, 0],
            [-ks / ms, -cs / ms, ks / ms, cs / ms],
            [0, 0, 0, 1],
            [ks / mu, cs / mu, -(ks + kt) / mu, -cs / mu],
        ]
    )
    x0 = np.array([z0, 0.0, 0.0, 0.0])
    return np.array([scipy.linalg.expm(a * ti) @ x0 for ti in t])


def test_the_fixture_validates_clean(quarter_car):
    assert validate_fmu(str(quarter_car)) == []
    md = read_model_description(str(quarter_car))
    assert md.modelExchange is not None and md.coSimulation is not None
    assert len(md.derivatives) == 4
    if md.fmiVersion == "3.0":
        # the independent variable, above the model's value references
        time = next(v for v in md.modelVariables if v.causality == "independent")
        assert (time.name, time.valueReference) == ("time", 18)


@pytest.mark.parametrize("fmi_type", ["CoSimulation", "ModelExchange"])
def test_the_response_is_the_closed_forms(quarter_car, fmi_type):
    """Body and wheel against expm: CS (RK4 at 0.1 ms) within 1e-10 m (measured 2e-13),
    ME (CVode at a relative tolerance of 1e-9) within 5e-8 m (measured 5e-9), the velocity
    within ten times that."""
    kwargs = dict(relative_tolerance=1e-9) if fmi_type == "ModelExchange" else {}
    r = simulate_fmu(
        str(quarter_car), fmi_type=fmi_type, stop_time=2.0, output_interval=1e-3, start_values={"suspension.damping": 800.0}, output=["body.z", "wheel.z", "body.v"], **kwargs
    )
    x = closed_form(r["time"], cs=800.0)
    tol = 1e-10 if fmi_type == "CoSimulation" else 5e-8
    for name, k in [("body.z", 0), ("wheel.z", 2), ("body.v", 1)]:
        err = np.abs(r[name] - x[:, k]).max()
        assert err < tol * (1 if k != 1 else 10), f"{fmi_type} {name}: {err:.3g}"
    # the response is not trivial: the body oscillates and decays
    assert r["body.z"].min() < -0.005 and abs(r["body.z"][-1]) < 0.01
