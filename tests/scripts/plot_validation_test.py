#!/usr/bin/env python3
"""Tests scripts/plot_validation.py on a synthetic report directory, as `lab2road validate --report` writes one.

Run: /usr/bin/python3 tests/scripts/plot_validation_test.py   (the script under test runs with the same Python)
"""
import json, math, os, random, shutil, struct, subprocess, sys, tempfile, unittest

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts", "plot_validation.py")
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
MIN_PNG_BYTES = 10_000
HEADER = ("time_s,speed_kmh,co2_gps_measured,co2_gps_simulated,engine_speed_rpm_measured,"
          "engine_speed_rpm_simulated,coolant_c_measured,coolant_c_simulated")


def synthetic_trip(seed, duration_s, measure_engine, measure_coolant, measure_co2=True, bias=1.02):
    """Rows of a 1 Hz trip: stop-and-go speed, a CO2 rate that grows with the tractive power, the simulation
    off by the factor bias, with noise; measured engine speed and coolant only when asked. Returns (rows, measured_gkm,
    simulated_gkm); the measured CO2 has a 20 s gap, as a PEMS drop-out."""
    rng = random.Random(seed)
    rows, speed_kmh, distance_km, measured_g, simulated_g = [], 0.0, 0.0, 0.0, 0.0
    for t in range(duration_s):
        target_kmh = 25.0 + 20.0 * math.sin(t / 90.0) + 30.0 * max(0.0, math.sin(t / 400.0))
        stop = (t % 150) < 15
        speed_kmh = max(0.0, speed_kmh + (-6.0 if stop else max(-4.0, min(3.0, 0.1 * (target_kmh - speed_kmh)))))
        accel_mps2 = 0.0 if t == 0 else (speed_kmh - rows[-1][1]) / 3.6
        power_kw = max(0.0, (1300.0 * accel_mps2 + 150.0 + 0.4 * (speed_kmh / 3.6) ** 2) * speed_kmh / 3.6 / 1000)
        co2_measured = 0.45 + 0.75 * power_kw + rng.gauss(0.0, 0.08)
        co2_simulated = bias * (0.45 + 0.75 * power_kw) + rng.gauss(0.0, 0.05)
        rpm_simulated = 800.0 + 38.0 * (speed_kmh % 40.0)
        coolant_simulated = 90.0 - 70.0 * math.exp(-t / 420.0)
        gap = 600 <= t < 620
        co2_m = "" if gap or not measure_co2 else f"{co2_measured:.4f}"
        rpm_m = f"{rpm_simulated + rng.gauss(0.0, 60.0):.1f}" if measure_engine else ""
        coolant_m = f"{coolant_simulated + 2.0 + rng.gauss(0.0, 0.3):.2f}" if measure_coolant else ""
        rows.append((t, speed_kmh, co2_m, co2_simulated, rpm_m, rpm_simulated, coolant_m, coolant_simulated))
        distance_km += speed_kmh / 3600.0
        measured_g += co2_measured
        simulated_g += co2_simulated
    return rows, measured_g / distance_km, simulated_g / distance_km


def write_timeseries(path, rows):
    with open(path, "w", encoding="utf-8") as f:
        f.write(HEADER + "\n")
        for t, v, co2_m, co2_s, rpm_m, rpm_s, cool_m, cool_s in rows:
            f.write(f"{t},{v:.3f},{co2_m},{co2_s:.4f},{rpm_m},{rpm_s:.1f},{cool_m},{cool_s:.2f}\n")


def trip_entry(name, measured_gkm, simulated_gkm, bags=(), measured_engine=True, measured_coolant=True):
    error_pct = None if measured_gkm is None else 100.0 * (simulated_gkm - measured_gkm) / measured_gkm
    return {"file": f"/data/trips/{name}.csv", "name": name, "timeseries": f"{name}.timeseries.csv",
            "measured_gkm": measured_gkm, "simulated_gkm": simulated_gkm, "error_pct": error_pct,
            "co2_rate_mae_gps": None if measured_gkm is None else 0.09,
            "engine_speed_mae_rpm": 52.0 if measured_engine else None,
            "coolant_mae_c": 2.1 if measured_coolant else None, "bags": list(bags)}


def write_report(report_dir, trips):
    errors = [t["error_pct"] for t in trips if t["error_pct"] is not None]
    mean = sum(errors) / len(errors) if errors else None
    mae = sum(map(abs, errors)) / len(errors) if errors else None
    summary = {"mean_error_pct": mean, "std_error_pct": None, "mae_pct": mae, "std_abs_error_pct": None,
               "trips": len(trips)}
    with open(os.path.join(report_dir, "validation.json"), "w", encoding="utf-8") as f:
        json.dump({"vehicle": "synthetic_petrol", "trips": trips, "summary": summary}, f, indent=2)


def build_report(report_dir):
    """Two trips: 'road' measures everything, 'lab' measures only CO2 (no engine speed, no coolant) and has bags."""
    rows, measured, simulated = synthetic_trip(1, 1800, measure_engine=True, measure_coolant=True)
    write_timeseries(os.path.join(report_dir, "road.timeseries.csv"), rows)
    road = trip_entry("road", measured, simulated)
    rows, measured, simulated = synthetic_trip(2, 1800, measure_engine=False, measure_coolant=False, bias=0.985)
    write_timeseries(os.path.join(report_dir, "lab.timeseries.csv"), rows)
    bags = [{"phase": p, "measured_gkm": m, "simulated_gkm": m * f}
            for p, m, f in (("low", 210.0, 1.04), ("medium", 150.0, 0.99), ("high", 131.0, 1.01),
                            ("extra_high", 158.0, 1.025))]
    lab = trip_entry("lab", measured, simulated, bags, measured_engine=False, measured_coolant=False)
    write_report(report_dir, [road, lab])


