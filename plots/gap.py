#!/usr/bin/python3
"""How far each solver is from the best possible: its mean TTE above the certified TTE bound (length only) and above
the certified flight-time bound over all orders (where the bounds file has it), and its mean length above the proven
shortest tour through the neighbourhoods, over delta (docs/bounds.md).

usage: plots/gap.py results/fig6-delta.csv OUT_DIR   (reads results/fig6-delta-bounds.csv beside it)
"""
import sweep_data as sd  # noqa: I001  (sets the file backend first)
import matplotlib.pyplot as plt  # noqa: E402


def main():
    a = sd.arguments(__doc__, lambda ap: ap.add_argument("--name", default="gap",
                                                         help="the figure's file name, without extension"))
    rows = sd.feasible(sd.read_results(a.results))
    bounds = sd.read_bounds(a.results)
    if not bounds:
        raise SystemExit(f"{a.results}: no bounds file beside it (an experiment with \"bounds\" writes one)")
    flight = any(b.get("flight_time_lb_s") is not None for b in bounds.values())
    fig, axes = plt.subplots(1, 3 if flight else 2, figsize=(16 if flight else 11, 4.2), sharex=True)
    tte_ax, len_ax = axes[0], axes[-1]
    for (config,), group in sd.group(rows, "config").items():
        colour, marker, label = sd.style(config)
        by_delta = sd.group([r for r in group if (r["instance"], r["delta"]) in bounds], "instance", "delta")
        keys = sorted(by_delta, key=lambda k: k[1])
        deltas = [d for (_, d) in keys]
        tte = {k: sd.mean([r["tte_s"] for r in by_delta[k]]) for k in keys}
        tte_gap = [100 * (tte[k] / bounds[k]["tte_lb_s"] - 1) for k in keys]
        len_gap = [100 * (sd.mean([r["length_m"] for r in by_delta[k]]) / bounds[k]["length_lb_m"] - 1) for k in keys]
        tte_ax.plot(deltas, tte_gap, marker=marker, color=colour, label=label)
        len_ax.plot(deltas, len_gap, marker=marker, color=colour, label=label)
        if flight:
            timed = [k for k in keys if bounds[k].get("flight_time_lb_s") is not None]
            axes[1].plot([k[1] for k in timed], [100 * (tte[k] / bounds[k]["flight_time_lb_s"] - 1) for k in timed],
                         marker=marker, color=colour, label=label)
    if flight:
        limits = sorted({b["flight_time_limit_s"] for b in bounds.values() if b.get("flight_time_limit_s") is not None})
        searched = f", {limits[0]:g} s each" if len(limits) == 1 else ""
        axes[1].set_ylabel(f"mean TTE above the flight-time bound{searched} [%]")
    tte_ax.set_ylabel("mean TTE above the TTE bound [%]")
    len_ax.set_ylabel("mean length above the shortest tour [%]")
    for ax in axes:
        ax.set_xlabel("sensing distance δ [m]")
        ax.set_ylim(bottom=0)
        ax.grid(alpha=0.3)
    tte_ax.legend(fontsize=8)
    proven = all(b["proven"] == "true" for b in bounds.values())
    fig.suptitle("Distance to the certified bounds, n = 22 (survplan bound: " +
                 ("all proven" if proven else "some not proven") + ")")
    sd.save(fig, a.out_dir, a.name)


if __name__ == "__main__":
    main()
