#!/usr/bin/env python3
"""Tests scripts/plot_diagnosis.py on a synthetic report directory, as `lab2road diagnose --report` writes one.

Run: /usr/bin/python3 tests/scripts/plot_diagnosis_test.py   (the script under test runs with the same Python)
"""
import json, math, os, random, shutil, subprocess, sys, tempfile, unittest

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts", "plot_diagnosis.py")
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
MIN_PNG_BYTES = 10_000
HEADER = ("trip,time_s,speed_kmh,accel_mps2,grade_pct,altitude_m,ambient_c,coolant_c,engine_load,"
          "measured_gps,before_gps,after_gps")
AC_KW_PER_K = 0.12   # the "true" effect the synthetic measurement has and the base model lacks
GPS_PER_KW = 0.23    # CO2 rate per kW of engine load (a Willans slope, petrol)
RATED_KW = 110.0
EFFECTS = (("auxiliary_load_ambient", "kW/K"), ("auxiliary_load_constant", "kW"), ("payload_mass", "kg"),
           ("rolling_resistance", "-"), ("aero_drag", "-"), ("altitude_engine", "1/km"), ("cold_start", "-"))


def moving_mean(values, width):
    out, total = [], 0.0
    for i, v in enumerate(values):
        total += v
        if i >= width:
            total -= values[i - width]
        out.append(total / min(i + 1, width))
    return out


def synthetic_trip(seed, duration_s, ambient_start_c, ambient_end_c, named=True):
    """A 1 Hz road trip whose measured CO2 rate has an A/C load growing with the ambient temperature above 20 °C;
    the base model lacks it, the diagnosed model has it (when named; else after is before). Returns the rows (rates
    as 10-s moving means, a 30 s gap in the measurement and in the grade, as a PEMS drop-out) and the trip's g/km,
    measured, before and after."""
    rng = random.Random(seed)
    speed, distance_km = 0.0, 0.0
    t_s, speed_kmh, accel, ambient, coolant, load, measured, before, after = ([] for _ in range(9))
    for t in range(duration_s):
        target = 30.0 + 25.0 * math.sin(t / 110.0) + 35.0 * max(0.0, math.sin(t / 500.0))
        previous = speed
        speed = 0.0 if (t % 180) < 12 else max(0.0, speed + max(-4.0, min(3.0, 0.12 * (target - speed))))
        a = (speed - previous) / 3.6
        power_kw = max(0.0, (1350.0 * a + 160.0 + 0.42 * (speed / 3.6) ** 2) * speed / 3.6 / 1000.0)
        amb = ambient_start_c + (ambient_end_c - ambient_start_c) * t / duration_s + rng.gauss(0.0, 0.2)
        ac_kw = AC_KW_PER_K * max(0.0, amb - 20.0)
        base_gps = 0.42 + GPS_PER_KW * power_kw
        t_s.append(float(t))
        speed_kmh.append(speed)
        accel.append(a)
        ambient.append(amb)
        coolant.append(90.0 - 68.0 * math.exp(-t / 400.0))
        load.append(power_kw / RATED_KW)
        measured.append(base_gps + GPS_PER_KW * ac_kw + rng.gauss(0.0, 0.12))
        before.append(base_gps)
        after.append(base_gps + (GPS_PER_KW * AC_KW_PER_K * 0.95 * max(0.0, amb - 20.0) if named else 0.0))
        distance_km += speed / 3600.0
    measured_gkm, before_gkm, after_gkm = (sum(r) / distance_km for r in (measured, before, after))
    measured, before, after = (moving_mean(r, 10) for r in (measured, before, after))
    rows = []
    for i in range(duration_s):
        gap = 700 <= i < 730
        rows.append((f"{t_s[i]:.1f}", f"{speed_kmh[i]:.2f}", f"{accel[i]:.3f}", "" if gap else "0.00",
                     f"{250.0 + 0.02 * i:.1f}", f"{ambient[i]:.2f}", f"{coolant[i]:.1f}", f"{load[i]:.4f}",
                     "" if gap else f"{measured[i]:.4f}", f"{before[i]:.4f}", f"{after[i]:.4f}"))
    return rows, measured_gkm, before_gkm, after_gkm


