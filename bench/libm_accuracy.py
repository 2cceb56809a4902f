"""Accuracy of the model's elementary functions (src/math.rs: the pure-Rust libm, exp by way of its exp2) on the
argument ranges the model uses: the largest error in ulps against a 60-digit mpmath
reference, with the platform's C library (glibc, through Python's math module) measured on
the same arguments as a peer. Writes out/libm_accuracy.json and prints a table for
docs/platforms.md.

    .venv/bin/python bench/libm_accuracy.py
"""

import json
import math
import pathlib
import struct
import subprocess

import mpmath

ROOT = pathlib.Path(__file__).resolve().parent.parent
mpmath.mp.dps = 60

REFERENCE = {
    "sin": lambda x, y: mpmath.sin(x),
    "cos": lambda x, y: mpmath.cos(x),
    "exp": lambda x, y: mpmath.exp(x),
    "exp2": lambda x, y: mpmath.power(2, x),
    "expm1": lambda x, y: mpmath.expm1(x),
    "log": lambda x, y: mpmath.log(x),
    "pow": lambda x, y: mpmath.power(x, y),
    "hypot": lambda x, y: mpmath.sqrt(x * x + y * y),
    "atan2": lambda x, y: mpmath.atan2(x, y),
}
PLATFORM = {
    "sin": lambda x, y: math.sin(x),
    "cos": lambda x, y: math.cos(x),
    "exp": lambda x, y: math.exp(x),
    "exp2": lambda x, y: 2.0**x,
    "expm1": lambda x, y: math.expm1(x),
    "log": lambda x, y: math.log(x),
    "pow": lambda x, y: math.pow(x, y),
    "hypot": lambda x, y: math.hypot(x, y),
    "atan2": lambda x, y: math.atan2(x, y),
}


def real(h: str) -> float:
    return struct.unpack(">d", bytes.fromhex(h))[0]


def ulps(value: float, exact) -> float:
    """|value − exact| in units of the last place of the double nearest to exact."""
    e = float(exact)
    if e == 0.0:
        return 0.0 if value == 0.0 else math.inf
    return float(abs(mpmath.mpf(value) - exact) / mpmath.mpf(math.ulp(e)))


def main():
    samples = subprocess.run(["cargo", "run", "--release", "--quiet", "--example", "libm_accuracy"], cwd=ROOT, capture_output=True, text=True, check=True).stdout
    rows = {}
    for line in samples.splitlines():
        f, label, xs, ys, rs = line.split("\t")
        x = real(xs)
        y = real(ys) if ys != "-" else None
        exact = REFERENCE[f](mpmath.mpf(x), mpmath.mpf(y) if y is not None else None)
        row = rows.setdefault((f, label), {"n": 0, "libm": 0.0, "platform": 0.0, "libm_correct": 0, "platform_correct": 0, "differ": 0})
        value = real(rs)
        peer = PLATFORM[f](x, y)
        row["n"] += 1
        row["libm"] = max(row["libm"], ulps(value, exact))
        row["platform"] = max(row["platform"], ulps(peer, exact))
        row["libm_correct"] += value == float(exact)
        row["platform_correct"] += peer == float(exact)
        row["differ"] += value != peer
    out = [{"function": f, "range": label, **r} for (f, label), r in rows.items()]
    path = ROOT / "out" / "libm_accuracy.json"
    path.parent.mkdir(exist_ok=True)
    path.write_text(json.dumps(out, indent=1))
    print("| function | arguments | samples | model: max error (ulp) | correctly rounded | glibc: max error (ulp) | correctly rounded | model ≠ glibc |")
    print("|---|---|---:|---:|---:|---:|---:|---:|")
    for r in out:
        n = r["n"]
        print(f"| {r['function']} | {r['range']} | {n} | {r['libm']:.3f} | {100 * r['libm_correct'] / n:.2f} % | {r['platform']:.3f} | {100 * r['platform_correct'] / n:.2f} % | {100 * r['differ'] / n:.2f} % |")


if __name__ == "__main__":
    main()
