"""The release FMU on every platform (docs/platforms.md): what it carries, what its binaries
need from the host, and the same bits for the same inputs on linux64 (x86_64), win64 (under
Wine) and aarch64 Linux (under qemu-user).

The bit-identity check drives each platform's binary through the C harness
`tests/platforms/bitcheck.c`, compiled natively, with mingw-w64 and for aarch64, over
scripted scenarios (the bump, a sine road, a random road on fixed-step RK4, hullDriven with
inputs, the equivalent model with asymmetric damping, a Discard and the recovery from a
saved state), and compares the reports byte for byte: every status, and every output at
every communication point as its IEEE 754 bits. The reference is no platform in particular:
all three must agree.

These tests need the release build (`bash scripts/release.sh`: the win64 and aarch64
binaries, mingw-w64, Wine and qemu-user). Without it they are skipped with a message, unless
TRACKEDSTATION_PLATFORMS=required (set by `.ci/run`), where a missing piece fails.
"""

import math
import os
import pathlib
import re
import shutil
import struct
import subprocess
import zipfile

import pytest
from fmpy import read_model_description

ROOT = pathlib.Path(__file__).resolve().parent.parent
FMU = ROOT / "dist" / "TrackedStation.fmu"
AARCH64 = ROOT / "dist" / "aarch64-linux" / "TrackedStation.so"
HARNESS = ROOT / "tests" / "platforms" / "bitcheck.c"
WORK = ROOT / "out" / "platforms"
REQUIRED = os.environ.get("TRACKEDSTATION_PLATFORMS") == "required"
TOOLS = {
    "mingw": "x86_64-w64-mingw32-gcc",
    "wine": "wine",
    "aarch64 gcc": "aarch64-linux-gnu-gcc",
    "qemu": "qemu-aarch64",
}


def need(condition: bool, what: str):
    if condition:
        return
    message = f"{what}: run `bash scripts/release.sh` first (it installs the cross toolchains)"
    if REQUIRED:
        pytest.fail(message)
    pytest.skip(message)


def release_fmu() -> zipfile.ZipFile:
    need(FMU.exists(), f"{FMU} is missing")
    z = zipfile.ZipFile(FMU)
    need("binaries/win64/TrackedStation.dll" in z.namelist(), f"{FMU} has no win64 binary (the quick-start build)")
    return z


@pytest.fixture(scope="module")
def binaries() -> dict:
    """The FMU's binaries unpacked, the aarch64 one beside them, and the harness compiled
    for each platform."""
    z = release_fmu()
    for tool, exe in TOOLS.items():
        need(shutil.which(exe) is not None, f"{tool} ({exe}) is not installed")
    need(AARCH64.exists(), f"{AARCH64} is missing")
    WORK.mkdir(parents=True, exist_ok=True)
    out = {}
    for platform, name in [("linux64", "TrackedStation.so"), ("win64", "TrackedStation.dll")]:
        path = WORK / platform / name
        path.parent.mkdir(exist_ok=True)
        path.write_bytes(z.read(f"binaries/{platform}/{name}"))
        out[platform] = path
    out["aarch64"] = AARCH64
    cc = {
        "linux64": ["gcc", "-ldl"],
        "win64": ["x86_64-w64-mingw32-gcc"],
        "aarch64": ["aarch64-linux-gnu-gcc", "-ldl"],
    }
    out["harness"] = {}
    for platform, (compiler, *libs) in cc.items():
        exe = WORK / (f"bitcheck-{platform}" + (".exe" if platform == "win64" else ""))
        subprocess.run([compiler, "-std=c99", "-O2", "-Wall", "-Wextra", "-Werror", "-o", str(exe), str(HARNESS), *libs], check=True)
        out["harness"][platform] = exe
    return out


# --- what the FMU carries ---------------------------------------------------------------