def run_script(report_dir):
    return subprocess.run([sys.executable, SCRIPT, report_dir], capture_output=True, text=True, timeout=300)


def png_height_px(path):
    with open(path, "rb") as f:
        head = f.read(24)
    return struct.unpack(">I", head[20:24])[0]  # IHDR: width at 16, height at 20


class PlotValidationTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="plot_validation_test.")
        self.addCleanup(shutil.rmtree, self.dir)
        build_report(self.dir)

    def assert_png(self, path):
        self.assertTrue(os.path.isfile(path), path)
        with open(path, "rb") as f:
            self.assertEqual(f.read(8), PNG_SIGNATURE, path)
        self.assertGreater(os.path.getsize(path), MIN_PNG_BYTES, path)

    def pngs(self):
        return sorted(n for n in os.listdir(self.dir) if n.endswith(".png"))

    def test_writes_trip_scatter_and_bag_plots_and_prints_each(self):
        result = run_script(self.dir)
        self.assertEqual(result.returncode, 0, result.stderr)
        expected = ["bags_lab.png", "lab.png", "road.png", "scatter.png"]
        self.assertEqual(self.pngs(), expected)
        for name in expected:
            self.assert_png(os.path.join(self.dir, name))
        printed = sorted(os.path.basename(line) for line in result.stdout.splitlines())
        self.assertEqual(printed, expected)
        # Atomic writes leave no temporary file behind.
        inputs = ["lab.timeseries.csv", "road.timeseries.csv", "validation.json"]
        self.assertEqual(sorted(os.listdir(self.dir)), sorted(expected + inputs))

    def test_panels_without_measurement_are_left_out(self):
        self.assertEqual(run_script(self.dir).returncode, 0)
        # road: speed, CO2, engine speed, coolant, cumulative error; lab: speed, CO2, cumulative error.
        self.assertLess(png_height_px(os.path.join(self.dir, "lab.png")),
                        png_height_px(os.path.join(self.dir, "road.png")))

    def test_trip_without_measured_co2_still_draws_the_simulated_rate(self):
        rows, _, simulated = synthetic_trip(3, 900, measure_engine=False, measure_coolant=False, measure_co2=False)
        write_timeseries(os.path.join(self.dir, "sim_only.timeseries.csv"), rows)
        with open(os.path.join(self.dir, "validation.json"), encoding="utf-8") as f:
            report = json.load(f)
        report["trips"].append(trip_entry("sim_only", None, simulated, measured_engine=False, measured_coolant=False))
        with open(os.path.join(self.dir, "validation.json"), "w", encoding="utf-8") as f:
            json.dump(report, f)
        result = run_script(self.dir)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assert_png(os.path.join(self.dir, "sim_only.png"))
        # speed and CO2 only: no cumulative error panel without a measurement.
        self.assertLess(png_height_px(os.path.join(self.dir, "sim_only.png")),
                        png_height_px(os.path.join(self.dir, "lab.png")))

    def assert_bad_input(self, named_file, also=None):
        result = run_script(self.dir)
        self.assertEqual(result.returncode, 2, result.stderr)
        self.assertIn(named_file, result.stderr)
        if also:
            self.assertIn(also, result.stderr)
        self.assertEqual(self.pngs(), [], "no plot is written from bad input")

    def test_malformed_json_exits_2_naming_the_file(self):
        path = os.path.join(self.dir, "validation.json")
        with open(path, "w", encoding="utf-8") as f:
            f.write('{"vehicle": "x", "trips": [')
        self.assert_bad_input(path)

    def test_wrong_type_in_json_exits_2_naming_file_and_key(self):
        path = os.path.join(self.dir, "validation.json")
        with open(path, encoding="utf-8") as f:
            report = json.load(f)
        report["trips"][1]["simulated_gkm"] = "151.2"
        with open(path, "w", encoding="utf-8") as f:
            json.dump(report, f)
        self.assert_bad_input(path, "trips[1].simulated_gkm")

    def test_missing_json_exits_2_naming_the_file(self):
        path = os.path.join(self.dir, "validation.json")
        os.remove(path)
        self.assert_bad_input(path)

    def test_missing_timeseries_exits_2_naming_the_file(self):
        path = os.path.join(self.dir, "lab.timeseries.csv")
        os.remove(path)
        self.assert_bad_input(path)

    def test_bad_timeseries_cell_exits_2_naming_file_line_and_column(self):
        path = os.path.join(self.dir, "road.timeseries.csv")
        with open(path, encoding="utf-8") as f:
            lines = f.read().splitlines()
        cells = lines[5].split(",")
        cells[3] = "1;5"  # not a number
        lines[5] = ",".join(cells)
        with open(path, "w", encoding="utf-8") as f:
            f.write("\n".join(lines) + "\n")
        self.assert_bad_input(path, "line 6, column co2_gps_simulated")


if __name__ == "__main__":
    unittest.main()
