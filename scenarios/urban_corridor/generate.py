#!/usr/bin/env python3
"""Generates the urban_corridor scenario: a 2 km arterial (2 lanes each way, 50 km/h) with 8 signalised
junctions 250 m apart, a side street at each, fixed-time signals coordinated as a green wave at
45 km/h eastbound, and an hour of stop-and-go traffic: arterial flows both ways, side streets
crossing and turning. A gentle rise of 1 % to the east. Deterministic; needs netconvert and duarouter.

Usage: scenarios/urban_corridor/generate.py
"""
import os, sys, tempfile
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
from scenario_tools import run, strip_generator_comment, write_fleet  # noqa: E402
JUNCTIONS, SPACING_M, SIDE_M = 8, 250.0, 200.0
WAVE_MPS = 12.5      # green-wave progression speed (45 km/h)
CYCLE_S = 80         # signal cycle
FLEET = {  # vType -> (model relative to this directory, share)
    "petrol_small": ("../../calibrations/paper_vehicle_6.vehicle.json", 0.35),
    "petrol_turbo": ("../../calibrations/paper_vehicle_4.vehicle.json", 0.25),
    "diesel_dct": ("../../calibrations/paper_vehicle_7.vehicle.json", 0.25),
    "camry": ("../../calibrations/camry_2018_xle.vehicle.json", 0.15),
}


def main():
    x_end = (JUNCTIONS + 1) * SPACING_M
    nodes = ['<node id="W" x="0" y="0" z="0" type="priority"/>',
             f'<node id="E" x="{x_end}" y="0" z="{0.01 * x_end:.1f}" type="priority"/>']
    edges = []
    for j in range(1, JUNCTIONS + 1):
        x = j * SPACING_M
        nodes.append(f'<node id="J{j}" x="{x}" y="0" z="{0.01 * x:.1f}" type="traffic_light"/>')
        nodes.append(f'<node id="N{j}" x="{x}" y="{SIDE_M}" z="{0.01 * x:.1f}" type="priority"/>')
        nodes.append(f'<node id="S{j}" x="{x}" y="{-SIDE_M}" z="{0.01 * x:.1f}" type="priority"/>')
        for a, b in ((f"N{j}", f"J{j}"), (f"J{j}", f"N{j}"), (f"S{j}", f"J{j}"), (f"J{j}", f"S{j}")):
            edges.append(f'<edge id="{a}{b}" from="{a}" to="{b}" numLanes="1" speed="8.33" type="side"/>')
    chain = ["W"] + [f"J{j}" for j in range(1, JUNCTIONS + 1)] + ["E"]
    for a, b in zip(chain, chain[1:]):
        for u, v in ((a, b), (b, a)):
            edges.append(f'<edge id="{u}{v}" from="{u}" to="{v}" numLanes="2" speed="13.89" type="arterial"/>')
    with tempfile.TemporaryDirectory() as tmp:
        with open(os.path.join(tmp, "c.nod.xml"), "w") as f:
            f.write("<nodes>\n" + "\n".join(nodes) + "\n</nodes>\n")
        with open(os.path.join(tmp, "c.edg.xml"), "w") as f:
            f.write("<edges>\n" + "\n".join(edges) + "\n</edges>\n")
        with open(os.path.join(tmp, "c.typ.xml"), "w") as f:
            f.write('<types>\n    <type id="arterial" priority="3" numLanes="2" speed="13.89"/>\n'
                    '    <type id="side" priority="1" numLanes="1" speed="8.33"/>\n</types>\n')
        net = os.path.join(HERE, "urban_corridor.net.xml")
        run("netconvert", "-n", os.path.join(tmp, "c.nod.xml"), "-e", os.path.join(tmp, "c.edg.xml"), "-t", os.path.join(tmp, "c.typ.xml"), "-o", net,
            "--tls.cycle.time", str(CYCLE_S), "--no-turnarounds", "true", "--no-warnings", "true")
    # Green wave eastbound: each signal starts later by its distance over the progression speed.
    tree = ET.parse(net)
    for tl in tree.getroot().iter("tlLogic"):
        x = int(tl.get("id")[1:]) * SPACING_M
        tl.set("offset", str(int(round(x / WAVE_MPS)) % CYCLE_S))
    tree.write(net, encoding="UTF-8", xml_declaration=True)
    strip_generator_comment(net)

    write_fleet(os.path.join(HERE, "fleet.add.xml"), "corridor_fleet", FLEET, HERE)
    flows = ['    <flow id="east" type="corridor_fleet" begin="0" end="3600" vehsPerHour="700" from="WJ1" to="J8E" departSpeed="max" departLane="best"/>',
             '    <flow id="west" type="corridor_fleet" begin="0" end="3600" vehsPerHour="600" from="EJ8" to="J1W" departSpeed="max" departLane="best"/>']
    for j in range(1, JUNCTIONS + 1):
        # Crossing the arterial, and turning onto it towards either end.
        flows.append(f'    <flow id="n{j}" type="corridor_fleet" begin="0" end="3600" vehsPerHour="60" from="N{j}J{j}" to="J{j}S{j}" departSpeed="max"/>')
        flows.append(f'    <flow id="s{j}" type="corridor_fleet" begin="0" end="3600" vehsPerHour="60" from="S{j}J{j}" to="J{j}N{j}" departSpeed="max"/>')
        flows.append(f'    <flow id="n{j}e" type="corridor_fleet" begin="0" end="3600" vehsPerHour="40" from="N{j}J{j}" to="J{JUNCTIONS}E" departSpeed="max"/>')
        flows.append(f'    <flow id="s{j}w" type="corridor_fleet" begin="0" end="3600" vehsPerHour="40" from="S{j}J{j}" to="J1W" departSpeed="max"/>')
    with open(os.path.join(HERE, "urban_corridor.rou.xml"), "w") as f:
        f.write("<routes>\n" + "\n".join(flows) + "\n</routes>\n")
    print("wrote urban_corridor.net.xml, urban_corridor.rou.xml, fleet.add.xml")


if __name__ == "__main__":
    main()
