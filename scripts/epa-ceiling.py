#!/usr/bin/python3
"""How far can a correction that depends only on the spec features lower lab2road's EPA error?

Usage (docs/validation.md, "How far a spec-only correction gets"; about 40 min on one core):
  LAB2ROAD=build/lab2road scripts/bench-epa --rows /tmp/epa-rows.csv
  scripts/epa-ceiling.py /tmp/epa-rows.csv        # needs python3-sklearn (apt-get install python3-sklearn)

Input: the per-vehicle CSV written by `scripts/bench-epa --rows` (default /tmp/epa-rows.csv).
Target per cycle: e = log(sim / meas). A model predicts e-hat from the spec features; the corrected
prediction is sim * exp(-e-hat), scored as corrected / meas - 1 in %. Everything reported is held out:
5-fold KFold over vehicles (shuffle, random_state=0); hyper-parameters are chosen by an inner 5-fold
CV on the training folds only (nested). The "all grid points" lines are the outer-CV score of every
fixed configuration, i.e. best-of-grid is optimistic (chosen on the held-out folds) and is shown
only as an upper bound.
"""
import csv, math, sys, warnings
import numpy as np

try:
    import sklearn  # noqa: F401  (Debian: python3-sklearn; not needed by anything else in lab2road)
except ImportError:
    sys.exit("epa-ceiling.py: needs scikit-learn: apt-get install python3-sklearn")
from sklearn.model_selection import KFold, GroupKFold, GridSearchCV
from sklearn.linear_model import LinearRegression, RidgeCV, QuantileRegressor
from sklearn.ensemble import HistGradientBoostingRegressor, GradientBoostingRegressor, RandomForestRegressor
from sklearn.neighbors import KNeighborsRegressor
from sklearn.pipeline import make_pipeline
from sklearn.preprocessing import StandardScaler

warnings.filterwarnings("ignore")
PATH = sys.argv[1] if len(sys.argv) > 1 else "/tmp/epa-rows.csv"
CYC = ("ftp75", "hwfet")
R = list(csv.DictReader(open(PATH)))
N = len(R)


def f(r, k):
    return float(r[k]) if r[k] != "" else math.nan


def features(r):
    """Spec features only (those bench-epa puts into the spec), plus simple combinations."""
    m, f0, f1, f2 = f(r, "etw_kg"), f(r, "f0_N"), f(r, "f1_N_per_kmh"), f(r, "f2_N_per_kmh2")
    disp, kw = f(r, "displacement_l"), f(r, "rated_hp") * 0.7457
    cyl = f(r, "cylinders")
    cyl_missing = math.isnan(cyl)
    if cyl_missing:
        cyl = max(3.0, round(disp / 0.5))
    gears = f(r, "gears")
    axle, nv = f(r, "axle_ratio"), f(r, "n_v_ratio")
    axle0, nv0 = not axle > 0, not nv > 0
    axle = axle if axle > 0 else 3.5
    nv = nv if nv > 0 else 26.0
    load = lambda v: f0 + f1 * v + f2 * v * v
    tr, dr, fu = r["transmission"], r["drive"], r["fuel"]
    x = {
        "log_m": math.log(m), "log_f0": math.log(f0), "f1": f1, "log_f2": math.log(f2),
        "log_load50_per_m": math.log(load(50) / m), "log_load100_per_m": math.log(load(100) / m),
        "log_disp": math.log(disp), "log_kw": math.log(kw), "log_kw_per_l": math.log(kw / disp),
        "log_kw_per_t": math.log(kw / m * 1000), "log_l_per_t": math.log(disp / m * 1000),
        "log_cyl": math.log(cyl), "log_l_per_cyl": math.log(disp / cyl), "cyl_missing": float(cyl_missing),
        "log_gears": math.log(gears) if tr != "cvt" else 0.0,
        "log_axle": math.log(axle), "axle_missing": float(axle0),
        "log_nv": math.log(nv), "nv_missing": float(nv0), "log_nv_per_axle": math.log(nv / axle),
        "log_rpm100_per_kwl": math.log(nv / 1.609344 * 100 / (kw / disp)),  # top-gear rpm at 100 km/h vs kW/L
    }
    for t in ("manual", "dct", "cvt"):  # automatic = reference
        x["tr_" + t] = float(tr == t)
    for d in ("rear", "awd"):  # front = reference
        x["dr_" + d] = float(dr == d)
    x["diesel"] = float(fu == "diesel")
    return x