def test_release_fmu_carries_win64_and_linux64_binaries_stripped():
    z = release_fmu()
    names = set(z.namelist())
    assert {"binaries/win64/TrackedStation.dll", "binaries/linux64/TrackedStation.so"} <= names
    WORK.mkdir(parents=True, exist_ok=True)
    for name, objdump in [("binaries/win64/TrackedStation.dll", "x86_64-w64-mingw32-objdump"), ("binaries/linux64/TrackedStation.so", "objdump")]:
        need(shutil.which(objdump) is not None, f"{objdump} is not installed")
        data = z.read(name)
        path = WORK / ("stripped-" + name.rsplit("/", 1)[1])
        path.write_bytes(data)
        headers = subprocess.run([objdump, "-h", str(path)], capture_output=True, text=True, check=True).stdout
        sections = re.findall(r"^\s*\d+\s+(\S+)", headers, re.M)
        assert ".text" in sections, headers
        assert not [s for s in sections if s.startswith((".debug", ".symtab"))], f"{name} keeps {sections}"
        assert ".gnu_debuglink" in sections, f"{name} does not link its debug information"
        assert len(data) < 2_000_000, f"{name} is {len(data)} bytes"
    debug = ROOT / "dist" / "debug"
    for name in ["TrackedStation.so.debug", "TrackedStation.dll.debug"]:
        assert (debug / name).exists(), f"the debug information {debug / name} is not kept"


def glibc_versions(elf: bytes) -> set:
    """The GLIBC_x.y versions an ELF file's dynamic symbols need (its .gnu.version_r)."""
    return set(re.findall(rb"GLIBC_(\d+\.\d+(?:\.\d+)?)\x00", elf))


def test_linux64_binary_needs_at_most_glibc_2_17():
    z = release_fmu()
    so = z.read("binaries/linux64/TrackedStation.so")
    versions = glibc_versions(so)
    assert versions, "no GLIBC symbol versions found"
    newest = max(tuple(int(p) for p in v.decode().split(".")) for v in versions)
    assert newest <= (2, 17), f"needs GLIBC_{'.'.join(map(str, newest))}"
    # and readelf, an independent reader, agrees on the version needs
    if shutil.which("readelf"):
        WORK.mkdir(parents=True, exist_ok=True)
        path = WORK / "linux64-check.so"
        path.write_bytes(so)
        listing = subprocess.run(["readelf", "--version-info", "--wide", str(path)], capture_output=True, text=True, check=True).stdout
        needed = re.findall(r"Name: GLIBC_(\d+(?:\.\d+)+)", listing)
        assert needed and max(tuple(int(p) for p in v.split(".")) for v in needed) <= (2, 17)


def test_win64_dll_imports_only_system_dlls():
    z = release_fmu()
    dll = z.read("binaries/win64/TrackedStation.dll")
    WORK.mkdir(parents=True, exist_ok=True)
    path = WORK / "win64-check.dll"
    path.write_bytes(dll)
    objdump = shutil.which("x86_64-w64-mingw32-objdump")
    need(objdump is not None, "x86_64-w64-mingw32-objdump is not installed")
    listing = subprocess.run([objdump, "-p", str(path)], capture_output=True, text=True, check=True).stdout
    dlls = {d.lower() for d in re.findall(r"DLL Name: (\S+)", listing)}
    assert dlls <= {"advapi32.dll", "kernel32.dll", "msvcrt.dll", "ntdll.dll", "userenv.dll", "ws2_32.dll", "bcryptprimitives.dll"}, dlls
    exports = set(re.findall(r"\]\s+(fmi2\w+)", listing))
    assert len(exports) == 44, sorted(exports)
    # the maths comes from the FMU itself (src/math.rs), not from msvcrt: floor, ceil and
    # fmod are exact in any correct library, and the only ones left
    msvcrt = listing.split("DLL Name: msvcrt.dll", 1)[1].split("DLL Name:", 1)[0]
    imported = set(re.findall(r"^\s+[0-9a-f]+\s+\d+\s+(\w+)$", msvcrt, re.M))
    transcendental = {"sin", "cos", "tan", "exp", "log", "pow", "atan2", "hypot", "expm1", "log1p", "sqrt", "atan", "asin", "acos"}
    assert not imported & transcendental, imported & transcendental


def test_fmpy_validates_the_release_fmu_and_lists_both_platforms():
    release_fmu()
    venv = ROOT / ".venv" / "bin" / "fmpy"
    fmpy = str(venv) if venv.exists() else "fmpy"
    validate = subprocess.run([fmpy, "validate", str(FMU)], capture_output=True, text=True)
    assert validate.returncode == 0, validate.stdout + validate.stderr
    assert "no problems found" in validate.stdout.lower(), validate.stdout
    info = subprocess.run([fmpy, "info", str(FMU)], capture_output=True, text=True, check=True).stdout
    platforms = re.search(r"Platforms\s+(.*)", info).group(1)
    assert "linux64" in platforms and "win64" in platforms, info


