"""ctest: each paraview/ script runs on tiny runs' output and writes what its --help promises.

    /usr/bin/python3 scripts_run.py PARAVIEW_DIR OUT_DIR TRAP_RUN UNPROTECTED_RUN BLAST_RUN UNPROTECTED_REFERENCE"""
import csv
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pvtest  # noqa: E402

PY = "/usr/bin/python3"


run = pvtest.run


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def main():
    pv, out, trap, flat, blast, flat_ref = sys.argv[1:7]
    os.makedirs(out, exist_ok=True)
    for script in ("wall_loads.py", "gauges.py", "table.py", "blast.py", "reference_compare.py"):
        assert "usage" in run([PY, os.path.join(pv, script), "--help"]).lower(), script
    assert "usage" in run(pvtest.PVBATCH + [os.path.join(pv, "fields.py"), "--help"]).lower()

    # wall_loads.py: both runs in one CSV, every history row kept, a figure.
    run([PY, os.path.join(pv, "wall_loads.py"), flat, trap, "--png", os.path.join(out, "loads.png"),
         "--csv", os.path.join(out, "loads.csv")])
    r = rows(os.path.join(out, "loads.csv"))
    for d in (flat, trap):
        name = os.path.basename(os.path.normpath(d))
        expected = len(rows(os.path.join(d, "wall_load.csv")))
        got = sum(1 for x in r if x["run"] == name)
        assert got == expected, (name, got, expected)
    pvtest.not_blank(os.path.join(out, "loads.png"))

    # gauges.py: the trap scene's gauge, as many rows as its history.
    run([PY, os.path.join(pv, "gauges.py"), trap, "--png", os.path.join(out, "gauges.png"),
         "--csv", os.path.join(out, "gauges.csv")])
    assert len(rows(os.path.join(out, "gauges.csv"))) == len(rows(os.path.join(trap, "gauges.csv")))
    pvtest.not_blank(os.path.join(out, "gauges.png"))

    # table.py: the baseline's own ratios are 1, the other's those of the summaries (the trap
    # run stops before 2 ms: its I_w(2 ms) and I* are NA).
    run([PY, os.path.join(pv, "table.py"), flat, trap, "--baseline", flat, "--csv", os.path.join(out, "table.csv"),
         "--md", os.path.join(out, "table.md"), "--png", os.path.join(out, "table.png")])
    t = rows(os.path.join(out, "table.csv"))
    assert len(t) == 2 and t[0]["f_star"] == "1.0000" and t[0]["I_star"] == "1.0000", t
    assert t[1]["I_star"] == "NA", t
    import json

    fa = json.load(open(os.path.join(flat, "summary.json")))["wall_load"]["f_max_N_per_m"]
    fb = json.load(open(os.path.join(trap, "summary.json")))["wall_load"]["f_max_N_per_m"]
    assert abs(float(t[1]["f_star"]) - fb / fa) < 1e-4, (t[1], fb / fa)
    pvtest.not_blank(os.path.join(out, "table.png"))

    # blast.py: one row per gauge of the run (11), the ratios those of its blast.csv, a figure.
    # Without a [blast] table a run is refused (exit 2).
    run([PY, os.path.join(pv, "blast.py"), blast, "--png", os.path.join(out, "blast.png"),
         "--csv", os.path.join(out, "blast.csv")])
    b = rows(os.path.join(out, "blast.csv"))
    own = rows(os.path.join(blast, "blast.csv"))
    assert len(b) == len(own) == 11, (len(b), len(own))
    assert [x["overpressure_ratio"] for x in b] == [x["overpressure_ratio"] for x in own]
    pvtest.not_blank(os.path.join(out, "blast.png"))
    refused = pvtest.run_failing([PY, os.path.join(pv, "blast.py"), flat, "--png", os.path.join(out, "no.png")])
    assert "blast" in refused, refused

    # reference_compare.py: the run's errors against `blastsph reference` are those of the two
    # summaries; a run directory that is not a reference is refused (exit 2).
    run([PY, os.path.join(pv, "reference_compare.py"), flat, "--reference", flat_ref,
         "--csv", os.path.join(out, "reference.csv"), "--png", os.path.join(out, "reference.png")])
    e = rows(os.path.join(out, "reference.csv"))
    ms = json.load(open(os.path.join(flat, "summary.json")))["conservation"]["mass"]["final"]
    mr = json.load(open(os.path.join(flat_ref, "summary.json")))["conservation"]["mass"]["final"]
    assert len(e) == 1 and abs(float(e[0]["mass_error"]) - (ms / mr - 1.0)) < 1e-12, (e, ms, mr)
    assert 0.0 < float(e[0]["l1_density_kg_m3"]) < 1.0, e
    pvtest.not_blank(os.path.join(out, "reference.png"))
    refused = pvtest.run_failing([PY, os.path.join(pv, "reference_compare.py"), flat, "--reference", trap])
    assert "not written by blastsph reference" in refused, refused

    # An axisymmetric run's state.py shows the body of revolution on request; a planar run's
    # refuses the request.
    revolved = run(pvtest.PVBATCH + [os.path.join(blast, "state.py"), "--png", os.path.join(out, "revolved"),
                                     "--revolve", "--color", "pressure", "--times", "1.2e-3"])
    pngs = [l for l in revolved.splitlines() if l.endswith(".png")]
    assert len(pngs) == 1 and os.path.basename(pngs[0]).startswith("revolved_pressure_"), pngs
    pvtest.not_blank(pngs[0])
    refused = pvtest.run_failing(pvtest.PVBATCH + [os.path.join(flat, "state.py"), "--png", os.path.join(out, "no"),
                                                   "--revolve"])
    assert "--revolve is for axisymmetric runs" in refused, refused

    # fields.py: the snapshots nearest two times, both colourings, and the panels.
    figs = os.path.join(out, "fields")
    run(pvtest.PVBATCH + [os.path.join(pv, "fields.py"), trap,
         "--times", "0", "3e-4", "--png", figs])
    for c in ("material", "pressure"):
        pvtest.not_blank(os.path.join(figs, "panel_%s.png" % c))
        pngs = [f for f in os.listdir(os.path.join(figs, os.path.basename(os.path.normpath(trap)))) if f.startswith(c)]
        assert len(pngs) == 2, pngs
    print("all paraview/ scripts wrote what they promise")


if __name__ == "__main__":
    main()
