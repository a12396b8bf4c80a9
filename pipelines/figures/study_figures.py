"""Figures of gsdem studies (`gsdem study`), the paper's Fig. 5-7, as PNG: means over the seeds with
a +-1 standard deviation band. Runs in pvpython (or python3): matplotlib draws them, since these are
static line plots with bands and a paper's fonts, which ParaView's chart views are not made for
(they are for exploring a run interactively).

    pvpython pipelines/figures/study_figures.py fig5 out/studies/element-counts docs/images/fig5_element_counts.png
    pvpython pipelines/figures/study_figures.py fig6 out/studies/sands docs/images/fig6_sands.png
    pvpython pipelines/figures/study_figures.py fig7 out/studies/sands docs/images/fig7_linearity.png
    pvpython pipelines/figures/study_figures.py all out/studies docs/images     # the three above
    pvpython pipelines/figures/study_figures.py table out/studies/sands         # a Markdown table of the groups

fig5: plate pressure against plate travel, and void fraction against plate pressure, per group; groups
named *-per-diameter (stiffness proportional to diameter) get a second row beside the first group.
fig6: void fraction against plate pressure per group (--groups: which, in order).
fig7: the mono-size sands (--mono) against the sands with a size distribution (--psd): void fraction
against plate pressure, and per group how straight the curve is above 0.05 MPa: R^2 of a straight
line and the curvature (the quadratic term of a parabola, 1/MPa^2). Also written as
linearity.csv beside the PNG.
Every figure is 7 x 3 inches at 200 dpi (two panels; 7 x 6 with a second row) or 3.5 x 3 inches (one),
8-point text. Fig. 8 (layer renders, the GreenSand plugin): fig8_layers.py; all of them from the
studies up: all_figures.sh.
"""
import argparse
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

plt.rcParams.update({"font.size": 8, "axes.titlesize": 8, "legend.fontsize": 7, "lines.linewidth": 1.2})
DPI = 200
COLOURS = ["#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#17becf"]


def load_study(study_dir):
    """study.json of a collected study (gsdem study collect)."""
    path = os.path.join(study_dir, "study.json")
    if not os.path.exists(path):
        sys.exit("%s: no study.json (run gsdem study, or gsdem study collect, first)" % study_dir)
    with open(path) as f:
        return json.load(f)


def squeeze_history(study_dir, run):
    """[(plate travel m, plate pressure Pa, void fraction)] of a run's squeeze rows."""
    rows = []
    with open(os.path.join(study_dir, run, "history.csv")) as f:
        for r in csv.DictReader(f):
            if r["phase"] == "squeeze":
                rows.append((float(r["plate_z_m"]), float(r["plate_pressure_Pa"]), float(r["void_fraction"])))
    if not rows:
        return []
    z0 = rows[0][0]
    return [(z0 - z, p, v) for z, p, v in rows]


def groups_of(study, wanted=None):
    """The study's groups with finished runs, in `wanted`'s order if given."""
    groups = {g["group"]: g for g in study["groups"] if g["runs"] > 0}
    names = wanted or [g["group"] for g in study["groups"] if g["runs"] > 0]
    missing = [n for n in names if n not in groups]
    if missing:
        sys.exit("%s: no finished runs for group(s) %s (groups: %s)" %
                 (study["study"], ", ".join(missing), ", ".join(groups)))
    return [groups[n] for n in names]


def finished_runs(study, group):
    return [r["run"] for r in study["runs"] if r["group"] == group and r["status"] == "finished"]


def mean_sd(values):
    n = len(values)
    m = sum(values) / n
    sd = math.sqrt(sum((v - m) ** 2 for v in values) / (n - 1)) if n > 1 else 0.0
    return m, sd


def label_of(group, runs):
    return "%s (%d run%s)" % (group, runs, "" if runs == 1 else "s")


def void_against_pressure(ax, study, groups, log_p=True, dashed=()):
    """Mean void fraction at the study's grid pressures, +-1 sd band; `dashed`: groups drawn dashed."""
    grid = study["pressures_Pa"]
    for k, g in enumerate(groups):
        pts = [(p / 1e6, g["void_at_%.4g_MPa" % (p / 1e6)]) for p in grid]
        pts = [(p, s["mean"], s["sd"] or 0.0) for p, s in pts if s["mean"] is not None]
        if not pts:
            continue
        p, m, sd = zip(*pts)
        c = COLOURS[k % len(COLOURS)]
        ax.plot(p, m, "--o" if g["group"] in dashed else "-o", color=c, markersize=2.5,
                label=label_of(g["group"], g["runs"]))
        ax.fill_between(p, [a - b for a, b in zip(m, sd)], [a + b for a, b in zip(m, sd)], color=c, alpha=0.2, lw=0)
    if log_p:
        ax.set_xscale("log")
    ax.set_xlabel("plate pressure P$_{sq}$ (MPa)")
    ax.set_ylabel("void fraction")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(loc="upper right")


