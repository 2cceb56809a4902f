"""The package's argument checks: every argument of the API and every option of the command is
checked before anything runs, and a refusal is one `ValueError` (`TypeError` for a value of
the wrong kind) that names the argument, its value and the rule (docs/reliability.md, the
package's guarantees)."""

from __future__ import annotations

import argparse
import importlib
import math
import numbers
import pathlib
import zipfile

#: the most communication points one run records: its rows are held in memory (8 bytes a
#: value), so that 10 million points of 10 signals take 0.8 GB
MAX_POINTS = 10_000_000

#: the optional extras of the package: the module each needs, and the extra that installs it
EXTRAS = {"libcosimpy": "cosim"}


class MissingExtra(ImportError):
    """A command or call that needs an optional extra the environment does not have."""


def require(module: str, what: str):
    """Import `module`, or say which extra of the package installs it."""
    try:
        return importlib.import_module(module)
    except ModuleNotFoundError:
        extra = EXTRAS.get(module)
        hint = f"pip install 'trackedstation[{extra}]'" if extra else f"pip install {module}"
        raise MissingExtra(f"{what} needs the Python package {module}, which is not installed: {hint}") from None


def real(name: str, value, *, unit: str = "", positive: bool = False) -> float:
    """A finite real number (and > 0 where `positive`), as float."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} = {value!r}: must be a real number{f' in {unit}' if unit else ''}")
    x = float(value)
    u = f" {unit}" if unit else ""
    if not math.isfinite(x):
        raise ValueError(f"{name} = {x!r}: must be a finite number{f' (in {unit})' if unit else ''}")
    if positive and not x > 0:
        raise ValueError(f"{name} = {x:g}{u}: must be > 0")
    return x


def integer(name: str, value, choices=None, lo: int | None = None, hi: int | None = None) -> int:
    """An integer (an int, or a float of integral value), within [lo, hi] and among `choices`."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} = {value!r}: must be an integer")
    if isinstance(value, numbers.Integral):
        n = int(value)
    else:
        x = float(value)
        if not (math.isfinite(x) and x == int(x)):
            raise ValueError(f"{name} = {value!r}: must be an integer (it is neither rounded nor truncated)")
        n = int(x)
    if choices is not None and n not in choices:
        raise ValueError(f"{name} = {n}: must be one of {', '.join(map(str, choices))}")
    if (lo is not None and n < lo) or (hi is not None and n > hi):
        raise ValueError(f"{name} = {n}: must lie in [{lo}, {hi}]")
    return n


def boolean(name: str, value) -> bool:
    """True or False (or 0 and 1, numpy's booleans included)."""
    if isinstance(value, (bool,)) or type(value).__name__ == "bool_":
        return bool(value)
    if isinstance(value, numbers.Integral) and int(value) in (0, 1):
        return bool(value)
    raise TypeError(f"{name} = {value!r}: must be a Boolean, True or False")


def points(t_start: float, t_end: float, h: float, what: str = "the run") -> tuple[int, bool]:
    """(n, multiple): the communication steps from `t_start` to `t_end` in steps of `h`, and
    whether `t_end − t_start` is a multiple of `h` (within 1e-9 of a step); where it is not,
    the last step is the shorter rest. Refused beyond `MAX_POINTS`."""
    span = t_end - t_start
    if not span > 0:
        raise ValueError(f"t_end = {t_end:g} s: must be after the start, {t_start:g} s")
    ratio = span / h
    if ratio + 1 > MAX_POINTS:
        raise ValueError(f"{what} from {t_start:g} s to t_end = {t_end:g} s in steps of h = {h:g} s is {ratio:.4g} communication points: at most {MAX_POINTS:,} (take a longer h or a shorter run)")
    n = round(ratio)
    if n >= 1 and abs(ratio - n) <= 1e-9 * max(1.0, ratio):
        return n, True
    return max(1, math.ceil(ratio)), False


def fmu_file(name: str, path, fmi_version: str = "2.0") -> pathlib.Path:
    """An existing FMU of the given FMI version with co-simulation."""
    p = pathlib.Path(path)
    if not p.is_file():
        raise FileNotFoundError(f"{name} = {str(p)!r}: no such file")
    if not zipfile.is_zipfile(p):
        raise ValueError(f"{name} = {str(p)!r}: not an FMU (an FMU is a zip archive with a modelDescription.xml)")
    with zipfile.ZipFile(p) as z:
        if "modelDescription.xml" not in z.namelist():
            raise ValueError(f"{name} = {str(p)!r}: not an FMU (it has no modelDescription.xml)")
    from fmpy import read_model_description

    try:
        md = read_model_description(str(p))
    except Exception as e:  # fmpy raises bare Exceptions for descriptions it cannot read
        raise ValueError(f"{name} = {str(p)!r}: its modelDescription.xml cannot be read: {e}") from None
    if md.fmiVersion != fmi_version:
        raise ValueError(f"{name} = {str(p)!r}: an FMI {md.fmiVersion} FMU; this takes an FMI {fmi_version} FMU with co-simulation (trackedstation.fmu('fmi2'))")
    if md.coSimulation is None:
        raise ValueError(f"{name} = {str(p)!r}: the FMU has no co-simulation interface")
    return p


def text_file(path, what: str, error=ValueError) -> str:
    """The UTF-8 text of the file at `path`, or `error` naming the path: no such file, a
    folder, or bytes that are not UTF-8. `what` names the kind of file in the messages."""
    p = pathlib.Path(path)
    try:
        return p.read_bytes().decode("utf-8")
    except FileNotFoundError:
        raise error(f"{p}: no such {what}") from None
    except IsADirectoryError:
        raise error(f"{p}: a folder, not a {what}") from None
    except UnicodeDecodeError as e:
        raise error(f"{p}: not UTF-8 text ({e.reason} at byte {e.start})") from None


def out_folder(name: str, path, file: bool = False) -> pathlib.Path:
    """A folder that exists or can be made, or with `file` a file whose folder can be
    (checked before the run, so that no result is lost)."""
    p = pathlib.Path(path)
    if file and p.is_dir():
        raise ValueError(f"{name} = {str(p)!r}: a folder; this is the path of a file")
    for parent in list(p.parents) if file else [p, *p.parents]:
        if parent.exists():
            if not parent.is_dir():
                raise ValueError(f"{name} = {str(p)!r}: {str(parent)!r} is a file, not a folder")
            break
    return p


# ---- argparse types: a bad option is one line of usage, not a traceback -------------------


def _arg(check):
    def parse(text: str):
        try:
            return check(text)
        except (TypeError, ValueError) as e:
            raise argparse.ArgumentTypeError(str(e)) from None

    return parse


def _positive(text: str, unit: str) -> float:
    try:
        x = float(text)
    except ValueError:
        raise ValueError(f"{text!r} is not a number") from None
    if not (math.isfinite(x) and x > 0):
        raise ValueError(f"{text}: must be a finite number > 0{unit}")
    return x


#: a time in s, finite and > 0
seconds = _arg(lambda text: _positive(text, " (s)"))
