#!/usr/bin/python3
"""Quality against time: per instance, the mean best TTE of every solver against CPU time (issue #38).

A line is a solver's longest budget, traced: the mean over the seeds of the best verified TTE found by that CPU
time, with its 95 % bootstrap band over the seeds (sweep_data.trace_curves). A marker is one budget's final tours:
their mean TTE at their median CPU time. A solver that stops by itself (SOM-Bézier, the Dubins heuristics) is one
marker where its line ends.

usage: plots/quality_time.py results/quality-time.csv OUT_DIR
"""
import math

import sweep_data as sd  # noqa: I001  (sets the file backend first)
import matplotlib.pyplot as plt  # noqa: E402

COLOURS = {"som-bezier": "tab:red", "aa": "tab:gray", "lio": "tab:blue", "som-dubins": "tab:green",
           "memetic": "tab:purple", "stop-and-go": "tab:olive", "cetsp": "tab:orange", "refine": "tab:pink",
           "order-search": "black"}


def main():
    a = sd.arguments(__doc__)
    rows = sd.read_results(a.results)
    curves = {(c["instance"], c["config"]): c for c in sd.trace_curves(a.results, rows)}
    feasible = sd.feasible(rows)
    instances = list(sd.group(feasible, "instance"))
    columns = 2
    lines = math.ceil(len(instances) / columns)
    fig, axes = plt.subplots(lines, columns, figsize=(12, 4.4 * lines), squeeze=False)
    for ax, (instance,) in zip(axes.flat, instances):
        here = [r for r in feasible if r["instance"] == instance]
        for (solver,), group in sd.group(here, "solver").items():
            colour = COLOURS.get(solver, None)
            configs = sd.group(group, "config")
            longest = max(configs, key=lambda k: max((r["time_limit_s"] or 0.0) for r in configs[k]))[0]
            curve = curves.get((instance, longest))
            if curve and len(curve["times"]) > 1:
                ax.step(curve["times"], curve["mean"], where="post", color=colour, lw=1.4, label=solver)
                ax.fill_between(curve["times"], curve["lo"], curve["hi"], step="post", color=colour, alpha=0.15, lw=0)
            for (config,), runs in configs.items():
                ax.plot(sd.median([r["cpu_s"] for r in runs]), sd.mean([r["tte_s"] for r in runs]), "o",
                        color=colour, ms=5, mec="white", mew=0.6,
                        label=None if curve and len(curve["times"]) > 1 else solver)
        ax.set_xscale("log")
        ax.set_title(instance, fontsize=11)
        ax.set_xlabel("CPU time [s]")
        ax.set_ylabel("mean best TTE [s]")
        ax.grid(alpha=0.3, which="both")
        low = min(r["tte_s"] for r in here)
        high = sorted(r["tte_s"] for r in here)[int(0.9 * (len(here) - 1))]
        ax.set_ylim(low * 0.97, high * 1.05)  # the slowest tenth (stop-and-go, AA) off the top
    for ax in list(axes.flat)[len(instances):]:
        ax.axis("off")
    handles, labels = axes.flat[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=len(labels), frameon=False, fontsize=9)
    fig.tight_layout(rect=(0, 0.05, 1, 1))
    sd.save(fig, a.out_dir, "quality-time")


if __name__ == "__main__":
    main()
