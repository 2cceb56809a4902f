"""Multibody (MBD) counterpart of one TrackedStation road-wheel station, in MuJoCo.

This plays the role MSC.ADAMS plays in Banerjee et al. (2014): an independent reference for
the FMU. It shares no code with the project. MuJoCo builds and integrates the equations of
motion of the bodies and joints; this file only describes the mechanism (bodies, joints,
attachment sites taken from the geometry of docs/model.md §1) and the force laws of docs/model.md §2, which are
evaluated from the sites' world positions and velocities and applied through the site
Jacobians in MuJoCo's passive-force callback, so every RK4 stage sees them.

Trailing arm: the hull is a body on a vertical slide joint; the arm hangs from it on a hinge
at the pivot P (axis −y, so that a positive joint angle swings the wheel down, as θ in the
spec); the wheel is a point mass welded at W. Sites A (cylinder pin, on the hull), B (crank
point, on the arm) and W (wheel centre). Forces:

- strut: gas (polytropic, from the strut length |B − A|) + damper (from the rate of |B − A|),
  applied at B and, reversed, at A, along B − A;
- contact: unilateral spring–damper between the ground plate z_r(t) and the wheel rim,
  applied at W, vertical;
- stops: rubber torque on the hinge when the joint angle leaves [bump, rebound].

Equivalent vertical model: two bodies on vertical slides (hull and unsprung mass), a linear
spring–damper between them with k_eq and c_eq computed here from the MBD mechanism itself (by
finite differences of its static wheel-load curve), and the same contact.

Usage: python mbd/station_mbd.py --out tests/reference/mbd     (writes one CSV per case and
metadata.json)
"""

from __future__ import annotations

import argparse
import json
import math
import pathlib
import platform
import sys
import time

import mujoco
import numpy as np
from scipy.optimize import brentq

# The FMU's defaults (docs/variables.md), by their variable names.
DEFAULTS = {
    "hull.mass": 3700.0,
    "wheel.mass": 180.0,
    "wheel.radius": 0.35,
    "arm.mass": 90.0,
    "arm.length": 0.5,
    "arm.cgDistance": 0.25,
    "arm.inertia": 2.0,
    "arm.bumpStopAngle": math.radians(-10.0),
    "arm.reboundStopAngle": math.radians(50.0),
    "stop.stiffness": 5e6,
    "stop.damping": 2e4,
    "hsu.crankRadius": 0.15,
    "hsu.crankAngle": -math.pi / 2,
    "hsu.mountX": 0.55,
    "hsu.mountZ": 0.13,
    "hsu.pistonDiameter": 0.09,
    "hsu.chargePressure": 110e5,
    "hsu.chargeVolume": 1.2e-3,
    "hsu.polytropicIndex": 1.4,
    "hsu.atmosphericPressure": 101325.0,
    "hsu.dampingBump": 1.5e5,
    "hsu.dampingRebound": 1.5e5,
    "track.stiffness": 2e6,
    "track.damping": 2e3,
    "g": 9.80665,
    "model": 1,
    "road.profile": 2,
    "road.speed": 5.0,
    "road.start": 2.0,
    "road.offset": 0.0,
    "road.amplitude": 0.05,
    "road.wavelength": 5.0,
    "road.bumpHeight": 0.1,
    "road.bumpLength": 1.0,
    "init.hullOffset": 0.0,
}

COLUMNS = ["time", "hull.z", "hull.a", "arm.angle", "wheel.travel", "track.force", "hsu.gasPressure"]


def road(p: dict, t: float) -> tuple[float, float]:
    """Ground height under the wheel and its rate (docs/model.md §12, sine and bump; 0 for input)."""
    v = p["road.speed"]
    s = v * t + p["road.offset"] - p["road.start"]
    if p["road.profile"] == 1 and s >= 0.0:
        k = 2.0 * math.pi / p["road.wavelength"]
        return p["road.amplitude"] * math.sin(k * s), v * p["road.amplitude"] * k * math.cos(k * s)
    if p["road.profile"] == 2 and 0.0 <= s <= p["road.bumpLength"]:
        k = 2.0 * math.pi / p["road.bumpLength"]
        h = p["road.bumpHeight"]
        return 0.5 * h * (1.0 - math.cos(k * s)), v * 0.5 * h * k * math.sin(k * s)
    return 0.0, 0.0


