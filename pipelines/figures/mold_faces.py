"""The table of docs/molds.md "Where the mold is soft": the solid fraction of the sand next to each
face of the two example patterns, averaged by area over the face's cells, from the cells
pipelines/mold_hardness.py writes with --csv (x, y, z, normal_z, area, solid_fraction).

    python3 pipelines/figures/mold_faces.py STEP.csv POCKET.csv

The faces are found from the patterns' shapes (examples/patterns/make_patterns.py, in mm: the step
a 70 x 40 block 12 high with a 35 wide step 24 high on it; the pocket two ribs 24 wide and 36 high on
a 6 mm base, a 12 mm slot between them) by each cell's centre and whether it faces up or sideways.
Prints the Markdown table.
"""
import argparse

import numpy as np


def near(a, b, tol=0.6):
    return np.abs(a - b) < tol


def faces_of_step(x, y, z, up, side):
    ax, ay = np.abs(x), np.abs(y)
    return [
        ("step: top of the upper step (24 mm)", up & near(z, 24)),
        ("step: top of the lower step (12 mm)", up & near(z, 12)),
        ("step: risers of the upper step", side & near(ax, 17.5) & (z > 12) & (ay < 19.5)),
        ("step: outer sides (x = +-35 mm)", side & near(ax, 35) & (z >= 4)),
        ("step: ends (y = +-20 mm)", side & near(ay, 20) & (z >= 4)),
        ("step: the feet of the sides, under 4 mm", side & (z < 4)),
    ]


def faces_of_pocket(x, y, z, up, side):
    ax, ay = np.abs(x), np.abs(y)
    walls = side & near(ax, 6) & (z > 6) & (ay < 19.5)
    return [
        ("pocket: tops of the ribs (36 mm)", up & near(z, 36)),
        ("pocket: outer sides of the ribs", side & near(ax, 30) & (ay < 19.5)),
        ("pocket: the pocket's walls", walls),
        ("pocket: the pocket's walls, lower half", walls & (z < 21)),
        ("pocket: the pocket's floor (6 mm)", up & near(z, 6) & (ax < 6)),
    ]


def face_means(csv_path, faces_of):
    cells = np.loadtxt(csv_path, delimiter=",", skiprows=1, ndmin=2)
    x, y, z = (1e3 * cells[:, k] for k in range(3))
    nz, area, solid = cells[:, 3], cells[:, 4], cells[:, 5]
    measured = ~np.isnan(solid)
    rows = []
    for name, mask in faces_of(x, y, z, nz > 0.9, np.abs(nz) < 0.1):
        m = mask & measured
        if not m.any():
            raise SystemExit("mold_faces: no measured cell on %s in %s" % (name, csv_path))
        rows.append((name, float(np.sum(solid[m] * area[m]) / np.sum(area[m]))))
    return rows


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("step_csv")
    p.add_argument("pocket_csv")
    a = p.parse_args()
    print("| face | solid fraction next to it |")
    print("| --- | --- |")
    for name, value in face_means(a.step_csv, faces_of_step) + face_means(a.pocket_csv, faces_of_pocket):
        print("| %s | %.2f |" % (name, value))


if __name__ == "__main__":
    main()
