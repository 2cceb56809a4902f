"""The full vehicle of vehicle.py as an SSP 1.0 system for standard co-simulation engines:
`out/TrackedVehicle.ssp` holds `SystemStructure.ssd` (one TrackedHull and 2 × 7
TrackedStation components, their connections and every component's parameters) and the two
FMUs under resources/.

    trackedstation ssp [--vehicle FILE] [--road bump|random | --terrain CSV] [--no-interface]
                       [--h 0.005] [--out out/TrackedVehicle.ssp]

The vehicle is a `trackedstation.description.Vehicle` (the default tank, or `--vehicle FILE`)
and its road one of `CASES`; the pivots' x from the CG, each station's share of the hull and
its design follow `description.layout`, the vehicle at rest.

Each station runs in `coupling = hullDriven`. With the affine interface (the default) the
hull receives each station's loads at zero pivot acceleration and their slopes
(hull.force0 … hull.momentSlope) and includes the stations' inertia in its own equations; with
`--no-interface` it receives the loads themselves (hull.force, hull.forceX, hull.moment),
its slope inputs left at 0: the classic explicit coupling.

The stations are the Integer-typed variant of the FMU (`trackedstation.fmu("integers")`, the
same binary): libcosim ignores FMI 2.0 Enumeration variables, so `coupling` and
`road.profile` could not be set there otherwise (docs/vehicle.md).
"""

from __future__ import annotations

import argparse
import sys
import pathlib
import xml.etree.ElementTree as ET
import zipfile

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

from trackedstation import _checks, _fmus
from trackedstation import description
from trackedstation.vehicle import CASES, Vehicle

SSP = pathlib.Path("out") / "TrackedVehicle.ssp"
SCHEMA = pathlib.Path(__import__("fmpy").__file__).parent / "ssp" / "schema"

NS = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
    "oms": "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd",
}
#: the hull's component. Not "hull": OMSimulator takes a parameter whose name starts with
#: its component's name and a dot as relative to it, so that in a component "hull" it would
#: look up hull.pitchInertia as pitchInertia, which the FMU does not have.
HULL = "body"
#: the communication step the SSD proposes to engines that read one from it (OMSimulator's
#: fixed-step master); every engine can be given another
STEP = 5e-3
LOADS = ["force0", "forceX0", "moment0", "forceSlope", "forceXSlope", "momentSlope"]
PLAIN = {"force0": "hull.force", "forceX0": "hull.forceX", "moment0": "hull.moment"}
MOTION = [("zOut", "hull.zIn"), ("vOut", "hull.vIn"), ("aOut", "hull.aIn")]
INTEGERS = {"coupling", "coupling.order", "road.profile", "road.isoClass", "road.seed", "road.track", "model", "solver.method"}


def station_parameters(vehicle: Vehicle, road: dict, speed: float, x: float, order: int = 2, share: float | None = None, design: dict | None = None) -> dict:
    """One station's parameters: its design, hullDriven, the coupling's order, its share of the
    hull, the road delayed by its position (road.offset = its pivot's x from the CG, as
    vehicle.py)."""
    share = vehicle.hull_mass / (2 * vehicle.stations_per_side) if share is None else share
    return {**(design or {}), "coupling": 2, "coupling.order": order, "road.speed": speed, "road.offset": float(x), "hull.mass": float(share), **road}


def station_fmu() -> pathlib.Path:
    """The stations' FMU (the Integer-typed variant)."""
    return pathlib.Path(_fmus.fmu("integers"))


def hull_fmu() -> pathlib.Path:
    return pathlib.Path(_fmus.fmu("hull"))


def static_loads(vehicle: Vehicle, road: dict, speed: float, fmu=None):
    """One station of the default design at rest under its equal share of the hull:
    (hull.force, hull.forceX, hull.moment), through fmpy."""
    fmu = fmu or station_fmu()
    md = read_model_description(str(fmu))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    unzip = extract(str(fmu))
    s = FMU2Slave(guid=md.guid, unzipDirectory=unzip, modelIdentifier=md.coSimulation.modelIdentifier, instanceName="probe")
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    for name, value in station_parameters(vehicle, road, speed, 0.0).items():
        (s.setInteger if name in INTEGERS else s.setReal)([vr[name]], [value])
    s.enterInitializationMode()
    s.exitInitializationMode()
    loads = s.getReal([vr[n] for n in ("hull.force", "hull.forceX", "hull.moment")])
    s.terminate()
    s.freeInstance()
    return loads