def error_pct(simulated, measured):
    return 100.0 * (simulated - measured) / measured


def build_report(report_dir, effect="auxiliary_load_ambient"):
    """Three trips at a cool, a warm and a hot ambient temperature. With effect "none", no candidate reaches the
    naming threshold and speed_kmh is listed as the most correlated condition."""
    named = effect != "none"
    trips, csv_lines = [], [HEADER]
    for seed, (name, duration_s, amb0, amb1) in enumerate((("morning_urban", 1500, 12.0, 17.0),
                                                          ("noon_motorway", 1800, 27.0, 31.0),
                                                          ("afternoon_mixed", 1700, 33.0, 36.0))):
        rows, measured, before, after = synthetic_trip(seed + 1, duration_s, amb0, amb1, named)
        csv_lines += [",".join((name,) + row) for row in rows]
        trips.append({"file": f"/data/road/{name}.csv", "name": name, "measured_gkm": measured,
                      "before_gkm": before, "after_gkm": after, "before_error_pct": error_pct(before, measured),
                      "after_error_pct": error_pct(after, measured)})
    shares = (0.81, 0.44, 0.21, 0.12, 0.05, -0.03, -0.35) if named else (0.31, 0.24, 0.11, 0.02, -0.08, -0.2, -2.4)
    strengths = (0.114, 1.9, 310.0, 0.21, 0.18, 0.05, 0.4)
    candidates = [{"effect": e, "unit": u, "strength": s, "score": 1.0 - x, "explained_share": x}
                  for (e, u), s, x in zip(EFFECTS, strengths, shares)]
    signals = [("ambient_c", "°C", -0.62), ("engine_load", "share of rated power", -0.21),
               ("speed_kmh", "km/h", -0.15)]
    if not named:
        signals = [signals[2], signals[1], signals[0]]
    conditions = [{"signal": s, "unit": u, "correlation": r,
                   "bins": [{"from": 0.0, "to": 1.0, "samples": 100, "mean_residual_gps": -0.1,
                             "relative_residual": -0.05}]} for s, u, r in signals]
    windows = [{"file": f"/data/road/{t['name']}.csv", "from_s": f, "to_s": f + 120.0, "error_g": -40.0,
                "measured_g": 400.0} for t in trips[1:] for f in (240.0, 960.0)]
    before_mae = sum(abs(t["before_error_pct"]) for t in trips) / len(trips)
    after_mae = sum(abs(t["after_error_pct"]) for t in trips) / len(trips)
    report = {"effect": effect, "strength": 0.114 if named else 0.0, "unit": "kW/K" if named else "",
              "driving_signal": "ambient_c" if named else "engine_load",
              "evidence": "Over 3 road trips the model is low on average. " + (
                  "auxiliary_load_ambient = 0.114 kW/K explains 81 % of the residual on trips it was not fitted on."
                  if named else "No candidate explains enough of it; none is named."),
              "before_mae_pct": before_mae, "after_mae_pct": after_mae,
              "trips": trips, "candidates": candidates, "conditions": conditions, "windows": windows}
    with open(os.path.join(report_dir, "report.json"), "w", encoding="utf-8") as f:
        json.dump(report, f, indent=2, ensure_ascii=False)
    with open(os.path.join(report_dir, "residuals.csv"), "w", encoding="utf-8") as f:
        f.write("\n".join(csv_lines) + "\n")


def run_script(report_dir):
    return subprocess.run([sys.executable, SCRIPT, report_dir], capture_output=True, text=True, timeout=300)


class PlotDiagnosisTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="plot_diagnosis_test.")
        self.addCleanup(shutil.rmtree, self.dir)
        build_report(self.dir)

    def assert_png(self, path):
        self.assertTrue(os.path.isfile(path), path)
        with open(path, "rb") as f:
            self.assertEqual(f.read(8), PNG_SIGNATURE, path)
        self.assertGreater(os.path.getsize(path), MIN_PNG_BYTES, path)

    def pngs(self):
        return sorted(n for n in os.listdir(self.dir) if n.endswith(".png"))

    def assert_writes(self, expected):
        result = run_script(self.dir)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(self.pngs(), sorted(expected))
        for name in expected:
            self.assert_png(os.path.join(self.dir, name))
        printed = sorted(os.path.basename(line) for line in result.stdout.splitlines())
        self.assertEqual(printed, sorted(expected))
        # Atomic writes leave no temporary file behind.
        self.assertEqual(sorted(os.listdir(self.dir)), sorted(expected + ["report.json", "residuals.csv"]))

    def test_named_effect_plots_against_its_driving_signal(self):
        self.assert_writes(["candidates.png", "cumulative_error.png", "residual_vs_ambient_c.png"])

    def test_no_effect_plots_against_the_most_correlated_condition(self):
        build_report(self.dir, effect="none")  # driving_signal engine_load, conditions[0] speed_kmh
        self.assert_writes(["candidates.png", "cumulative_error.png", "residual_vs_speed_kmh.png"])

    def assert_bad_input(self, named_file, also=None):
        result = run_script(self.dir)
        self.assertEqual(result.returncode, 2, result.stderr)
        self.assertIn(named_file, result.stderr)
        if also:
            self.assertIn(also, result.stderr)
        self.assertEqual(self.pngs(), [], "no plot is written from bad input")

    def test_malformed_json_exits_2_naming_the_file(self):
        path = os.path.join(self.dir, "report.json")
        with open(path, "w", encoding="utf-8") as f:
            f.write('{"effect": "payload_mass", "trips": [')
        self.assert_bad_input(path, "line 1")

    def test_wrong_type_in_json_exits_2_naming_file_and_key(self):
        path = os.path.join(self.dir, "report.json")
        with open(path, encoding="utf-8") as f:
            report = json.load(f)
        report["candidates"][2]["explained_share"] = "21 %"
        with open(path, "w", encoding="utf-8") as f:
            json.dump(report, f)
        self.assert_bad_input(path, "candidates[2].explained_share")

    def test_unknown_driving_signal_exits_2_naming_the_key(self):
        path = os.path.join(self.dir, "report.json")
        with open(path, encoding="utf-8") as f:
            report = json.load(f)
        report["driving_signal"] = "ambient_k"
        with open(path, "w", encoding="utf-8") as f:
            json.dump(report, f)
        self.assert_bad_input(path, "driving_signal")

    def test_missing_json_exits_2_naming_the_file(self):
        path = os.path.join(self.dir, "report.json")
        os.remove(path)
        self.assert_bad_input(path)

    def test_missing_residuals_exits_2_naming_the_file(self):
        path = os.path.join(self.dir, "residuals.csv")
        os.remove(path)
        self.assert_bad_input(path)

    def rewrite_residual_line(self, number, column, text):
        path = os.path.join(self.dir, "residuals.csv")
        with open(path, encoding="utf-8") as f:
            lines = f.read().splitlines()
        cells = lines[number - 1].split(",")
        cells[HEADER.split(",").index(column)] = text
        lines[number - 1] = ",".join(cells)
        with open(path, "w", encoding="utf-8") as f:
            f.write("\n".join(lines) + "\n")
        return path

    def test_bad_residual_cell_exits_2_naming_file_line_and_column(self):
        path = self.rewrite_residual_line(6, "after_gps", "1;5")  # not a number
        self.assert_bad_input(path, "line 6, column after_gps")

    def test_residual_row_of_an_unknown_trip_exits_2_naming_the_line(self):
        path = self.rewrite_residual_line(9, "trip", "evening_urban")
        self.assert_bad_input(path, "line 9, column trip")


if __name__ == "__main__":
    unittest.main()
