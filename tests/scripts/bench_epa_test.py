#!/usr/bin/env python3
"""Tests scripts/bench-epa's hybrid specs: each hybrid row of the EPA table becomes a spec of its
powertrain, with what the table gives and nothing it could not take (docs/validation.md).

Run: /usr/bin/python3 tests/scripts/bench_epa_test.py
"""
import csv, importlib.machinery, importlib.util, os, subprocess, sys, unittest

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


if __name__ == "__main__":
    unittest.main()
