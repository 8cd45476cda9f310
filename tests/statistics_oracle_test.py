#!/usr/bin/env python3
"""`survplan summary` against scipy (Debian's python3-scipy): on a committed results file, every setting's median,
quartiles and bootstrap interval of the mean, and every `--versus` comparison's win/tie/loss counts, median
difference, bootstrap interval, Wilcoxon p-value and Holm-adjusted p-value are recomputed here from the raw rows
and must agree (the bootstrap intervals within their Monte-Carlo error).

Usage: statistics_oracle_test.py SURVPLAN RESULTS.csv WORKDIR [REFERENCE...]
"""
import csv
import os
import subprocess
import sys
from collections import defaultdict

import numpy as np
from scipy import stats


def fail(message):
    print(f"statistics_oracle: FAIL {message}")
    sys.exit(1)


def number(text):
    return float(text)


def canonical(text):
    # The summary's keys spell numbers as the shortest round trip, as survplan's format_number does.
    if text == "":
        return ""
    x = float(text)
    return str(int(x)) if x.is_integer() else repr(x)


def read_trials(path):
    rows, seen = [], set()
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            key = (r["experiment"], r["instance"], r["config"], r["rho"], r["delta"], r["time_limit_s"], r["trial"])
            if key in seen:
                continue
            seen.add(key)
            rows.append(r)
    return rows


def close(a, b, tolerance, what):
    if abs(a - b) > tolerance:
        fail(f"{what}: survplan {a!r}, scipy {b!r} (allowed {tolerance:.3g})")


def check_settings(rows, table):
    tte = defaultdict(list)
    for r in rows:
        if r["feasible"] == "true":
            tte[(r["instance"], r["config"], canonical(r["rho"]), canonical(r["delta"]))].append(number(r["tte_s"]))
    checked = 0
    for s in table:
        key = (s["instance"], s["config"], s["rho"], s["delta"])
        v = np.array(tte.get(key, []))
        if int(s["feasible"]) != len(v):
            fail(f"{key}: {s['feasible']} feasible trials, the rows hold {len(v)}")
        if len(v) == 0:
            continue
        what = " ".join(k for k in key if k)
        close(float(s["mean_tte_s"]), v.mean(), 1e-9 * v.mean(), f"{what} mean")
        for column, p in (("q1_tte_s", 25), ("median_tte_s", 50), ("q3_tte_s", 75)):
            close(float(s[column]), np.percentile(v, p), 1e-9 * v.mean(), f"{what} {column}")
        lo, hi = float(s["mean_tte_ci_lo"]), float(s["mean_tte_ci_hi"])
        if v.min() == v.max():
            close(lo, v[0], 0.0, f"{what} interval of equal values")
            close(hi, v[0], 0.0, f"{what} interval of equal values")
        else:
            ref = stats.bootstrap((v,), np.mean, method="percentile", n_resamples=10000, confidence_level=0.95,
                                  random_state=np.random.default_rng(7)).confidence_interval
            # Each endpoint's Monte-Carlo error is about 1 % of the width at 10^4 resamples: 5 % is five of it.
            width = ref.high - ref.low
            close(lo, ref.low, 0.05 * width, f"{what} interval low")
            close(hi, ref.high, 0.05 * width, f"{what} interval high")
        checked += 1
    return checked


def holm(p):
    order = sorted(range(len(p)), key=lambda i: p[i])
    adjusted, running = [0.0] * len(p), 0.0
    for k, i in enumerate(order):
        running = max(running, min(1.0, (len(p) - k) * p[i]))
        adjusted[i] = running
    return adjusted


def check_comparisons(rows, comparisons):
    by_seed = defaultdict(dict)
    for r in rows:
        if r["feasible"] == "true":
            key = (r["instance"], r["config"], canonical(r["rho"]), canonical(r["delta"]))
            by_seed[key].setdefault(int(r["seed"]), number(r["tte_s"]))
    p_values = []
    for c in comparisons:
        ref = by_seed[(c["instance"], c["reference"], c["reference_rho"], c["delta"])]
        other = by_seed[(c["instance"], c["versus"], c["versus_rho"], c["delta"])]
        d = np.array([other[s] - ref[s] for s in sorted(other) if s in ref])
        what = f"{c['instance']} delta {c['delta']} {c['reference']} versus {c['versus']} {c['versus_rho']}"
        if int(c["pairs"]) != len(d):
            fail(f"{what}: {c['pairs']} pairs, the rows pair {len(d)}")
        counts = (int((d > 0).sum()), int((d == 0).sum()), int((d < 0).sum()))
        if counts != (int(c["wins"]), int(c["ties"]), int(c["losses"])):
            fail(f"{what}: win/tie/loss {c['wins']}/{c['ties']}/{c['losses']}, the rows {counts}")
        scale = max(1.0, float(np.abs(d).max()))
        close(float(c["median_difference_s"]), float(np.median(d)), 1e-9 * scale, f"{what} median")
        if d.min() != d.max():
            ref_ci = stats.bootstrap((d,), np.median, method="percentile", n_resamples=10000,
                                     random_state=np.random.default_rng(7)).confidence_interval
            width = max(ref_ci.high - ref_ci.low, 1e-12)
            # The median's bootstrap distribution is lumpy (it takes few values): allow a tenth of the width.
            close(float(c["difference_ci_lo"]), ref_ci.low, 0.1 * width + 1e-9, f"{what} interval low")
            close(float(c["difference_ci_hi"]), ref_ci.high, 0.1 * width + 1e-9, f"{what} interval high")
        nonzero = d[d != 0]
        if len(nonzero) == 0:
            p = 1.0
        else:
            method = "exact" if c["exact"] == "true" else "approx"
            no_ties = len(np.unique(np.abs(nonzero))) == len(nonzero)
            if (method == "exact") != (len(nonzero) <= 50 and no_ties):
                fail(f"{what}: method {method} for {len(nonzero)} non-zero differences (ties: {not no_ties})")
            res = stats.wilcoxon(nonzero, zero_method="wilcox", correction=False, method=method)
            p = float(res.pvalue)
            close(float(c["statistic"]), float(res.statistic), 1e-9, f"{what} statistic")
        close(float(c["p"]), p, 1e-9 * max(p, 1e-300) + 1e-15, f"{what} p")
        p_values.append(p)
    for c, expected in zip(comparisons, holm(p_values)):
        close(float(c["holm_p"]), expected, 1e-9 * expected + 1e-15, f"{c['versus']} holm p")
    return len(comparisons)


def main():
    if len(sys.argv) < 4:
        print(__doc__)
        sys.exit(2)
    survplan, results, work = sys.argv[1:4]
    references = sys.argv[4:] or ["som-bezier"]
    os.makedirs(work, exist_ok=True)
    rows = read_trials(results)
    settings = comparisons = 0
    for reference in references:
        table, versus = os.path.join(work, "table.csv"), os.path.join(work, "versus.csv")
        run = subprocess.run([survplan, "summary", results, "--versus", reference, "--csv", table,
                              "--versus-csv", versus], capture_output=True, text=True)
        if run.returncode not in (0, 1):
            fail(f"survplan summary exited {run.returncode}: {run.stderr}")
        with open(table, newline="") as f:
            settings = check_settings(rows, list(csv.DictReader(f)))
        with open(versus, newline="") as f:
            listed = list(csv.DictReader(f))
        if not listed:
            fail(f"--versus {reference}: no comparison")
        comparisons += check_comparisons(rows, listed)
    print(f"statistics_oracle: {settings} settings and {comparisons} comparisons of {results} agree with scipy")


if __name__ == "__main__":
    main()
