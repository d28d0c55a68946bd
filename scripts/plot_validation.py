#!/usr/bin/env python3
"""Draws the plots of a validation report written by `lab2road validate --report REPORT_DIR`.

Usage: scripts/plot_validation.py REPORT_DIR   (needs matplotlib: /usr/bin/python3 has it)

Reads REPORT_DIR/validation.json and the per-trip <stem>.timeseries.csv it names, and writes into REPORT_DIR:
- <stem>.png: panels sharing the time axis, as Figs. 5-12 of Tsiakmakis et al. 2019 ("From lab-to-road &
  vice-versa", Energy 169): speed; CO2 rate, engine speed and coolant temperature, measured vs simulated;
  the cumulative CO2 error (simulated - measured, g and % of measured). A panel whose measured column is
  entirely empty is left out, except CO2, whose simulated rate is always drawn (and then no error panel).
- scatter.png: simulated vs measured g/km per trip (and per bag where there are bags), 1:1 and +-3 % lines.
- bags_<stem>.png: measured vs simulated g/km per phase, for a trip with bags.
Every file is written atomically (a temporary file in REPORT_DIR, then a rename); one line is printed per file.
Exit code 2, with a message naming the file, when validation.json is missing or malformed or a timeseries
file is missing or malformed.
"""
import argparse, csv, json, math, os, sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plot_common  # noqa: E402  (beside this script)
from plot_common import BadInput, is_number  # noqa: E402

PROG = "plot_validation.py"
plt = plot_common.pyplot(PROG)
TIMESERIES_COLUMNS = ("time_s", "speed_kmh", "co2_gps_measured", "co2_gps_simulated", "engine_speed_rpm_measured",
                      "engine_speed_rpm_simulated", "coolant_c_measured", "coolant_c_simulated")
# The cumulative error in % of the measured cumulative is noise while the measured total is small: it is drawn
# once the measured cumulative reaches this fraction of its final value.
PERCENT_FROM_FRACTION = 0.05
BAND_PCT = 3.0  # the +- band of the scatter plot
MEASURED_STYLE = dict(color="black", linewidth=0.9, label="measured")
SIMULATED_STYLE = dict(color="tab:red", linewidth=0.9, alpha=0.85, label="simulated")
DPI = 120


def fail(message):
    plot_common.fail(PROG, message)


# --- reading -----------------------------------------------------------------------------------------------------



def get_number(obj, key, where, path, nullable):
    if key not in obj:
        raise BadInput(f"{path}: {where}.{key}: missing")
    value = obj[key]
    if value is None and nullable:
        return None
    if not is_number(value):
        expected = "a number or null" if nullable else "a number"
        raise BadInput(f"{path}: {where}.{key}: expected {expected}, got {json.dumps(value)}")
    return float(value)


def get_string(obj, key, where, path):
    value = obj.get(key)
    if not isinstance(value, str) or not value:
        raise BadInput(f"{path}: {where}.{key}: expected a non-empty string, got {json.dumps(value)}")
    return value


