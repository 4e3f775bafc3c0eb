"""Field snapshots of one or many blastsph runs as PNG, rendered offscreen by ParaView: the
material distribution (the paper's Figs. 14, 18) and the pressure field (log scale), at
chosen times, and a panel that stacks them (one row per time, one column per run); or, with
--animate, every snapshot as numbered PNG frames, joined into a movie by ffmpeg when it is
installed (ParaView's own movie writers are not in Debian's build). It drives each run's
DIR/state.py, so the pictures are the ones that state sets up. Run under pvbatch:

    scripts/pvbatch.sh paraview/fields.py out/trap --times 0.5e-3 1e-3 2e-3 --png figs/
    scripts/pvbatch.sh paraview/fields.py out/trap --animate --color pressure --png frames/
(scripts/pvbatch.sh is xvfb-run -a pvbatch, retried once if pvbatch aborts opening its window.)

Writes OUTDIR/<run>/<color>_NNNNN.png (NNNNN the snapshot's number) and, for --times,
OUTDIR/panel_<color>.png; with --animate and ffmpeg, OUTDIR/<run>/<color>.mp4.
"""
import argparse
import os
import runpy
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import blastsph_runs as br  # noqa: E402


def nearest_snapshot(run, t):
    """The number of the run's snapshot nearest time t, as state.py numbers its PNGs."""
    import xml.etree.ElementTree as ET

    times = [float(d.get("timestep")) for d in ET.parse(os.path.join(run, "particles.pvd")).getroot().iter("DataSet")]
    return min(range(len(times)), key=lambda k: abs(times[k] - t))


def render(run, out, color, times, size):
    state = os.path.join(run, "state.py")
    if not os.path.exists(state):
        br.fail("%s has no state.py (runs by a blastsph older than the state scripts lack one; rerun it)" % run)
    argv = [state, "--png", out, "--color", color]
    if times:
        argv += ["--times"] + ["%.17g" % t for t in times]
    if size:
        argv += ["--size"] + [str(v) for v in size]
    from paraview import simple

    simple.ResetSession()
    saved = sys.argv
    sys.argv = argv
    try:
        runpy.run_path(state, run_name="__main__")
    finally:
        sys.argv = saved


def panel(path, grid, row_labels, col_labels):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.image as mpimg
    import matplotlib.pyplot as plt

    first = mpimg.imread(grid[0][0])
    h, w = first.shape[0], first.shape[1]
    cols, rows = len(grid[0]), len(grid)
    fig, axes = plt.subplots(rows, cols, figsize=(6.4 * cols, 6.4 * cols * h / w * rows / cols + 0.4 * rows),
                             squeeze=False)
    for r in range(rows):
        for c in range(cols):
            ax = axes[r][c]
            ax.imshow(mpimg.imread(grid[r][c]))
            ax.set_axis_off()
            if r == 0:
                ax.set_title(col_labels[c], fontsize=10)
        axes[r][0].text(-0.01, 0.5, row_labels[r], transform=axes[r][0].transAxes, ha="right", va="center", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=150)
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+", help="run directories")
    ap.add_argument("--png", required=True, metavar="OUTDIR", help="where the images go")
    ap.add_argument("--times", type=float, nargs="+", help="times (s): the nearest snapshot of each")
    ap.add_argument("--animate", action="store_true", help="every snapshot, as frames (and a movie with ffmpeg)")
    ap.add_argument("--color", choices=["material", "pressure", "both"], default="both")
    ap.add_argument("--labels", nargs="+", help="one label per run (default: the directory names)")
    ap.add_argument("--size", type=int, nargs=2, metavar=("W", "H"), help="image size in pixels")
    args = ap.parse_args(argv)
    if not args.times and not args.animate:
        br.fail("give --times T1 T2 ... or --animate")
    colors = ["material", "pressure"] if args.color == "both" else [args.color]
    frames = {}
    for k, run in enumerate(args.runs):
        br.summary(run)  # a run directory, or a clear error
        out = os.path.join(args.png, br.label(run, args.labels, k))
        render(run, out, args.color, None if args.animate else args.times, args.size)
        frames[run] = out
        if args.animate:
            for c in colors:
                movie = os.path.join(out, c + ".mp4")
                if shutil.which("ffmpeg"):
                    subprocess.run(["ffmpeg", "-y", "-loglevel", "error", "-framerate", "8", "-pattern_type", "glob",
                                    "-i", os.path.join(out, c + "_*.png"), "-pix_fmt", "yuv420p",
                                    "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", movie], check=True)
                    print("wrote " + movie)
                else:
                    print("fields.py: ffmpeg is not installed: the frames are in %s (%s_NNNNN.png)" % (out, c))
    if args.times:
        for c in colors:
            cells = [[os.path.join(frames[run], "%s_%05d.png" % (c, nearest_snapshot(run, t))) for run in args.runs]
                     for t in args.times]
            path = os.path.join(args.png, "panel_%s.png" % c)
            panel(path, cells, ["t = %.4g ms" % (t * 1e3) for t in args.times],
                  [br.label(r, args.labels, k) for k, r in enumerate(args.runs)])
            print("wrote " + path)

main()
