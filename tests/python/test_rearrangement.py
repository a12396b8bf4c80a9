"""pipelines/figures/rearrangement.py on the tiny squeeze (examples/tiny-squeeze.yaml, 300
elements): the measures of a squeeze stopped every 0.25 mm of plate travel, checked against what
they must be whatever the sand: the strain is the plate's travel over the bed's height, the plate's
work is the history's pressure integrated over the travel, the shells store no more than the plate
did, contacts come and go, and the plot writes its binned table.
"""
import csv
import math
import os
import subprocess
import sys

import pytest

SRC = os.environ.get("GSDEM_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
FIGURES = os.path.join(SRC, "pipelines", "figures")
sys.path.insert(0, FIGURES)
import rearrangement  # noqa: E402


@pytest.fixture(scope="module")
def tiny(tmp_path_factory):
    rearrangement.SANDS["tiny"] = "tiny-squeeze.yaml"
    out = tmp_path_factory.mktemp("rearrangement")
    path, stops = rearrangement.measure("tiny", 1, str(out / "tiny" / "seed-1.csv"))
    with open(path) as f:
        return out, [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)], stops


def test_a_row_every_quarter_millimetre_of_travel_from_where_the_plate_meets_the_bed(tiny):
    _, rows, stops = tiny
    assert len(rows) == stops > 100  # the tiny squeeze's plate travels about 38 mm
    travel = [r["plate_travel_m"] for r in rows]
    steps = [b - a for a, b in zip(travel, travel[1:])]
    # The last stop is where the squeeze reached its target pressure, part way.
    assert min(steps[:-1]) >= 0.25e-3 - 1e-9 and max(steps[:-1]) < 0.26e-3
    height = rows[0]["plate_travel_m"] / rows[0]["strain"]  # the bed's height where the plate met it
    for r in rows:
        assert r["strain"] == pytest.approx(r["plate_travel_m"] / height, rel=1e-5)
    assert 0.04 < height < 0.12 and rows[-1]["plate_pressure_Pa"] > 0.9e6


def test_the_plates_work_is_its_force_over_its_travel_and_the_shells_keep_less(tiny):
    _, rows, _ = tiny
    area = math.pi * 0.025 ** 2
    work, prev = 0.0, (0.0, 0.0)
    for r in rows:  # the same trapezoids, from the rows' own pressures and travels
        work += 0.5 * (prev[1] + r["plate_pressure_Pa"]) * area * (r["plate_travel_m"] - prev[0])
        prev = (r["plate_travel_m"], r["plate_pressure_Pa"])
    # The first trapezoid starts where the plate met the bed, at no load.
    assert rows[-1]["plate_work_J"] == pytest.approx(work, rel=1e-4)
    stored = [r["pair_energy_gained_J"] for r in rows]
    assert 0 < stored[-1] < rows[-1]["plate_work_J"]
    # Shells flatten only as the pressure builds: none at first, some at 0.98 MPa.
    assert rows[0]["share_with_a_flat_shell"] == 0 < rows[-1]["share_with_a_flat_shell"] < 1


def test_contacts_are_made_and_broken_and_elements_leave_the_affine_field(tiny):
    _, rows, _ = tiny
    assert all(r["contact_changes_per_contact_per_strain"] > 0 for r in rows[:10])
    assert all(r["nonaffine_diameters_per_strain"] > 0 for r in rows)
    assert rows[-1]["contacts"] > rows[0]["contacts"]  # a squeezed bed has more contacts


def test_the_plot_bins_the_seeds_by_pressure(tiny, tmp_path):
    out, _, _ = tiny
    png, table = tmp_path / "r.png", tmp_path / "r.csv"
    subprocess.run([sys.executable, os.path.join(FIGURES, "rearrangement.py"), "plot", str(out), str(png),
                    "--table", str(table)], check=True)
    assert png.stat().st_size > 10000
    with open(table) as f:
        bins = [r for r in csv.DictReader(f) if r["measure"] == "share_with_a_flat_shell"]
    assert [float(r["pressure_bin_centre_MPa"]) for r in bins] == sorted(float(r["pressure_bin_centre_MPa"]) for r in bins)
    assert all(r["seeds"] == "1" and r["sand"] == "tiny" for r in bins)
