"""A squeeze driven from Python, its compaction curve drawn as it goes: void fraction against plate
pressure (matplotlib), redrawn every few samples, in a window or (without a display, or with --png)
into a PNG at the end.

    PYTHONPATH=build/python python3 pipelines/python/squeeze_live_plot.py examples/squeeze-650.yaml \\
        [--png compaction.png] [--threads 2] [--every 20]
"""
import argparse
import os

import matplotlib

import gsdem


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("scene")
    p.add_argument("--png", help="write the figure here at the end (no window)")
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--every", type=int, default=20, help="samples between redraws")
    a = p.parse_args(argv)
    if a.png or not os.environ.get("DISPLAY"):
        matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    sim = gsdem.Simulation(gsdem.Scene.load(a.scene), threads=a.threads)
    fig, ax = plt.subplots(figsize=(5, 4))
    (curve,) = ax.plot([], [], lw=2)
    ax.set_xlabel("plate pressure (MPa)")
    ax.set_ylabel("void fraction")
    def draw(s):
        h = s.history
        squeezed = [k for k, ph in enumerate(h["phase"]) if ph != "fill"]
        curve.set_data(h["plate_pressure_Pa"][squeezed] * 1e-6, h["void_fraction"][squeezed])
        ax.relim()
        ax.autoscale_view()
        ax.set_title("%s, t = %.3f s" % (s.phase or "finished", s.time_s))
        if not a.png:
            plt.pause(0.001)

    samples = [0]

    def every_few(s):
        samples[0] += 1
        if samples[0] % a.every == 0 and s.phase != "fill":
            draw(s)

    sim.run(callback=every_few)
    draw(sim)
    s = sim.sample()
    print("final: void fraction %.4f at %.3f MPa, %d steps" % (s["void_fraction"], s["plate_pressure_Pa"] * 1e-6, sim.steps))
    if a.png:
        fig.savefig(a.png, dpi=150, bbox_inches="tight")
        print(a.png)
    else:
        plt.show()


if __name__ == "__main__":
    main()
