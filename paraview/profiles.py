#!/usr/bin/env python3
"""Plot 1D profiles (density, velocity, pressure, internal energy against x) of a blastsph
run's snapshot, with the exact solution the run wrote (DIR/reference.csv) when it has one
(or, for a `finite_volume` reference, the scene on the finite-volume grid).

Reads the .vtp files with the VTK that ships in ParaView (python3-paraview) and plots with
matplotlib, which draws publication line plots more directly than ParaView's chart views.
Run with /usr/bin/python3 or pvpython:

    /usr/bin/python3 paraview/profiles.py out/sod_1d --png docs/img/sod_1d.png

In 2D runs every particle is plotted against its x (a tube periodic in y collapses onto one
curve when the flow is one-dimensional); runs whose reference is radial (Noh, Sedov) are
plotted against the distance r from the reference centre, with the radial velocity.
"""
import argparse
import csv
import os
import sys
import tomllib
import xml.etree.ElementTree as ET

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader  # noqa: E402

FIELDS = [("density", "density [kg/m$^3$]"), ("velocity", "velocity $v_x$ [m/s]"),
          ("pressure", "pressure [Pa]"), ("internal_energy", "internal energy [J/kg]")]


def series(run_dir):
    root = ET.parse(os.path.join(run_dir, "particles.pvd")).getroot()
    return [(float(d.get("timestep")), os.path.join(run_dir, d.get("file"))) for d in root.iter("DataSet")]


def reference_label(run_dir):
    """What the run's reference.csv holds: the exact solution, or the scene on the finite-volume grid."""
    path = os.path.join(run_dir, "scene.resolved.toml")
    if os.path.exists(path):
        with open(path, "rb") as f:
            if tomllib.load(f).get("reference", {}).get("type") == "finite_volume":
                return "finite-volume reference"
    return "exact"


def radial_center(run_dir):
    """The reference centre of a run with a radial reference (Noh, Sedov), else None."""
    path = os.path.join(run_dir, "scene.resolved.toml")
    if not os.path.exists(path):
        return None
    with open(path, "rb") as f:
        ref = tomllib.load(f).get("reference", {})
    return ref.get("center") if ref.get("type") in ("noh", "sedov") else None


def read_vtp(path, center=None):
    """Arrays of one snapshot; 'x' is the x coordinate, or the radius about `center`, and
    'velocity' the x component, or the radial one."""
    r = vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    out = r.GetOutput()
    pd = out.GetPointData()
    pts = vtk_to_numpy(out.GetPoints().GetData())
    data = {}
    for k in range(pd.GetNumberOfArrays()):
        data[pd.GetArrayName(k)] = vtk_to_numpy(pd.GetArray(k))
    if center is None:
        data["x"] = pts[:, 0]
        if "velocity" in data:
            data["velocity"] = data["velocity"][:, 0]
    else:
        c = np.zeros(3)
        c[: len(center)] = center
        d = pts - c
        rad = np.linalg.norm(d, axis=1)
        data["x"] = rad
        if "velocity" in data:
            data["velocity"] = np.einsum("ij,ij->i", data["velocity"], d) / np.where(rad > 0, rad, 1.0)
    return data


def read_reference(run_dir):
    path = os.path.join(run_dir, "reference.csv")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        rows = list(csv.DictReader(f))
    cols = {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}
    coord = cols["x_m"] if "x_m" in cols else cols["r_m"]
    return {"x": coord, "density": cols["density_kg_m3"], "velocity": cols["velocity_m_s"],
            "pressure": cols["pressure_Pa"], "internal_energy": cols["internal_energy_J_kg"]}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+", help="run directories (each holding particles.pvd)")
    ap.add_argument("--time", type=float, default=None, help="snapshot time [s] (default: the last)")
    ap.add_argument("--png", required=True, help="output image")
    ap.add_argument("--title", default=None)
    args = ap.parse_args(argv)

    fig, axes = plt.subplots(2, 2, figsize=(10, 7), sharex=True)
    ref_drawn = False
    for run in args.runs:
        snaps = series(run)
        if not snaps:
            sys.exit(f"{run}: particles.pvd lists no snapshots")
        t, path = snaps[-1] if args.time is None else min(snaps, key=lambda s: abs(s[0] - args.time))
        center = radial_center(run)
        d = read_vtp(path, center)
        label = f"{os.path.basename(os.path.normpath(run))} ({len(d['x'])} particles)"
        for ax, (key, name) in zip(axes.flat, FIELDS):
            if key in d:
                ax.plot(d["x"], d[key], ".", ms=2.5, label=label)
            ax.set_ylabel(name)
        ref = read_reference(run)
        if ref is not None and not ref_drawn and args.time is None:
            for ax, (key, _) in zip(axes.flat, FIELDS):
                lo, hi = ax.get_ylim()
                ax.plot(ref["x"], ref[key], "k-", lw=1.0, label=reference_label(run))
                # An exact profile that diverges (Sedov's u at the origin) must not squash
                # the particles' range.
                if key in d and np.nanmax(ref[key]) > 3.0 * max(np.nanmax(d[key]), 1e-300):
                    ax.set_ylim(lo, hi)
            ref_drawn = True
    for ax in axes[1]:
        ax.set_xlabel("x [m]" if center is None else "r [m]")
    if center is not None:
        axes[0][1].set_ylabel("radial velocity $v_r$ [m/s]")
    axes[0][0].legend(fontsize=8)
    fig.suptitle(args.title or f"t = {t:.4g} s")
    fig.tight_layout()
    fig.savefig(args.png, dpi=120)
    print(f"wrote {args.png}")


if __name__ == "__main__":
    main()
