#!/usr/bin/env python3
"""Tables and plots of scripts/sembian_sweep.sh: reads OUT/no_foam, OUT/lf_<cm>cm and
OUT/lf_2cm_sod_8cm (summary.json, gauges.csv) and writes OUT/sweep.csv, OUT/arrival.png and
OUT/gauges.png. Line plots with matplotlib.

usage: sembian_plot.py OUT CM [CM ...]"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    if len(sys.argv) < 2 or sys.argv[1] in ("-h", "--help"):
        print(__doc__)
        return 0 if len(sys.argv) > 1 else 2
    out, cms = sys.argv[1], [float(c) for c in sys.argv[2:]]
    cases = [("no_foam", 0.0, 0.0)] + [("lf_%scm" % fmt(c), c, 0.0) for c in cms] + [("lf_2cm_sod_8cm", 2.0, 8.0)]
    rows = []
    for name, lf, sod in cases:
        s = json.load(open(os.path.join(out, name, "summary.json")))
        row = {"case": name, "foam_thickness_cm": lf, "stand_off_cm": sod, "particles": s["particles"]}
        for g in ("S1", "S2", "S3"):
            e = s["gauges"][g]
            row[g + "_arrival_ms"] = e["arrival_time_s"] * 1e3 if e["arrival_time_s"] is not None else ""
            row[g + "_peak_bar"] = e["peak_pressure_Pa"] / 1e5
        rows.append(row)
    with open(os.path.join(out, "sweep.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        for r in rows:
            w.writerow({k: ("%.5g" % v if isinstance(v, float) else v) for k, v in r.items()})
    print(open(os.path.join(out, "sweep.csv")).read(), end="")

    zero = [r for r in rows if r["stand_off_cm"] == 0.0]
    fig, ax = plt.subplots(figsize=(5.5, 4))
    ax.plot([r["foam_thickness_cm"] for r in zero], [r["S3_arrival_ms"] for r in zero], "o-", label="foam at S3 (zero stand-off)")
    ax.axhline(rows[0]["S3_arrival_ms"], color="gray", ls="--", label="no foam")
    ax.set_xlabel("foam thickness $L_f$ [cm]")
    ax.set_ylabel("time of arrival at S3 [ms]")
    ax.set_title("Sembian foam tube, %d particles" % rows[0]["particles"])
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(out, "arrival.png"), dpi=120)

    fig, axes = plt.subplots(1, 3, figsize=(12, 3.6), sharey=True)
    for ax, g in zip(axes, ("S1", "S2", "S3")):
        for name, label in (("no_foam", "no foam"), ("lf_2cm_sod_8cm", "$L_f$ = 2 cm, SOD 8 cm")):
            t, p = [], []
            with open(os.path.join(out, name, "gauges.csv")) as f:
                for r in csv.DictReader(f):
                    t.append(float(r["time_s"]) * 1e3)
                    p.append(float(r[g + "_Pa"]) / 1e5)
            ax.plot(t, p, label=label)
        ax.set_title(g)
        ax.set_xlabel("t [ms]")
        ax.set_yscale("log")
    axes[0].set_ylabel("pressure [bar]")
    axes[0].legend()
    fig.tight_layout()
    fig.savefig(os.path.join(out, "gauges.png"), dpi=120)
    print("wrote %s/sweep.csv, arrival.png, gauges.png" % out)
    return 0


def fmt(c):
    return ("%g" % c)


if __name__ == "__main__":
    sys.exit(main())
