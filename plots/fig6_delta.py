#!/usr/bin/python3
"""Paper Fig. 6: mean TTE and median computational time over the sensing distance delta.

usage: plots/fig6_delta.py results/fig6-delta.csv OUT_DIR [--name NAME]
"""
import sweep_data as sd  # noqa: I001  (sets the file backend first)
import matplotlib.pyplot as plt  # noqa: E402


def main():
    a = sd.arguments(__doc__, lambda ap: ap.add_argument("--name", default="fig6-delta",
                                                         help="the figure's file name, without extension"))
    rows = sd.feasible(sd.read_results(a.results))
    fig, (tte_ax, cpu_ax) = plt.subplots(1, 2, figsize=(11, 4.2))
    for (config,), group in sd.group(rows, "config").items():
        colour, marker, label = sd.style(config)
        by_delta = sd.group(group, "delta")
        deltas = sorted(d for (d,) in by_delta)
        tte_ax.plot(deltas, [sd.mean([r["tte_s"] for r in by_delta[(d,)]]) for d in deltas], marker=marker,
                    color=colour, label=label)
        cpu_ax.plot(deltas, [sd.median([r["cpu_s"] for r in by_delta[(d,)]]) for d in deltas], marker=marker,
                    color=colour, label=label)
    tte_ax.set_ylabel("mean TTE [s]")
    cpu_ax.set_ylabel("median CPU time [s]")
    cpu_ax.set_yscale("log")
    for ax in (tte_ax, cpu_ax):
        ax.set_xlabel("sensing distance δ [m]")
        ax.grid(alpha=0.3, which="both")
    tte_ax.legend(fontsize=8)
    rho = sorted({r["rho"] for r in rows if r["rho"] is not None})
    fig.suptitle(f"Influence of δ, n = 22" +
                 (f", ρ = {', '.join(f'{x:g}' for x in rho)} m for the Dubins solvers" if rho else ""))
    sd.save(fig, a.out_dir, a.name)


if __name__ == "__main__":
    main()
