# ---------------------------------------------------------------------------------------
# The rest is the same for every run (paraview/state_template.py in blastsph).
#
# Run in ParaView (View > Python Shell > Run Script, or `paraview --script=state.py`) it
# loads this run and sets the scene up. Under pvbatch it renders:
#
#   xvfb-run -a pvbatch state.py --png OUTDIR [--color material|pressure|both]
#                               [--times T1 T2 ...] [--size W H] [--revolve]
#
# one PNG per snapshot (or per chosen time: the nearest snapshot) and colouring, named
# OUTDIR/<color>_NNNNN.png (NNNNN the snapshot's number in particles.pvd), and prints them.
# An axisymmetric run (x the radius, y the axis) shows its meridional plane; with --revolve
# the body of revolution instead, three quarters of it, so that the cut shows the plane
# (OUTDIR/revolved_<color>_NNNNN.png).
import argparse
import math
import os
import sys

from paraview.simple import (ColorBy, GetAnimationScene, GetColorTransferFunction, GetOpacityTransferFunction,
                             GetScalarBar, Hide, PVDReader, Render, SaveScreenshot, Show, Text, XMLPolyDataReader,
                             CreateView, SetActiveView, Delaunay2D, RotationalExtrusion, Transform)

# Distinct colours for materials 0, 1, 2, ... (RGB in 0..1), chosen apart in hue and
# lightness so that two materials are told apart on screen and by a test reading pixels.
MATERIAL_COLOURS = [(0.12, 0.47, 0.71), (1.0, 0.5, 0.05), (0.17, 0.63, 0.17), (0.84, 0.15, 0.16),
                    (0.58, 0.40, 0.74), (0.55, 0.34, 0.29)]


def here():
    path = globals().get("__file__") or (sys.argv[0] if sys.argv and sys.argv[0] else "")
    return os.path.dirname(os.path.abspath(path)) if path else os.getcwd()


def options(argv):
    p = argparse.ArgumentParser(prog="state.py", description="ParaView state of the blastsph run " + RUN_NAME)
    p.add_argument("--png", metavar="OUTDIR", help="render PNGs into OUTDIR (offscreen under pvbatch) and stop")
    p.add_argument("--color", choices=["material", "pressure", "both"], default="both")
    p.add_argument("--times", type=float, nargs="+", metavar="T", help="only the snapshots nearest these times (s)")
    p.add_argument("--size", type=int, nargs=2, metavar=("W", "H"), help="image size in pixels")
    p.add_argument("--revolve", action="store_true",
                   help="axisymmetric runs: the body of revolution (three quarters) instead of the meridional plane")
    args, _ = p.parse_known_args(argv)
    if args.revolve and not AXISYMMETRIC:
        p.error("--revolve is for axisymmetric runs (this one is planar)")
    return args


def revolved(reader):
    """The meridional plane (x = r, y = z) triangulated and turned about the axis through 270
    degrees: the axis becomes the 3D z axis, and the quarter left open shows the plane."""
    plane = Delaunay2D(Input=reader)
    upright = Transform(Input=plane)
    upright.Transform = "Transform"
    upright.Transform.Rotate = [90.0, 0.0, 0.0]  # (r, z, 0) -> (r, 0, z)
    body = RotationalExtrusion(Input=upright)
    body.Resolution = 54
    body.Angle = 270.0
    return body


def frame_3d(view):
    """A perspective camera on the body of revolution from above its open quarter."""
    r, z0, z1 = DOMAIN_MAX[0], DOMAIN_MIN[1], DOMAIN_MAX[1]
    zc = 0.5 * (z0 + z1)
    size = max(2.0 * r, z1 - z0)
    view.CameraParallelProjection = 0
    view.CameraFocalPoint = [0.0, 0.0, zc]
    view.CameraPosition = [1.6 * size, -1.9 * size, zc + 1.3 * size]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.CameraViewAngle = 30.0


def frame(view, width_px, height_px, bottom_px):
    """A 2D camera looking down z that frames the domain, with a small margin, above a strip
    of bottom_px pixels left for the colour bar."""
    lo, hi = list(DOMAIN_MIN), list(DOMAIN_MAX)
    if DIMENSION == 1:  # a line: give it a strip of height to sit in
        lo, hi = [lo[0], -0.05 * (hi[0] - lo[0])], [hi[0], 0.05 * (hi[0] - lo[0])]
    w, h = hi[0] - lo[0], hi[1] - lo[1]
    usable = height_px - bottom_px
    m_per_px = max(h / usable, w / width_px) * 1.04
    cx = 0.5 * (lo[0] + hi[0])
    cy = 0.5 * (lo[1] + hi[1]) - 0.5 * bottom_px * m_per_px
    view.CameraPosition = [cx, cy, 10.0 * max(w, h)]
    view.CameraFocalPoint = [cx, cy, 0.0]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    view.CameraParallelProjection = 1
    view.CameraParallelScale = 0.5 * height_px * m_per_px
    return m_per_px


BAR_PX = 110  # the strip below the domain that holds the colour bar
view_height = [1]  # set once the image size is known


def image_size(args):
    if args.size:
        return args.size
    lo, hi = DOMAIN_MIN, DOMAIN_MAX
    aspect = (hi[1] - lo[1]) / (hi[0] - lo[0]) if DIMENSION == 2 else 0.1
    w = 1600
    return [w, max(240, min(1600, int(round(w * aspect * 1.04 / 8.0)) * 8 + BAR_PX + 40))]