class GasStrut:
    """Polytropic gas spring charged at full rebound, and the asymmetric damper."""

    def __init__(self, p: dict, charge_length: float):
        self.area = math.pi * p["hsu.pistonDiameter"] ** 2 / 4.0
        self.p = p
        self.charge_length = charge_length

    def pressure(self, length: float) -> float:
        p = self.p
        volume = p["hsu.chargeVolume"] - self.area * (self.charge_length - length)
        if volume <= 0.0:
            raise FloatingPointError(f"gas volume {volume} <= 0")
        return p["hsu.chargePressure"] * (p["hsu.chargeVolume"] / volume) ** p["hsu.polytropicIndex"]

    def force(self, length: float, rate: float) -> float:
        c = self.p["hsu.dampingBump"] if rate < 0.0 else self.p["hsu.dampingRebound"]
        return (self.pressure(length) - self.p["hsu.atmosphericPressure"]) * self.area - c * rate


def contact_force(p: dict, penetration: float, rate: float) -> float:
    if penetration <= 0.0:
        return 0.0
    return max(0.0, p["track.stiffness"] * penetration + p["track.damping"] * rate)


def arm_xml(p: dict) -> str:
    """The trailing-arm mechanism. Body frames: the hull body's origin is the pivot P; the
    arm is drawn at joint angle 0 (arm horizontal, wheel behind P)."""
    L, Lc, r, gam = p["arm.length"], p["arm.cgDistance"], p["hsu.crankRadius"], p["hsu.crankAngle"]
    bx, bz = -r * math.cos(gam), -r * math.sin(gam)
    tiny = 1e-9
    return f"""
<mujoco model="road_wheel_station_arm">
  <option timestep="{{dt}}" integrator="RK4" gravity="0 0 {-p['g']}">
    <flag contact="disable" constraint="disable"/>
  </option>
  <worldbody>
    <body name="hull" pos="0 0 0">
      <joint name="hull_slide" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="{p['hull.mass']}" diaginertia="1 1 1"/>
      <site name="A" pos="{p['hsu.mountX']} 0 {p['hsu.mountZ']}"/>
      <body name="arm" pos="0 0 0">
        <joint name="arm_hinge" type="hinge" axis="0 -1 0"/>
        <inertial pos="{-Lc} 0 0" mass="{p['arm.mass']}" diaginertia="{p['arm.inertia'] / 2} {p['arm.inertia']} {p['arm.inertia'] / 2}"/>
        <site name="B" pos="{bx} 0 {bz}"/>
        <body name="wheel" pos="{-L} 0 0">
          <inertial pos="0 0 0" mass="{p['wheel.mass']}" diaginertia="{tiny} {tiny} {tiny}"/>
          <site name="W" pos="0 0 0"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
"""


