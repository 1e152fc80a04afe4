#!/usr/bin/env python3
"""The positions study's C2-C7 figure from Python (traction study positions:
c2c7_{anterior,posterior}_vs_angle.svg): the change of the C2-C7 disc space
against the traction angle, inclined and sitting, simulated and measured.

    PYTHONPATH=build/python python3 examples/python/positions_c2c7.py --out results/py-positions

Writes OUT/c2c7_vs_angle.png and .svg (matplotlib, Agg backend: nothing is shown).
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import traction  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--model", default="model2-calibrated", help="model (the study's: model2-calibrated)")
    ap.add_argument("--engine", default="bullet", help="physics engine")
    ap.add_argument("--protocol", default="ch45", help="trial protocol")
    ap.add_argument("--force", type=float, default=148.0, help="traction force, N")
    ap.add_argument("--angles", type=float, nargs="+", default=[10, 20, 30, 40], help="traction angles, deg")
    ap.add_argument("--jobs", type=int, default=2, help="worker threads")
    ap.add_argument("--out", default="results/py-positions", help="output directory")
    a = ap.parse_args()

    devices = ["inclined", "sitting"]
    trials = [traction.Trial(model=a.model, device=d, angle_deg=x, force_n=a.force, protocol=a.protocol,
                             engine=a.engine, series_stride=0) for d in devices for x in a.angles]
    results = traction.run_trials(trials, jobs=a.jobs)
    measured = traction.read_measured("segment_changes.csv")

    fig, axes = plt.subplots(1, 2, figsize=(10, 4), sharex=True)
    for ax, side in zip(axes, ["anterior", "posterior"]):
        for colour, dev in zip(["tab:red", "tab:blue"], devices):
            sim = [(r.angle_deg, getattr(r.c2c7, side + "_mm")) for r in results if r.device == dev]
            ax.plot([x for x, _ in sim], [y for _, y in sim], "-o", color=colour, label=f"{dev} simulated")
            meas = [(x, measured.find(dev, side, "C27", x)) for x in a.angles]
            meas = [(x, y) for x, y in meas if y is not None]
            if meas:
                ax.plot([x for x, _ in meas], [y for _, y in meas], "s", mfc="none", color=colour,
                        label=f"{dev} measured")
        ax.axhline(0, color="0.7", lw=0.8)
        ax.set_title(f"C2-C7 {side} vs traction angle")
        ax.set_xlabel("traction angle (deg)")
        ax.set_ylabel("change of disc space (mm)")
        ax.legend(fontsize=8)
    fig.suptitle(f"{a.model}, {a.force:g} N, {a.protocol} ({a.engine})")
    fig.tight_layout()
    os.makedirs(a.out, exist_ok=True)
    for ext in ("png", "svg"):
        path = os.path.join(a.out, f"c2c7_vs_angle.{ext}")
        tmp = path + ".tmp"
        fig.savefig(tmp, format=ext, dpi=120)
        os.replace(tmp, path)
        print("wrote", path)
    for r in results:
        print(f"{r.device:9s} {r.angle_deg:4.0f} deg  C2-C7 anterior {r.c2c7.anterior_mm:+.3f} mm, "
              f"posterior {r.c2c7.posterior_mm:+.3f} mm")


if __name__ == "__main__":
    main()
