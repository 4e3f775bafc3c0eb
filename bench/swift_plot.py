#!/usr/bin/env python3
"""Error against wall time for bench/swift_comparison.sh: one panel per problem, L1(rho) per
particle (filled) and binned (open) for each variant, and SWIFT's points measured on this
machine type (2 threads, SPHENIX) where both its wall time and its error are known. Writes
OUT/comparison.csv (every run, both errors) and OUT/comparison.png.

    /usr/bin/python3 bench/swift_plot.py OUT
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# SWIFT 2026.04, SPHENIX, Wendland C6, 2 threads on this machine type: (particles, wall s,
# per-particle L1 rho, binned L1 rho); None where not measured.
SWIFT = {
    "sod_1d": [(14400, 63.5, None, None)],
    "sod_2d": [(37376, 17.1, None, None), (149504, 120.0, 0.0046, 0.00265)],
    "sedov_2d": [],
}
PROBLEMS = ["sod_1d", "sod_2d", "sedov_2d"]


def main():
    out = sys.argv[1]
    rows = []
    for p in PROBLEMS:
        study, binned = os.path.join(out, p, "study.csv"), os.path.join(out, p, "binned.csv")
        if not os.path.exists(study):
            continue
        b = {}
        if os.path.exists(binned):
            for r in csv.DictReader(open(binned)):
                b[(r["variant"], float(r["spacing_m"]))] = float(r["L1_density_binned"])
        for r in csv.DictReader(open(study)):
            if r["status"] != "completed":
                continue
            rows.append({"problem": p, "code": "blastsph", "variant": r["variant"], "particles": r["particles"],
                         "steps": r["steps"], "wall_s": r["wall_s"], "cpu_s": r["cpu_s"],
                         "L1_density": r["L1_density"],
                         "L1_density_binned": b.get((r["variant"], float(r["spacing_m"])), "")})
        for n, wall, l1, l1b in SWIFT[p]:
            rows.append({"problem": p, "code": "SWIFT", "variant": "sphenix", "particles": n, "steps": "",
                         "wall_s": wall, "cpu_s": "", "L1_density": l1 or "", "L1_density_binned": l1b or ""})
    with open(os.path.join(out, "comparison.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    fig, axes = plt.subplots(1, len(PROBLEMS), figsize=(5 * len(PROBLEMS), 4.2))
    for ax, p in zip(axes, PROBLEMS):
        mine = [r for r in rows if r["problem"] == p]
        for (variant, code), colour in zip(sorted({(r["variant"], r["code"]) for r in mine}), ["C0", "C1", "C2", "C4", "C5", "C3"]):
            sel = [r for r in mine if r["variant"] == variant and r["code"] == code]
            for key, marker, fill in (("L1_density", "o", colour), ("L1_density_binned", "s", "none")):
                pts = [(float(r["wall_s"]), float(r[key])) for r in sel if r[key] != ""]
                if pts:
                    ax.plot(*zip(*pts), marker=marker, color=colour, mfc=fill, ls="-" if code == "blastsph" else "none",
                            label=f"{code} {variant} ({'binned' if 'binned' in key else 'per particle'})")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("wall time [s], 2 threads")
        ax.set_ylabel("L1 density error")
        ax.set_title(p)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "comparison.png"), dpi=120)
    print(f"{os.path.join(out, 'comparison.csv')}, {os.path.join(out, 'comparison.png')}")


main()