def style_bar(bar, title):
    bar.Title = title
    bar.ComponentTitle = ""
    bar.TitleColor = bar.LabelColor = [0.0, 0.0, 0.0]
    bar.TitleFontSize = bar.LabelFontSize = 14
    bar.WindowLocation = "Any Location"
    bar.Orientation = "Horizontal"
    bar.Position = [0.35, 0.25 * BAR_PX / view_height[0]]
    bar.ScalarBarLength = 0.3


def colour_by_material(disp, view):
    ColorBy(disp, ("POINTS", "material"))
    lut = GetColorTransferFunction("material")
    lut.InterpretValuesAsCategories = 1
    ann, idx = [], []
    for k, name in enumerate(MATERIALS):
        ann += [str(k), name]
        idx += list(MATERIAL_COLOURS[k % len(MATERIAL_COLOURS)])
    lut.Annotations = ann
    lut.IndexedColors = idx
    bar = GetScalarBar(lut, view)
    style_bar(bar, "material")
    disp.SetScalarBarVisibility(view, True)
    return lut


def pressure_range(reader, times):
    """Smallest positive and largest pressure over the whole series (log colour scale)."""
    lo, hi = math.inf, 0.0
    for t in times:
        reader.UpdatePipeline(t)
        a = reader.PointData["pressure"]
        r = a.GetRange() if a is not None else (0.0, 0.0)
        hi = max(hi, r[1])
        if r[0] > 0.0:
            lo = min(lo, r[0])
    if hi <= 0.0:
        return 1.0, 10.0
    if not math.isfinite(lo) or lo <= 0.0:
        lo = hi * 1e-6
    return lo, max(hi, lo * 1.0001)


def colour_by_pressure(disp, view, rng):
    ColorBy(disp, ("POINTS", "pressure"))
    lut = GetColorTransferFunction("pressure")
    lut.ApplyPreset("Viridis (matplotlib)", True)
    lut.UseLogScale = 1
    lut.RescaleTransferFunction(rng[0], rng[1])
    lut.AutomaticRescaleRangeMode = "Never"
    GetOpacityTransferFunction("pressure").RescaleTransferFunction(rng[0], rng[1])
    bar = GetScalarBar(lut, view)
    style_bar(bar, "pressure [Pa]")
    disp.SetScalarBarVisibility(view, True)
    return lut


def main(argv):
    args = options(argv)
    d = here()
    reader = PVDReader(registrationName=RUN_NAME, FileName=os.path.join(d, "particles.pvd"))
    reader.UpdatePipelineInformation()
    times = list(reader.TimestepValues) if hasattr(reader.TimestepValues, "__len__") else [reader.TimestepValues]
    view = CreateView("RenderView")
    SetActiveView(view)
    view.OrientationAxesVisibility = 0
    view.Background = [1.0, 1.0, 1.0]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    W, H = image_size(args)
    view.ViewSize = [W, H]
    view_height[0] = H

    source = revolved(reader) if args.revolve else reader
    disp = Show(source, view)
    disp.SetRepresentationType("Surface" if args.revolve else "Points")
    # Obstacle outlines, and the wall particles (shown only where they act: the skew-gradient
    # walls and the fixed ghosts; with mirror surfaces they are in the pipeline, hidden).
    for name in ("obstacles.vtp", "walls.vtp"):
        path = os.path.join(d, "geometry", name)
        if os.path.exists(path):
            g = XMLPolyDataReader(registrationName=name, FileName=[path])
            gd = Show(g, view)
            gd.ColorArrayName = ["POINTS", ""]
            gd.AmbientColor = gd.DiffuseColor = [0.25, 0.25, 0.25] if name == "obstacles.vtp" else [0.6, 0.6, 0.6]
            gd.SetRepresentationType("Wireframe" if name == "obstacles.vtp" else "Points")
            gd.LineWidth = 2.0
            if name == "walls.vtp" and OBSTACLE_TREATMENT == "mirror":
                Hide(g, view)
    Render(view)  # the first render resets the camera: frame the domain after it
    if args.revolve:
        frame_3d(view)
    else:
        m_per_px = frame(view, W, H, BAR_PX)
        disp.PointSize = max(2.0, min(40.0, SPACING / m_per_px))
    label = Text(registrationName="time")
    label_disp = Show(label, view)
    label_disp.Color = [0.0, 0.0, 0.0]
    label_disp.FontSize = 14
    label_disp.WindowLocation = "Upper Left Corner"

    chosen = list(enumerate(times))
    if args.times:
        chosen = sorted({min(range(len(times)), key=lambda k: abs(times[k] - t)) for t in args.times})
        chosen = [(k, times[k]) for k in chosen]
    colours = ["material", "pressure"] if args.color == "both" else [args.color]
    prange = pressure_range(reader, [t for _, t in chosen]) if "pressure" in colours else None
    if not args.png:  # interactive: pressure, log scale, at the last snapshot
        colour_by_pressure(disp, view, prange or pressure_range(reader, times))
        label.Text = "%s  t = %.4g s" % (RUN_NAME, times[-1])
        GetAnimationScene().UpdateAnimationUsingDataTimeSteps()
        view.ViewTime = times[-1]
        Render(view)
        return
    os.makedirs(args.png, exist_ok=True)
    written = []
    for c in colours:
        lut = colour_by_material(disp, view) if c == "material" else colour_by_pressure(disp, view, prange)
        for k, t in chosen:
            view.ViewTime = t
            label.Text = "%s  t = %.4g ms" % (RUN_NAME, t * 1e3)
            Render(view)
            out = os.path.join(args.png, "%s%s_%05d.png" % ("revolved_" if args.revolve else "", c, k))
            SaveScreenshot(out, view, ImageResolution=[W, H], TransparentBackground=0)
            written.append(out)
        disp.SetScalarBarVisibility(view, False)
    for w in written:
        print(w)


main(sys.argv[1:])