FX = [features(r) for r in R]
FN = list(FX[0])
X = np.array([[x[k] for k in FN] for x in FX])
meas = {c: np.array([f(r, f"{c}_meas_gkm") for r in R]) for c in CYC}
sim = {c: np.array([f(r, f"{c}_sim_gkm") for r in R]) for c in CYC}
E = {c: np.log(sim[c] / meas[c]) for c in CYC}  # nan where not measured
# model outputs are also functions of the spec alone: a second feature set adds them
# (3 rows per cycle were not run, having no measurement: their missing log sim is the other cycle's
# plus the median log ratio, so they can still serve to fit the cycle they have)
ls = {c: np.log(sim[c]) for c in CYC}
mr = np.nanmedian(ls["ftp75"] - ls["hwfet"])
ls["ftp75"] = np.where(np.isnan(ls["ftp75"]), ls["hwfet"] + mr, ls["ftp75"])
ls["hwfet"] = np.where(np.isnan(ls["hwfet"]), ls["ftp75"] - mr, ls["hwfet"])
XS = np.column_stack([X, ls["ftp75"], ls["hwfet"], ls["ftp75"] - ls["hwfet"]])

def row_folds(seed):
    fo = np.empty(N, int)
    for k, (_, te) in enumerate(KFold(5, shuffle=True, random_state=seed).split(X)):
        fo[te] = k
    return fo


def group_folds(keys, seed=0):
    """5 folds of whole groups: groups shuffled (seed), each put in the fold with fewest rows so far."""
    uniq = sorted(set(keys))
    np.random.default_rng(seed).shuffle(uniq)
    size, where = [0] * 5, {}
    for g in uniq:
        k = int(np.argmin(size)); where[g] = k; size[k] += keys.count(g)
    return np.array([where[g] for g in keys])


# The spec list repeats engines: 461 of the 565 rows share (make, displacement, rated power) with
# another row, and within such a group the FTP-75 error varies by ~2 % (sd) against 9 % overall.
# Row folds (the brief's split) thus let a learner recognise an engine seen in training; the group
# splits score cars whose engine (or make) the correction has not seen.
ENGINE = [f"{r['make'].lower()}|{r['displacement_l']}|{r['rated_hp']}" for r in R]
MAKE = [r["make"].lower() for r in R]
SPLITS = {"rows (KFold seed 0)": (row_folds(0), None),
          "engine groups (make, L, hp)": (group_folds(ENGINE), ENGINE),
          "make groups": (group_folds(MAKE), MAKE)}
fold, GROUPS = SPLITS["rows (KFold seed 0)"]


def score(c, ehat, mask):
    err = (np.exp(E[c][mask] - ehat[mask]) - 1) * 100
    return np.mean(np.abs(err)), np.mean(err)


def outer(c, make, Xm=X):
    """Held-out e-hat for every row with cycle c measured; make() returns a fresh estimator."""
    ok = ~np.isnan(E[c])
    ehat = np.full(N, np.nan)
    for k in range(5):
        tr, te = ok & (fold != k), ok & (fold == k)
        est = make()
        if isinstance(est, Nested):
            est.fit(Xm[tr], E[c][tr], None if GROUPS is None else [g for g, t in zip(GROUPS, tr) if t])
        else:
            est.fit(Xm[tr], E[c][tr])
        ehat[te] = est.predict(Xm[te])
    return ehat, ok


class Nested:
    """Grid search by an inner 5-fold CV on the training rows only (group folds if the outer split is grouped)."""
    def __init__(self, est, grid):
        self.est, self.grid = est, grid

    def fit(self, X, y, groups=None):
        cv = KFold(5, shuffle=True, random_state=1) if groups is None else GroupKFold(5)
        self.gs = GridSearchCV(self.est, self.grid, cv=cv, scoring="neg_mean_absolute_error", n_jobs=1)
        self.gs.fit(X, y, groups=groups)
        return self

    def predict(self, X):
        return self.gs.predict(X)


def nested(est, grid):
    return lambda: Nested(est, grid)


class Const:
    def fit(self, X, y):
        self.m = np.median(y); return self

    def predict(self, X):
        return np.full(len(X), self.m)


class Zero:
    def fit(self, X, y):
        return self

    def predict(self, X):
        return np.zeros(len(X))


HGB_GRID = {"max_depth": [1, 2, 3], "learning_rate": [0.03, 0.1], "max_iter": [100, 300],
            "loss": ["squared_error", "absolute_error"]}
GBR_GRID = {"max_depth": [1, 2, 3], "learning_rate": [0.03, 0.1], "n_estimators": [100, 300]}
KNN_GRID = {"kneighborsregressor__n_neighbors": [3, 5, 10, 20, 40],
            "kneighborsregressor__weights": ["uniform", "distance"]}
