#!/usr/bin/env python3
"""Tests scripts/bench-epa's hybrid specs: each hybrid row of the EPA table becomes a spec of its
powertrain, with what the table gives and nothing it could not take (docs/validation.md); and its
--markdown output: a section for every key its JSON scores, conventional, hybrid and battery-electric.

Run: LAB2ROAD=build/lab2road /usr/bin/python3 tests/scripts/bench_epa_test.py (the markdown test runs
the real lab2road; ctest passes it)
"""
import csv, importlib.machinery, importlib.util, json, os, subprocess, sys, tempfile, unittest

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(HERE, "..", "..", "scripts", "bench-epa")
_loader = importlib.machinery.SourceFileLoader("bench_epa", SCRIPT)
bench = importlib.util.module_from_spec(importlib.util.spec_from_loader("bench_epa", _loader))
_loader.exec_module(bench)


def table_rows(powertrain):
    with open(bench.DEFAULT_TABLE, newline="") as f:
        return [r for r in csv.DictReader(f) if r["powertrain"] == powertrain]


class HybridSpecs(unittest.TestCase):
    def test_every_hybrid_row_gives_a_spec_of_its_powertrain_without_a_converter(self):
        for powertrain in bench.HYBRID_POWERTRAINS:
            rows = table_rows(powertrain)
            self.assertGreater(len(rows), 10, powertrain)
            for row in rows:
                spec, reason = bench.hybrid_spec_of(row)
                self.assertIsNone(reason, row["model"])
                self.assertEqual(spec["powertrain"], powertrain)
                self.assertFalse(spec["transmission"]["torque_converter"], row["model"])
                # The road load and mass are the table's, as for the conventional rows.
                self.assertAlmostEqual(spec["vehicle"]["test_mass_kg"], float(row["etw_kg"]))
                self.assertAlmostEqual(spec["vehicle"]["f0_n"], float(row["f0_N"]))

    def test_plug_ins_start_charge_sustaining_and_mild_hybrids_have_a_belt_machine(self):
        for row in table_rows("plugin_hybrid"):
            spec, _ = bench.hybrid_spec_of(row)
            self.assertEqual(spec["hybrid"]["initial_soc"], bench.PLUGIN_CHARGE_SUSTAINING_SOC)
        mild = [r for r in table_rows("hybrid") if bench.MILD_HYBRID_NAME in r["model"].upper()]
        self.assertGreater(len(mild), 3)
        for row in mild:
            spec, _ = bench.hybrid_spec_of(row)
            self.assertEqual(spec["hybrid"]["motor_position"], "P0")
            self.assertEqual(spec["battery"]["voltage_v"], 48.0)
            # A belt machine: far below a full hybrid's motor for the car's mass.
            self.assertLess(spec["motor"]["rated_power_kw"] / spec["vehicle"]["test_mass_kg"], 0.01)
        full = next(r for r in table_rows("hybrid") if bench.MILD_HYBRID_NAME not in r["model"].upper())
        self.assertNotIn("motor", bench.hybrid_spec_of(full)[0])  # a full hybrid's motor is generic

    def test_an_unknown_cycle_key_is_an_error_naming_the_hybrid_keys(self):
        p = subprocess.run([sys.executable, SCRIPT, "--cycles", "hybrid_us06"], capture_output=True, text=True,
                           env=dict(os.environ, LAB2ROAD="/bin/true"))
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("hybrid_us06", p.stderr)
        self.assertIn("hybrid_ftp75", p.stderr)


def markdown_sections(text):
    """### key -> the markdown table's rows under it: group name -> its cells (n, bias, std, MAE, p90)."""
    sections, key = {}, None
    for line in text.splitlines():
        if line.startswith("### "):
            key = line[4:].strip()
            sections[key] = {}
        elif key and line.startswith("| ") and not line.startswith("| group"):
            cells = [c.strip() for c in line.strip("|").split("|")]
            sections[key].setdefault(cells[0], cells[1:])
    return sections


@unittest.skipUnless(os.environ.get("LAB2ROAD"), "needs LAB2ROAD, the lab2road binary (ctest sets it)")
class MarkdownOutput(unittest.TestCase):
    def test_markdown_has_a_section_per_scored_key_with_the_json_figures(self):
        # A small table of every kind the bench scores: two conventional, four hybrid (two plug-ins),
        # two battery-electric rows, the columns of both tables.
        with open(bench.DEFAULT_TABLE, newline="") as f:
            main = list(csv.DictReader(f))
        electric_table = os.path.join(os.path.dirname(bench.DEFAULT_TABLE), "epa_electric_cars_2022_dev.csv")
        with open(electric_table, newline="") as f:
            electric = list(csv.DictReader(f))
        pick = lambda rows, pt, k: [r for r in rows if r["powertrain"] == pt][:k]
        rows = pick(main, "conventional", 2) + pick(main, "hybrid", 2) + pick(main, "plugin_hybrid", 2) + \
            pick(electric, "bev", 2)
        columns = list(dict.fromkeys(list(main[0]) + list(electric[0])))
        with tempfile.TemporaryDirectory() as tmp:
            table, md_path = os.path.join(tmp, "table.csv"), os.path.join(tmp, "bench.md")
            with open(table, "w", newline="") as f:
                w = csv.DictWriter(f, fieldnames=columns, restval="")
                w.writeheader()
                w.writerows(rows)
            p = subprocess.run([sys.executable, SCRIPT, "--table", table, "--jobs", "2", "--markdown", md_path,
                                "--cycles", "ftp75,hwfet,hybrid_ftp75,hybrid_hwfet"],
                               capture_output=True, text=True, timeout=600)
            self.assertEqual(p.returncode, 0, p.stderr)
            summary = json.loads(p.stdout.strip().splitlines()[-1])
            with open(md_path) as f:
                sections = markdown_sections(f.read())
        keys = ("ftp75", "hwfet", "hybrid_ftp75", "hybrid_hwfet", "bev_udds", "bev_hwfet")
        for key in keys:
            self.assertIn(key, summary)
            self.assertIn(key, sections, f"--markdown has no section for {key}")
            n, bias, _, mae, _ = sections[key]["all"]
            self.assertGreater(summary[key]["n"], 0, key)
            self.assertEqual(int(n), summary[key]["n"], key)
            self.assertAlmostEqual(float(mae), summary[key]["mae_pct"], delta=0.051, msg=key)
            self.assertAlmostEqual(float(bias), summary[key]["bias_pct"], delta=0.051, msg=key)
        for key in ("hybrid_ftp75", "hybrid_hwfet"):  # split by powertrain, as the JSON is
            for powertrain, figures in summary[key]["by_powertrain"].items():
                self.assertEqual(int(sections[key][powertrain][0]), figures["n"], (key, powertrain))


if __name__ == "__main__":
    unittest.main()