# --- the same bits on every platform -----------------------------------------------------


def bits(x: float) -> str:
    return struct.pack(">d", x).hex()


class Script:
    """Operations for the harness, with names resolved to value references."""

    def __init__(self, md):
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.types = {v.name: v.type for v in md.modelVariables}
        self.outputs = [v.valueReference for v in md.modelVariables if v.causality == "output" and v.type == "Real"]
        self.lines = []

    def new(self, name, **params):
        self.lines.append(f"new {name}")
        for key, value in params.items():
            name = key.replace("__", ".")
            if self.types[name] == "Real":
                self.lines.append(f"setr {self.vr[name]} {bits(value)}")
            elif self.types[name] == "Enumeration":
                self.lines.append(f"sete {self.vr[name]} {int(value)}")
            else:
                self.lines.append(f"seti {self.vr[name]} {int(value)}")
        self.lines.append(f"outputs {len(self.outputs)} " + " ".join(map(str, self.outputs)))

    def init(self, stop=None):
        self.lines.append(f"init {bits(0.0)} {bits(stop) if stop is not None else 'none'}")

    def steps(self, t0, h, n, inputs=None):
        """n steps of h from t0; `inputs(t)` gives {name: value} to set before each step."""
        for k in range(n):
            t = t0 + k * h
            for name, value in (inputs(t) if inputs else {}).items():
                self.lines.append(f"setr {self.vr[name]} {bits(value)}")
            self.lines.append(f"step {bits(t)} {bits(h)}")
        return t0 + n * h

    def text(self):
        return "\n".join(self.lines) + "\n"


def scenarios(md) -> dict:
    out = {}
    s = Script(md)
    s.new("bump")
    s.init(4.0)
    s.steps(0.0, 1e-3, 4000)
    s.lines.append("free")
    out["bump"] = s

    s = Script(md)
    s.new("sine", road__profile=1, road__speed=8.0, road__wavelength=2.5, road__amplitude=0.03)
    s.init()
    s.steps(0.0, 2e-3, 2000)
    s.lines.append("free")
    out["sine"] = s

    s = Script(md)
    s.new("random_rk4", road__profile=3, road__isoClass=4, road__seed=7, road__speed=10.0, solver__method=2, solver__fixedStep=1e-4)
    s.init()
    s.steps(0.0, 1e-3, 3000)
    s.lines.append("free")
    out["random_rk4"] = s

    s = Script(md)
    s.new("hull_driven", coupling=2, road__profile=3, road__isoClass=5, road__seed=3, road__speed=6.0)
    s.init()
    w = 2 * math.pi * 1.3
    s.steps(0.0, 1e-3, 3000, lambda t: {"hull.zIn": 0.02 * math.sin(w * t), "hull.vIn": 0.02 * w * math.cos(w * t), "hull.aIn": -0.02 * w * w * math.sin(w * t)})
    s.lines.append("free")
    out["hull_driven"] = s

    s = Script(md)
    s.new("equivalent", model=2, hsu__dampingBump=0.75e5, hsu__dampingRebound=3.0e5, road__bumpHeight=0.15)
    s.init()
    s.steps(0.0, 1e-3, 3000)
    s.lines.append("free")
    out["equivalent"] = s

    # a step over the work budget (10⁷ internal steps: 101 s at RK4's 10 µs) is fmi2Discard;
    # the state saved before it is restored and the run goes on
    s = Script(md)
    s.new("discard_recovery", solver__method=2, solver__fixedStep=1e-5)
    s.init()
    t = s.steps(0.0, 1e-3, 500)
    s.lines.append("save")
    s.lines.append(f"step {bits(t)} {bits(101.0)}")
    s.lines.append("restore")
    s.steps(t, 1e-3, 500)
    s.lines.append("free")
    out["discard_recovery"] = s
    return out