MODELS = [
    ("none (current model)", Zero, X),
    ("constant (train median of e)", Const, X),
    ("(a) linear OLS, spec features", LinearRegression, X),
    ("(a) ridge, alpha by inner CV", lambda: make_pipeline(StandardScaler(), RidgeCV(np.logspace(-2, 4, 25))), X),
    ("(a) linear LAD (median), alpha inner CV", nested(make_pipeline(StandardScaler(), QuantileRegressor(quantile=0.5, solver="highs")),
                                                     {"quantileregressor__alpha": [0.0, 1e-4, 1e-3, 1e-2]}), X),
    ("(a) ridge, spec + model outputs", lambda: make_pipeline(StandardScaler(), RidgeCV(np.logspace(-2, 4, 25))), XS),
    ("(b) HistGB, nested grid (24)", nested(HistGradientBoostingRegressor(min_samples_leaf=20, random_state=0), HGB_GRID), X),
    ("(b) HistGB spec + model outputs, nested", nested(HistGradientBoostingRegressor(min_samples_leaf=20, random_state=0), HGB_GRID), XS),
    ("(b) GBR huber, nested grid (12)", nested(GradientBoostingRegressor(loss="huber", subsample=0.8, min_samples_leaf=10, random_state=0), GBR_GRID), X),
    ("(b) random forest, leaf by inner CV", nested(RandomForestRegressor(300, max_features=0.33, random_state=0, n_jobs=1),
                                                   {"min_samples_leaf": [3, 10, 30]}), X),
    ("(b) kNN standardized, nested (10)", nested(make_pipeline(StandardScaler(), KNeighborsRegressor()), KNN_GRID), X),
]

results = {}
print(f"{N} vehicles, {len(FN)} spec features: {', '.join(FN)}")
for split, (fold, GROUPS) in SPLITS.items():
    print(f"\nheld-out split: {split}, {len(set(fold))} folds of {sorted(np.bincount(fold))} rows")
    print(f"{'model':44s} {'FTP MAE':>8s} {'FTP bias':>9s} {'HW MAE':>8s} {'HW bias':>8s}")
    for name, make, Xm in MODELS:
        line = []
        for c in CYC:
            ehat, ok = outer(c, make, Xm)
            results[(split, name, c)] = ehat
            line += list(score(c, ehat, ok))
        print(f"{name:44s} {line[0]:8.2f} {line[1]:+9.2f} {line[2]:8.2f} {line[3]:+8.2f}", flush=True)
fold, GROUPS = SPLITS["rows (KFold seed 0)"]
ROWS = "rows (KFold seed 0)"

# fold-shuffle sensitivity of the row split (other seeds; nothing is chosen on them)
print("\nrow split, other shuffle seeds (ridge / LAD / HistGB fixed depth 2, lr 0.1, 300 it.):")
for seed in range(1, 5):
    fold = row_folds(seed)
    out = []
    for make in (lambda: make_pipeline(StandardScaler(), RidgeCV(np.logspace(-2, 4, 25))),
                 lambda: make_pipeline(StandardScaler(), QuantileRegressor(quantile=0.5, alpha=1e-4, solver="highs")),
                 lambda: HistGradientBoostingRegressor(max_depth=2, learning_rate=0.1, max_iter=300, min_samples_leaf=20, random_state=0)):
        out.append(" / ".join(f"{score(c, *outer(c, make))[0]:.2f}" for c in CYC))
    print(f"  seed {seed}: FTP/HWFET MAE  ridge {out[0]}   LAD {out[1]}   HistGB {out[2]}")
fold = SPLITS[ROWS][0]

# every fixed grid point scored on the outer folds (optimistic if one picks the best)
print("\nall fixed grid points on the outer folds (best-of-grid is NOT held out):")
import itertools
for label, base, grid, Xm in [("HistGB", lambda **p: HistGradientBoostingRegressor(min_samples_leaf=20, random_state=0, **p), HGB_GRID, X),
                              ("kNN", lambda **p: make_pipeline(StandardScaler(), KNeighborsRegressor()).set_params(**p), KNN_GRID, X)]:
    keys = list(grid)
    rows = []
    for vals in itertools.product(*(grid[k] for k in keys)):
        p = dict(zip(keys, vals))
        s = [score(c, *outer(c, lambda: base(**p), Xm)) for c in CYC]
        if label == "HistGB":  # the same fixed point on engine groups
            fold, GROUPS = SPLITS["engine groups (make, L, hp)"]
            s2 = [score(c, *outer(c, lambda: base(**p), Xm)) for c in CYC]
            fold, GROUPS = SPLITS[ROWS]
            p = dict(p, engine_groups=f"{s2[0][0]:.2f}/{s2[1][0]:.2f}")
        rows.append((s[0][0], s[1][0], p))
    rows.sort(key=lambda t: t[0] / 6 + t[1] / 4.5)
    for a, b, p in rows[:3] + rows[-1:]:
        print(f"  {label:7s} FTP {a:5.2f}  HW {b:5.2f}  {p}")
    print(f"  {label:7s} min over grid: FTP {min(r[0] for r in rows):.2f}, HWFET {min(r[1] for r in rows):.2f} ({len(rows)} configs)")

