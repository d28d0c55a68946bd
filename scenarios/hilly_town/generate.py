#!/usr/bin/env python3
"""Generates the hilly_town scenario: a 8 x 8 town grid (250 m blocks, traffic lights) on a hill, and
an hour of random demand drawn from the calibrated cars of calibrations/.

The hill: node heights z = 40 m * exp(-r^2 / (2 * 600 m)^2) around the grid centre, plus a ridge
along x, so edges climb and fall with grades of about 2-8 %. Deterministic (fixed seeds); needs SUMO's
netgenerate, netconvert and tools/randomTrips.py (SUMO_HOME, default /usr/share/sumo).

Usage: scenarios/hilly_town/generate.py [--period 0.35] [--end 3600] [--grid 8] [--out-dir DIR]
(--grid and --out-dir make bigger variants for benchmarks; the committed scenario uses the defaults.)
"""
import argparse, math, os, shutil, sys, tempfile
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
from scenario_tools import run, strip_generator_comment, write_fleet  # noqa: E402
SUMO_HOME = os.environ.get("SUMO_HOME", "/usr/share/sumo")
BLOCK_M = 250.0

# The fleet: vType id -> (calibration file relative to this directory, share, vClass).
FLEET = {
    "petrol_small": ("../../calibrations/paper_vehicle_6.vehicle.json", 0.25),
    "petrol_turbo": ("../../calibrations/paper_vehicle_4.vehicle.json", 0.20),
    "diesel_dct": ("../../calibrations/paper_vehicle_7.vehicle.json", 0.20),
    "diesel_wagon": ("../../calibrations/paper_vehicle_3.vehicle.json", 0.15),
    "suv_automatic": ("../../calibrations/paper_vehicle_5.vehicle.json", 0.10),
    "camry": ("../../calibrations/camry_2018_xle.vehicle.json", 0.10),
}


def height_m(x, y, grid):
    cx = cy = (grid - 1) * BLOCK_M / 2
    r2 = (x - cx) ** 2 + (y - cy) ** 2
    return 40.0 * math.exp(-r2 / (2 * 600.0 ** 2)) + 12.0 * math.sin(x / 350.0)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--period", type=float, default=0.35, help="seconds between departures (randomTrips -p)")
    ap.add_argument("--end", type=float, default=3600, help="last departure, s")
    ap.add_argument("--grid", type=int, default=8, help="junctions per side")
    ap.add_argument("--out-dir", default=HERE, help="where to write (default: this directory)")
    a = ap.parse_args()
    out = os.path.abspath(a.out_dir)
    os.makedirs(out, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        flat = os.path.join(tmp, "flat.net.xml")
        run("netgenerate", "--grid", "--grid.number", str(a.grid), "--grid.length", str(BLOCK_M), "-L", "2",
            "-j", "traffic_light", "--tls.guess", "true", "--no-turnarounds", "true", "--seed", "1", "-o", flat)
        plain = os.path.join(tmp, "plain")
        run("netconvert", "-s", flat, "--plain-output-prefix", plain)
        nodes = ET.parse(plain + ".nod.xml")
        for node in nodes.getroot().iter("node"):
            node.set("z", "%.2f" % height_m(float(node.get("x")), float(node.get("y")), a.grid))
        nodes.write(plain + ".nod.xml")
        run("netconvert", "-n", plain + ".nod.xml", "-e", plain + ".edg.xml", "-x", plain + ".con.xml",
            "-i", plain + ".tll.xml", "-o", os.path.join(out, "hilly_town.net.xml"), "--no-warnings", "true")
    net = os.path.join(out, "hilly_town.net.xml")
    strip_generator_comment(net)
    write_fleet(os.path.join(out, "fleet.add.xml"), "town_fleet", FLEET, HERE)
    run(sys.executable, os.path.join(SUMO_HOME, "tools", "randomTrips.py"), "-n", net,
        "-r", os.path.join(out, "hilly_town.rou.xml"), "-o", os.path.join(tempfile.gettempdir(), "hilly_town.trips.xml"),
        "-b", "0", "-e", str(a.end), "-p", str(a.period), "--seed", "1", "--min-distance", "600",
        "--fringe-factor", "5", "--validate", "--trip-attributes", 'type="town_fleet" departSpeed="max"',
        "--additional-file", os.path.join(out, "fleet.add.xml"))
    # duarouter copies the fleet into the routes: keep it in fleet.add.xml only, and drop the generator's
    # comment (it carries a date and absolute paths), so the files are reproducible.
    routes_path = os.path.join(out, "hilly_town.rou.xml")
    routes = ET.parse(routes_path)
    root = routes.getroot()
    for element in list(root):
        if element.tag in ("vType", "vTypeDistribution"):
            root.remove(element)
    ET.indent(routes, "    ")
    routes.write(routes_path, encoding="UTF-8", xml_declaration=True)
    alt = os.path.join(out, "hilly_town.rou.alt.xml")
    if os.path.exists(alt):
        os.remove(alt)
    if out != HERE:
        shutil.copy(os.path.join(HERE, "hilly_town.sumocfg"), out)
    print("wrote", net, "and hilly_town.rou.xml, fleet.add.xml")


if __name__ == "__main__":
    main()
