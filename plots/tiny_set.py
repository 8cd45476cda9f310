#!/usr/bin/python3
"""Issue #37's tiny set: per instance, the fastest verified flight over all its orders (refine's exact flight) and the
certified flight-time bound over all orders, with their gap; and per order, how far the exact flight is above its
4x finer transcription and below the flight of equal pieces (docs/bounds.md, sections 5 and 8).

usage: plots/tiny_set.py results/exact-flight-orders.csv results/exact-flight-instances.csv OUT_DIR
"""
import argparse
import csv
import statistics

import sweep_data as sd  # noqa: I001  (sets the file backend first)
import matplotlib.pyplot as plt  # noqa: E402


def read(path, required):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise SystemExit(f"{path}: no rows")
    missing = [c for c in required if c not in rows[0]]
    if missing:
        raise SystemExit(f"{path}: no column {', '.join(missing)}")
    return rows


def label(instance):
    # "tiny7-3d-n7" -> "tiny7 3D 6": its number, dimension and locations (the depot left out)
    name, dims, n = instance.split("-")
    return f"{name} {dims.upper()} {int(n[1:]) - 1}"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("orders")
    ap.add_argument("instances")
    ap.add_argument("out_dir")
    ap.add_argument("--name", default="tiny-set", help="the figure's file name, without extension")
    a = ap.parse_args()
    orders = read(a.orders, ["instance", "exact_s", "fine_s", "equal_s", "exact_verified", "fine_verified",
                             "equal_verified"])
    bounds = {r["instance"]: r for r in read(a.instances, ["instance", "fastest_s", "bound_s", "gap_pct"])}
    names = sorted(bounds, key=lambda s: int(s.split("-")[0][4:]))
    fig, (gap_ax, conv_ax) = plt.subplots(1, 2, figsize=(14, 4.6))
    gaps = [float(bounds[s]["gap_pct"]) for s in names]
    colours = ["tab:green" if g <= 1.0 else "tab:orange" for g in gaps]
    gap_ax.bar(range(len(names)), gaps, color=colours)
    gap_ax.axhline(1.0, color="black", lw=0.8, ls="--", label="1 % (issue #37's target)")
    gap_ax.set_xticks(range(len(names)), [label(s) for s in names], rotation=70, fontsize=7)
    gap_ax.set_ylabel("fastest flight above the bound over all orders [%]")
    proven = sum(g <= 1.0 for g in gaps)
    gap_ax.set_title(f"bound over all orders: {proven} of {len(names)} within 1 %", fontsize=10)
    gap_ax.legend(fontsize=8)
    # Per order: the exact flight against its finer transcription (convergence) and against equal pieces.
    above_fine, below_equal = [], []
    for r in orders:
        if r["exact_verified"] == "1" and r["fine_verified"] == "1":
            above_fine.append(100 * (float(r["exact_s"]) / float(r["fine_s"]) - 1))
        if r["exact_verified"] == "1" and r["equal_verified"] == "1":
            below_equal.append(100 * (1 - float(r["exact_s"]) / float(r["equal_s"])))
    conv_ax.hist([above_fine, below_equal], bins=40, log=True, color=["tab:blue", "tab:gray"],
                 label=[f"exact above its 4x finer flight (median {statistics.median(above_fine):.3f} %)",
                        f"exact faster than equal pieces (median {statistics.median(below_equal):.2f} %)"])
    conv_ax.axvline(0.5, color="black", lw=0.8, ls="--", label="0.5 % (the optimiser's target)")
    conv_ax.set_xlabel("per order [%]")
    conv_ax.set_ylabel("orders")
    conv_ax.set_title(f"{len(orders)} orders of {len({r['instance'] for r in orders})} instances", fontsize=10)
    conv_ax.legend(fontsize=8)
    for ax in (gap_ax, conv_ax):
        ax.grid(alpha=0.3)
    fig.suptitle("The tiny set (issue #37): refine's exact flight and the certified flight-time bound")
    sd.save(fig, a.out_dir, a.name)


if __name__ == "__main__":
    main()