def hull_parameters(vehicle: Vehicle, x, order: int = 2, roll: bool = False) -> dict:
    """The hull's parameters, its datum at the CG; driver.x at the driver's seat (or the
    first). With `roll` the tracks' spacing, the stations on the left track (the first half),
    the roll inertia and the driver's y: the hull rolls."""
    p = {
        "stationCount": len(x),
        "coupling.order": order,
        "hull.mass": vehicle.mass,
        "hull.pitchInertia": vehicle.inertia,
        "hull.cgX": 0.0,
        "hull.cgZ": 0.0,
        "driver.x": vehicle.driver_x,
    }
    if roll:
        p |= {"hull.rollInertia": vehicle.roll_inertia, "tracks.spacing": vehicle.track_spacing, "tracks.leftStations": vehicle.stations_per_side, "driver.y": vehicle.seat()[1].y}
    for k, xk in enumerate(x, start=1):
        p[f"station{k}.pivotX"] = float(xk)
        p[f"station{k}.pivotZ"] = -vehicle.cg_height
    return p


def _q(prefix, tag):
    return f"{{{NS[prefix]}}}{tag}"


def _component(system_elements, name, source, connectors, params):
    c = ET.SubElement(system_elements, _q("ssd", "Component"), name=name, source=source, type="application/x-fmu-sharedlibrary")
    cons = ET.SubElement(c, _q("ssd", "Connectors"))
    for cname, kind in connectors:
        con = ET.SubElement(cons, _q("ssd", "Connector"), name=cname, kind=kind)
        ET.SubElement(con, _q("ssc", "Real"))
    bindings = ET.SubElement(c, _q("ssd", "ParameterBindings"))
    values = ET.SubElement(ET.SubElement(bindings, _q("ssd", "ParameterBinding")), _q("ssd", "ParameterValues"))
    pset = ET.SubElement(values, _q("ssv", "ParameterSet"), version="1.0", name=f"{name}.parameters")
    plist = ET.SubElement(pset, _q("ssv", "Parameters"))
    for pname, value in params.items():
        p = ET.SubElement(plist, _q("ssv", "Parameter"), name=pname)
        if isinstance(value, bool):
            ET.SubElement(p, _q("ssv", "Boolean"), value="true" if value else "false")
        elif pname in INTEGERS or pname in ("stationCount", "tracks.leftStations"):
            ET.SubElement(p, _q("ssv", "Integer"), value=str(int(value)))
        else:
            ET.SubElement(p, _q("ssv", "Real"), value=repr(float(value)))


def case(vehicle: Vehicle, road, speed: float | None = None, tracks: str = "one"):
    """(title, road, speed, stop time) of a road: a name of `CASES`, or a measured `Terrain`
    (at `speed`, 8 m/s unless given, until the whole vehicle has crossed it). The road is one
    dict of road parameters under both tracks, or a pair (left, right): a terrain's two
    profiles, or with `tracks = "two"` a random road's two lines (`vehicle.two_tracks`)."""
    from trackedstation.terrain import Terrain
    from trackedstation.vehicle import two_tracks

    if tracks not in ("one", "two"):
        raise ValueError(f"tracks = {tracks!r}: 'one' (one profile under both) or 'two' (each track its own)")
    if isinstance(road, Terrain):
        speed = 8.0 if speed is None else _checks.real("speed", speed, unit="m/s", positive=True)
        names = road.left.name + (f" / {road.right.name}" if road.two_tracks else "")
        return f"measured terrain {names} at {speed:g} m/s", road.roads(), speed, road.duration(speed, vehicle)
    if road not in CASES:
        raise ValueError(f"unknown road {road!r}: one of {', '.join(sorted(CASES))}, or a trackedstation.terrain.Terrain")
    title, params, speed, t_end = CASES[road]
    if tracks == "two":
        params = two_tracks(params, vehicle)
        title += ", two tracks" if isinstance(params, tuple) else ""
    return title, params, speed, t_end


