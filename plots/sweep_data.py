"""The one reader of the figure scripts: sweep CSVs (results/README.md), the files the sweep keeps beside a
solution (its trajectory and sampled path, which the C++ profile and geometry wrote), instance text, and saving a
figure as PNG and PDF. The scripts read data only: they never sample curves or run the program.
Only the standard library, numpy, matplotlib."""
import argparse
import csv
import glob
import json
import math
import os
import statistics
import sys

import matplotlib

matplotlib.use("Agg")  # files only; before any script imports pyplot
import numpy as np  # noqa: E402

NUMERIC = ("n", "rho", "delta", "altitude_lo", "altitude_hi", "time_limit_s", "trial", "seed", "tte_s",
           "length_m", "cpu_s", "wall_s", "epochs", "tte_evaluations", "peak_rss_mb", "energy_wh")

# One colour and marker per solver configuration, the same in every figure.
STYLE = {
    "som-bezier": ("tab:red", "o", "SOM (Bézier)"),
    "aa": ("tab:gray", "v", "AA"),
    "lio": ("tab:blue", "s", "LIO"),
    "som-dubins": ("tab:green", "^", "SOM (Dubins)"),
    "memetic-10s": ("tab:purple", "D", "Memetic (10 s)"),
    "memetic-100s": ("tab:brown", "P", "Memetic (100 s)"),
    "catmull-rom-py": ("tab:orange", "*", "Catmull-Rom (Python, external)"),
    "stop-and-go": ("tab:olive", "<", "Stop-and-go polygon"),
    "refine-som-bezier": ("tab:pink", "o", "SOM (Bézier), refined"),
    "refine-stop-and-go": ("tab:cyan", "<", "Stop-and-go order, refined"),
    "order-search": ("black", "*", "Order search (refined flights)"),
    "order-search-1s": ("dimgray", "*", "Order search (1 s)"),
}


def arguments(doc, extra=None):
    """The command line of a figure script: RESULTS.csv OUT_DIR, and what `extra(parser)` adds."""
    ap = argparse.ArgumentParser(description=doc.splitlines()[0])
    ap.add_argument("results")
    ap.add_argument("out_dir")
    if extra:
        extra(ap)
    return ap.parse_args()


def style(config):
    if config in STYLE:
        return STYLE[config]
    for base in ("aa", "lio", "som-dubins", "stop-and-go"):  # time-limited configurations, e.g. lio-60s
        if config.startswith(base + "-") and config[len(base) + 1:].rstrip("s").replace(".", "").isdigit():
            colour, marker, label = STYLE[base]
            return colour, marker, f"{label} ({config[len(base) + 1:]})"
    if config.startswith("memetic-"):
        return ("tab:pink", "X", f"Memetic ({config[len('memetic-'):]})")
    return ("black", "x", config)


def read_results(path):
    """The rows of a sweep CSV, numbers as floats (None where empty), feasible as bool."""
    rows = []
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            for key in NUMERIC:  # peak_rss_mb and energy_wh are missing from files of earlier schemas
                row[key] = float(row[key]) if row.get(key, "") not in ("", None) else None
            row["feasible"] = row["feasible"] == "true"
            row["file"] = path
            rows.append(row)
    if not rows:
        sys.exit(f"{path}: no rows")
    return rows


def read_bounds(results_path):
    """The bounds file beside a results CSV (<stem>-bounds.csv, results/README.md) as {(instance, delta): row},
    the largest bound where several rows hold one; {} when the sweep wrote none. The flight-time columns are None
    where they are empty (no flight-time bound asked for, or a file written before them)."""
    path = os.path.splitext(results_path)[0] + "-bounds.csv"
    if not os.path.exists(path):
        return {}
    out = {}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            for key, value in row.items():
                if key not in ("experiment", "instance", "proven", "version"):
                    row[key] = float(value) if value != "" else None
            key = (row["instance"], row["delta"])
            if key not in out or row["tte_lb_s"] > out[key]["tte_lb_s"]:
                out[key] = row
    return out


def feasible(rows):
    return [r for r in rows if r["feasible"]]


def group(rows, *keys):
    """{tuple of key values: rows}, in order of first appearance."""
    out = {}
    for r in rows:
        out.setdefault(tuple(r[k] for k in keys), []).append(r)
    return out


def mean(values):
    return statistics.fmean(values) if values else float("nan")


def median(values):
    return statistics.median(values) if values else float("nan")


def best(rows):
    """The feasible row with the lowest TTE that kept its solution file."""
    kept = [r for r in feasible(rows) if r["solution_file"]]
    if not kept:
        sys.exit("no kept solution among the rows (set keep_solutions in the experiment)")
    return min(kept, key=lambda r: r["tte_s"])


def solution_path(row):
    return os.path.join(os.path.dirname(row["file"]), row["solution_file"])


def read_solution(path):
    with open(path) as f:
        solution = json.load(f)
    solution["instance_path"] = os.path.normpath(os.path.join(os.path.dirname(path), solution["instance"]))
    return solution


def read_instance(path):
    """[[x, y, z, radius or None], ...] of the text format (instances/README.md); depot first."""
    rows = []
    with open(path) as f:
        for number, line in enumerate(f, 1):
            fields = line.split("#", 1)[0].split()
            if not fields:
                continue
            try:
                v = [float(x) for x in fields]
            except ValueError:
                sys.exit(f"{path}:{number}: not a number")
            rows.append([v[0], v[1], v[2] if len(v) > 2 else 0.0, v[3] if len(v) > 3 else None])
    return rows


