"""Regenerate every paper figure: ``python -m railvib_lib.figures [--out DIR]``.

Writes PNG and PDF files whose names contain ``fig1`` (the model sketch),
``fig2``, ``fig3`` and ``fig5`` to ``figures/`` (or DIR). The output is deterministic.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import matplotlib

from . import plotting

#: (file stem, function drawing it)
FIGURES = {
    "fig1_track_model_sketch": plotting.model_sketch,
    "fig2_force_transmissibility": plotting.fig2,
    "fig3_force_density_along_track": plotting.fig3,
    "fig5_wheel_rail_and_transmitted_force": plotting.fig5,
}


def make_all(out_dir="figures") -> list:
    """Draw and save every figure; return the paths written."""
    import matplotlib.pyplot as plt

    paths = []
    for stem, draw in FIGURES.items():
        fig = draw()
        paths += plotting.save_figure(fig, stem, out_dir)
        plt.close(fig)
    return paths


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m railvib_lib.figures", description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="figures", help="output folder (default: figures/)")
    args = ap.parse_args(argv)
    matplotlib.use("Agg")
    for p in make_all(Path(args.out)):
        print(p)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
