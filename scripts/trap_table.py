#!/usr/bin/env python3
"""Writes tables.csv / tables.md (and sweep.csv) of scripts/trap_tables.sh from the runs'
summary.json files, or with --convergence the rows of several such tables side by side.
Usage: trap_table.py OUT SPACING [SWEEP_RUN ...]
       trap_table.py --convergence OUT DIR1 DIR2 ...   (each DIR a trap_tables.sh output)"""
import json
import os
import sys

# Tables II and III of the paper, L_f = 0.1 m: t_a (ms), f_max and f_I (1e7 N/m), I_w(2 ms) (N s/m).
PAPER = {
    "unprotected": (0.315, 0.595, None, 1495.2),
    "aqueous_foam_barrier": (0.706, 0.702, 0.073, 2023.2),
    "shock_trap": (0.485, 0.083, None, 579.62),
    "aqueous_foam_trap": (0.921, 0.014, None, 106.07),
    "polystyrene_foam_barrier": (0.518, 1.5, 0.15, 1550.5),
    "polystyrene_foam_trap": (0.757, 0.017, None, 170.01),
}
ROWS = list(PAPER)


def load(out, name):
    path = os.path.join(out, name, "summary.json")
    if not os.path.exists(path):
        return None
    return json.load(open(path))


def fmt(v, spec):
    return "NA" if v is None else spec % v


def row(name, s, base):
    """Our columns for one run: status, t_a, f_max, f_I, I_w, f*, I*."""
    if s is None:
        return ["missing"] + ["NA"] * 6
    w = s.get("wall_load", {})
    status = s["status"] if s["status"] == "completed" else "%s at %.3g ms" % (s["status"], s["time_reached"] * 1e3)
    ta, fm, fi, iw = w.get("t_a_s"), w.get("f_max_N_per_m"), w.get("f_first_jump_N_per_m"), w.get("impulse_2ms_Ns_per_m")
    bw = base.get("wall_load", {}) if base else {}
    fstar = fm / bw["f_max_N_per_m"] if fm and bw.get("f_max_N_per_m") else None
    istar = iw / bw["impulse_2ms_Ns_per_m"] if iw and bw.get("impulse_2ms_Ns_per_m") else None
    return [status, fmt(ta and ta * 1e3, "%.3f"), fmt(fm, "%.4g"), fmt(fi, "%.3g"), fmt(iw, "%.5g"),
            fmt(fstar, "%.3f"), fmt(istar, "%.3f")]


def mass_balance(s):
    """(M - M0 - in + out) / M0 of a run with open faces: what the run lost or made."""
    if s is None:
        return "NA"
    return fmt(s.get("open_boundaries", {}).get("mass_balance_relative"), "%.1e")


def convergence(out, dirs):
    """One row per approach and spacing: t_a, f*, I*, mass balance; then the paper's."""
    md = ["| approach | spacing (m) | status | t_a (ms) | f_max (N/m) | I_w(2 ms) (N s/m) | f* | I* | mass balance |",
          "|" + "---|" * 9]
    lines = ["approach,spacing_m,status,t_a_ms,f_max_N_per_m,I_w_2ms_Ns_per_m,f_star,I_star,mass_balance_relative"]
    pb = PAPER["unprotected"]
    for name in ROWS:
        for d in dirs:
            spacing = open(os.path.join(d, "spacing")).read().strip() if os.path.exists(os.path.join(d, "spacing")) else d
            s = load(d, name)
            r = row(name, s, load(d, "unprotected"))
            cells = [name, spacing, r[0], r[1], r[2], r[4], r[5], r[6], mass_balance(s)]
            md.append("| " + " | ".join(cells) + " |")
            lines.append(",".join(cells))
        ta, fm, fi, iw = PAPER[name]
        md.append("| " + " | ".join([name, "paper (4e-4)", "", "%.3f" % ta, "%.4g" % (fm * 1e7), "%.5g" % iw,
                                     "%.3f" % (fm / pb[1]), "%.3f" % (iw / pb[3]), ""]) + " |")
    os.makedirs(out, exist_ok=True)
    open(os.path.join(out, "convergence.csv"), "w").write("\n".join(lines) + "\n")
    open(os.path.join(out, "convergence.md"), "w").write("\n".join(md) + "\n")
    print("\n".join(md))
    print("wrote " + os.path.join(out, "convergence.csv") + " and convergence.md")


def main():
    if sys.argv[1] == "--convergence":
        convergence(sys.argv[2], sys.argv[3:])
        return
    out, spacing, sweep = sys.argv[1], sys.argv[2], sys.argv[3:]
    open(os.path.join(out, "spacing"), "w").write(spacing + "\n")
    base = load(out, "unprotected")
    head = ["approach", "status", "t_a_ms", "f_max_N_per_m", "f_I_N_per_m", "I_w_2ms_Ns_per_m", "f_star", "I_star",
            "paper_t_a_ms", "paper_f_max_N_per_m", "paper_f_I_N_per_m", "paper_I_w_Ns_per_m", "paper_f_star", "paper_I_star"]
    lines, md = [",".join(head)], []
    md.append("| approach | status | t_a (ms) | f_max (N/m) | f_I (N/m) | I_w(2 ms) (N s/m) | f* | I* "
              "| paper t_a | paper f_max | paper f_I | paper I_w | paper f* | paper I* |")
    md.append("|" + "---|" * 14)
    pb = PAPER["unprotected"]
    for name in ROWS:
        ours = row(name, load(out, name), base)
        ta, fm, fi, iw = PAPER[name]
        paper = [fmt(ta, "%.3f"), fmt(fm * 1e7, "%.4g"), fmt(fi and fi * 1e7, "%.3g"), fmt(iw, "%.5g"),
                 "%.3f" % (fm / pb[1]), "%.3f" % (iw / pb[3])]
        lines.append(",".join([name] + ours + paper))
        md.append("| " + " | ".join([name] + ours + paper) + " |")
    open(os.path.join(out, "tables.csv"), "w").write("\n".join(lines) + "\n")
    open(os.path.join(out, "tables.md"), "w").write(
        "Tables II and III at spacing %s m (scripts/trap_tables.sh)\n\n" % spacing + "\n".join(md) + "\n")
    print("\n".join(md))
    if sweep:
        sl = [",".join(["run"] + head[1:8])]
        for name in sweep:
            sl.append(",".join([name] + row(name, load(out, name), base)))
        open(os.path.join(out, "sweep.csv"), "w").write("\n".join(sl) + "\n")
        print("\n".join(sl))
    print("wrote " + os.path.join(out, "tables.csv") + (" and sweep.csv" if sweep else ""))


if __name__ == "__main__":
    main()