def kept_files(solution_file):
    """The files the sweep writes beside a kept solution X.json: X.trajectory.csv and X.path.csv."""
    stem = solution_file[:-len(".json")] if solution_file.endswith(".json") else solution_file
    files = {"solution": solution_file, "trajectory": stem + ".trajectory.csv", "path": stem + ".path.csv"}
    for kind in ("trajectory", "path"):
        if not os.path.exists(files[kind]):
            sys.exit(f"{files[kind]}: missing; `survplan export {solution_file}` writes it")
    return files


def read_path(path):
    """Points (k x 3) along a solution's path from its X.path.csv (segment,u,x,y,z)."""
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        if header != ["segment", "u", "x", "y", "z"]:
            sys.exit(f"{path}: not a sampled path (header {header})")
        return np.array([[float(v) for v in row[2:]] for row in reader])


def read_team_path(path):
    """{vehicle: points (k x 3)} of a team's X.path.csv (vehicle,segment,u,x,y,z)."""
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        if header != ["vehicle", "segment", "u", "x", "y", "z"]:
            sys.exit(f"{path}: not a team's sampled paths (header {header})")
        paths = {}
        for row in reader:
            paths.setdefault(int(row[0]), []).append([float(v) for v in row[3:]])
    return {k: np.array(v) for k, v in paths.items()}


def read_trajectory(path):
    """Columns t, x, y, z, vx, vy, vz, ax, ay, az of a trajectory CSV as a dict of arrays."""
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        if header != ["t", "x", "y", "z", "vx", "vy", "vz", "ax", "ay", "az"]:
            sys.exit(f"{path}: not a trajectory CSV (header {header})")
        data = np.array([[float(v) for v in row] for row in reader])
    return {name: data[:, i] for i, name in enumerate(header)}


def draw_locations(ax, locations, delta, colour="black", size=3.5):
    from matplotlib.patches import Circle
    for i, (x, y, _, radius) in enumerate(locations):
        r = radius if radius is not None else (0.0 if i == 0 else delta)
        if r > 0:
            ax.add_patch(Circle((x, y), r, color="gold", alpha=0.35, lw=0))
        ax.plot(x, y, "s" if i == 0 else "o", color="darkred" if i == 0 else colour, ms=size, zorder=3)


def save(fig, out_dir, name):
    os.makedirs(out_dir, exist_ok=True)
    for ext in ("png", "pdf"):
        fig.savefig(os.path.join(out_dir, f"{name}.{ext}"), dpi=140, bbox_inches="tight")
    print(os.path.join(out_dir, f"{name}.png"))


def finite(x):
    return x is not None and math.isfinite(x)


def number_text(x):
    """A number as survplan spells it in keys and file names: integers without a point; "" for none."""
    if x is None or x == "":
        return ""
    x = float(x)
    return str(int(x)) if x.is_integer() else repr(x)


def trace_curves(results_path, rows, points=60):
    """The quality-time curves of a sweep's traced trials (<stem>-traces/<config>/*.csv, one row per improvement of
    a trial's best verified tour): per setting (instance, config, rho, delta), the mean over its seeds of the best
    TTE by CPU time on `points` log-spaced times, from when every seed has a tour to the end of the longest run
    (its row's cpu_s), with a 95 % bootstrap band over the seeds (2000 resamples, fixed seed)."""
    improvements = {}
    for traces_file in sorted(glob.glob(os.path.join(os.path.splitext(results_path)[0] + "-traces", "*", "*.csv"))):
        with open(traces_file, newline="") as f:
            for r in csv.DictReader(f):
                key = (r["instance"], r["config"], number_text(r["rho"]), number_text(r["delta"]))
                improvements.setdefault(key, {}).setdefault(r["seed"], []).append((float(r["cpu_s"]),
                                                                                    float(r["tte_s"])))
    finished = {}  # each run lasts until its row's CPU time: its last improvement holds until then
    for r in rows:
        if r["cpu_s"] is not None:
            key = (r["instance"], r["config"], number_text(r["rho"]), number_text(r["delta"]), str(int(r["seed"])))
            finished[key] = max(finished.get(key, 0.0), r["cpu_s"])
    out = []
    rng = np.random.default_rng(1)
    for (instance, config, rho, delta), seeds in sorted(improvements.items()):
        runs = [sorted(v) for v in seeds.values()]
        start = max(run[0][0] for run in runs)  # every seed has a tour from here on
        end = max([run[-1][0] for run in runs] +
                  [finished.get((instance, config, rho, delta, seed), 0.0) for seed in seeds])
        times = np.geomspace(max(start, 1e-4), max(end, start * 1.0001, 1e-4), points)
        best = np.array([[min((t for c, t in run if c <= x), default=np.nan) for x in times] for run in runs])
        mean = best.mean(axis=0)
        resampled = best[rng.integers(0, len(runs), size=(2000, len(runs)))].mean(axis=1)
        lo, hi = np.percentile(resampled, [2.5, 97.5], axis=0)
        out.append({"instance": instance, "config": config, "rho": rho, "delta": delta, "seeds": len(runs),
                    "times": [round(float(x), 6) for x in times], "mean": [round(float(x), 6) for x in mean],
                    "lo": [round(float(x), 6) for x in lo], "hi": [round(float(x), 6) for x in hi]})
    return out
