#!/usr/bin/env python3
"""Set 1D runs against a finite-volume reference of their scene (`blastsph reference`): the
domain's mass and energy at the end (summary.json "conservation"), the wall load at the end
and the wall impulse at 2 ms ("wall_load"), and the L1 norm of the density at the last
snapshot against the reference's profile at that time (profiles.csv), weighted by particle
volume m / rho (1 / rho where the snapshot has no mass field: the scene's particles then
have one mass).

    /usr/bin/python3 paraview/reference_compare.py out/unprotected_1d --reference out/unprotected_1d_reference \\
        [--csv errors.csv] [--png profiles.png]

Prints one line per run; --csv writes them (run,spacing_m,time_s,mass_error,energy_error,
f_end_error,impulse_2ms_error,l1_density_kg_m3), each error relative to the reference;
--png plots each run's density and pressure at the last snapshot over the reference's.
"""
import argparse
import csv
import os
import tomllib

import numpy as np

import blastsph_runs as runs
from profiles import read_vtp, series


def reference_profile(ref, time):
    """The reference's cells at the output time closest to `time` (which must be one of them)."""
    with open(os.path.join(ref, "profiles.csv")) as f:
        rows = list(csv.DictReader(f))
    times = np.array([float(r["time_s"]) for r in rows])
    t = times[np.argmin(np.abs(times - time))]
    if abs(t - time) > 1e-9 * max(abs(time), 1e-30):
        runs.fail("%s has no profile at t = %g s (the run's last snapshot); the nearest is %g s" % (ref, time, t))
    sel = [r for r, tt in zip(rows, times) if tt == t]
    return {k: np.array([float(r[c]) for r in sel])
            for k, c in [("x", "x_m"), ("density", "density_kg_m3"), ("pressure", "pressure_Pa")]}


def spacing(run):
    with open(os.path.join(run, "scene.resolved.toml"), "rb") as f:
        return tomllib.load(f)["resolution"]["spacing"]


def relative(a, b):
    return (a - b) / b if a is not None and b not in (None, 0.0) else float("nan")


def compare(run, ref, ref_summary):
    s = runs.summary(run)
    time, path = series(run)[-1]
    d = read_vtp(path)
    prof = reference_profile(ref, time)
    rho_ref = np.interp(d["x"], prof["x"], prof["density"])
    vol = d["mass"] / d["density"] if "mass" in d else 1.0 / d["density"]
    l1 = float(np.sum(vol * np.abs(d["density"] - rho_ref)) / np.sum(vol))
    c, cr = s["conservation"], ref_summary["conservation"]
    w, wr = s.get("wall_load", {}), ref_summary.get("wall_load", {})
    row = [runs.label(run), spacing(run), time,
           relative(c["mass"]["final"], cr["mass"]["final"]), relative(c["energy"]["final"], cr["energy"]["final"]),
           relative(w.get("f_end_N_per_m"), wr.get("f_end_N_per_m")),
           relative(w.get("impulse_2ms_Ns_per_m"), wr.get("impulse_2ms_Ns_per_m")), l1]
    return row, d, prof


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+", help="run directories of 1D runs of the reference's scene")
    ap.add_argument("--reference", required=True, help="the directory `blastsph reference` wrote")
    ap.add_argument("--csv")
    ap.add_argument("--png")
    ap.add_argument("--labels", nargs="+")
    args = ap.parse_args(argv)
    ref_summary = runs.summary(args.reference)
    if ref_summary.get("kind") != "finite_volume_reference":
        runs.fail("%s was not written by blastsph reference" % args.reference)
    header = ["run", "spacing_m", "time_s", "mass_error", "energy_error", "f_end_error", "impulse_2ms_error",
              "l1_density_kg_m3"]
    rows, shown = [], []
    for k, run in enumerate(args.runs):
        row, d, prof = compare(run, args.reference, ref_summary)
        row[0] = runs.label(run, args.labels, k)
        rows.append(row)
        shown.append((row[0], d, prof))
        print("%-24s dx %.3g m  t %.4g s  mass %+.2f %%  energy %+.2f %%  f_end %+.2f %%  I_2ms %+.2f %%  "
              "L1(rho) %.4g kg/m3" % (row[0], row[1], row[2], 100 * row[3], 100 * row[4], 100 * row[5], 100 * row[6],
                                      row[7]))
    if args.csv:
        runs.write_csv(args.csv, header, rows)
    if args.png:
        plt = runs.pyplot()
        fig, axes = plt.subplots(1, 2, figsize=(11, 4))
        prof = shown[0][2]
        for ax, field, name in [(axes[0], "density", "density [kg/m$^3$]"), (axes[1], "pressure", "pressure [Pa]")]:
            ax.plot(prof["x"], prof[field], "k-", lw=1.2, label="finite-volume reference")
            for label, d, _ in shown:
                ax.plot(d["x"], d[field], ".", ms=2.5, label=label)
            ax.set_xlabel("x [m]")
            ax.set_ylabel(name)
        axes[0].legend(fontsize=8)
        fig.suptitle("t = %.4g s" % rows[0][2])
        runs.save(fig, args.png)


if __name__ == "__main__":
    main()
