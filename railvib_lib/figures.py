"""Regenerate every paper figure: ``python -m railvib_lib.figures [--out DIR]``.

Writes PNG and PDF files whose names contain ``fig1`` (the model sketch),
``fig2``, ``fig3`` and ``fig5`` to the repository's ``figures/`` folder (next to
``railvib_lib``, wherever the command is run from), or to DIR. The output is
deterministic.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import matplotlib

from . import plotting
from .coursefiles import output_folder

#: The repository's figures folder (next to the railvib_lib package).
FIGURES_DIR = Path(__file__).resolve().parent.parent / "figures"

#: (file stem, function drawing it)
FIGURES = {
    "fig1_track_model_sketch": plotting.model_sketch,
    "fig2_force_transmissibility": plotting.fig2,
    "fig3_force_density_along_track": plotting.fig3,
    "fig5_wheel_rail_and_transmitted_force": plotting.fig5,
}


def make_all(out_dir=FIGURES_DIR) -> list:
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
    ap.add_argument("--out", default=str(FIGURES_DIR),
                    help=f"output folder (default: the repository's figures folder, {FIGURES_DIR})")
    args = ap.parse_args(argv)
    out = output_folder(ap, args.out)
    matplotlib.use("Agg")
    try:
        for p in make_all(out):
            print(p)
    except OSError as exc:  # a file in the folder that cannot be replaced, a full disk
        ap.error(f"--out {args.out}: cannot write the figures there ({exc.strerror or exc}: "
                 f"{exc.filename or ''})")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
