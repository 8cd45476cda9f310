#!/usr/bin/python3
"""Paper Fig. 5: mean TTE of the DTSP solvers over the turning radius rho, against SOM-Bezier (no rho).

usage: plots/fig5_rho.py results/fig5-rho.csv OUT_DIR
"""
import sweep_data as sd  # noqa: I001  (sets the file backend first)
import matplotlib.pyplot as plt  # noqa: E402


def main():
    a = sd.arguments(__doc__)
    rows = sd.feasible(sd.read_results(a.results))
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    rhos = sorted({r["rho"] for r in rows if r["rho"] is not None})
    for (config,), group in sd.group(rows, "config").items():
        colour, marker, label = sd.style(config)
        if group[0]["rho"] is None:  # SOM-Bezier: one value for every rho
            tte = [r["tte_s"] for r in group]
            ax.axhline(sd.mean(tte), color=colour, lw=2, label=f"{label} (mean, {len(tte)} trials)")
            ax.axhspan(min(tte), max(tte), color=colour, alpha=0.12, lw=0)
            continue
        by_rho = sd.group(group, "rho")
        xs = [rho for rho in rhos if (rho,) in by_rho]
        means = [sd.mean([r["tte_s"] for r in by_rho[(rho,)]]) for rho in xs]
        counts = sorted({len(by_rho[(rho,)]) for rho in xs})
        trials = "/".join(str(c) for c in counts)
        ax.plot(xs, means, marker=marker, color=colour, label=f"{label} ({trials} trials)")
    ax.set_xlabel("turning radius ρ [m]")
    ax.set_ylabel("mean TTE [s]")
    ax.set_title("DTSP solutions against Bézier curves, δ = 0, n = 22")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    sd.save(fig, a.out_dir, "fig5-rho")


if __name__ == "__main__":
    main()
