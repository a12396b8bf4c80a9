"""The Python module (python/gsdem_module.cpp, python/gsdem/__init__.py), under pytest:

    PYTHONPATH=build/python GSDEM_SOURCE_DIR=$PWD GSDEM_BIN=build/bin/gsdem python3 -m pytest tests/python

Scenes from files and dicts, their check and echo, errors as exceptions naming key and line, a
run stepped from Python (phases, steps, simulated time) with its state as read-only numpy views,
and the same run as the program's, bit for bit.
"""
import os
import re
import subprocess
import threading
import time

import numpy as np
import pytest
import yaml

import gsdem

SRC = os.environ.get("GSDEM_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
GSDEM = os.environ.get("GSDEM_BIN", os.path.join(SRC, "build", "bin", "gsdem"))
TINY = os.path.join(SRC, "examples", "tiny-squeeze.yaml")


def test_scene_load_with_overrides_echoes_them():
    scene = gsdem.Scene.load(TINY, set={"material.friction": 0.4, "seed": 3})
    echo = yaml.safe_load(scene.echo())
    assert echo["material"]["friction"] == 0.4
    assert echo["seed"] == 3
    assert scene.name == "tiny-squeeze" and scene.elements == 300


def test_scene_from_a_dict_is_the_scene_from_its_file():
    with open(TINY) as f:
        as_dict = yaml.safe_load(f)
    assert gsdem.Scene(as_dict).echo() == gsdem.Scene.load(TINY).echo()


def test_check_reports_what_the_program_says():
    report = gsdem.Scene.load(TINY).check()
    assert report["elements"] == sum(c["count"] for c in report["classes"]) == 300
    assert [p["type"] for p in report["phases"]] == ["fill", "squeeze", "hold"]
    assert report["time_step"]["adaptive"] and report["time_step"]["dt_s"] < report["time_step"]["max_dt_s"]
    # The program's own check prints the same expected steps (3 significant digits).
    out = subprocess.run([GSDEM, "check", TINY, "--no-timing"], capture_output=True, text=True, check=True).stdout
    printed = float(re.search(r"expected: .* s simulated \(.*\), ([0-9.e+]+) steps", out).group(1))
    assert report["expected_steps"] == pytest.approx(printed, rel=5e-3)
    assert report["expected_steps"] < report["max_steps"]
    memory = float(re.search(r"memory about ([0-9.]+) MB", out).group(1))
    assert report["memory_MB"] == pytest.approx(memory, abs=0.05)


def test_check_warns_of_the_element_table_as_the_program_does(tmp_path):
    # 0.3 % on an 8 mm sieve is about 0.02 of an element among 942 (none comes from it); 1 % on a
    # 0.5 mm sieve gives elements a sixth of the 3.2 mm ones' size (beyond 4:1).
    sieve = tmp_path / "sand.csv"
    sieve.write_text("sieve_mm,mass_percent\n8.0,0.3\n3.2,50\n1.6,48.7\n0.5,1.0\n")
    with open(TINY) as f:
        scene = yaml.safe_load(f)
    scene["sand"] = {"sieve_file": str(sieve), "elements": 942, "solid_volume_m3": 7e-5}
    path = tmp_path / "own-sand.yaml"
    path.write_text(yaml.safe_dump(scene))
    warnings = gsdem.Scene.load(str(path)).check()["warnings"]
    assert len(warnings) == 2
    assert warnings[0].startswith("no element comes from the sieve 8 mm (0.3 %)")
    assert warnings[1].startswith("the largest element is")
    out = subprocess.run([GSDEM, "check", str(path), "--no-timing"], capture_output=True, text=True, check=True).stdout
    assert [line[len("warning: "):] for line in out.splitlines() if line.startswith("warning: ")] == warnings
    assert gsdem.Scene.load(TINY).check()["warnings"] == []  # the paper's table, sizes within 4:1


def test_a_bad_scene_raises_scene_error_with_key_and_line():
    bad = os.path.join(SRC, "tests", "fixtures", "bad_scenes", "negative_friction.yaml")
    with pytest.raises(gsdem.SceneError) as caught:
        gsdem.Scene.load(bad)
    e = caught.value
    assert (e.key, e.line) == ("material.friction", 3)
    assert e.message == "must not be negative, got -0.2"
    # The program's message, word for word.
    p = subprocess.run([GSDEM, "check", bad], capture_output=True, text=True)
    assert p.returncode == 2 and p.stderr.strip() == "gsdem: error: " + str(e)
    # An override as well, and a SceneError is a ValueError.
    with pytest.raises(ValueError, match="material.friction: must not be negative"):
        gsdem.Scene.load(TINY, set={"material.friction": -1})
    with pytest.raises(gsdem.SceneError) as caught:
        gsdem.Scene({"sand": {"preset": "650", "elements": 10}, "phases": [{"type": "fill"}]})
    assert caught.value.key == "effects" and caught.value.line is None
    assert str(caught.value).startswith("scene 'given as a dict': effects: required")


def test_advance_by_steps_and_by_time_and_a_phase():
    sim = gsdem.Simulation(gsdem.Scene.load(TINY), threads=1)
    assert sim.phase == "fill" and sim.steps == 0
    sim.advance(steps=250)
    assert sim.steps == 250
    t = sim.time_s
    sim.advance(time_s=0.01)
    assert 0.01 <= sim.time_s - t < 0.01 + 2e-5  # to the first step at or past it
    sim.run_phase()  # the rest of the fill
    assert sim.phase == "squeeze"
    assert sim.sample()["void_fraction"] == pytest.approx(0.6, abs=0.03)
    with pytest.raises(ValueError):
        sim.advance()
    sim.run()
    assert sim.finished and sim.phase is None
    assert sim.sample()["plate_pressure_Pa"] == pytest.approx(0.98e6, rel=0.05)


def test_the_state_as_read_only_live_numpy_views():
    sim = gsdem.Simulation(gsdem.Scene.load(TINY), threads=1)
    pos, ids, radii, layers = sim.positions, sim.ids, sim.radii, sim.layers
    assert pos.shape == (300, 3) and pos.dtype == np.float64
    assert sorted(ids) == list(range(300))
    assert radii.shape == (300,) and np.all(radii > 0)
    with pytest.raises(ValueError):
        pos[0, 0] = 1.0  # read-only
    z_before = pos[:, 2].mean()
    sim.run_phase()  # the fill: the bed falls
    # The same arrays, no copy, now showing the settled bed (sorted anew in memory: by id).
    assert pos[:, 2].mean() < z_before - 0.01
    assert set(np.unique(layers)) == set(range(5))
    order = np.argsort(ids)
    assert np.array_equal(sim.positions[order], pos[order])
    assert np.all(np.abs(sim.velocities) < 5) and sim.forces.shape == (300, 3)


def test_contacts_are_every_touching_pair_with_its_stored_energy():
    sim = gsdem.Simulation(gsdem.Scene.load(TINY), threads=1)
    sim.run_phase()  # the settled fill
    c = sim.contacts()
    x, r = sim.positions, sim.radii
    # Every pair of the bed whose spheres overlap, found by brute force, is listed once.
    d = np.linalg.norm(x[:, None, :] - x[None, :, :], axis=2)
    gap = d - (r[:, None] + r[None, :])
    touching = {(a, b) for a, b in zip(*np.nonzero(np.triu(gap < 0, k=1)))}
    listed = {(min(a, b), max(a, b)) for a, b in zip(c["i"], c["j"])}
    assert len(listed) == len(c["i"]) == len(touching) == sim.sample()["contacts"] > 300
    assert listed == touching
    assert np.allclose(c["overlap_m"], -gap[c["i"], c["j"]], rtol=1e-12, atol=0)
    # Pressed shells store energy in every contact; a loose fill's weight presses none flat.
    assert np.all(c["elastic_energy_J"] > 0)
    assert np.all(c["flat_shells"] == 0)


def test_the_gil_is_released_while_it_steps():
    sim = gsdem.Simulation(gsdem.Scene.load(TINY), threads=1)
    worker = threading.Thread(target=lambda: sim.advance(steps=5000))
    ticks = 0
    worker.start()
    while worker.is_alive():
        ticks += 1
        time.sleep(0.001)
    worker.join()
    assert sim.steps == 5000
    assert ticks > 10  # Python ran beside the stepping


def test_a_run_from_python_is_the_programs_bit_for_bit(tmp_path):
    scene = gsdem.Scene.load(TINY)
    mine, theirs = tmp_path / "python", tmp_path / "cli"
    sim = gsdem.Simulation(scene, output=str(mine), threads=1)
    sim.advance(steps=1000)  # paused on the way, in pieces: still the same run
    sim.run_phase()
    sim.run()
    subprocess.run([GSDEM, "run", TINY, "-o", str(theirs), "--threads", "1", "--quiet"], check=True)
    assert (mine / "history.csv").read_bytes() == (theirs / "history.csv").read_bytes()
    import json
    a, b = (json.load(open(d / "run.json")) for d in (mine, theirs))
    assert a["status"] == b["status"] == "finished"
    assert a["final"] == b["final"] and a["steps"] == b["steps"]
    assert sim.sample()["void_fraction"] == b["final"]["void_fraction"]
    # The views equal the last snapshot the program wrote.
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    from vtkmodules.util.numpy_support import vtk_to_numpy
    last = sorted((theirs / "particles").glob("*.vtp"))[-1]
    r = vtkXMLPolyDataReader()
    r.SetFileName(str(last))
    r.Update()
    out = r.GetOutput()
    file_ids = vtk_to_numpy(out.GetPointData().GetArray("id"))
    file_pos = vtk_to_numpy(out.GetPoints().GetData())
    assert np.array_equal(file_pos[np.argsort(file_ids)], sim.positions[np.argsort(sim.ids)])


def test_a_run_directory_that_holds_another_run_is_refused(tmp_path):
    (tmp_path / "x").mkdir()
    (tmp_path / "x" / "notes.txt").write_text("mine")
    with pytest.raises(RuntimeError, match="not empty and holds no gsdem run"):
        gsdem.Simulation(gsdem.Scene.load(TINY), output=str(tmp_path / "x"))
    assert (tmp_path / "x" / "notes.txt").read_text() == "mine"


def test_a_callback_after_every_sample_or_every_n_steps_may_pause_the_run(tmp_path):
    sim = gsdem.Simulation(gsdem.Scene.load(TINY), output=str(tmp_path / "run"), threads=1)
    seen = []
    sim.run_phase(callback=lambda s: seen.append(s.time_s))  # after every history row
    assert len(seen) > 100 and all(b > a for a, b in zip(seen, seen[1:]))
    steps = []
    sim.advance(steps=1000, callback=lambda s: steps.append(s.steps), every_steps=250)
    assert np.all(np.diff(steps) == 250) and steps[-1] % 250 == 0
    # Returning False pauses the run there: the squeeze stopped as the plate first bears 10 kPa.
    sim.run(callback=lambda s: s.walls["plate_pressure_Pa"] < 1e4, every_steps=10)
    assert not sim.finished and sim.phase == "squeeze"
    assert 1e4 <= sim.walls["plate_pressure_Pa"] < 1e5 and sim.walls["plate_present"]
    # An exception in it pauses the run too, and reaches the caller.
    with pytest.raises(ZeroDivisionError):
        sim.advance(steps=100, callback=lambda s: 1 / 0, every_steps=10)
    sim.run()
    assert sim.finished


def test_the_history_is_history_csv_by_column(tmp_path):
    sim = gsdem.Simulation(gsdem.Scene.load(TINY), output=str(tmp_path / "run"), threads=1)
    sim.run()
    h = sim.history
    with open(tmp_path / "run" / "history.csv") as f:
        header = f.readline().strip().split(",")
        rows = [line.strip().split(",") for line in f]
    assert len(h["time_s"]) == len(rows)
    assert list(h["phase"]) == [r[header.index("phase")] for r in rows]
    for name in ("time_s", "void_fraction", "plate_pressure_Pa", "mean_coordination"):
        assert np.allclose(h[name], [float(r[header.index(name)]) for r in rows], rtol=1e-9, atol=0)


def test_ctrl_c_stops_with_a_checkpoint_and_restart_continues_it_bit_for_bit(tmp_path):
    import json
    import signal
    scene = gsdem.Scene.load(TINY)
    run = tmp_path / "stopped"
    sim = gsdem.Simulation(scene, output=str(run), threads=1)
    sim.advance(steps=3000)
    # Ctrl-C as the terminal sends it, during the next stretch of steps.
    with pytest.raises(KeyboardInterrupt, match="stopped by SIGINT at .* the checkpoint"):
        sim.advance(steps=50000, callback=lambda s: os.kill(os.getpid(), signal.SIGINT) if s.steps == 4000 else None,
                    every_steps=1000)
    assert json.load(open(run / "run.json"))["status"] == "stopped"
    with pytest.raises(RuntimeError, match="restart"):
        sim.run()
    again = gsdem.Simulation.restart(scene, str(run), threads=1)
    assert again.steps > 4000
    again.run()
    subprocess.run([GSDEM, "run", TINY, "-o", str(tmp_path / "whole"), "--threads", "1", "--quiet"], check=True)
    a, b = (json.load(open(d / "run.json")) for d in (run, tmp_path / "whole"))
    assert a["status"] == "finished" and a["final"] == b["final"] and a["steps"] == b["steps"]


def test_to_vtk_gives_the_elements_with_the_contracts_arrays():
    sim = gsdem.Simulation(gsdem.Scene.load(TINY), threads=1)
    sim.advance(steps=100)
    pd = gsdem.to_vtk(sim)
    assert pd.GetNumberOfPoints() == pd.GetNumberOfVerts() == 300
    from vtkmodules.util.numpy_support import vtk_to_numpy
    assert np.array_equal(vtk_to_numpy(pd.GetPoints().GetData()), sim.positions)
    for name in ("id", "radius", "layer", "velocity", "force"):
        assert pd.GetPointData().GetArray(name) is not None, name
    assert np.array_equal(vtk_to_numpy(pd.GetPointData().GetArray("id")), sim.ids)


def test_a_study_runs_and_collects_as_records(tmp_path):
    path = os.path.join(SRC, "examples", "studies", "tiny.yaml")
    out = str(tmp_path / "tiny")
    done = gsdem.study.run(path, jobs=2, out=out)
    assert done["ran"] == 4 and done["failed"] == []
    records = gsdem.study.collect(path, out=out)
    assert [r["status"] for r in records] == ["finished"] * 4
    assert {r["group"] for r in records} == {"walls-mu-0.3", "walls-mu-0.6"}
    assert all(0.2 < r["final_void"] < 0.4 for r in records), [r["final_void"] for r in records]
    assert gsdem.study.run(path, jobs=2, out=out)["done_before"] == 4  # resumable: nothing left


def test_calibrate_finds_the_cohesion_of_the_fill_void(tmp_path):
    scene = gsdem.Scene.load(TINY)
    c = gsdem.calibrate(scene, target_fill_void=0.60, tolerance=0.01, seeds=2, out=str(tmp_path / "cal"), jobs=2,
                        write=str(tmp_path / "calibrated.yaml"))
    assert c["key"] == "material.cohesion_strength_N_per_m"
    assert c["converged"] and abs(c["fill_void"] - 0.60) <= 0.01
    assert len(c["points"]) >= 1 and c["strength"] > 0
    calibrated = gsdem.Scene.load(str(tmp_path / "calibrated.yaml"))
    assert yaml.safe_load(calibrated.echo())["material"]["cohesion_strength_N_per_m"] == pytest.approx(c["strength"])
