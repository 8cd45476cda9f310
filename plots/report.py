#!/usr/bin/python3
"""One self-contained HTML page of one or more sweeps' results, to open offline in a browser: the summary table with
its intervals, the seed-by-seed comparisons with their tests, box plots per setting, every trial's TTE against CPU
time, the quality-time curves where the sweep kept traces, the gap to the certified bounds, and the best kept tour
of each setting on its instance; filters by instance, delta and solver (docs/report.md).

The tables' statistics come from `survplan summary --csv --versus-csv`, the one implementation that
tests/statistics_oracle_test.py holds to scipy; the page draws with Apache ECharts, inlined with its licence
(plots/vendor/echarts). The output depends on the inputs only, so a report can be committed and diffed.

usage: plots/report.py RESULTS.csv... --out report.html [--versus SOLVER] [--survplan PATH] [--title TEXT]
"""
import argparse
import csv
import html
import json
import os
import shutil
import subprocess
import sys
import tempfile

import sweep_data as sd

HERE = os.path.dirname(os.path.abspath(__file__))
VENDOR = os.path.join(HERE, "vendor", "echarts")
TRIAL_COLUMNS = ["instance", "solver", "config", "rho", "delta", "trial", "seed", "feasible", "tte_s", "length_m",
                 "cpu_s", "wall_s"]
MOST_PATH_POINTS = 600  # a drawn tour keeps at most this many of its sampled points


def fail(message):
    sys.exit(f"report: {message}")


def find_survplan(given):
    if given:
        return given
    built = os.path.join(HERE, "..", "build", "release", "app", "survplan")
    if os.path.exists(built):
        return os.path.normpath(built)
    on_path = shutil.which("survplan")
    if not on_path:
        fail("no survplan program: build it (scripts/build.sh release) or pass --survplan PATH")
    return on_path


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def statistics(survplan, results, versus):
    """The summary's settings and, against `versus` (or the first solver of the table), its comparisons."""
    with tempfile.TemporaryDirectory() as work:
        table, versus_csv = os.path.join(work, "table.csv"), os.path.join(work, "versus.csv")

        def summary(*extra):
            run = subprocess.run([survplan, "summary", *results, "--csv", table, *extra], capture_output=True,
                                 text=True)
            if run.returncode not in (0, 1) or not os.path.exists(table):
                fail(f"survplan summary {' '.join(extra)} failed ({run.returncode}): {run.stderr.strip()}")
            return read_csv(table)

        # Without --versus the table comes first: its first solver with a feasible trial is the reference.
        reference = versus or next((s["config"] for s in summary() if s["feasible"] != "0"), None)
        if not reference:
            return read_csv(table), None, []
        settings = summary("--versus", reference, "--versus-csv", versus_csv)
        return settings, reference, read_csv(versus_csv)


