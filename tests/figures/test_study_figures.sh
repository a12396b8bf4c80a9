#!/usr/bin/env bash
# The study figures on a tiny study (examples/studies/tiny.yaml: 2 cases x 2 seeds): each pipeline
# runs and writes a PNG of its stated size (7 x 3, 7 x 6 with Fig. 5's second row, 3.5 x 3, or the
# Pareto plot's 7 x 4.5 inches at 200 dpi) that is not blank.
# With the plugin, Fig. 8's layer renders too (under Xvfb).
# Usage: test_study_figures.sh GSDEM PVPYTHON [GreenSand.so]
set -euo pipefail
gsdem=$1 pvpython=$2 plugin=${3:-}
src=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$gsdem" study "$src/examples/studies/tiny.yaml" -o "$work/tiny" --jobs 2 > "$work/study.log"
figures="$src/pipelines/figures/study_figures.py"
"$pvpython" "$figures" fig5 "$work/tiny" "$work/fig5.png"
"$pvpython" "$figures" fig6 "$work/tiny" "$work/fig6.png"
"$pvpython" "$figures" fig7 "$work/tiny" "$work/fig7.png" --mono walls-mu-0.3 --psd walls-mu-0.6
# What accuracy costs: the tiny study's reference is walls-mu-0.3.
"$pvpython" "$src/pipelines/figures/accuracy_pareto.py" "$work/tiny" "$work/pareto.png" --table "$work/pareto.md"
grep -q "^| walls-mu-0.3 | 2 | 0.0000 (" "$work/pareto.md" || { echo "the reference's row: $(cat "$work/pareto.md")"; exit 1; }
pngs=(fig5:600x1400 fig6:600x700 fig7:600x1400 fig5rows:1200x1400 pareto:900x1400)
# Fig. 5's second row: a group named *-per-diameter (here a renamed copy of the study's record).
mkdir -p "$work/rows"
"$pvpython" - "$work/tiny/study.json" "$work/rows/study.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
for g in s["groups"] + s["runs"]:
    if g["group"] == "walls-mu-0.6":
        g["group"] = "walls-mu-0.6-per-diameter"
json.dump(s, open(sys.argv[2], "w"))
PY
for g in walls-mu-0.3 walls-mu-0.6; do ln -s "$work/tiny/$g" "$work/rows/$g"; done
"$pvpython" "$figures" fig5 "$work/rows" "$work/fig5rows.png"
# The sensitivity figure: the tiny study's groups as one setting of a sand (X, walls-mu-0.6) and of
# its one-size twin (MX, walls-mu-0.3); its difference is Fig. 7's two R^2 (linearity.csv).
mkdir -p "$work/pair"
"$pvpython" - "$work/tiny/study.json" "$work/pair/study.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
names = {"walls-mu-0.6": "X-default", "walls-mu-0.3": "MX-default"}
for g in s["groups"] + s["runs"]:
    g["group"] = names[g["group"]]
json.dump(s, open(sys.argv[2], "w"))
PY
for g in walls-mu-0.3 walls-mu-0.6; do ln -s "$work/tiny/$g" "$work/pair/$g"; done  # the runs keep their paths
"$pvpython" "$src/pipelines/figures/fig7_sensitivity.py" "$work/pair" "$work/fig7s.png" --csv "$work/fig7s.csv"
pngs+=(fig7s:640x1400)
if [ -n "$plugin" ]; then
  "$src/tests/plugin/with_xvfb.sh" 140 "$pvpython" "$src/pipelines/figures/fig8_layers.py" "$work/tiny" "$work/fig8.png" \
    --groups walls-mu-0.3 walls-mu-0.6 --plugin "$plugin"
  pngs+=(fig8:1380x1400)
fi
"$pvpython" - "$work" "${pngs[@]}" <<'PY'
import csv, sys
import matplotlib.image as image
work = sys.argv[1]
for arg in sys.argv[2:]:
    name, dims = arg.split(":")
    size = tuple(int(x) for x in dims.split("x"))
    img = image.imread("%s/%s.png" % (work, name))
    assert img.shape[:2] == size, "%s.png is %s, expected %s" % (name, img.shape[:2], size)
    grey = img[..., :3].mean(axis=2)
    # Drawn: a white page with dark axes and text, and some colour (the curves and bands).
    dark = (grey < 0.3).mean()
    coloured = ((img[..., :3].max(axis=2) - img[..., :3].min(axis=2)) > 0.3).mean()
    # The Pareto plot's colour is its markers on the front: with two groups and CPU times that
    # differ by noise, the other group may be off the front (grey), leaving the reference's marker
    # and label alone, 0.07 % of the image.
    least = 0.0003 if name == "pareto" else 0.001
    assert 0.005 < dark < 0.5 and coloured > least, "%s.png looks blank (dark %.4f, coloured %.4f)" % (name, dark, coloured)
    print("%s.png %dx%d, dark %.3f, coloured %.3f" % (name, size[1], size[0], dark, coloured))
rows = list(csv.DictReader(open(work + "/linearity.csv")))
assert [r["group"] for r in rows] == ["walls-mu-0.3", "walls-mu-0.6"], rows
assert all(0.5 < float(r["r2_line_mean"]) <= 1 for r in rows), rows
r2 = {r["group"]: float(r["r2_line_mean"]) for r in rows}
pair = list(csv.DictReader(open(work + "/fig7s.csv")))
assert [p["setting"] for p in pair] == ["default"], pair
assert abs(float(pair[0]["difference"]) - (r2["walls-mu-0.6"] - r2["walls-mu-0.3"])) < 2e-5, (pair, r2)
PY