def read_report(report_dir):
    path = os.path.join(report_dir, "validation.json")
    report = plot_common.read_json_object(path, f"is {report_dir} the directory given to lab2road validate --report?")
    if not isinstance(report.get("trips"), list):
        raise BadInput(f"{path}: trips: expected a list")
    vehicle = report.get("vehicle")
    if not isinstance(vehicle, str):
        raise BadInput(f"{path}: vehicle: expected a string, got {json.dumps(vehicle)}")
    trips = []
    for i, t in enumerate(report["trips"]):
        where = f"trips[{i}]"
        if not isinstance(t, dict):
            raise BadInput(f"{path}: {where}: expected an object")
        trip = {"name": get_string(t, "name", where, path), "timeseries": get_string(t, "timeseries", where, path)}
        if "/" in trip["name"] or "\\" in trip["name"] or trip["name"] in (".", ".."):
            raise BadInput(f"{path}: {where}.name: expected a file stem, got {json.dumps(trip['name'])}")
        trip["simulated_gkm"] = get_number(t, "simulated_gkm", where, path, nullable=False)
        for key in ("measured_gkm", "error_pct", "co2_rate_mae_gps", "engine_speed_mae_rpm", "coolant_mae_c"):
            trip[key] = get_number(t, key, where, path, nullable=True)
        bags = t.get("bags", [])
        if not isinstance(bags, list):
            raise BadInput(f"{path}: {where}.bags: expected a list")
        trip["bags"] = []
        for j, b in enumerate(bags):
            bwhere = f"{where}.bags[{j}]"
            if not isinstance(b, dict):
                raise BadInput(f"{path}: {bwhere}: expected an object")
            trip["bags"].append({"phase": get_string(b, "phase", bwhere, path),
                                 "measured_gkm": get_number(b, "measured_gkm", bwhere, path, nullable=False),
                                 "simulated_gkm": get_number(b, "simulated_gkm", bwhere, path, nullable=False)})
        trips.append(trip)
    names = [t["name"] for t in trips]
    for name in names:
        if names.count(name) > 1:
            raise BadInput(f"{path}: trips: the name {json.dumps(name)} appears twice (its plots would overwrite)")
    summary = report.get("summary") if isinstance(report.get("summary"), dict) else {}
    return {"vehicle": vehicle, "trips": trips, "summary": summary}


def parse_cell(text):
    """A float, or NaN for an empty (not measured) or non-finite cell; None when not a number."""
    text = text.strip()
    if not text:
        return math.nan
    try:
        value = float(text)
    except ValueError:
        return None
    return value if math.isfinite(value) else math.nan


def read_timeseries(path):
    try:
        f = open(path, newline="", encoding="utf-8")
    except FileNotFoundError:
        raise BadInput(f"{path}: missing (named by validation.json)")
    except OSError as e:
        raise BadInput(f"{path}: cannot be read: {e}")
    with f:
        reader = csv.reader(f)
        header = [h.strip() for h in next(reader, [])]
        missing = [c for c in TIMESERIES_COLUMNS if c not in header]
        if missing:
            raise BadInput(f"{path}: line 1: header lacks {', '.join(missing)} "
                           f"(expected {','.join(TIMESERIES_COLUMNS)})")
        index = {c: header.index(c) for c in TIMESERIES_COLUMNS}
        columns = {c: [] for c in TIMESERIES_COLUMNS}
        for row in reader:
            line = reader.line_num
            if not row or all(not cell.strip() for cell in row):
                continue
            if len(row) < len(header):
                raise BadInput(f"{path}: line {line}: {len(row)} cells, expected {len(header)}")
            for c, k in index.items():
                value = parse_cell(row[k])
                if value is None:
                    raise BadInput(f"{path}: line {line}, column {c}: expected a number or nothing, got {row[k]!r}")
                columns[c].append(value)
            t = columns["time_s"]
            if math.isnan(t[-1]):
                raise BadInput(f"{path}: line {line}, column time_s: missing")
            if len(t) > 1 and t[-1] < t[-2]:
                raise BadInput(f"{path}: line {line}, column time_s: {t[-1]} s is before the previous {t[-2]} s")
    if not columns["time_s"]:
        raise BadInput(f"{path}: no samples after the header")
    return columns


# --- drawing -----------------------------------------------------------------------------------------------------

def has_values(values):
    return any(not math.isnan(v) for v in values)


def cumulative_g(time_s, measured_gps, simulated_gps):
    """Cumulative measured and simulated CO2 (g), trapezoidal, over the intervals where both rates are known at
    both ends, so that a gap in the measurement leaves out the same time from both."""
    cum_measured, cum_simulated = [0.0], [0.0]
    for i in range(1, len(time_s)):
        dt = time_s[i] - time_s[i - 1]
        ends = (measured_gps[i - 1], measured_gps[i], simulated_gps[i - 1], simulated_gps[i])
        known = not any(math.isnan(v) for v in ends)
        cum_measured.append(cum_measured[-1] + (0.5 * dt * (ends[0] + ends[1]) if known else 0.0))
        cum_simulated.append(cum_simulated[-1] + (0.5 * dt * (ends[2] + ends[3]) if known else 0.0))
    return cum_measured, cum_simulated