def pressure_against_travel(ax, study_dir, study, groups):
    """Plate pressure against plate travel: the runs resampled on a common travel grid, mean +- sd."""
    for k, g in enumerate(groups):
        curves = [squeeze_history(study_dir, r) for r in finished_runs(study, g["group"])]
        curves = [c for c in curves if len(c) > 1]
        if not curves:
            continue
        top = min(c[-1][0] for c in curves)  # the travel every run reached
        xs = [top * i / 100 for i in range(101)]
        at = []
        for c in curves:
            ys, j = [], 0
            for x in xs:
                while j + 1 < len(c) - 1 and c[j + 1][0] < x:
                    j += 1
                (x0, p0, _), (x1, p1, _) = c[j], c[j + 1]
                ys.append(p0 + (x - x0) / (x1 - x0) * (p1 - p0) if x1 > x0 else p1)
            at.append(ys)
        stats = [mean_sd([a[i] for a in at]) for i in range(len(xs))]
        m = [s[0] / 1e6 for s in stats]
        sd = [s[1] / 1e6 for s in stats]
        c = COLOURS[k % len(COLOURS)]
        mm = [x * 1e3 for x in xs]
        ax.plot(mm, m, color=c, label=label_of(g["group"], len(curves)))
        ax.fill_between(mm, [a - b for a, b in zip(m, sd)], [a + b for a, b in zip(m, sd)], color=c, alpha=0.2, lw=0)
    ax.set_xlabel("plate travel from the start of the squeeze (mm)")
    ax.set_ylabel("plate pressure P$_{sq}$ (MPa)")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="upper left")


def fig5(study_dir, png, groups=None):
    """(a, b) the groups; with groups named *-per-diameter (stiffness proportional to the element
    diameter, sand.stiffness_from_elements) a second row (c, d): the first group against those."""
    study = load_study(study_dir)
    everything = [g["group"] for g in groups_of(study)]
    scaled = [n for n in everything if n.endswith("-per-diameter")]
    first = groups or [n for n in everything if n not in scaled]
    rows = [first] + ([[first[0]] + scaled] if scaled and not groups else [])
    fig, axes = plt.subplots(len(rows), 2, figsize=(7, 3 * len(rows)), squeeze=False)
    for k, names in enumerate(rows):
        gs = groups_of(study, names)
        a, b = axes[k]
        pressure_against_travel(a, study_dir, study, gs)
        void_against_pressure(b, study, gs)
        how = "" if len(rows) == 1 else ("the paper's tables: " if k == 0 else "k $\\propto$ d$_e$: ")
        a.set_title("(%s) %spressure against travel" % ("abcd"[2 * k], how))
        b.set_title("(%s) %svoid fraction against pressure" % ("abcd"[2 * k + 1], how))
    save(fig, png)


def fig6(study_dir, png, groups=None):
    study = load_study(study_dir)
    fig, ax = plt.subplots(figsize=(3.5, 3))
    void_against_pressure(ax, study, groups_of(study, groups), log_p=False)
    ax.set_title("void fraction against squeeze pressure")
    save(fig, png)


def fit(xs, ys, degree):
    """Least-squares polynomial coefficients (lowest power first) and R^2."""
    n = degree + 1
    a = [[sum(x ** (i + j) for x in xs) for j in range(n)] for i in range(n)]
    b = [sum(y * x ** i for x, y in zip(xs, ys)) for i in range(n)]
    for i in range(n):  # Gauss-Jordan on the normal equations (a few points, well scaled in MPa)
        piv = max(range(i, n), key=lambda r: abs(a[r][i]))
        a[i], a[piv], b[i], b[piv] = a[piv], a[i], b[piv], b[i]
        for r in range(n):
            if r != i:
                f = a[r][i] / a[i][i]
                a[r] = [u - f * v for u, v in zip(a[r], a[i])]
                b[r] -= f * b[i]
    coef = [b[i] / a[i][i] for i in range(n)]
    mean = sum(ys) / len(ys)
    ss_tot = sum((y - mean) ** 2 for y in ys)
    ss_res = sum((y - sum(c * x ** i for i, c in enumerate(coef))) ** 2 for x, y in zip(xs, ys))
    return coef, 1 - ss_res / ss_tot if ss_tot > 0 else 1.0


def linearity(study_dir, study, group, p_min_Pa=5e4):
    """Per run of the group: R^2 of a straight line and the quadratic coefficient (1/MPa^2) of void
    fraction against plate pressure (MPa) over the squeeze rows above p_min_Pa."""
    out = []
    for r in finished_runs(study, group):
        pts = [(p / 1e6, v) for _, p, v in squeeze_history(study_dir, r) if p > p_min_Pa]
        if len(pts) < 4:
            continue
        xs, ys = zip(*pts)
        _, r2 = fit(xs, ys, 1)
        (_, _, c2), _ = fit(xs, ys, 2)
        out.append((r2, c2))
    return out


