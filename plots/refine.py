#!/usr/bin/python3
"""The time-optimal reference for a given order: each SOM-Bézier seed's TTE before and after refining it in its own
visiting order, with the stop-and-go polygon's order refined and the certified TTE bound (docs/bounds.md).

usage: plots/refine.py results/refine.csv OUT_DIR   (reads results/refine-bounds.csv beside it)
"""
import sweep_data as sd  # noqa: I001  (sets the file backend first)
import matplotlib.pyplot as plt  # noqa: E402


def main():
    a = sd.arguments(__doc__, lambda ap: ap.add_argument("--name", default="refine",
                                                         help="the figure's file name, without extension"))
    rows = sd.feasible(sd.read_results(a.results))
    bounds = sd.read_bounds(a.results)
    deltas = sorted({r["delta"] for r in rows})
    fig, axes = plt.subplots(1, len(deltas), figsize=(5.5 * len(deltas), 4.2), squeeze=False)
    for ax, delta in zip(axes[0], deltas):
        at = [r for r in rows if r["delta"] == delta]
        by_config = sd.group(at, "config")
        som = {r["trial"]: r["tte_s"] for r in by_config.get(("som-bezier",), [])}
        refined = {r["trial"]: r["tte_s"] for r in by_config.get(("refine-som-bezier",), [])}
        trials = sorted(set(som) & set(refined))
        ax.plot(trials, [som[t] for t in trials], "o", color="tab:red", label="SOM (Bézier)")
        ax.plot(trials, [refined[t] for t in trials], "o", color="tab:red", mfc="none",
                label="SOM (Bézier), refined")
        for t in trials:
            ax.plot([t, t], [som[t], refined[t]], color="tab:red", alpha=0.3, lw=1)
        lines = [("stop-and-go", "tab:olive", "--"), ("refine-stop-and-go", "tab:olive", "-")]
        for config, colour, style in lines:
            if (config,) in by_config:
                value = by_config[(config,)][0]["tte_s"]
                label = "stop-and-go polygon" + (", its order refined" if config.startswith("refine") else "")
                ax.axhline(value, color=colour, ls=style, label=f"{label} ({value:.1f} s)")
        bound = bounds.get(("paper22-2d", delta)) or next((b for (i, d), b in bounds.items() if d == delta), None)
        if bound:
            ax.axhline(bound["tte_lb_s"], color="black", ls=":", label=f"certified TTE bound ({bound['tte_lb_s']:.1f} s)")
        ax.set_title(f"δ = {delta:g} m")
        ax.set_xlabel("seed")
        ax.set_ylabel("TTE [s]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle("Refining a tour in its own visiting order (point mass, LP), n = 22")
    sd.save(fig, a.out_dir, a.name)


if __name__ == "__main__":
    main()
