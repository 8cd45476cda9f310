#!/usr/bin/python3
"""Paper Fig. 8: mean TTE and median computational time over the altitude range, one line per n.

usage: plots/fig8_altitude.py results/fig8-altitude.csv OUT_DIR
"""
import sweep_data as sd  # noqa: I001  (sets the file backend first)
import matplotlib.pyplot as plt  # noqa: E402


def main():
    a = sd.arguments(__doc__)
    rows = sd.feasible(sd.read_results(a.results))
    ranges = sorted({(r["altitude_lo"], r["altitude_hi"]) for r in rows})
    labels = [f"[{lo:g}, {hi:g}]" for lo, hi in ranges]
    fig, (tte_ax, cpu_ax) = plt.subplots(1, 2, figsize=(10, 4))
    for (n,), group in sd.group(rows, "n").items():
        by_range = sd.group(group, "altitude_lo", "altitude_hi")
        xs = [i for i, rg in enumerate(ranges) if rg in by_range]
        tte = [sd.mean([r["tte_s"] for r in by_range[ranges[i]]]) for i in xs]
        cpu = [sd.median([r["cpu_s"] for r in by_range[ranges[i]]]) for i in xs]
        trials = len(by_range[ranges[xs[0]]])
        tte_ax.plot(xs, tte, marker="o", label=f"n = {int(n)} ({trials} trials per range)")
        cpu_ax.plot(xs, cpu, marker="o", label=f"n = {int(n)}")
    for ax in (tte_ax, cpu_ax):
        ax.set_xticks(range(len(ranges)), labels)
        ax.set_xlabel("altitude range [m]")
        ax.grid(alpha=0.3, which="both")
    tte_ax.set_ylabel("mean TTE [s]")
    cpu_ax.set_ylabel("median CPU time [s]")
    cpu_ax.set_yscale("log")
    tte_ax.legend(fontsize=8)
    delta = sorted({r["delta"] for r in rows})
    fig.suptitle(f"SOM (Bézier) in 3D, δ = {', '.join(f'{d:g}' for d in delta)} m")
    sd.save(fig, a.out_dir, "fig8-altitude")


if __name__ == "__main__":
    main()