def tours(rows):
    """The best kept solution of each setting: its sampled path (x, y) and its instance's locations (x, y, r)."""
    best = {}
    for r in sd.feasible(rows):
        if not r["solution_file"]:
            continue
        key = (r["instance"], r["config"], sd.number_text(r["rho"]), sd.number_text(r["delta"]))
        if key not in best or r["tte_s"] < best[key]["tte_s"]:
            best[key] = r
    out = []
    for (instance, config, rho, delta), r in best.items():
        solution_file = sd.solution_path(r)
        stem = solution_file[:-len(".json")] if solution_file.endswith(".json") else solution_file
        if not os.path.exists(stem + ".path.csv") or not os.path.exists(solution_file):
            continue  # a team's plan, or a file moved away: not drawn
        with open(stem + ".path.csv", newline="") as f:
            header = next(csv.reader(f))
        if header != ["segment", "u", "x", "y", "z"]:
            continue
        path = sd.read_path(stem + ".path.csv")
        step = max(1, len(path) // MOST_PATH_POINTS)
        points = [[round(float(p[0]), 3), round(float(p[1]), 3)] for p in path[::step]] + \
                 [[round(float(path[-1][0]), 3), round(float(path[-1][1]), 3)]]
        solution = sd.read_solution(solution_file)
        locations = []
        for i, (x, y, _, radius) in enumerate(sd.read_instance(solution["instance_path"])):
            reach = radius if radius is not None else (0.0 if i == 0 else float(solution["delta"]))
            locations.append([x, y, reach])
        out.append({"instance": instance, "config": config, "rho": rho, "delta": delta, "trial": int(r["trial"]),
                    "seed": int(r["seed"]), "tte_s": r["tte_s"], "path": points, "locations": locations})
    return out


def page(title, data):
    def read(name):
        with open(os.path.join(VENDOR, name), encoding="utf-8") as f:
            return f.read()
    with open(os.path.join(HERE, "report.js"), encoding="utf-8") as f:
        script = f.read()
    licence = "\n\n".join(read(n) for n in ("NOTICE", "LICENSE", "LICENSE-d3"))
    payload = json.dumps(data, separators=(",", ":"), sort_keys=True).replace("</", "<\\/")
    sources = ", ".join(html.escape(s) for s in data["sources"])
    return f"""<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>{html.escape(title)}</title>
<style>
body {{ font: 14px/1.4 system-ui, sans-serif; margin: 0 auto; max-width: 1200px; padding: 0 16px 40px; color: #222; }}
h1 {{ font-size: 22px; margin: 18px 0 4px; }} h2 {{ font-size: 17px; margin: 28px 0 6px; }}
.filters {{ position: sticky; top: 0; background: #fafafa; border-bottom: 1px solid #ddd; padding: 8px 0; z-index: 5; }}
.filters div {{ margin: 3px 0; }} .filters label {{ margin-right: 12px; white-space: nowrap; }}
table {{ border-collapse: collapse; font-size: 12px; width: 100%; }}
th, td {{ border-bottom: 1px solid #e3e3e3; padding: 2px 6px; text-align: right; white-space: nowrap; }}
th {{ background: #f0f0f0; position: sticky; top: 0; }} td:nth-child(-n+2), th:nth-child(-n+2) {{ text-align: left; }}
.scroll {{ max-height: 360px; overflow: auto; border: 1px solid #ddd; }}
.chart {{ height: 420px; }} .square {{ height: 640px; max-width: 700px; }} .note {{ color: #555; font-size: 12px; }}
details pre {{ white-space: pre-wrap; font-size: 11px; }}
</style>
</head>
<body>
<h1>{html.escape(title)}</h1>
<p class="note">From {sources}: {data["row_count"]} trials. Written by plots/report.py of survplan
{html.escape(data["version"])}; the statistics are those of <code>survplan summary</code> (docs/statistics.md).</p>
<div class="filters">
<div><b>Instance</b> <select id="filter-instance"></select> <span id="shown-count" class="note"></span></div>
<div id="filter-delta"><b>δ</b> </div>
<div id="filter-config"><b>Solver</b> </div>
</div>
<h2>Summary per setting</h2>
<div class="scroll"><table id="summary-table"></table></div>
<h2>Seed by seed against the reference</h2>
<p class="note" id="versus-note"></p>
<div class="scroll"><table id="versus-table"></table></div>
<h2>Spread of the TTE</h2>
<div id="chart-box" class="chart"></div>
<h2>At what cost</h2>
<div id="chart-trials" class="chart"></div>
<p class="note" id="anytime-note"></p>
<div id="chart-anytime" class="chart"></div>
<h2>Distance to the certified bounds</h2>
<p class="note" id="gap-note"></p>
<div id="chart-gap" class="chart"></div>
<h2>Best tours</h2>
<p class="note" id="tour-note"></p>
<select id="tour-select"></select>
<div id="chart-tour" class="square"></div>
<details><summary class="note">Apache ECharts 6.1.0 is inlined in this page under the Apache License 2.0</summary>
<pre>{html.escape(licence)}</pre></details>
<script type="application/json" id="report-data">{payload}</script>
<script>{read("echarts.min.js")}</script>
<script>{script}</script>
</body>
</html>
"""


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("results", nargs="+", help="sweep results CSV files")
    ap.add_argument("--out", required=True, help="the HTML file to write (replaced if it exists)")
    ap.add_argument("--versus", help="the reference solver or configuration of the comparisons (default: the "
                                     "table's first)")
    ap.add_argument("--survplan", help="the survplan program (default: build/release/app/survplan, else PATH)")
    ap.add_argument("--title", help="the page's title (default: the experiments' names)")
    a = ap.parse_args()
    for path in a.results:
        if not os.path.isfile(path):
            fail(f"{path}: no such results file")
        if os.path.abspath(path) == os.path.abspath(a.out):
            fail(f"--out {a.out} is an input")
    rows = [r for path in a.results for r in sd.read_results(path)]
    settings, reference, comparisons = statistics(find_survplan(a.survplan), a.results, a.versus)
    experiments = sorted({r["experiment"] for r in rows})
    data = {
        "sources": [os.path.basename(p) for p in a.results],
        "row_count": len(rows),
        "version": ", ".join(sorted({r["version"] for r in rows if r.get("version")})) or "unknown",
        "reference": reference,
        "trial_columns": TRIAL_COLUMNS,
        "trials": [[sd.number_text(r[c]) if c in ("rho", "delta") else r[c] for c in TRIAL_COLUMNS] for r in rows],
        "settings": settings,
        "comparisons": comparisons,
        "tours": tours(rows),
        "traces": [curve for path in a.results for curve in sd.trace_curves(path, rows)],
    }
    for t in data["trials"]:
        for i, c in enumerate(TRIAL_COLUMNS):
            if c in ("trial", "seed") and t[i] is not None:
                t[i] = int(t[i])
    title = a.title or "survplan results: " + ", ".join(experiments)
    tmp = a.out + ".tmp"
    with open(tmp, "w", encoding="utf-8") as f:
        f.write(page(title, data))
    os.replace(tmp, a.out)
    print(a.out)


if __name__ == "__main__":
    main()
