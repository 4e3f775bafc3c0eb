#!/usr/bin/env python3
"""The wall-load table of several blastsph runs in the paper's columns (Tables II, III): the
arrival time t_a, the peak force f_max, the first jump f_I, the impulse I_w at 2 ms, and
f* = f_max / f_max(baseline), I* = I_w / I_w(baseline) against a chosen baseline run, from
each run's summary.json (scenes with a [wall_load] table). Writes CSV and Markdown, and with
--png a figure of f* and I* (Figs. 10, 13a, 17a): bars per run, or lines against --x (a
sweep, e.g. the foam thickness L_f). matplotlib for the figure. Run with /usr/bin/python3:

    /usr/bin/python3 paraview/table.py out/unprotected out/foam out/trap --baseline out/unprotected \\
        --csv table.csv --md table.md --png table.png
    ... out/lf_0.02 out/lf_0.05 out/lf_0.1 --x 0.02 0.05 0.1 --x-label "L_f [m]" --png sweep.png
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import blastsph_runs as br  # noqa: E402

HEAD = ["run", "status", "t_a_ms", "f_max_N_per_m", "f_I_N_per_m", "I_w_2ms_Ns_per_m", "f_star", "I_star"]


def loads(run):
    s = br.summary(run)
    w = s.get("wall_load")
    if w is None:
        br.fail("%s has no wall load (its scene has no [wall_load] table)" % run)
    status = s["status"] if s["status"] == "completed" else "%s at %.4g ms" % (s["status"], s["time_reached"] * 1e3)
    return status, w.get("t_a_s"), w.get("f_max_N_per_m"), w.get("f_first_jump_N_per_m"), w.get("impulse_2ms_Ns_per_m")


def ratio(a, b):
    return a / b if a is not None and b else None


def fmt(v, spec):
    return "NA" if v is None else spec % v


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+", help="run directories")
    ap.add_argument("--baseline", help="the run f* and I* are relative to (default: the first)")
    ap.add_argument("--labels", nargs="+", help="one label per run (default: the directory names)")
    ap.add_argument("--csv", help="write the table as CSV")
    ap.add_argument("--md", help="write the table as Markdown")
    ap.add_argument("--png", help="a figure of f* and I*")
    ap.add_argument("--x", type=float, nargs="+", help="one abscissa per run: lines against it instead of bars")
    ap.add_argument("--x-label", default="x")
    args = ap.parse_args(argv)
    if args.x and len(args.x) != len(args.runs):
        br.fail("--x needs one value per run (%d runs, %d values)" % (len(args.runs), len(args.x)))
    base = loads(args.baseline or args.runs[0])
    rows = []
    for k, run in enumerate(args.runs):
        status, ta, fm, fi, iw = loads(run)
        rows.append([br.label(run, args.labels, k), status, ta and ta * 1e3, fm, fi, iw, ratio(fm, base[2]), ratio(iw, base[4])])
    specs = ["%s", "%s", "%.4f", "%.4g", "%.4g", "%.5g", "%.4f", "%.4f"]
    text = [[fmt(v, sp) if not isinstance(v, str) else v for v, sp in zip(r, specs)] for r in rows]
    md = ["| " + " | ".join(HEAD) + " |", "|" + "---|" * len(HEAD)] + ["| " + " | ".join(r) + " |" for r in text]
    print("\n".join(md))
    if args.csv:
        br.write_csv(args.csv, HEAD, text)
    if args.md:
        with open(args.md, "w") as f:
            f.write("baseline: %s\n\n" % (args.baseline or args.runs[0]) + "\n".join(md) + "\n")
        print("wrote " + args.md)
    if args.png:
        plt = br.pyplot()
        fs = [r[6] if r[6] is not None else float("nan") for r in rows]
        ins = [r[7] if r[7] is not None else float("nan") for r in rows]
        fig, ax = plt.subplots(figsize=(7, 4))
        if args.x:
            ax.plot(args.x, fs, "o-", label="$f^*$")
            ax.plot(args.x, ins, "s--", label="$I^*$")
            ax.set_xlabel(args.x_label)
        else:
            pos = range(len(rows))
            ax.bar([p - 0.2 for p in pos], fs, width=0.4, label="$f^*$")
            ax.bar([p + 0.2 for p in pos], ins, width=0.4, label="$I^*$")
            ax.set_xticks(list(pos), [r[0] for r in rows], rotation=20, ha="right", fontsize=8)
        ax.axhline(1.0, color="k", lw=0.8)
        ax.set_ylabel("relative to " + br.label(args.baseline or args.runs[0]))
        ax.grid(alpha=0.3)
        ax.legend()
        br.save(fig, args.png)


if __name__ == "__main__":
    main()
