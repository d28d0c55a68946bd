#!/usr/bin/env python3
"""Generates the motorway scenario: 6 km of three-lane motorway eastbound (edge type "motorway",
speed limit 130 km/h) over a low ridge (up to +40 m, grades within ±2 %), two on-ramps and two
off-ramps (type "ramp", 80 km/h), and an hour of traffic near capacity. What-if runs change the speed
limit of all edges of type "motorway". Deterministic; needs netconvert.

Usage: scenarios/motorway/generate.py
"""
import os, sys, tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
from scenario_tools import run, strip_generator_comment, write_fleet  # noqa: E402
HEIGHTS_M = [0, 10, 30, 40, 30, 10, 0]  # at the mainline nodes M0..M6, 1 km apart
FLEET = {  # vType -> (model relative to this directory, share)
    "diesel_dct": ("../../calibrations/paper_vehicle_7.vehicle.json", 0.25),
    "diesel_wagon": ("../../calibrations/paper_vehicle_3.vehicle.json", 0.20),
    "bmw_automatic": ("../../calibrations/paper_vehicle_2.vehicle.json", 0.15),
    "suv_automatic": ("../../calibrations/paper_vehicle_5.vehicle.json", 0.15),
    "petrol_turbo": ("../../calibrations/paper_vehicle_4.vehicle.json", 0.10),
    "camry": ("../../calibrations/camry_2018_xle.vehicle.json", 0.15),
}


def main():
    nodes, edges = [], []
    for i, z in enumerate(HEIGHTS_M):
        nodes.append(f'<node id="M{i}" x="{1000 * i}" y="0" z="{z}" type="priority"/>')
    for i in range(len(HEIGHTS_M) - 1):
        # After each on-ramp an added lane, which becomes the exit lane of the next off-ramp.
        lanes = ' numLanes="4"' if i in (1, 3) else ""
        edges.append(f'<edge id="M{i}M{i + 1}" from="M{i}" to="M{i + 1}" type="motorway"{lanes}/>')
    # On-ramps join at M1 and M3, off-ramps leave at M2 and M4.
    for at, kind in ((1, "on"), (3, "on"), (2, "off"), (4, "off")):
        z = HEIGHTS_M[at]
        if kind == "on":
            nodes.append(f'<node id="ON{at}" x="{1000 * at - 500}" y="-120" z="{z}" type="priority"/>')
            edges.append(f'<edge id="ON{at}M{at}" from="ON{at}" to="M{at}" type="ramp"/>')
        else:
            nodes.append(f'<node id="OFF{at}" x="{1000 * at + 500}" y="-120" z="{z}" type="priority"/>')
            edges.append(f'<edge id="M{at}OFF{at}" from="M{at}" to="OFF{at}" type="ramp"/>')
    with tempfile.TemporaryDirectory() as tmp:
        files = {"nod": nodes, "edg": edges}
        for ext, lines in files.items():
            root = "nodes" if ext == "nod" else "edges"
            with open(os.path.join(tmp, f"m.{ext}.xml"), "w") as f:
                f.write(f"<{root}>\n" + "\n".join(lines) + f"\n</{root}>\n")
        with open(os.path.join(tmp, "m.typ.xml"), "w") as f:
            f.write('<types>\n    <type id="motorway" priority="5" numLanes="3" speed="36.11"/>\n'
                    '    <type id="ramp" priority="2" numLanes="1" speed="22.22"/>\n</types>\n')
        net = os.path.join(HERE, "motorway.net.xml")
        run("netconvert", "-n", os.path.join(tmp, "m.nod.xml"), "-e", os.path.join(tmp, "m.edg.xml"),
            "-t", os.path.join(tmp, "m.typ.xml"), "-o", net, "--no-turnarounds", "true", "--no-warnings", "true")
        strip_generator_comment(net)
    write_fleet(os.path.join(HERE, "fleet.add.xml"), "motorway_fleet", FLEET, HERE,
                ' speedFactor="normc(1.05,0.1,0.8,1.3)"')
    flows = [
        ("through", "M0M1", "M5M6", 2000), ("exit2", "M0M1", "M2OFF2", 300), ("exit4", "M0M1", "M4OFF4", 300),
        ("on1", "ON1M1", "M5M6", 500), ("on1exit4", "ON1M1", "M4OFF4", 100), ("on3", "ON3M3", "M5M6", 500),
    ]
    with open(os.path.join(HERE, "motorway.rou.xml"), "w") as f:
        f.write("<routes>\n")
        for fid, src, dst, per_hour in flows:
            f.write(f'    <flow id="{fid}" type="motorway_fleet" begin="0" end="3600" vehsPerHour="{per_hour}" '
                    f'from="{src}" to="{dst}" departSpeed="max" departLane="best"/>\n')
        f.write("</routes>\n")
    print("wrote motorway.net.xml, motorway.rou.xml, fleet.add.xml")


if __name__ == "__main__":
    main()