class ArmMBD:
    """The trailing-arm station in MuJoCo."""

    def __init__(self, params: dict, dt: float):
        self.p = p = {**DEFAULTS, **params}
        self.model = mujoco.MjModel.from_xml_string(arm_xml(p).replace("{dt}", repr(dt)))
        self.data = mujoco.MjData(self.model)
        m = self.model
        self.site = {n: mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, n) for n in "ABW"}
        self.dof = {n: m.jnt_dofadr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, n)] for n in ("hull_slide", "arm_hinge")}
        self.jac = {n: (np.zeros((3, m.nv)), np.zeros((3, m.nv))) for n in "ABW"}
        # the charging length is the strut length at the rebound stop, read off the mechanism
        self.strut = GasStrut(p, self.strut_length_at(p["arm.reboundStopAngle"]))
        self.log = {}
        self.at_rest = False
        self.static_angle, self.pivot_height = self.static_state()

    # -- kinematics read off MuJoCo --------------------------------------------------------
    def pose(self, hull_z: float, angle: float) -> None:
        d = self.data
        d.qpos[self.dof["hull_slide"]] = hull_z
        d.qpos[self.dof["arm_hinge"]] = angle
        d.qvel[:] = 0.0
        mujoco.mj_kinematics(self.model, d)

    def site_pos(self, n: str) -> np.ndarray:
        return self.data.site_xpos[self.site[n]].copy()

    def strut_length_at(self, angle: float) -> float:
        self.pose(0.0, angle)
        return float(np.linalg.norm(self.site_pos("B") - self.site_pos("A")))

    # -- forces, evaluated at every stage --------------------------------------------------
    def forces(self, m, d) -> None:
        p = self.p
        for n in "ABW":
            mujoco.mj_jacSite(m, d, self.jac[n][0], None, self.site[n])
        xa, xb, xw = (d.site_xpos[self.site[n]] for n in "ABW")
        va, vb, vw = (self.jac[n][0] @ d.qvel for n in "ABW")
        ab = xb - xa
        length = float(np.linalg.norm(ab))
        u = ab / length
        rate = float(u @ (vb - va))
        f_strut = self.strut.force(length, rate)
        qf = (self.jac["B"][0].T @ (f_strut * u)) - (self.jac["A"][0].T @ (f_strut * u))
        zr, dzr = road(p, d.time)
        if self.at_rest:
            dzr = 0.0  # statics: the road at its initial height, not moving
        penetration = zr + p["wheel.radius"] - float(xw[2])
        fc = contact_force(p, penetration, dzr - float(vw[2]))
        qf += self.jac["W"][0].T @ np.array([0.0, 0.0, fc])
        angle = d.qpos[self.dof["arm_hinge"]]
        omega = d.qvel[self.dof["arm_hinge"]]
        tau = 0.0
        if angle < p["arm.bumpStopAngle"]:
            e, de = p["arm.bumpStopAngle"] - angle, -omega
            tau = max(0.0, p["stop.stiffness"] * e + p["stop.damping"] * de)
        elif angle > p["arm.reboundStopAngle"]:
            e, de = angle - p["arm.reboundStopAngle"], omega
            tau = -max(0.0, p["stop.stiffness"] * e + p["stop.damping"] * de)
        qf[self.dof["arm_hinge"]] += tau
        d.qfrc_passive[:] += qf
        self.log = {"track.force": fc, "hsu.gasPressure": self.strut.pressure(length)}

    # -- statics ---------------------------------------------------------------------------
    def static_state(self) -> tuple[float, float]:
        """θ_s where the hinge's generalised forces balance with the wheel carrying M·g
        (contact deflection M·g/k_t), from MuJoCo's gravity and the force callback."""
        p = self.p
        total = p["hull.mass"] + p["wheel.mass"] + p["arm.mass"]
        deflection = total * p["g"] / p["track.stiffness"]
        m, d = self.model, self.data
        mujoco.set_mjcb_passive(None)

        def residual(angle: float) -> float:
            self.pose(0.0, angle)
            w = self.site_pos("W")
            hull_z = p["wheel.radius"] - deflection - w[2]  # puts the wheel at static deflection
            self.pose(hull_z, angle)
            mujoco.mj_forward(m, d)
            d.qfrc_passive[:] = 0.0
            self.forces(m, d)
            return float(d.qfrc_passive[self.dof["arm_hinge"]] - d.qfrc_bias[self.dof["arm_hinge"]])

        self.at_rest = True
        angle = brentq(residual, p["arm.bumpStopAngle"] + 1e-6, p["arm.reboundStopAngle"] - 1e-6, xtol=1e-15, rtol=1e-15)
        self.at_rest = False
        self.pose(0.0, angle)
        hull_z = p["wheel.radius"] - deflection - self.site_pos("W")[2]
        return angle, hull_z

    # -- simulation ------------------------------------------------------------------------
    def simulate(self, t_end: float, sample: float) -> dict:
        m, d = self.model, self.data
        mujoco.mj_resetData(m, d)
        d.qpos[self.dof["hull_slide"]] = self.pivot_height + self.p["init.hullOffset"]
        d.qpos[self.dof["arm_hinge"]] = self.static_angle
        self.pose(d.qpos[self.dof["hull_slide"]], self.static_angle)
        rel0 = self.site_pos("W")[2] - self.site_pos("A")[2]
        mujoco.set_mjcb_passive(lambda mm, dd: self.forces(mm, dd))
        rows = []
        every = int(round(sample / m.opt.timestep))
        steps = int(round(t_end / m.opt.timestep))
        for k in range(steps + 1):
            if k % every == 0:
                mujoco.mj_forward(m, d)
                rel = d.site_xpos[self.site["W"]][2] - d.site_xpos[self.site["A"]][2]
                rows.append(
                    [
                        d.time,
                        d.qpos[self.dof["hull_slide"]] - self.pivot_height,
                        d.qacc[self.dof["hull_slide"]],
                        d.qpos[self.dof["arm_hinge"]],
                        rel - rel0,
                        self.log["track.force"],
                        self.log["hsu.gasPressure"],
                    ]
                )
            if k < steps:
                mujoco.mj_step(m, d)
        mujoco.set_mjcb_passive(None)
        return np.array(rows)

    def wheel_load(self, angle: float) -> tuple[float, float]:
        """Static wheel load at an arm angle (vertical force at W balancing gas force and
        unsprung weight about P, by virtual work from MuJoCo's Jacobians) and the wheel
        position relative to the hull."""
        m, d = self.model, self.data
        self.pose(0.0, angle)
        mujoco.mj_forward(m, d)
        for n in "ABW":
            mujoco.mj_jacSite(m, d, self.jac[n][0], None, self.site[n])
        xa, xb = self.site_pos("A"), self.site_pos("B")
        length = float(np.linalg.norm(xb - xa))
        u = (xb - xa) / length
        h = self.dof["arm_hinge"]
        gas = (self.strut.pressure(length) - self.p["hsu.atmosphericPressure"]) * self.strut.area
        torque = gas * float(u @ (self.jac["B"][0][:, h] - self.jac["A"][0][:, h])) - d.qfrc_bias[h]
        dzw = self.jac["W"][0][2, h]  # dz_W/dθ = −L cos θ
        return -torque / dzw, float(self.site_pos("W")[2] - self.site_pos("A")[2])


