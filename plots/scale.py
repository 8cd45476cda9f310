#!/usr/bin/python3
"""Large missions: median CPU time, peak memory and mean TTE per location of every solver over the number of
locations, log-log (docs/performance.md).

usage: plots/scale.py results/scale.csv OUT_DIR
"""
import sweep_data as sd  # noqa: I001  (sets the file backend first)
import matplotlib.pyplot as plt  # noqa: E402


def main():
    a = sd.arguments(__doc__, lambda ap: ap.add_argument("--name", default="scale",
                                                         help="the figure's file name, without extension"))
    rows = sd.read_results(a.results)
    fig, (cpu_ax, mem_ax, tte_ax) = plt.subplots(1, 3, figsize=(15, 4.4))
    for (config,), group in sd.group(rows, "config").items():
        colour, marker, label = sd.style(config)
        by_n = sd.group(group, "n")
        ns = sorted(n for (n,) in by_n)
        feasible = {n: sd.feasible(by_n[(n,)]) for n in ns}
        cpu_ax.plot(ns, [sd.median([r["cpu_s"] for r in by_n[(n,)] if r["cpu_s"] is not None]) for n in ns],
                    marker=marker, color=colour, label=label)
        mem_ax.plot(ns, [max((r["peak_rss_mb"] for r in by_n[(n,)] if r["peak_rss_mb"] is not None),
                             default=float("nan")) for n in ns], marker=marker, color=colour, label=label)
        at = [n for n in ns if feasible[n]]
        tte_ax.plot(at, [sd.mean([r["tte_s"] for r in feasible[n]]) / n for n in at], marker=marker, color=colour,
                    label=label)
    cpu_ax.set_ylabel("median CPU time [s]")
    mem_ax.set_ylabel("peak memory of the trial [MB]")
    tte_ax.set_ylabel("mean TTE per location [s]")
    for ax in (cpu_ax, mem_ax, tte_ax):
        ax.set_xscale("log")
        ax.set_xlabel("locations n")
        ax.grid(alpha=0.3, which="both")
    cpu_ax.set_yscale("log")
    mem_ax.set_yscale("log")
    cpu_ax.legend(fontsize=8)
    fig.suptitle("Scaling, 22 locations per 100 m × 60 m, δ = 2.5 m, 3 seeds (ρ = 5 m for the Dubins methods)")
    sd.save(fig, a.out_dir, a.name)


if __name__ == "__main__":
    main()
