"""The figures command: every paper figure, PNG and PDF, deterministic."""

import hashlib
import subprocess
import sys
from pathlib import Path

import pytest


def digest(folder):
    return {p.name: hashlib.sha256(p.read_bytes()).hexdigest() for p in sorted(folder.iterdir())}


@pytest.fixture(scope="module")
def first_run(tmp_path_factory):
    """The figures command's output, run once for the tests below."""
    out = tmp_path_factory.mktemp("figures")
    subprocess.run([sys.executable, "-m", "railvib_lib.figures", "--out", str(out)], check=True)
    return out


def test_figures_command_writes_every_figure_deterministically(first_run, tmp_path):
    a, b = first_run, tmp_path / "b"
    subprocess.run([sys.executable, "-m", "railvib_lib.figures", "--out", str(b)], check=True)
    names = sorted(p.name for p in a.iterdir())
    for key in ("fig1", "fig2", "fig3", "fig5"):
        assert any(key in n and n.endswith(".png") for n in names)
        assert any(key in n and n.endswith(".pdf") for n in names)
    assert digest(a) == digest(b)


def test_committed_figures_are_what_the_command_produces(first_run):
    from pathlib import Path

    committed = Path(__file__).parent.parent / "figures"
    fresh = digest(first_run)
    assert {k: v for k, v in digest(committed).items() if k in fresh} == fresh


README = Path(__file__).parent.parent / "README.md"


MODULES = ["railvib_lib.figures", "railvib_lib.student", "railvib_lib.export"]
BAD_OUT = ["README.md", "README.md/sub", "/proc/railvib-x", ""]


def _bad_target(out):
    return str(README) if out == "README.md" else str(README) + "/sub" if out == "README.md/sub" else out


@pytest.mark.parametrize("module", MODULES)
def test_a_bad_out_folder_is_a_one_line_error_with_status_2(module, tmp_path):
    """As a user runs it, python -m: status 2 and a one-line error, no traceback."""
    run = subprocess.run([sys.executable, "-m", module, "--out", _bad_target("README.md")],
                         capture_output=True, text=True, cwd=tmp_path)
    assert run.returncode == 2, (run.returncode, run.stderr)
    assert "Traceback" not in run.stderr and "--out" in run.stderr.splitlines()[-1], run.stderr
    assert not any(tmp_path.iterdir())  # nothing written into the current folder


@pytest.mark.parametrize("module", MODULES)
@pytest.mark.parametrize("out", BAD_OUT)
def test_every_bad_out_folder_is_refused_with_status_2(module, out, tmp_path, monkeypatch, capsys):
    """The same through each module's main() in this process (no interpreter start per case): it
    exits with status 2 and a last line naming --out, raising nothing else."""
    import importlib

    monkeypatch.chdir(tmp_path)
    with pytest.raises(SystemExit) as exit_:
        importlib.import_module(module).main(["--out", _bad_target(out)])
    assert exit_.value.code == 2, exit_.value.code
    assert "--out" in capsys.readouterr().err.splitlines()[-1]
    assert not any(tmp_path.iterdir())  # nothing written into the current folder


def test_default_out_is_the_repository_figures_folder(tmp_path):
    """Run from anywhere, the command writes to the repository's figures/, and says so in --help."""
    run = subprocess.run([sys.executable, "-m", "railvib_lib.figures", "--help"], capture_output=True, text=True,
                         cwd=tmp_path, check=True)
    assert str(Path(__file__).resolve().parent.parent / "figures") in " ".join(run.stdout.split())
