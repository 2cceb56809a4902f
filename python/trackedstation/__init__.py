"""TrackedStation from Python: the FMUs, one station's simulation, the chained vehicle,
ride and mobility limits, and parameter sweeps.

    import trackedstation as ts
    ts.fmu("fmi2")                                  # path of TrackedStation.fmu
    r = ts.simulate({"hsu.chargePressure": 9e6}, road={"road.profile": 1}, t_end=3.0)
    r["hull.a"].max()

Modules: `station` (one station), `vehicle` (the chained vehicle in fmpy), `ssp` (the
vehicle as an SSP), `engines` (libcosim and the engine comparison), `mobility` (NRMM's
ride- and shock-limited speeds), `sweep` (designs on a Dask cluster); `cli` is the
`trackedstation` command.
"""

from trackedstation._fmus import KINDS, fmu
from trackedstation.station import FMUError, Result, Station, simulate

__version__ = "0.3.0"

__all__ = ["KINDS", "FMUError", "Result", "Station", "fmu", "simulate", "__version__"]