def equivalent_parameters(p: dict) -> dict:
    """k_eq and c_eq from the MBD mechanism: the slope of its static wheel-load curve at θ_s
    (central differences), and c·(dl/dz_w)² from its strut length."""
    mbd = ArmMBD(p, 1e-4)
    th = mbd.static_angle
    h = 1e-5
    (f1, z1), (f2, z2) = mbd.wheel_load(th - h), mbd.wheel_load(th + h)
    k_eq = (f2 - f1) / (z2 - z1)
    dl = (mbd.strut_length_at(th + h) - mbd.strut_length_at(th - h))
    ratio = dl / (z2 - z1)
    return {"k_eq": k_eq, "c_bump": p["hsu.dampingBump"] * ratio**2, "c_rebound": p["hsu.dampingRebound"] * ratio**2, "static_angle": th}


class EquivalentMBD:
    """The equivalent vertical 2-DOF model: hull and unsprung mass on vertical slides."""

    def __init__(self, params: dict, dt: float):
        self.p = p = {**DEFAULTS, **params}
        self.eq = equivalent_parameters(p)
        mu = p["wheel.mass"] + p["arm.mass"]
        xml = f"""
<mujoco model="road_wheel_station_equivalent">
  <option timestep="{dt}" integrator="RK4" gravity="0 0 {-p['g']}">
    <flag contact="disable" constraint="disable"/>
  </option>
  <worldbody>
    <body name="hull"><joint name="hull_slide" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="{p['hull.mass']}" diaginertia="1 1 1"/><site name="H"/></body>
    <body name="unsprung"><joint name="wheel_slide" type="slide" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="{mu}" diaginertia="1 1 1"/><site name="W"/></body>
  </worldbody>
</mujoco>"""
        self.model = mujoco.MjModel.from_xml_string(xml)
        self.data = mujoco.MjData(self.model)
        self.log = {}

    def forces(self, m, d) -> None:
        p, eq = self.p, self.eq
        z, zu = d.qpos
        v, vu = d.qvel
        x, xd = zu - z, vu - v
        c = eq["c_bump"] if xd > 0.0 else eq["c_rebound"]
        spring = p["hull.mass"] * p["g"] + eq["k_eq"] * x + c * xd
        zr, dzr = road(p, d.time)
        deflection = (p["hull.mass"] + p["wheel.mass"] + p["arm.mass"]) * p["g"] / p["track.stiffness"]
        fc = contact_force(p, zr + deflection - zu, dzr - vu)
        d.qfrc_passive[0] += spring
        d.qfrc_passive[1] += fc - spring
        self.log = {"track.force": fc}

    def simulate(self, t_end: float, sample: float) -> np.ndarray:
        m, d = self.model, self.data
        mujoco.mj_resetData(m, d)
        d.qpos[:] = self.p["init.hullOffset"]
        mujoco.set_mjcb_passive(lambda mm, dd: self.forces(mm, dd))
        rows = []
        every = int(round(sample / m.opt.timestep))
        steps = int(round(t_end / m.opt.timestep))
        for k in range(steps + 1):
            if k % every == 0:
                mujoco.mj_forward(m, d)
                rows.append([d.time, d.qpos[0], d.qacc[0], self.eq["static_angle"], d.qpos[1] - d.qpos[0], self.log["track.force"], float("nan")])
            if k < steps:
                mujoco.mj_step(m, d)
        mujoco.set_mjcb_passive(None)
        return np.array(rows)


