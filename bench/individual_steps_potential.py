"""What individual time steps could save on a finished run with a global step: for each
snapshot, the particle-updates that power-of-two time bins would make, as a fraction of a
global step's (1 = no gain), the way sph/individual_steps.hpp chooses the bins:
- a particle's step is Eq. (35), C h / (|v| + c), taken at the particle and at every
  neighbour within its support 2h (the neighbours' CFL limit; C cancels);
- its bin is the coarsest power of two of the shortest step that the step fits,
  at most `levels` (default 8) bins coarser;
- the limiter: no bin more than 2 coarser than a neighbour's (iterated to a fixed point).
The acceleration and energy-change limits are left out (they bind in the first steps of a
tube only), and so are the wake-ups and the macro step's 5 % margin: the fraction is a lower
bound of the work, i.e. the gain is an upper bound. The run needs the fields velocity,
smoothing_length and sound_speed in its snapshots, at equal intervals. Prints one CSV row per
snapshot (time_s, particles, work_fraction) and the run's fraction: the snapshots' after
the first (a state at rest is one bin), each weighted by its global steps per second, 1 /
min dt.

    blastsph run SCENE --out RUN --set output.interval=1e-4 \
        --set 'output.fields=["velocity","smoothing_length","sound_speed"]'
    pvpython bench/individual_steps_potential.py RUN [levels]
"""
import os
import sys
import xml.etree.ElementTree as ET

import numpy as np
from scipy.spatial import cKDTree
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader


def snapshots(run):
    root = ET.parse(os.path.join(run, "particles.pvd")).getroot()
    for ds in root.iter("DataSet"):
        yield float(ds.get("timestep")), os.path.join(run, ds.get("file"))


def work_fraction(path, levels):
    r = vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    out = r.GetOutput()
    pd = out.GetPointData()
    field = lambda name: vtk_to_numpy(pd.GetArray(name))
    x = vtk_to_numpy(out.GetPoints().GetData())
    h, c = field("smoothing_length"), field("sound_speed")
    v = field("velocity").reshape(len(h), -1)
    own = h / (np.linalg.norm(v, axis=1) + c)  # Eq. (35) without C
    tree = cKDTree(x)
    ngb = tree.query_ball_point(x, 2.0 * h)  # the support
    dt = np.array([own[n].min() for n in ngb])
    k = np.minimum(np.floor(np.log2(dt / dt.min())), levels).astype(int)
    while True:  # the limiter: within 2 bins of every neighbour
        finest = np.array([k[n].min() for n in ngb])
        limited = np.minimum(k, finest + 2)
        if np.array_equal(limited, k):
            break
        k = limited
    return len(h), float(np.mean(np.ldexp(1.0, -k))), float(dt.min())


def main():
    run = sys.argv[1]
    levels = int(sys.argv[2]) if len(sys.argv) > 2 else 8
    print("time_s,particles,work_fraction")
    work, rate = [], []
    for t, path in snapshots(run):
        n, w, dt_min = work_fraction(path, levels)
        work.append(w)
        rate.append(1.0 / dt_min)
        print(f"{t:.6g},{n},{w:.4f}")
    if len(work) > 1:
        w, r = np.array(work[1:]), np.array(rate[1:])
        print(f"# work fraction of the run: {np.sum(w * r) / np.sum(r):.3f}", file=sys.stderr)


if __name__ == "__main__":
    main()
