"""The figures command: every paper figure, PNG and PDF, deterministic."""

import hashlib
import subprocess
import sys


def digest(folder):
    return {p.name: hashlib.sha256(p.read_bytes()).hexdigest() for p in sorted(folder.iterdir())}


def test_figures_command_writes_every_figure_deterministically(tmp_path):
    a, b = tmp_path / "a", tmp_path / "b"
    for out in (a, b):
        subprocess.run([sys.executable, "-m", "railvib_lib.figures", "--out", str(out)], check=True)
    names = sorted(p.name for p in a.iterdir())
    for key in ("fig1", "fig2", "fig3", "fig5"):
        assert any(key in n and n.endswith(".png") for n in names)
        assert any(key in n and n.endswith(".pdf") for n in names)
    assert digest(a) == digest(b)


def test_committed_figures_are_what_the_command_produces(tmp_path):
    from pathlib import Path

    committed = Path(__file__).parent.parent / "figures"
    subprocess.run([sys.executable, "-m", "railvib_lib.figures", "--out", str(tmp_path)], check=True)
    fresh = digest(tmp_path)
    assert {k: v for k, v in digest(committed).items() if k in fresh} == fresh