def system_structure(vehicle: Vehicle, road_name="bump", interface: bool = True, order: int = 2, step: float = STEP, speed: float | None = None, tracks: str = "one") -> str:
    """SystemStructure.ssd as text. `road_name`: a name of `CASES` or a `Terrain` (`case`).
    `order`: the coupling.order of every component, 2 (the pivots' accelerations and the
    stations' loads extrapolated linearly over a step) or 1 (held). `step`: the
    communication step (s) the SSD proposes to engines that read it from the file
    (OMSimulator)."""
    title, road, speed, t_end = case(vehicle, road_name, speed, tracks)
    # a road of its own under each track: the hull rolls
    roll = isinstance(road, tuple)
    n_side = vehicle.stations_per_side
    rest = description.layout(vehicle)
    x = rest.x
    for prefix, uri in NS.items():
        ET.register_namespace(prefix, uri)
    root = ET.Element(_q("ssd", "SystemStructureDescription"), version="1.0", name="TrackedVehicle")
    system = ET.SubElement(root, _q("ssd", "System"), name="vehicle", description=f"{len(x)} TrackedStation FMUs under a TrackedHull FMU: {title}")
    elements = ET.SubElement(system, _q("ssd", "Elements"))
    connections = []
    hull_connectors = [(n, "output") for n in ("hull.z", "hull.pitch", "hull.a", "hull.pitchAcc", "driver.a", *(("hull.roll", "hull.rollAcc") if roll else ()))]
    for k, xk in enumerate(x, start=1):
        # the hull's inputs for station k are station{k}.*; the component is station{k:02d}
        # (fmpy's SSP reader matches parameters to components by name prefix, so that
        # "station1" would also claim station10's)
        station, prefix = f"station{k:02d}", f"station{k}"
        used = LOADS if interface else list(PLAIN)
        hull_connectors += [(f"{prefix}.{n}", "input") for n in used] + [(f"{prefix}.{n}", "output") for n, _ in MOTION]
        outs = [("hull." + n) for n in LOADS] if interface else list(PLAIN.values())
        _component(
            elements,
            station,
            "resources/TrackedStation-integers.fmu",
            [(n, "output") for n in outs] + [(i, "input") for _, i in MOTION],
            station_parameters(vehicle, (road[0] if k <= n_side else road[1]) if roll else road, speed, xk, order, rest.shares[k - 1], rest.designs[k - 1]),
        )
        for n in used:
            connections.append((station, "hull." + n if interface else PLAIN[n], HULL, f"{prefix}.{n}"))
        for out, inp in MOTION:
            connections.append((HULL, f"{prefix}.{out}", station, inp))
    _component(elements, HULL, "resources/TrackedHull.fmu", hull_connectors, hull_parameters(vehicle, x, order, roll))
    cons = ET.SubElement(system, _q("ssd", "Connections"))
    for a, ca, b, cb in connections:
        ET.SubElement(cons, _q("ssd", "Connection"), startElement=a, startConnector=ca, endElement=b, endConnector=cb)
    # OMSimulator needs a master algorithm, which SSP 1.0 leaves to each engine: its vendor
    # annotation, which other engines ignore
    annotation = ET.SubElement(ET.SubElement(system, _q("ssd", "Annotations")), _q("ssc", "Annotation"), type="org.openmodelica")
    info = ET.SubElement(ET.SubElement(annotation, _q("oms", "Annotations")), _q("oms", "SimulationInformation"))
    ET.SubElement(info, _q("oms", "FixedStepMaster"), description="oms-ma", stepSize=repr(float(step)), relativeTolerance="1e-06")
    experiment = ET.SubElement(root, _q("ssd", "DefaultExperiment"), startTime="0", stopTime=repr(float(t_end)))
    # an empty vendor annotation: without one, OMSimulator warns that the file is deprecated
    ET.SubElement(ET.SubElement(ET.SubElement(experiment, _q("ssd", "Annotations")), _q("ssc", "Annotation"), type="org.openmodelica"), _q("oms", "Annotations"))
    ET.indent(root)
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(root, encoding="unicode") + "\n"


