"""How much a bed rearranges while the plate squeezes it, measured directly: the paper's Fig. 7
explains #650's curved void-pressure line by rearrangement (small elements moving into the pores
between large ones), which a one-size sand (M650) lacks. This runs the squeeze of each sand from
Python (the gsdem module), stops every 0.25 mm of plate travel and measures, between stops:

- contacts made or broken (by element ids), per contact and per unit of the bed's strain;
- the non-affine displacement: each element's move less the bed's uniform compression between
  the bottom and the plate (z scaled by the bed's height ratio), its mean over the elements in
  element diameters, per unit strain;
- the shells: the plate's work so far against the elastic energy the element pairs' shells gained
  since the plate met the bed (Simulation.contacts(); the rest went into sliding, rolling, damping
  and the walls' contacts), and the share of contacts with a shell pressed flat, the Hard-Core/
  Soft-Shell law's switch to the stiff core (paper Fig. 1).

    python3 pipelines/figures/rearrangement.py run out/docs/rearrangement          # 4 sands x 3 seeds
    python3 pipelines/figures/rearrangement.py plot out/docs/rearrangement docs/images/fig7_rearrangement.png \
        --table docs/studies/rearrangement/summary.csv

`run` writes one CSV per run (SAND/seed-K.csv, a row per stop) and skips those already there;
runs two at a time (--jobs). `plot` draws the measures against plate pressure, means of the seeds
in pressure bins, and writes the binned table. Needs the gsdem module on PYTHONPATH (build/python).
"""
import argparse
import concurrent.futures
import csv
import math
import os
import sys

SRC = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
SANDS = {"650": "squeeze-650.yaml", "M650": "squeeze-M650-961.yaml",
         "950": "squeeze-950-3007.yaml", "M950": "squeeze-M950-2998.yaml"}
COLUMNS = ["plate_travel_m", "plate_pressure_Pa", "void_fraction", "strain", "contacts",
           "contact_changes_per_contact_per_strain", "nonaffine_diameters_per_strain", "plate_work_J",
           "pair_energy_gained_J", "share_with_a_flat_shell"]
BINS_MPa = [0.0, 0.02, 0.05, 0.1, 0.2, 0.35, 0.5, 0.7, 0.98]


def by_id(sim):
    """Positions (N, 3) in id order, and the contacts as sorted int64 keys min(id) * N + max(id)."""
    import numpy as np
    ids = np.asarray(sim.ids)
    order = np.argsort(ids)
    c = sim.contacts()
    a, b = ids[c["i"]], ids[c["j"]]
    keys = np.minimum(a, b) * len(ids) + np.maximum(a, b)
    return np.array(sim.positions)[order], np.sort(keys), c


def measure(sand, seed, out_csv, travel_step_m=0.25e-3):
    """One run's squeeze, measured every travel_step_m of plate travel, into out_csv."""
    import numpy as np
    import gsdem
    scene = gsdem.Scene.load(os.path.join(SRC, "examples", SANDS[sand]), set={"seed": seed})
    sim = gsdem.Simulation(scene, threads=1)
    sim.run_phase()  # the fill
    if sim.phase != "squeeze":
        raise RuntimeError("%s seed %d: the phase after the fill is %s, not a squeeze" % (sand, seed, sim.phase))
    d_mean = 2 * float(np.mean(sim.radii))
    area = math.pi * sim_flask_radius(scene) ** 2
    sim.advance(steps=1)  # the squeeze's first step places the plate
    x0, keys0, c0 = by_id(sim)
    h0, p0 = sim.walls["plate_z_m"], 0.0
    h_start, work, rows = None, 0.0, []
    while sim.phase == "squeeze":
        # Step until the plate has travelled travel_step_m further, at its speed of now (a servo's
        # changes: then again for what is left).
        while sim.phase == "squeeze" and h0 - sim.walls["plate_z_m"] < travel_step_m:
            w = sim.walls
            left_m, speed = travel_step_m - (h0 - w["plate_z_m"]), -w["plate_speed_m_per_s"]
            sim.advance(time_s=left_m / speed) if speed > 0 else sim.advance(steps=50)
        walls = sim.walls
        h1, p1 = walls["plate_z_m"], walls["plate_pressure_Pa"]
        x1, keys1, c = by_id(sim)
        if h_start is None and p1 > 0:  # the plate's approach ends: it meets the bed
            h_start, energy_start = h0, float(np.sum(c0["elastic_energy_J"]))
        if h_start is not None:
            strain = (h0 - h1) / h0
            work += 0.5 * (p0 + p1) * area * (h0 - h1)
            changes = len(np.setxor1d(keys0, keys1, assume_unique=True))
            mean_contacts = 0.5 * (len(keys0) + len(keys1))
            affine = x0.copy()
            affine[:, 2] *= h1 / h0  # uniform compression between the bottom (z = 0) and the plate
            nonaffine = np.linalg.norm(x1 - affine, axis=1).mean()
            rows.append([h_start - h1, p1, sim.sample()["void_fraction"], (h_start - h1) / h_start, len(keys1),
                         changes / max(mean_contacts, 1) / strain, nonaffine / d_mean / strain, work,
                         float(np.sum(c["elastic_energy_J"])) - energy_start, float(np.mean(c["flat_shells"] > 0))])
        x0, keys0, c0, h0, p0 = x1, keys1, c, h1, p1
    os.makedirs(os.path.dirname(out_csv), exist_ok=True)
    with open(out_csv + ".part", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(COLUMNS)
        w.writerows(["%.6g" % v for v in r] for r in rows)
    os.replace(out_csv + ".part", out_csv)  # a run stopped half way leaves no CSV to skip
    return out_csv, len(rows)


def sim_flask_radius(scene):
    import yaml
    return float(yaml.safe_load(scene.echo())["flask"]["radius_m"])


def run(a):
    todo = [(s, k, os.path.join(a.out, s, "seed-%d.csv" % k)) for s in a.sands for k in range(1, a.seeds + 1)]
    todo = [t for t in todo if not os.path.exists(t[2])]
    print("rearrangement: %d runs to measure in %s, %d at a time" % (len(todo), a.out, a.jobs), flush=True)
    with concurrent.futures.ProcessPoolExecutor(a.jobs) as pool:
        futures = {pool.submit(measure, s, k, path): (s, k) for s, k, path in todo}
        for f in concurrent.futures.as_completed(futures):
            path, n = f.result()
            print("  %s seed %d: %d stops, %s" % (futures[f] + (n, path)), flush=True)


def read_rows(path):
    with open(path) as f:
        return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]