def label_with(base, value, fmt, unit):
    return base if value is None else f"{base} (MAE {value:{fmt}} {unit})"


def draw_pair(ax, time_s, measured, simulated, ylabel, mae, mae_fmt, mae_unit):
    if has_values(measured):
        ax.plot(time_s, measured, **MEASURED_STYLE)
    ax.plot(time_s, simulated, **dict(SIMULATED_STYLE, label=label_with("simulated", mae, mae_fmt, mae_unit)))
    ax.set_ylabel(ylabel)
    outside_legend(ax)


def outside_legend(ax, handles=None):
    """A legend above the panel's right end, off the data."""
    kwargs = {} if handles is None else {"handles": handles}
    ax.legend(loc="lower right", bbox_to_anchor=(1.0, 1.0), fontsize="small", ncol=4, frameon=False,
              borderaxespad=0.1, handlelength=1.5, **kwargs)


def trip_title(vehicle, trip):
    parts = []
    if trip["measured_gkm"] is not None:
        parts.append(f"measured {trip['measured_gkm']:.1f} g/km")
    parts.append(f"simulated {trip['simulated_gkm']:.1f} g/km")
    if trip["error_pct"] is not None:
        parts.append(f"error {trip['error_pct']:+.1f} %")
    return f"{trip['name']}  ({vehicle})\n" + ", ".join(parts)


def plot_trip(vehicle, trip, ts):
    time_s = ts["time_s"]
    panels = ["speed", "co2"]
    if has_values(ts["engine_speed_rpm_measured"]):
        panels.append("engine")
    if has_values(ts["coolant_c_measured"]):
        panels.append("coolant")
    co2_measured = has_values(ts["co2_gps_measured"])
    if co2_measured:
        panels.append("cumulative")
    fig, axes = plt.subplots(len(panels), 1, sharex=True, figsize=(11, 1.1 + 2.1 * len(panels)), squeeze=False,
                             layout="constrained")
    axes = [a[0] for a in axes]
    for ax, panel in zip(axes, panels):
        ax.grid(True, linewidth=0.4, alpha=0.5)
        if panel == "speed":
            ax.plot(time_s, ts["speed_kmh"], color="tab:blue", linewidth=0.9)
            ax.set_ylabel("speed (km/h)")
        elif panel == "co2":
            draw_pair(ax, time_s, ts["co2_gps_measured"], ts["co2_gps_simulated"], "CO2 rate (g/s)",
                      trip["co2_rate_mae_gps"], ".2f", "g/s")
        elif panel == "engine":
            draw_pair(ax, time_s, ts["engine_speed_rpm_measured"], ts["engine_speed_rpm_simulated"],
                      "engine speed (rpm)", trip["engine_speed_mae_rpm"], ".0f", "rpm")
        elif panel == "coolant":
            draw_pair(ax, time_s, ts["coolant_c_measured"], ts["coolant_c_simulated"], "coolant (°C)",
                      trip["coolant_mae_c"], ".1f", "°C")
        elif panel == "cumulative":
            draw_cumulative(ax, time_s, ts["co2_gps_measured"], ts["co2_gps_simulated"])
    axes[-1].set_xlabel("time (s)")
    if time_s[-1] > time_s[0]:
        axes[-1].set_xlim(time_s[0], time_s[-1])
    fig.suptitle(trip_title(vehicle, trip), fontsize="medium")
    fig.align_ylabels(axes)
    return fig


