#!/usr/bin/env python3
"""Gauge pressure histories of one or many blastsph runs (the paper's Figs. 3, 4b): one panel
per gauge name, one line per run, from each run's gauges.csv (scenes with [[gauge]] tables).
Also writes every history into one CSV (run, gauge, time_s, pressure_Pa). matplotlib, not
ParaView's chart views (line plots of tables). Run with /usr/bin/python3 (or pvpython):

    /usr/bin/python3 paraview/gauges.py out/foam_tube --png gauges.png --csv gauges.csv
    ... --gauge mid --overpressure 1e5      (one gauge; p - p0 instead of p)
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import blastsph_runs as br  # noqa: E402

plt = br.pyplot()


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    br.plot_arguments(ap)
    ap.add_argument("--gauge", nargs="+", help="only these gauges (default: every gauge of the first run)")
    ap.add_argument("--overpressure", type=float, metavar="P0", help="plot p - P0 (Pa)")
    args = ap.parse_args(argv)
    data = [(br.label(r, args.labels, k), br.history(r, "gauges.csv", ("time_s",))) for k, r in enumerate(args.runs)]
    names = args.gauge or [c[:-3] for c in data[0][1] if c.endswith("_Pa")]
    if not names:
        br.fail("%s has no gauge columns" % os.path.join(args.runs[0], "gauges.csv"))
    for name, h in data:
        for g in names:
            if g + "_Pa" not in h:
                br.fail("run %s has no gauge %s (it has %s)" % (name, g, ", ".join(c[:-3] for c in h if c.endswith("_Pa"))))
    p0 = args.overpressure or 0.0
    fig, axes = plt.subplots(len(names), 1, sharex=True, figsize=(7, 2.6 * len(names) + 0.6), squeeze=False)
    rows = []
    for ax, g in zip(axes[:, 0], names):
        for name, h in data:
            p = [v - p0 for v in h[g + "_Pa"]]
            ax.plot([t * 1e3 for t in h["time_s"]], p, label=name, lw=1.2)
            rows += [[name, g, t, v] for t, v in zip(h["time_s"], h[g + "_Pa"])]
        ax.set_ylabel(("p - %g" % p0 if p0 else "p") + " [Pa]")
        ax.set_title("gauge " + g, fontsize=10)
        ax.grid(alpha=0.3)
    axes[-1, 0].set_xlabel("time [ms]")
    axes[0, 0].legend(fontsize=8)
    br.finish(fig, args, "gauge pressure", ["run", "gauge", "time_s", "pressure_Pa"], rows)


if __name__ == "__main__":
    main()