# The reference cases: (name, parameters, duration). Frequencies: hull resonance ≈ 0.9 Hz,
# wheel hop ≈ 11 Hz (docs/model.md §4 and the linearisation), so sines at 0.9, 3.5 and 11 Hz.
CASES = [
    ("bump5_90bar", {"hsu.chargePressure": 90e5}, 4.0),
    ("bump5_110bar", {}, 4.0),
    ("bump5_130bar", {"hsu.chargePressure": 130e5}, 4.0),
    ("sine_hull_resonance", {"road.profile": 1, "road.amplitude": 0.03, "road.wavelength": 5.0, "road.speed": 4.5, "road.start": 0.0}, 6.0),
    ("sine_between", {"road.profile": 1, "road.amplitude": 0.02, "road.wavelength": 2.0, "road.speed": 7.0, "road.start": 0.0}, 4.0),
    ("sine_wheel_hop", {"road.profile": 1, "road.amplitude": 0.01, "road.wavelength": 1.0, "road.speed": 11.0, "road.start": 0.0}, 3.0),
    ("sine_hull_resonance_130bar", {"hsu.chargePressure": 130e5, "road.profile": 1, "road.amplitude": 0.03, "road.wavelength": 5.0, "road.speed": 4.5, "road.start": 0.0}, 6.0),
    ("bump12_stop_liftoff", {"road.speed": 12.0, "road.bumpHeight": 0.3}, 3.0),
    ("drop", {"road.profile": 0, "init.hullOffset": 0.15}, 3.0),
    ("equivalent_sine", {"model": 2, "road.profile": 1, "road.amplitude": 0.03, "road.wavelength": 5.0, "road.speed": 4.5, "road.start": 0.0}, 6.0),
    ("equivalent_bump", {"model": 2}, 4.0),
    # unequal bump and rebound damping (the damper's direction switch), both models
    ("bump5_asymmetric_damping", {"hsu.dampingBump": 0.75e5, "hsu.dampingRebound": 3.0e5}, 4.0),
    ("sine_asymmetric_damping", {"hsu.dampingBump": 0.75e5, "hsu.dampingRebound": 3.0e5, "road.profile": 1, "road.amplitude": 0.02, "road.wavelength": 2.0, "road.speed": 7.0, "road.start": 0.0}, 4.0),
    ("equivalent_bump_asymmetric_damping", {"model": 2, "hsu.dampingBump": 0.75e5, "hsu.dampingRebound": 3.0e5}, 4.0),
    # another geometry: crank, mount, arm, piston, charge volume and wheel all changed
    (
        "bump5_geometry",
        {
            "hsu.crankRadius": 0.13,
            "hsu.crankAngle": -1.4,
            "hsu.mountX": 0.6,
            "hsu.mountZ": 0.10,
            "arm.length": 0.45,
            "arm.cgDistance": 0.2,
            "arm.inertia": 1.6,
            "hsu.pistonDiameter": 0.1,
            "hsu.chargeVolume": 1.5e-3,
            "wheel.radius": 0.32,
        },
        4.0,
    ),
]

DT = 1e-4
SAMPLE = 1e-3


def main() -> None:
    parser = argparse.ArgumentParser(description="Regenerate the MBD reference CSVs.")
    parser.add_argument("--out", default="tests/reference/mbd")
    parser.add_argument("--only", nargs="*", help="case names to regenerate")
    args = parser.parse_args()
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    meta_path = out / "metadata.json"
    meta = json.loads(meta_path.read_text()) if meta_path.exists() else {}
    meta.update(
        {
            "engine": f"MuJoCo {mujoco.__version__} (PyPI package mujoco)",
            "integrator": "MuJoCo RK4",
            "timestep_s": DT,
            "sample_interval_s": SAMPLE,
            "command": "python mbd/station_mbd.py --out tests/reference/mbd",
            "python": sys.version.split()[0],
            "platform": platform.platform(),
            "columns": COLUMNS,
        }
    )
    cases = meta.setdefault("cases", {})
    for name, params, duration in CASES:
        if args.only and name not in args.only:
            continue
        t0 = time.process_time()
        p = {**DEFAULTS, **params}
        sim = EquivalentMBD(params, DT) if p["model"] == 2 else ArmMBD(params, DT)
        rows = sim.simulate(duration, SAMPLE)
        cpu = time.process_time() - t0
        header = ",".join(COLUMNS)
        np.savetxt(out / f"{name}.csv", rows, delimiter=",", header=header, comments="", fmt="%.12e")
        cases[name] = {"parameters": params, "duration_s": duration, "cpu_s": round(cpu, 2)}
        print(f"{name}: {len(rows)} rows, {cpu:.1f} s CPU")
    meta_path.write_text(json.dumps(meta, indent=2) + "\n")


if __name__ == "__main__":
    main()
