"""What decides how straight void fraction against plate pressure is: the sensitivity study of
examples/studies/fig7-sensitivity.yaml (#650 against M650) or fig7-sensitivity-950.yaml (#950
against M950), drawn as the R^2 of a straight line over 0.05-0.98 MPa (study_figures.py's
linearity, per run) of each sand at each setting, and their difference, size distribution less
one size, with its standard error. The paper's Fig. 7 has the one-size sand straighter: a negative
difference.

    pvpython pipelines/figures/fig7_sensitivity.py out/docs/studies/fig7-sensitivity \\
        docs/images/fig7_sensitivity.png --csv docs/studies/fig7-sensitivity/sensitivity.csv

Groups are named SAND-SETTING (650-friction-0.3, M650-friction-0.3); the first sand found is the
one with the size distribution, the one named M... the mono-size one.
"""
import argparse
import csv
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import study_figures as sf  # noqa: E402

plt = sf.plt


def settings_of(study):
    """[(setting, psd group, mono group)] in the study's order."""
    names = [g["group"] for g in study["groups"] if g["runs"] > 0]
    mono = sorted({n.split("-", 1)[0] for n in names if n.startswith("M")})
    psd = sorted({n.split("-", 1)[0] for n in names if not n.startswith("M")})
    if len(mono) != 1 or len(psd) != 1:
        sys.exit("fig7_sensitivity: expected groups SAND-SETTING of one sand and its M sand, got %s" % ", ".join(names))
    out = []
    for n in names:
        sand, setting = n.split("-", 1)
        if sand == psd[0] and "%s-%s" % (mono[0], setting) in names:
            out.append((setting, n, "%s-%s" % (mono[0], setting)))
    return psd[0], mono[0], out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("study")
    ap.add_argument("png")
    ap.add_argument("--csv")
    a = ap.parse_args()
    study = sf.load_study(a.study)
    psd, mono, settings = settings_of(study)
    rows = []
    for setting, g_psd, g_mono in settings:
        r_psd = [x[0] for x in sf.linearity(a.study, study, g_psd)]
        r_mono = [x[0] for x in sf.linearity(a.study, study, g_mono)]
        if len(r_psd) < 2 or len(r_mono) < 2:
            continue
        (m1, s1), (m2, s2) = sf.mean_sd(r_psd), sf.mean_sd(r_mono)
        diff, se = m1 - m2, math.sqrt(s1 ** 2 / len(r_psd) + s2 ** 2 / len(r_mono))
        rows.append((setting, len(r_psd), m1, s1, len(r_mono), m2, s2, diff, se))
    if not rows:
        sys.exit("fig7_sensitivity: %s: no setting with two finished runs of each sand" % a.study)
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(7, 3.2), sharey=True)
    ys = list(range(len(rows)))[::-1]
    ax.errorbar([r[2] for r in rows], [y + 0.12 for y in ys], xerr=[r[3] for r in rows], fmt="o", capsize=2,
                color=sf.COLOURS[1], label="#" + psd)
    ax.errorbar([r[5] for r in rows], [y - 0.12 for y in ys], xerr=[r[6] for r in rows], fmt="s", capsize=2,
                color=sf.COLOURS[0], mfc="none", label=mono)
    ax.set_yticks(ys)
    ax.set_yticklabels([r[0] for r in rows])
    ax.set_xlabel("R$^2$ of a straight line, 0.05-0.98 MPa (mean $\\pm$ sd)")
    ax.set_title("(a) how straight each sand's curve is")
    ax.legend(loc="lower left")
    ax.grid(True, alpha=0.3)
    bx.errorbar([r[7] for r in rows], ys, xerr=[2 * r[8] for r in rows], fmt="o", capsize=2, color="k")
    bx.axvline(0, color="grey", lw=0.8)
    bx.set_xlabel("R$^2$(#%s) $-$ R$^2$(%s) ($\\pm$ 2 standard errors)" % (psd, mono))
    bx.set_title("(b) < 0: the paper's trend (%s straighter)" % mono)
    bx.grid(True, alpha=0.3)
    sf.save(fig, a.png)
    if a.csv:
        os.makedirs(os.path.dirname(a.csv) or ".", exist_ok=True)
        with open(a.csv, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["setting", "runs_" + psd, "r2_%s_mean" % psd, "r2_%s_sd" % psd, "runs_" + mono,
                        "r2_%s_mean" % mono, "r2_%s_sd" % mono, "difference", "difference_standard_error"])
            w.writerows([r[0], r[1], "%.5f" % r[2], "%.5f" % r[3], r[4], "%.5f" % r[5], "%.5f" % r[6],
                         "%.5f" % r[7], "%.5f" % r[8]] for r in rows)
    for r in rows:
        print("%-16s R2 #%s %.4f +- %.4f  %s %.4f +- %.4f  difference %+.4f +- %.4f" % ((r[0], psd) + r[2:4] + (mono,) + r[5:]))


if __name__ == "__main__":
    main()