def draw_cumulative(ax, time_s, measured_gps, simulated_gps):
    cum_measured, cum_simulated = cumulative_g(time_s, measured_gps, simulated_gps)
    error_g = [s - m for s, m in zip(cum_simulated, cum_measured)]
    ax.axhline(0.0, color="0.5", linewidth=0.6)
    line_g, = ax.plot(time_s, error_g, color="tab:purple", linewidth=1.0, label="simulated − measured (g)")
    ax.set_ylabel("cum. CO2 error (g)")
    handles = [line_g]
    threshold_g = PERCENT_FROM_FRACTION * cum_measured[-1]
    if cum_measured[-1] > 0.0:
        error_pct = [100.0 * e / m if m >= threshold_g and m > 0.0 else math.nan
                     for e, m in zip(error_g, cum_measured)]
        right = ax.twinx()
        line_pct, = right.plot(time_s, error_pct, color="tab:green", linewidth=1.0, linestyle="--",
                               label="% of measured cumulative")
        right.set_ylabel("cum. CO2 error (%)")
        # Both axes put zero at the same height, so the one zero line serves both.
        align_zero(ax, right)
        handles.append(line_pct)
        end = f"end: {error_g[-1]:+.1f} g, {100.0 * error_g[-1] / cum_measured[-1]:+.1f} % of {cum_measured[-1]:.0f} g"
    else:
        end = f"end: {error_g[-1]:+.1f} g"
    outside_legend(ax, handles)
    ax.set_title(end, loc="left", fontsize="small")


def align_zero(ax_left, ax_right):
    """Sets both y ranges so that 0 is at the same height and each range still holds its data."""
    lo1, hi1 = ax_left.get_ylim()
    lo2, hi2 = ax_right.get_ylim()
    lo1, hi1, lo2, hi2 = min(lo1, 0.0), max(hi1, 0.0), min(lo2, 0.0), max(hi2, 0.0)
    if hi1 - lo1 <= 0.0 or hi2 - lo2 <= 0.0:
        return
    below = max(-lo1 / (hi1 - lo1), -lo2 / (hi2 - lo2))  # the fraction of the height under zero
    above = 1.0 - below
    if below <= 0.0:
        ax_left.set_ylim(0.0, hi1)
        ax_right.set_ylim(0.0, hi2)
    elif above <= 0.0:
        ax_left.set_ylim(lo1, 0.0)
        ax_right.set_ylim(lo2, 0.0)
    else:
        scale1 = max(hi1 / above, -lo1 / below)
        scale2 = max(hi2 / above, -lo2 / below)
        ax_left.set_ylim(-below * scale1, above * scale1)
        ax_right.set_ylim(-below * scale2, above * scale2)


def plot_scatter(report):
    fig, ax = plt.subplots(figsize=(6.5, 6.5))
    trips = [t for t in report["trips"] if t["measured_gkm"] is not None]
    bags = [(t["name"], b) for t in report["trips"] for b in t["bags"]]
    values = [t["measured_gkm"] for t in trips] + [t["simulated_gkm"] for t in trips]
    values += [b["measured_gkm"] for _, b in bags] + [b["simulated_gkm"] for _, b in bags]
    if values:
        lo, hi = min(values), max(values)
        pad = max(0.06 * (hi - lo), 0.05 * hi, 1.0)
        lo, hi = max(0.0, lo - pad), hi + pad
    else:
        lo, hi = 0.0, 300.0
        ax.text(0.5, 0.5, "no trip with a measured g/km", transform=ax.transAxes, ha="center", va="center")
    ax.plot([lo, hi], [lo, hi], color="0.2", linewidth=1.0, label="1:1")
    for sign, style in ((1.0, "--"), (-1.0, "--")):
        factor = 1.0 + sign * BAND_PCT / 100.0
        ax.plot([lo, hi], [lo * factor, hi * factor], color="0.5", linewidth=0.8, linestyle=style,
                label=f"±{BAND_PCT:g} %" if sign > 0 else None)
    if bags:
        ax.scatter([b["measured_gkm"] for _, b in bags], [b["simulated_gkm"] for _, b in bags], marker="s",
                   facecolors="none", edgecolors="tab:orange", s=36, label="bags (phases)", zorder=3)
    if trips:
        ax.scatter([t["measured_gkm"] for t in trips], [t["simulated_gkm"] for t in trips], marker="o",
                   color="tab:blue", s=40, label="trips", zorder=4)
        if len(trips) <= 20:
            for t in trips:
                ax.annotate(t["name"], (t["measured_gkm"], t["simulated_gkm"]), xytext=(5, -10),
                            textcoords="offset points", fontsize="x-small")
    ax.set_xlim(lo, hi)
    ax.set_ylim(lo, hi)
    ax.set_aspect("equal", adjustable="box")
    ax.set_xlabel("measured CO2 (g/km)")
    ax.set_ylabel("simulated CO2 (g/km)")
    ax.grid(True, linewidth=0.4, alpha=0.5)
    ax.legend(loc="upper left", fontsize="small")
    ax.set_title(f"{report['vehicle']}: simulated vs measured CO2", fontsize="medium")
    summary = summary_text(report["summary"])
    if summary:
        ax.text(0.98, 0.02, summary, transform=ax.transAxes, ha="right", va="bottom", fontsize="small",
                bbox=dict(facecolor="white", edgecolor="0.7", alpha=0.9))
    fig.tight_layout()
    return fig


