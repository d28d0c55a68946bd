"""Pieces the scenario generators share: reproducible files and the fleet file."""
import os
import subprocess


def run(*cmd):
    """Runs a SUMO tool; its chatter is dropped, its errors stop the generator."""
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)


def strip_generator_comment(path):
    """Drops a SUMO tool's header comment (a date and temporary paths): the files stay reproducible."""
    with open(path) as f:
        text = f.read()
    start = text.find("<!-- generated on")
    if start >= 0:
        text = text[:start] + text[text.find("-->", start) + 4:]
    with open(path, "w") as f:
        f.write(text)


def write_fleet(path, distribution_id, fleet, models_dir, vtype_attributes=""):
    """fleet.add.xml: a vTypeDistribution whose vTypes name their calibrated models.

    fleet: vType id -> (model path relative to models_dir, share); written relative to the file."""
    out_dir = os.path.dirname(os.path.abspath(path))
    with open(path, "w") as f:
        f.write("<!-- The fleet: each vType names its calibrated model (paths relative to this file). -->\n")
        f.write(f'<additional>\n    <vTypeDistribution id="{distribution_id}">\n')
        for vtype, (model, share) in fleet.items():
            model_path = os.path.relpath(os.path.join(models_dir, model), out_dir)
            f.write(f'        <vType id="{vtype}" probability="{share}" vClass="passenger"{vtype_attributes}>\n')
            f.write(f'            <param key="lab2road.vehicle" value="{model_path}"/>\n        </vType>\n')
        f.write("    </vTypeDistribution>\n</additional>\n")