def validate(ssd_text: str) -> list[str]:
    """Errors of the SSD against the SSP 1.0 schema that fmpy ships (empty: valid)."""
    from lxml import etree

    schema = etree.XMLSchema(etree.parse(str(SCHEMA / "SystemStructureDescription.xsd")))
    doc = etree.fromstring(ssd_text.encode())
    return [] if schema.validate(doc) else [str(e) for e in schema.error_log]


def build(out=SSP, vehicle: Vehicle | None = None, road="bump", interface: bool = True, order: int = 2, step: float = STEP, speed: float | None = None, tracks: str = "one") -> pathlib.Path:
    """Write the vehicle on `road` (a name of `CASES`, or a measured `Terrain` at `speed`)
    as an SSP at `out`; its path. With `interface` the hull takes the stations' affine
    loads, else their plain loads; `order` is the coupling's and `step` the communication
    step the file proposes (`system_structure`). On a terrain, the stations' FMU carries the
    profile among its resources. `tracks`: "two" puts a random road's two lines under the
    tracks, and the hull rolls (as it does on a terrain of two profiles)."""
    from trackedstation.terrain import Terrain

    vehicle = description.resolve(vehicle)
    case(vehicle, road, speed, tracks)  # the road checked before anything is written
    interface = _checks.boolean("interface", interface)
    order = _checks.integer("order", order, choices=(1, 2))
    out = pathlib.Path(out)
    _checks.out_folder("out", out, file=True)
    station, hull = station_fmu(), hull_fmu()
    if isinstance(road, Terrain):
        station = road.fmu(station)
    step = _checks.real("step", step, unit="s", positive=True)
    text = system_structure(vehicle, road, interface, order, step, speed, tracks)
    errors = validate(text)
    if errors:
        raise RuntimeError("SystemStructure.ssd does not validate:\n" + "\n".join(errors))
    out.parent.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("SystemStructure.ssd", text)
        z.write(station, "resources/TrackedStation-integers.fmu")
        z.write(hull, "resources/TrackedHull.fmu")
    return out


def add_arguments(parser: argparse.ArgumentParser) -> None:
    from trackedstation.vehicle import add_vehicle_argument

    add_vehicle_argument(parser)
    parser.add_argument("--road", choices=sorted(CASES), default="bump", help="the road the stations run on (trackedstation.vehicle.CASES)")
    parser.add_argument("--no-interface", action="store_true", help="connect the stations' plain loads instead of the affine interface (the classic explicit coupling)")
    parser.add_argument(
        "--order", type=int, choices=(1, 2), default=2, help="coupling.order of the hull and the stations: 2 extrapolates their inputs linearly over a step, 1 holds them"
    )
    from trackedstation.vehicle import add_terrain_arguments

    add_terrain_arguments(parser)
    parser.add_argument("--tracks", choices=["one", "two"], default="two", help="two: a random road's two lines under the tracks (or a terrain's two profiles), and the hull rolls; one: one profile under both")
    parser.add_argument("--h", type=_checks.seconds, default=STEP, help="the communication step the file proposes to engines that read one from it (OMSimulator)")
    parser.add_argument("--out", default=str(SSP), help="the SSP file to write")


def command(args: argparse.Namespace) -> None:
    from trackedstation.vehicle import terrain_of

    terrain = terrain_of(args, args.vehicle)
    road = terrain if terrain is not None else args.road
    print(build(args.out, args.vehicle, road=road, interface=not args.no_interface, order=args.order, step=args.h, speed=args.speed, tracks=args.tracks))


def main(argv=None) -> int:
    """`python -m trackedstation.ssp`: the same as `trackedstation ssp`."""
    from trackedstation.cli import main as cli

    return cli(["ssp", *(sys.argv[1:] if argv is None else argv)])


if __name__ == "__main__":
    sys.exit(main())