# oracle: correct a car's error with its own other-cycle error (slope and intercept fitted on train folds)
both = ~np.isnan(E["ftp75"]) & ~np.isnan(E["hwfet"])
print(f"\ncorr(e_ftp, e_hwfet) = {np.corrcoef(E['ftp75'][both], E['hwfet'][both])[0, 1]:.3f} over {both.sum()} cars")
ORACLES = [("other-cycle error only, OLS", LinearRegression, lambda o: E[o][:, None]),
           ("other-cycle error only, LAD", lambda: QuantileRegressor(quantile=0.5, alpha=0, solver="highs"),
            lambda o: E[o][:, None]),
           ("other-cycle error + spec features, ridge",
            lambda: make_pipeline(StandardScaler(), RidgeCV(np.logspace(-2, 4, 25))), lambda o: np.column_stack([X, E[o]]))]
for split in (ROWS, "engine groups (make, L, hp)"):
    fold = SPLITS[split][0]
    print(f"  [{split}]")
    for c, o in (("ftp75", "hwfet"), ("hwfet", "ftp75")):
        for label, make, xo in ORACLES:
            Xm, ehat, slopes = xo(o), np.full(N, np.nan), []
            for k in range(5):
                tr, te = both & (fold != k), both & (fold == k)
                est = make().fit(Xm[tr], E[c][tr])
                ehat[te] = est.predict(Xm[te])
                if Xm.shape[1] == 1:
                    slopes.append(est.coef_[0])
            mae, bias = score(c, ehat, both)
            sl = f", slope {np.mean(slopes):.2f}" if slopes else ""
            print(f"  oracle for {c:5s}: {label:42s} MAE {mae:5.2f} bias {bias:+5.2f}{sl}")
fold, GROUPS = SPLITS[ROWS]

# concentration of the error in the worst 5 % of rows (uncorrected and best spec-only correction)
print("\nshare of the MAE from the worst 5 % of rows:")
for split, name in [(ROWS, "none (current model)"), (ROWS, "(a) ridge, alpha by inner CV"), (ROWS, "(b) HistGB, nested grid (24)"),
                    ("engine groups (make, L, hp)", "(a) ridge, alpha by inner CV"), ("engine groups (make, L, hp)", "(b) HistGB, nested grid (24)")]:
    for c in CYC:
        ok = ~np.isnan(E[c])
        a = np.sort(np.abs((np.exp(E[c][ok] - results[(split, name, c)][ok]) - 1) * 100))[::-1]
        k = int(round(0.05 * len(a)))
        print(f"  {split[:6]:6s} {name:30s} {c:5s}: worst {k} rows = {a[:k].sum() / a.sum() * 100:4.1f} % of the total |error|; "
              f"MAE {a.mean():.2f} -> {a[k:].mean():.2f} without them; median |e| {np.median(a):.2f}")

# data-error candidates
print("\ndata-error candidates:")
ratio = meas["ftp75"] / meas["hwfet"]
kwl = np.array([f(r, "rated_hp") * 0.7457 / f(r, "displacement_l") for r in R])
sig = {}
for i, r in enumerate(R):
    key = (r["etw_kg"], r["f0_N"], r["f1_N_per_kmh"], r["f2_N_per_kmh2"])
    sig.setdefault(key, []).append(i)
flags = []
for i, r in enumerate(R):
    why = []
    if not np.isnan(ratio[i]) and not 1.15 < ratio[i] < 1.9:
        why.append(f"FTP/HWFET measured ratio {ratio[i]:.2f}")
    if kwl[i] > 130 and r["fuel"] == "gasoline":
        why.append(f"{kwl[i]:.0f} kW/L")
    for c in CYC:
        if not np.isnan(E[c][i]) and abs(math.expm1(E[c][i])) > 0.25:
            why.append(f"{c} err {math.expm1(E[c][i]) * 100:+.0f} %")
    if why:
        flags.append((i, why))
for i, why in flags:
    r = R[i]
    print(f"  {r['make']} {r['model']} [{r['test_vehicle_id']}/{r['config']}] {r['transmission']} {r['drive']} "
          f"{r['displacement_l']} L {r['rated_hp']} hp etw {r['etw_kg']} kg; meas FTP {r['ftp75_meas_gkm']} HW {r['hwfet_meas_gkm']}; "
          f"sim FTP {float(r['ftp75_sim_gkm'] or 'nan'):.0f} HW {float(r['hwfet_sim_gkm'] or 'nan'):.0f}: " + "; ".join(why))