def run_everywhere(binaries, name, script, fmi3=False, platforms=("linux64", "win64", "aarch64")) -> dict:
    """The harness's report of the script on each platform, through the FMI 2.0 functions or,
    with `fmi3`, the FMI 3.0 ones of the library in `binaries`."""
    md = read_model_description(str(FMU))
    path = WORK / f"{name}.script"
    path.write_text(script.text())
    reports = {}
    for platform in platforms:
        exe = binaries["harness"][platform]
        report = WORK / f"{name}.{platform}{'.fmi3' if fmi3 else ''}.report"
        report.unlink(missing_ok=True)
        args = [str(exe), str(binaries[platform]), md.guid, str(path), str(report)] + (["fmi3"] if fmi3 else [])
        if platform == "win64":
            # Wine maps the Unix file system to Z:, so the paths can stay as they are
            args = ["wine", *args]
            env = dict(os.environ, WINEDEBUG="-all", WINEPREFIX=str(ROOT / "out" / "wineprefix"))
        elif platform == "aarch64":
            args = ["qemu-aarch64", "-L", "/usr/aarch64-linux-gnu", *args]
            env = dict(os.environ)
        else:
            env = dict(os.environ)
        done = subprocess.run(args, capture_output=True, text=True, env=env, timeout=900)
        assert done.returncode == 0, f"{platform}: {done.stderr[-2000:]}"
        reports[platform] = report.read_bytes()
    return reports


def first_difference(a: bytes, b: bytes, outputs: list, names: dict) -> str:
    for k, (la, lb) in enumerate(zip(a.split(b"\n"), b.split(b"\n"), strict=False)):
        if la != lb:
            fa, fb = la.split(), lb.split()
            for i, (x, y) in enumerate(zip(fa, fb, strict=False)):
                if x != y and fa[0] == b"step" and i >= 3 and i - 3 < len(outputs):
                    xa, xb = struct.unpack(">d", bytes.fromhex(x.decode()))[0], struct.unpack(">d", bytes.fromhex(y.decode()))[0]
                    return f"line {k + 1}: {names[outputs[i - 3]]} {xa!r} vs {xb!r}"
            return f"line {k + 1}: {la[:120]!r} vs {lb[:120]!r}"
    return f"lengths {len(a)} vs {len(b)}"


@pytest.mark.parametrize("name", ["bump", "sine", "random_rk4", "hull_driven", "equivalent", "discard_recovery"])
def test_every_output_is_bit_identical_on_linux64_win64_and_aarch64(binaries, name):
    md = read_model_description(str(FMU))
    script = scenarios(md)[name]
    reports = run_everywhere(binaries, name, script)
    names = {v.valueReference: v.name for v in md.modelVariables if v.type == "Real"}
    reference = reports["linux64"]
    lines = reference.split(b"\n")
    steps = [ln for ln in lines if ln.startswith(b"step ")]
    assert len(steps) >= 1000, f"only {len(steps)} steps reported"
    if name == "discard_recovery":
        # the Discard happened, with the last good time, and the steps after it succeeded
        assert any(ln.startswith(b"step 2 last 0 ") for ln in lines), "no fmi2Discard in the run"
        assert b"restore 0" in reference and lines[-3].startswith(b"step 0 0 ")
    else:
        assert all(ln.startswith(b"step 0 0 ") for ln in steps), "a step did not return fmi2OK"
    for platform in ["win64", "aarch64"]:
        assert reports[platform] == reference, f"{platform} differs from linux64 in {name}: " + first_difference(reference, reports[platform], script.outputs, names)


FMU3 = ROOT / "dist" / "TrackedStation-fmi3.fmu"
FMI3_FOLDERS = {"linux64": ("x86_64-linux", "TrackedStation.so"), "win64": ("x86_64-windows", "TrackedStation.dll"), "aarch64": ("aarch64-linux", "TrackedStation.so")}


@pytest.fixture(scope="module")
def binaries3(binaries) -> dict:
    """The FMI 3.0 FMU's three binaries unpacked, with the same harness."""
    need(FMU3.exists(), f"{FMU3} is missing")
    z = zipfile.ZipFile(FMU3)
    out = {"harness": binaries["harness"]}
    for platform, (folder, name) in FMI3_FOLDERS.items():
        need(f"binaries/{folder}/{name}" in z.namelist(), f"{FMU3} has no {folder} binary (the quick-start build)")
        path = WORK / "fmi3" / folder / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_bytes(z.read(f"binaries/{folder}/{name}"))
        out[platform] = path
    return out