def fig7(study_dir, png, mono=("M650", "M950"), psd=("650", "950")):
    study = load_study(study_dir)
    gs = groups_of(study, list(mono) + list(psd))
    fig, (a, b) = plt.subplots(1, 2, figsize=(7, 3))
    void_against_pressure(a, study, gs, log_p=False, dashed=set(mono))
    a.set_title("(a) mono-size (dashed) and size distribution")
    rows = []
    for k, g in enumerate(gs):
        per_run = linearity(study_dir, study, g["group"])
        if not per_run:
            continue
        r2 = mean_sd([x[0] for x in per_run])
        c2 = mean_sd([x[1] for x in per_run])
        rows.append((g["group"], len(per_run), r2, c2))
        c = COLOURS[k % len(COLOURS)]
        b.errorbar([k], [r2[0]], yerr=[r2[1]], fmt="o", color=c, capsize=3)
    b.set_xlim(-0.5, len(rows) - 0.5)
    b.set_xticks(range(len(rows)))
    b.set_xticklabels([r[0] for r in rows])
    b.set_ylabel("R$^2$ of a straight line, P$_{sq}$ > 0.05 MPa")
    b.set_title("(b) how straight each curve is (mean +- sd)")
    b.grid(True, alpha=0.3)
    save(fig, png)
    with open(os.path.join(os.path.dirname(png) or ".", "linearity.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["group", "runs", "r2_line_mean", "r2_line_sd", "curvature_per_MPa2_mean", "curvature_per_MPa2_sd"])
        for g, n, r2, c2 in rows:
            w.writerow([g, n, "%.5f" % r2[0], "%.5f" % r2[1], "%.4f" % c2[0], "%.4f" % c2[1]])


TABLE_COLUMNS = [("fill_void", "fill void", 3), ("void_at_0.483_MPa", "void at 0.48 MPa", 3),
                 ("final_void", "final void", 3), ("fill_height_m", "fill height mm", 1),
                 ("final_height_m", "final height mm", 1), ("compactability", "compactability", 3),
                 ("bottom_over_plate_pressure", "P_bottom/P_sq", 3), ("side_over_plate_pressure", "P_side/P_sq", 3),
                 ("mean_coordination", "coordination", 2), ("cpu_time_s", "CPU s per run", 0)]


def table(study_dir):
    """The groups' main aggregates as a Markdown table: mean +- sd over the seeds."""
    study = load_study(study_dir)
    lines = ["| group | runs | " + " | ".join(t for _, t, _ in TABLE_COLUMNS) + " |",
             "| --- | --- |" + " --- |" * len(TABLE_COLUMNS)]
    for g in groups_of(study):
        cells = []
        for key, _, digits in TABLE_COLUMNS:
            m, sd = g[key]["mean"], g[key]["sd"]
            scale = 1e3 if key.endswith("_m") else 1.0
            if m is None:
                cells.append("")
            else:
                cells.append("%.*f" % (digits, m * scale) + ("" if sd is None else " +- %.*f" % (digits, sd * scale)))
        lines.append("| %s | %d | %s |" % (g["group"], g["runs"], " | ".join(cells)))
    print("\n".join(lines))


def save(fig, png):
    os.makedirs(os.path.dirname(png) or ".", exist_ok=True)
    fig.tight_layout()
    fig.savefig(png, dpi=DPI)
    plt.close(fig)
    print("wrote", png)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("figure", choices=["fig5", "fig6", "fig7", "all", "table"])
    ap.add_argument("study", help="the study's directory (all: the folder of element-counts/ and sands/)")
    ap.add_argument("png", nargs="?", help="the PNG to write (all: the folder for them; table: none)")
    ap.add_argument("--groups", nargs="+", help="fig5, fig6: the groups to draw, in order (default: all)")
    ap.add_argument("--mono", nargs="+", default=["M650", "M950"], help="fig7: the mono-size groups")
    ap.add_argument("--psd", nargs="+", default=["650", "950"], help="fig7: the groups with a size distribution")
    a = ap.parse_args()
    if a.figure == "table":
        return table(a.study)
    if not a.png:
        ap.error("which PNG (or folder, for all) to write")
    if a.figure == "fig5":
        fig5(a.study, a.png, a.groups)
    elif a.figure == "fig6":
        fig6(a.study, a.png, a.groups)
    elif a.figure == "fig7":
        fig7(a.study, a.png, a.mono, a.psd)
    else:
        fig5(os.path.join(a.study, "element-counts"), os.path.join(a.png, "fig5_element_counts.png"))
        fig6(os.path.join(a.study, "sands"), os.path.join(a.png, "fig6_sands.png"), ["silica", "650", "950"])
        fig7(os.path.join(a.study, "sands"), os.path.join(a.png, "fig7_linearity.png"))


if __name__ == "__main__":
    main()
