"""The `trackedstation` command: one subcommand per job, results under `out/`.

    trackedstation run        one station, a CSV and a PNG (the default experiment)
    trackedstation vehicle    the chained vehicle in the fmpy master
    trackedstation cosim      the vehicle from its SSP in libcosim
    trackedstation ssp        the vehicle as an SSP file
    trackedstation mobility   NRMM ride- and shock-limited speeds, on Dask
    trackedstation sweep      a grid of designs, on Dask

`trackedstation <command> --help` shows each one's options with their defaults.
"""

from __future__ import annotations

import argparse
import importlib
import sys

COMMANDS = {
    "run": ("trackedstation.run", "simulate one station; write a CSV and a PNG"),
    "vehicle": ("trackedstation.vehicle", "a vehicle (the default tank, or --vehicle FILE) in the fmpy master; a figure and CSVs"),
    "cosim": ("trackedstation.cosim", "the vehicle's SSP in libcosim or OMSimulator; a CSV and a figure"),
    "ssp": ("trackedstation.ssp", "write the vehicle as an SSP file"),
    "mobility": ("trackedstation.mobility", "NRMM ride- and shock-limited speeds on Dask; curves as CSV and PNG"),
    "sweep": ("trackedstation.sweep", "a grid of suspension designs on Dask; results.csv and heat maps"),
}


class HelpFormatter(argparse.ArgumentDefaultsHelpFormatter):
    """Shows an option's default unless its help already says it, or it has none."""

    def _get_help_string(self, action):
        text = action.help or ""
        if "default" in text or action.default in (None, False, [], argparse.SUPPRESS):
            return text
        return super()._get_help_string(action)


def parser() -> argparse.ArgumentParser:
    from trackedstation import __version__

    top = argparse.ArgumentParser(
        prog="trackedstation", description=__doc__.splitlines()[0], formatter_class=argparse.RawDescriptionHelpFormatter, epilog="\n".join(__doc__.splitlines()[2:10])
    )
    top.add_argument("--version", action="version", version=f"trackedstation {__version__}")
    sub = top.add_subparsers(dest="command", metavar="command", required=True)
    for name, (module, summary) in COMMANDS.items():
        mod = importlib.import_module(module)
        p = sub.add_parser(name, help=summary, description=(mod.__doc__ or summary).strip().splitlines()[0], formatter_class=HelpFormatter)
        mod.add_arguments(p)
        p.set_defaults(handler=mod.command)
    return top


def main(argv=None) -> int:
    """Run one command: 0 when it succeeded, 1 with one line on stderr when it was refused
    (a bad value, a file that cannot be read or written, an FMU's refusal, a missing extra),
    2 for options argparse refuses (its usage and one line)."""
    from trackedstation._checks import MissingExtra
    from trackedstation.station import FMUError

    args = parser().parse_args(argv)
    try:
        args.handler(args)
    except FMUError as e:
        print(f"trackedstation {args.command}: the FMU refused: {e}", file=sys.stderr)
        return 1
    except SystemExit as e:
        if not isinstance(e.code, str):
            raise
        # a command's own refusal of an option
        print(f"trackedstation {args.command}: error: {e.code}", file=sys.stderr)
        return 1
    except MissingExtra as e:
        print(f"trackedstation {args.command}: {e}", file=sys.stderr)
        return 1
    except (KeyError, ValueError, TypeError) as e:
        print(f"trackedstation {args.command}: error: {e.args[0] if isinstance(e, KeyError) else e}", file=sys.stderr)
        return 1
    except OSError as e:
        where = f" {e.filename!r}" if e.filename else ""
        print(f"trackedstation {args.command}: error:{where} {e.strerror or e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
