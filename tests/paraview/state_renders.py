"""ctest: a run's state.py renders under pvbatch (offscreen, in xvfb) one PNG per snapshot and
colouring, none blank, both materials' colours present in every material image; and the
snapshots carry `kind`: the fluid (0, as many as the run's particles) and, for a scene with
an inflow face, its buffer particles (2).

    /usr/bin/python3 state_renders.py RUN_DIR OUT_DIR MATERIALS"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pvtest  # noqa: E402


def main():
    run, out, materials = sys.argv[1], sys.argv[2], int(sys.argv[3])
    import xml.etree.ElementTree as ET

    snapshots = len(list(ET.parse(os.path.join(run, "particles.pvd")).getroot().iter("DataSet")))
    stdout = pvtest.run(pvtest.PVBATCH + [os.path.join(run, "state.py"), "--png", out])
    written = [l for l in stdout.splitlines() if l.endswith(".png")]
    expected = {os.path.join(out, "%s_%05d.png" % (c, k)) for c in ("material", "pressure") for k in range(snapshots)}
    missing = expected - set(written)
    if missing:
        sys.exit("state.py did not write %s (wrote %s)" % (sorted(missing), written))
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    import json

    last = sorted(f for f in os.listdir(run) if f.startswith("particles_") and f.endswith(".vtp"))[-1]
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(os.path.join(run, last))
    reader.Update()
    kind = vtk_to_numpy(reader.GetOutput().GetPointData().GetArray("kind"))
    fluid = json.load(open(os.path.join(run, "summary.json")))["particles_final"]
    if (kind == 0).sum() != fluid or (kind == 2).sum() == 0 or set(kind.tolist()) - {0, 2}:
        sys.exit("%s: kind has %d fluid (run: %d), %d buffer, values %s" % (last, (kind == 0).sum(), fluid,
                                                                            (kind == 2).sum(), set(kind.tolist())))
    print("%s: %d fluid, %d buffer particles" % (last, (kind == 0).sum(), (kind == 2).sum()))
    for path in sorted(expected):
        spread = pvtest.not_blank(path)
        counts = pvtest.material_pixels(path, materials) if "material_" in os.path.basename(path) else []
        print("%s: spread %.1f, material pixels %s" % (path, spread, counts))


if __name__ == "__main__":
    main()
