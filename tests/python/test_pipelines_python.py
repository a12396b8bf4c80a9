"""The Python pipelines (pipelines/python/): each run on the tiny squeeze as a user would.

    PYTHONPATH=build/python GSDEM_SOURCE_DIR=$PWD python3 -m pytest tests/python/test_pipelines_python.py
"""
import os
import re
import shutil
import subprocess
import sys

import pytest

SRC = os.environ.get("GSDEM_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
TINY = os.path.join(SRC, "examples", "tiny-squeeze.yaml")
PIPELINES = os.path.join(SRC, "pipelines", "python")


def run(*argv):
    p = subprocess.run(list(argv), capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stdout + p.stderr
    return p.stdout


def test_the_parameter_scan_finds_a_frictionless_bed_denser():
    out = run(sys.executable, os.path.join(PIPELINES, "parameter_scan.py"), TINY, "0.2", "0.8")
    voids = [float(v) for v in re.findall(r"final void fraction ([0-9.]+)", out)]
    assert len(voids) == 2 and 0.2 < voids[0] < voids[1] < 0.4, out


def test_the_live_plot_draws_the_compaction_curve(tmp_path):
    png = tmp_path / "compaction.png"
    out = run(sys.executable, os.path.join(PIPELINES, "squeeze_live_plot.py"), TINY, "--png", str(png), "--threads", "1")
    final = float(re.search(r"final: void fraction ([0-9.]+) at ([0-9.]+) MPa", out).group(1))
    assert 0.25 < final < 0.35
    assert png.stat().st_size > 10000  # a figure, not an empty canvas


@pytest.mark.skipif(not shutil.which("pvpython") or not shutil.which("Xvfb"), reason="needs pvpython and Xvfb")
def test_the_render_in_situ_without_catalyst_saves_an_image_per_stretch(tmp_path):
    out = run(os.path.join(SRC, "tests", "plugin", "with_xvfb.sh"), "190", "pvpython",
              os.path.join(PIPELINES, "insitu_render.py"), TINY, str(tmp_path), "--every-s", "0.1", "--threads", "1")
    images = sorted(tmp_path.glob("bed_*.png"))
    # The tiny squeeze lasts 0.35 s: four stretches of 0.1 s, the last one cut short by its end.
    assert len(images) == 4 and "4 images" in out
    assert all(i.stat().st_size > 5000 for i in images)
