"""Void fraction against height in the flask (GreenSand plugin, Void Fraction filter, height
profile output) at chosen output steps of a gsdem run: the density gradient from the plate
to the bottom. Writes a CSV (one void-fraction column per step) and, with --png, a chart.

    pvpython pipelines/void_profile.py RUN/run.json profile.csv [--steps 0 -1] [--slices N] \
        [--png profile.png] [--plugin build/lib/paraview-5.11/plugins/GreenSand/GreenSand.so]

--steps are output indices (default: the end of the fill and the last output). Each profile
has as many slices as fit its bed with none thinner than the largest element, unless --slices
says otherwise. The chart is drawn by matplotlib (no X server needed).
"""
import argparse
import csv
import os
import sys

from paraview.simple import *
from paraview import servermanager as sm

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import render_layers  # plugin loading and the end-of-fill step


def largest_diameter_m(src):
    info = src.GetDataInformation().DataInformation.GetPointDataInformation().GetArrayInformation("radius")
    return 2.0 * info.GetComponentRange(0)[1]


def profiles(run_json, steps, slices):
    """[(time, state, [(z_m, void_fraction), ...]), ...] for the output indices `steps`.

    slices None: as many as fit the bed with none thinner than the largest element (a thinner
    slice cuts through one layer of elements or the pores between, and the profile zig-zags)."""
    src = OpenDataFile(run_json)
    src.UpdatePipelineInformation()
    times = list(src.TimestepValues) or [0.0]
    rows = render_layers.run_history(run_json)
    if steps is None:
        steps = [render_layers.end_of_fill_index(rows, times), -1]
    src.UpdatePipeline(times[-1])
    d_max = largest_diameter_m(src)
    vf = VoidFraction(Input=src, ComputeVoxels=0, NumberOfSlices=1)
    out = []
    for k in steps:
        t = times[k]
        profile = ForceTime(Input=OutputPort(vf, 2), ForcedTime=t, IgnorePipelineTime=1)
        if slices is None:
            vf.NumberOfSlices = 1
            top = sm.Fetch(profile).GetColumnByName("z_top_m").GetValue(0)
            vf.NumberOfSlices = max(1, int(top / d_max))
        else:
            vf.NumberOfSlices = slices
        table = sm.Fetch(profile)
        z, phi = table.GetColumnByName("z_m"), table.GetColumnByName("void_fraction")
        state = render_layers.state_of(rows, t)[0].replace("\n", ", ")
        out.append((t, state, [(z.GetValue(i), phi.GetValue(i)) for i in range(table.GetNumberOfRows())]))
    return out


def write_csv(path, result):
    """One row per slice and step: the step's time, the slice's mid-height and its void fraction
    (the steps may have different numbers of slices)."""
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time_s", "state", "slice", "z_m", "void_fraction"])
        for t, state, rows in result:
            for i, (z, phi) in enumerate(rows):
                w.writerow([t, state, i, z, phi])


def chart(path, result):
    """Void fraction (x) against height in mm (y), one line per step, labelled by the state."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(5, 5.5), dpi=140)
    for t, state, rows in result:
        ax.plot([phi for _, phi in rows], [1e3 * z for z, _ in rows], marker="o", label=state)
    ax.set_xlabel("void fraction of the slice")
    ax.set_ylabel("height of the slice's middle (mm)")
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    ax.set_title("Void fraction against height\n(slices no thinner than the largest element)", fontsize=10)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("input", help="run.json of a gsdem run")
    p.add_argument("output", help="CSV to write")
    p.add_argument("--steps", type=int, nargs="+", help="output indices (default: end of fill, last)")
    p.add_argument("--slices", type=int, default=None,
                   help="slices of each profile (default: none thinner than the largest element)")
    p.add_argument("--png", help="also draw the profiles to this PNG")
    p.add_argument("--plugin", help="path of GreenSand.so")
    a = p.parse_args(argv)
    render_layers.load_plugin(a.plugin)
    globals().update({k: v for k, v in vars(render_layers).items() if k in
                      ("VoidFraction", "LayerColouring", "CoordinationNumber")})
    result = profiles(a.input, a.steps, a.slices)
    write_csv(a.output, result)
    for t, state, rows in result:
        print("%s: %d slices, void fraction %.3f (bottom slice) ... %.3f (top slice)"
              % (state, len(rows), rows[0][1], rows[-1][1]))
    if a.png:
        chart(a.png, result)


if __name__ == "__main__":
    main()
