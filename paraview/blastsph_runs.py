"""What the paraview/ scripts share: reading blastsph run directories (summary.json and the
CSV histories a run writes, docs/output.md) and naming runs on plots and tables."""
import csv
import json
import os
import sys


def fail(msg):
    """A clear error and exit code 2, as the solver does for bad input."""
    print("%s: %s" % (os.path.basename(sys.argv[0]), msg), file=sys.stderr)
    sys.exit(2)


def summary(run):
    path = os.path.join(run, "summary.json")
    if not os.path.exists(path):
        fail("%s is not a blastsph run directory (no summary.json)" % run)
    with open(path) as f:
        return json.load(f)


def label(run, labels=None, k=0):
    """The run's label: the k-th of --labels if given, else the run directory's name."""
    if labels and k < len(labels):
        return labels[k]
    return os.path.basename(os.path.normpath(run))


def history(run, name, needed=()):
    """A CSV history of a run (wall_load.csv, gauges.csv) as {column: [floats]}."""
    path = os.path.join(run, name)
    if not os.path.exists(path):
        fail("%s has no %s (does its scene have the table that writes it? docs/output.md)" % (run, name))
    with open(path) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        fail("%s is empty" % path)
    cols = {k: [float(r[k]) for r in rows] for k in rows[0]}
    for n in needed:
        if n not in cols:
            fail("%s has no column %s (it has %s)" % (path, n, ", ".join(cols)))
    return cols


def plot_arguments(ap):
    """The options every plotting script takes."""
    ap.add_argument("runs", nargs="+", help="run directories (blastsph run ... --out DIR)")
    ap.add_argument("--png", required=True, help="the figure")
    ap.add_argument("--csv", help="every history in one CSV")
    ap.add_argument("--labels", nargs="+", help="one label per run (default: the directory names)")
    ap.add_argument("--title")


def pyplot():
    """matplotlib's pyplot, drawing to files (no display needed)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def save(fig, path):
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    fig.savefig(path, dpi=150)
    print("wrote " + path)


def write_csv(path, header, rows):
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)
    print("wrote " + path)


def finish(fig, args, title, header, rows):
    """Titles a history plot (--title or `title`), writes its PNG and, with --csv, its lines."""
    fig.suptitle(args.title or title)
    save(fig, args.png)
    if args.csv:
        write_csv(args.csv, header, rows)
