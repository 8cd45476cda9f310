#!/usr/bin/python3
"""Teams of vehicles: mean mission time (the longest vehicle's TTE) over the team size m, one panel per delta.

usage: plots/team.py results/team.csv OUT_DIR
"""
import re

import sweep_data as sd  # noqa: I001  (sets the file backend first)
import matplotlib.pyplot as plt  # noqa: E402


def main():
    a = sd.arguments(__doc__)
    rows = sd.feasible(sd.read_results(a.results))
    for r in rows:
        m = re.search(r"-vehicles(\d+)$", r["config"])
        if not m:
            raise SystemExit(f"{a.results}: config {r['config']} has no -vehicles<m> (grid.vehicles)")
        r["vehicles"], r["method"] = int(m.group(1)), r["config"][:m.start()]
    deltas = sorted({r["delta"] for r in rows})
    fig, axes = plt.subplots(1, len(deltas), figsize=(5 * len(deltas), 4.2), sharey=True, squeeze=False)
    for ax, delta in zip(axes[0], deltas):
        for (method,), group in sd.group([r for r in rows if r["delta"] == delta], "method").items():
            colour, marker, label = sd.style(method)
            by_m = sd.group(group, "vehicles")
            ms = sorted(m for (m,) in by_m)
            ax.plot(ms, [sd.mean([r["tte_s"] for r in by_m[(m,)]]) for m in ms], marker=marker, color=colour,
                    label=label)
        ax.set_title(f"δ = {delta:g} m")
        ax.set_xlabel("vehicles m")
        ax.set_xticks(sorted({r["vehicles"] for r in rows}))
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("mean mission time [s]")
    axes[0][0].legend(fontsize=8)
    fig.suptitle("Teams from one depot, min-max, n = 22")
    sd.save(fig, a.out_dir, "team")


if __name__ == "__main__":
    main()
