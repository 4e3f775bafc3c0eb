"""Binned L1 density error of every run of a `blastsph study` directory: in bins of the
reference coordinate (x for a Riemann problem, r for Sedov; bins of twice the run's spacing
over the reference's range), the particles' mean density against the mean of the exact
density at the same particles (the run's reference.csv, interpolated), averaged over the
bins. Averaging both sides over the same particles leaves out the bins' own resolution, so
the binned error is the per-particle one without the particle noise: much smaller where the
per-particle L1 of summary.json is noise, close to it where it is smearing. Prints CSV:
variant, spacing_m, particles, L1_density_binned.

    pvpython bench/swift_binned.py STUDY_DIR
"""
import bisect
import csv
import glob
import json
import math
import os
import sys
import tomllib

from paraview import servermanager as sm
from paraview.simple import XMLPolyDataReader
from vtk.numpy_interface import dataset_adapter as dsa


def exact_table(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    xs = [float(r[0]) for r in rows[1:]]
    rho = [float(r[1]) for r in rows[1:]]
    return rows[0][0], xs, rho


def interpolate(xs, ys, x):
    k = min(max(bisect.bisect_left(xs, x), 1), len(xs) - 1)
    t = (x - xs[k - 1]) / (xs[k] - xs[k - 1])
    return ys[k - 1] + t * (ys[k] - ys[k - 1])


def binned_l1(run):
    s = json.load(open(os.path.join(run, "summary.json")))
    coord, xs, rho_exact = exact_table(os.path.join(run, "reference.csv"))
    last = sorted(glob.glob(os.path.join(run, "particles_*.vtp")))[-1]
    d = dsa.WrapDataObject(sm.Fetch(XMLPolyDataReader(FileName=[last])))
    pts, rho = d.Points, d.PointData["density"]
    spacing = float(os.path.basename(run)[3:])
    if coord.startswith("r"):
        with open(os.path.join(run, "scene.resolved.toml"), "rb") as f:
            c = tomllib.load(f)["reference"]["center"]
        q = [math.hypot(p[0] - c[0], p[1] - c[1]) for p in pts]
    else:
        q = [p[0] for p in pts]
    lo, hi, w = xs[0], xs[-1], 2.0 * spacing
    nb = max(1, int((hi - lo) / w))
    sums, exact, counts = [0.0] * nb, [0.0] * nb, [0] * nb
    for qi, ri in zip(q, rho):
        k = int((qi - lo) / w)
        if 0 <= k < nb and lo <= qi <= hi:
            sums[k] += ri
            exact[k] += interpolate(xs, rho_exact, qi)
            counts[k] += 1
    err = [abs(sums[k] - exact[k]) / counts[k] for k in range(nb) if counts[k]]
    return s["particles"], sum(err) / len(err)


def main():
    study = sys.argv[1]
    print("variant,spacing_m,particles,L1_density_binned")
    for run in sorted(glob.glob(os.path.join(study, "*", "dx_*"))):
        n, e = binned_l1(run)
        print(f"{os.path.basename(os.path.dirname(run))},{os.path.basename(run)[3:]},{n},{e:.6g}")


main()