def summary_text(summary):
    lines = []
    if is_number(summary.get("trips")):
        lines.append(f"trips: {summary['trips']}")
    for key, label in (("mean_error_pct", "mean error"), ("std_error_pct", "std of error"),
                       ("mae_pct", "mean abs. error"), ("std_abs_error_pct", "std of abs. error")):
        if is_number(summary.get(key)):
            lines.append(f"{label}: {summary[key]:.2f} %")
    return "\n".join(lines)


def plot_bags(vehicle, trip):
    bags = trip["bags"]
    fig, ax = plt.subplots(figsize=(max(5.0, 1.3 * len(bags) + 2.0), 4.2))
    xs = list(range(len(bags)))
    width = 0.38
    ax.bar([x - width / 2 for x in xs], [b["measured_gkm"] for b in bags], width, color="0.35", label="measured")
    ax.bar([x + width / 2 for x in xs], [b["simulated_gkm"] for b in bags], width, color="tab:red", alpha=0.85,
           label="simulated")
    for x, b in zip(xs, bags):
        if b["measured_gkm"] > 0.0:
            error = 100.0 * (b["simulated_gkm"] - b["measured_gkm"]) / b["measured_gkm"]
            top = max(b["measured_gkm"], b["simulated_gkm"])
            ax.annotate(f"{error:+.1f} %", (x, top), xytext=(0, 3), textcoords="offset points", ha="center",
                        fontsize="small")
    ax.set_xticks(xs)
    ax.set_xticklabels([b["phase"] for b in bags])
    ax.set_ylabel("CO2 (g/km)")
    ax.set_ylim(0.0, 1.12 * max(max(b["measured_gkm"], b["simulated_gkm"]) for b in bags) or 1.0)
    ax.grid(True, axis="y", linewidth=0.4, alpha=0.5)
    outside_legend(ax)
    ax.set_title(f"{trip['name']} ({vehicle}): CO2 per phase", fontsize="medium", loc="left")
    fig.tight_layout()
    return fig


# --- writing -----------------------------------------------------------------------------------------------------

def save_atomically(fig, path):
    plot_common.save_atomically(fig, path, DPI)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("report_dir", metavar="REPORT_DIR", help="the directory given to lab2road validate --report")
    args = ap.parse_args()
    try:
        report = read_report(args.report_dir)
        # Read every timeseries first, so that a bad file fails the run before any plot is written.
        series = [read_timeseries(os.path.join(args.report_dir, t["timeseries"])) for t in report["trips"]]
    except BadInput as e:
        fail(str(e))
    for trip, ts in zip(report["trips"], series):
        save_atomically(plot_trip(report["vehicle"], trip, ts), os.path.join(args.report_dir, trip["name"] + ".png"))
    save_atomically(plot_scatter(report), os.path.join(args.report_dir, "scatter.png"))
    for trip in report["trips"]:
        if trip["bags"]:
            save_atomically(plot_bags(report["vehicle"], trip),
                            os.path.join(args.report_dir, f"bags_{trip['name']}.png"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