def binned(runs, column):
    """Per pressure bin: the mean over the runs of each run's mean of `column` in the bin."""
    out = []
    for lo, hi in zip(BINS_MPa, BINS_MPa[1:]):
        per_run = []
        for rows in runs:
            v = [r[column] for r in rows if lo <= r["plate_pressure_Pa"] / 1e6 < hi]
            if v:
                per_run.append(sum(v) / len(v))
        m = sum(per_run) / len(per_run) if per_run else float("nan")
        sd = math.sqrt(sum((x - m) ** 2 for x in per_run) / (len(per_run) - 1)) if len(per_run) > 1 else 0.0
        out.append((0.5 * (lo + hi), m, sd, len(per_run)))
    return out


def stored_share(rows):
    """The energy the pairs' shells gained over the plate's work, at the end of the squeeze."""
    return rows[-1]["pair_energy_gained_J"] / rows[-1]["plate_work_J"]


def plot(a):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    plt.rcParams.update({"font.size": 8, "axes.titlesize": 8, "legend.fontsize": 7, "lines.linewidth": 1.2})
    present = sorted(d for d in os.listdir(a.out) if os.path.isdir(os.path.join(a.out, d))) if os.path.isdir(a.out) else []
    sands = [s for s in SANDS if s in present] + [s for s in present if s not in SANDS]
    if not sands:
        sys.exit("rearrangement: no runs in %s (rearrangement.py run %s first)" % (a.out, a.out))
    runs = {s: [read_rows(os.path.join(a.out, s, f)) for f in sorted(os.listdir(os.path.join(a.out, s)))
                if f.endswith(".csv")] for s in sands}
    panels = [("contact_changes_per_contact_per_strain", "contacts made or broken\nper contact per unit strain"),
              ("nonaffine_diameters_per_strain", "non-affine displacement\n(element diameters per unit strain)"),
              ("share_with_a_flat_shell", "share of contacts with\na shell pressed flat")]
    style = {"650": ("#d62728", "-"), "M650": ("#d62728", "--"), "950": ("#1f77b4", "-"), "M950": ("#1f77b4", "--")}
    fig, axes = plt.subplots(1, 3, figsize=(7, 2.6))
    table = []
    for ax, (col, label) in zip(axes, panels):
        for s in sands:
            b = [x for x in binned(runs[s], col) if x[3] > 0]
            colour, ls = style.get(s, ("k", ":"))
            ax.errorbar([x[0] for x in b], [x[1] for x in b], yerr=[x[2] for x in b], color=colour, ls=ls,
                        capsize=2, label="#" + s if s[0] != "M" else s)
            table += [(s, col, x[0], x[1], x[2], x[3]) for x in b]
        ax.set_xlabel("plate pressure (MPa)")
        ax.set_title(label)
        ax.set_xscale("log")
    axes[0].legend()
    fig.tight_layout()
    fig.savefig(a.png, dpi=200)
    print("rearrangement: %s" % a.png)
    if a.table:
        os.makedirs(os.path.dirname(a.table) or ".", exist_ok=True)
        with open(a.table, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["sand", "measure", "pressure_bin_centre_MPa", "mean", "sd_over_seeds", "seeds"])
            w.writerows([s, c, "%.3g" % p, "%.4g" % m, "%.2g" % sd, n] for s, c, p, m, sd, n in table)
        print("rearrangement: %s" % a.table)
    for s in sands:
        shares = [stored_share(r) for r in runs[s]]
        print("  %-5s stored in the shells at the end: %.3f of the plate's work (seeds: %s)" %
              (s, sum(shares) / len(shares), " ".join("%.3f" % x for x in shares)))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="what", required=True)
    r = sub.add_parser("run", help="measure the squeezes (resumable)")
    r.add_argument("out")
    r.add_argument("--sands", nargs="+", default=list(SANDS), choices=list(SANDS))
    r.add_argument("--seeds", type=int, default=3)
    r.add_argument("--jobs", type=int, default=2)
    p = sub.add_parser("plot", help="draw the measures and write their table")
    p.add_argument("out")
    p.add_argument("png")
    p.add_argument("--table")
    a = ap.parse_args()
    run(a) if a.what == "run" else plot(a)


if __name__ == "__main__":
    main()
