"""Reads a blastsph run back through ParaView's own readers (pvpython / paraview.simple):
the .pvd as a time series and one .vtp, and checks point count, arrays and time values.

usage: read_back.py RUN_DIR EXPECTED_POINTS EXPECTED_SNAPSHOTS ARRAY [ARRAY ...]
"""
import json
import os
import sys

from paraview import servermanager as sm
from paraview.simple import PVDReader, XMLPolyDataReader

run, npts, nsnap, arrays = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4:]
fail = []

series = PVDReader(FileName=os.path.join(run, "particles.pvd"))
times = list(series.TimestepValues)
if len(times) != nsnap:
    fail.append(f"pvd lists {len(times)} time steps, expected {nsnap}: {times}")
summary = json.load(open(os.path.join(run, "summary.json")))
if times and abs(times[-1] - summary["time_reached"]) > 1e-12 * max(1.0, summary["time_reached"]):
    fail.append(f"last time step {times[-1]} is not the end time {summary['time_reached']}")
series.UpdatePipeline(times[-1] if times else 0.0)
data = sm.Fetch(series)
if data.GetNumberOfPoints() != npts:
    fail.append(f"series has {data.GetNumberOfPoints()} points, expected {npts}")

one = XMLPolyDataReader(FileName=[os.path.join(run, "particles_00000.vtp")])
one.UpdatePipeline()
d0 = sm.Fetch(one)
pd = d0.GetPointData()
names = [pd.GetArrayName(i) for i in range(pd.GetNumberOfArrays())]
for a in arrays:
    if a not in names:
        fail.append(f"array {a} missing; the file has {names}")
    elif pd.GetArray(a).GetNumberOfTuples() != npts:
        fail.append(f"array {a} has {pd.GetArray(a).GetNumberOfTuples()} tuples")
if d0.GetNumberOfVerts() != npts:
    fail.append(f"{d0.GetNumberOfVerts()} vertex cells, expected one per particle")
if d0.GetFieldData().GetArray("TimeValue") is None:
    fail.append("no TimeValue field array")
# What the snapshot is, readable without its run directory: against the run's own summary
# and resolved scene (each check names what a file without the label would lack).
fd = d0.GetFieldData()
def field(name):
    a = fd.GetAbstractArray(name)
    return None if a is None else [a.GetVariantValue(k).ToString() for k in range(a.GetNumberOfValues())]
expect = {"scene": [summary["scene"]["name"]], "step": ["0"], "spacing": ["0.02"], "material_names": None, "dt": None,
          "blastsph": None}
for name, want in expect.items():
    got = field(name)
    if got is None:
        fail.append(f"no field array {name}")
    elif want is not None and got != want:
        fail.append(f"field array {name} is {got}, expected {want}")
label = field("blastsph")
if label and not label[0].startswith("blastsph " + summary["provenance"]["version"] + " (commit " +
                                     summary["provenance"]["commit"][:12]):
    fail.append(f"field array blastsph is {label}, the summary's provenance {summary['provenance']}")
names_of = field("material_names")
if names_of is not None and names_of != ["gas"]:
    fail.append(f"material_names {names_of}, expected the scene's one material ['gas']")

if fail:
    print("\n".join(fail))
    sys.exit(1)
print(f"read back {npts} points, {len(names)} arrays, {len(times)} time steps: ok")
