#!/usr/bin/env python3
"""Force and impulse on the wall, f_w(t) and I_w(t), of one or many blastsph runs on one
figure (the paper's Figs. 9, 11, 12, 16, 19): two panels sharing the time axis, one line per
run, from each run's wall_load.csv (scenes with a [wall_load] table). Also writes every
history into one CSV (run, time_s, force_N_per_m, impulse_Ns_per_m). matplotlib, not
ParaView's chart views: these are line plots of tables, and matplotlib's are publication
ready with less code. Run with /usr/bin/python3 (or pvpython):

    /usr/bin/python3 paraview/wall_loads.py out/unprotected out/trap --png loads.png --csv loads.csv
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
    ap.add_argument("--t-max", type=float, help="end of the time axis (s)")
    args = ap.parse_args(argv)
    fig, (af, ai) = plt.subplots(2, 1, sharex=True, figsize=(7, 6))
    rows = []
    for k, run in enumerate(args.runs):
        h = br.history(run, "wall_load.csv", ("time_s", "force_N_per_m", "impulse_Ns_per_m"))
        name = br.label(run, args.labels, k)
        t_ms = [t * 1e3 for t in h["time_s"]]
        af.plot(t_ms, h["force_N_per_m"], label=name, lw=1.2)
        ai.plot(t_ms, h["impulse_Ns_per_m"], label=name, lw=1.2)
        rows += [[name, t, f, i] for t, f, i in zip(h["time_s"], h["force_N_per_m"], h["impulse_Ns_per_m"])]
    af.set_ylabel("force $f_w$ [N/m]")
    ai.set_ylabel("impulse $I_w$ [N s/m]")
    ai.set_xlabel("time [ms]")
    if args.t_max:
        ai.set_xlim(0.0, args.t_max * 1e3)
    for a in (af, ai):
        a.grid(alpha=0.3)
    af.legend(fontsize=8)
    br.finish(fig, args, "wall load", ["run", "time_s", "force_N_per_m", "impulse_Ns_per_m"], rows)


if __name__ == "__main__":
    main()