def test_the_fmi3_fmu_carries_three_platforms_and_validates(binaries3):
    venv = ROOT / ".venv" / "bin" / "fmpy"
    fmpy = str(venv) if venv.exists() else "fmpy"
    validate = subprocess.run([fmpy, "validate", str(FMU3)], capture_output=True, text=True)
    assert validate.returncode == 0 and "no problems found" in validate.stdout.lower(), validate.stdout + validate.stderr
    objdump = shutil.which("x86_64-w64-mingw32-objdump")
    need(objdump is not None, "x86_64-w64-mingw32-objdump is not installed")
    listing = subprocess.run([objdump, "-p", str(binaries3["win64"])], capture_output=True, text=True, check=True).stdout
    assert len(set(re.findall(r"\]\s+(fmi3\w+)", listing))) == 75, "the DLL exports every function of fmi3Functions.h"
    header = subprocess.run(["file", str(binaries3["aarch64"])], capture_output=True, text=True).stdout if shutil.which("file") else "ARM aarch64"
    assert "aarch64" in header, header


@pytest.mark.parametrize("name", ["bump", "sine", "random_rk4", "hull_driven", "equivalent", "discard_recovery"])
def test_fmi3_outputs_are_the_fmi2_bits_on_every_platform(binaries, binaries3, name):
    """The FMI 3.0 FMU's binaries, driven through the FMI 3.0 functions on each platform, give
    the report that the FMI 2.0 functions give natively: every status and every bit."""
    md = read_model_description(str(FMU))
    script = scenarios(md)[name]
    reference = run_everywhere(binaries, name, script, platforms=("linux64",))["linux64"]
    reports = run_everywhere(binaries3, name, script, fmi3=True)
    names = {v.valueReference: v.name for v in md.modelVariables if v.type == "Real"}
    assert sum(ln.startswith(b"step ") for ln in reference.split(b"\n")) >= 1000
    for platform, report in reports.items():
        assert report == reference, f"FMI 3.0 on {platform} differs from FMI 2.0 in {name}: " + first_difference(reference, report, script.outputs, names)


def test_release_hull_fmu_carries_both_binaries_with_the_stations_host_needs():
    """TrackedHull.fmu of the release: linux64 and win64, stripped, the DLL importing only
    system DLLs and exporting the 34 functions of FMI 2.0 co-simulation and the 75 of FMI 3.0,
    the .so needing at most GLIBC_2.17 (as the station's: docs/platforms.md); the FMI 3.0
    hull carries the same binaries and aarch64 Linux's."""
    hull = ROOT / "dist" / "TrackedHull.fmu"
    need(hull.exists(), f"{hull} is missing")
    z = zipfile.ZipFile(hull)
    need("binaries/win64/TrackedHull.dll" in z.namelist(), f"{hull} has no win64 binary (the quick-start build)")
    WORK.mkdir(parents=True, exist_ok=True)
    so = z.read("binaries/linux64/TrackedHull.so")
    newest = max(tuple(int(p) for p in v.decode().split(".")) for v in glibc_versions(so))
    assert newest <= (2, 17), newest
    path = WORK / "hull-check.dll"
    path.write_bytes(z.read("binaries/win64/TrackedHull.dll"))
    objdump = shutil.which("x86_64-w64-mingw32-objdump")
    need(objdump is not None, "x86_64-w64-mingw32-objdump is not installed")
    listing = subprocess.run([objdump, "-p", "-h", str(path)], capture_output=True, text=True, check=True).stdout
    dlls = {d.lower() for d in re.findall(r"DLL Name: (\S+)", listing)}
    assert dlls <= {"advapi32.dll", "kernel32.dll", "msvcrt.dll", "ntdll.dll", "userenv.dll", "ws2_32.dll", "bcryptprimitives.dll"}, dlls
    exports = set(re.findall(r"\]\s+(fmi2\w+)", listing))
    assert len(exports) == 34, sorted(exports)
    assert len(set(re.findall(r"\]\s+(fmi3\w+)", listing))) == 75
    assert ".debug_info" not in listing
    hull3 = zipfile.ZipFile(ROOT / "dist" / "TrackedHull-fmi3.fmu")
    assert hull3.read("binaries/x86_64-windows/TrackedHull.dll") == z.read("binaries/win64/TrackedHull.dll")
    assert hull3.read("binaries/x86_64-linux/TrackedHull.so") == so
    assert "binaries/aarch64-linux/TrackedHull.so" in hull3.namelist()
