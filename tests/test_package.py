"""railvib_lib installs as a package (issue 21, item 5): the wheel holds every subpackage and
the Jupyter settings, declares every package the source imports, and says the Python it needs;
``pip install`` of it (not editable) into a fresh environment gives a working library."""

import ast
import importlib.metadata as metadata
import re
import subprocess
import sys
import tomllib
import zipfile
from pathlib import Path

import pytest
from packaging.requirements import Requirement
from packaging.specifiers import SpecifierSet

ROOT = Path(__file__).resolve().parent.parent
PYPROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text())


@pytest.fixture(scope="module")
def wheel(tmp_path_factory):
    out = tmp_path_factory.mktemp("wheel")
    subprocess.run([sys.executable, "-m", "pip", "wheel", str(ROOT), "--no-deps", "--no-build-isolation",
                    "-q", "-w", str(out)], check=True, capture_output=True, text=True)
    (path,) = out.glob("railvib_lib-*.whl")
    return path


def test_the_wheel_holds_every_module_and_the_jupyter_settings(wheel):
    names = set(zipfile.ZipFile(wheel).namelist())
    source = {p.relative_to(ROOT).as_posix() for p in (ROOT / "railvib_lib").rglob("*.py")
              if "jupyter_config" not in p.parts and "__pycache__" not in p.parts}
    assert source - names == set(), sorted(source - names)
    for needed in ("railvib_lib/exercises/_core.py", "railvib_lib/exercises/answer_key/__init__.py",
                   "railvib_lib/lectures/nb01.py", "railvib_lib/jupyter_config/railvib.json"):
        assert needed in names
    data = [n for n in names if ".data/data/" in n]
    assert any(n.endswith("overrides.d/railvib.json") for n in data)
    assert any(n.endswith("etc/jupyter/voila.json") for n in data)
    assert any(n.endswith("licenses/LICENSE") or n.endswith("/LICENSE") for n in names)
    assert not any("fingerprints.json" in n for n in names)   # the student edition's file only


def _imports():
    found = set()
    for path in (ROOT / "railvib_lib").rglob("*.py"):
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Import):
                found |= {a.name.split(".")[0] for a in node.names}
            elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
                found.add(node.module.split(".")[0])
    return found - set(sys.stdlib_module_names) - {"railvib_lib", "__future__"}


def test_every_package_the_source_imports_is_declared():
    declared = {Requirement(r).name.lower().replace("_", "-") for r in PYPROJECT["project"]["dependencies"]}
    dists = metadata.packages_distributions()
    missing = {}
    for module in _imports():
        names = {d.lower().replace("_", "-") for d in dists.get(module, [module])}
        if not names & declared:
            missing[module] = sorted(names)
    assert not missing, f"imported but not declared in pyproject.toml: {missing}"


def test_requires_python_is_true_for_the_pinned_requirements():
    ours = SpecifierSet(PYPROJECT["project"]["requires-python"])
    pins = [ln.split("==") for ln in (ROOT / "requirements.txt").read_text().splitlines()
            if re.match(r"^[A-Za-z0-9_.-]+==", ln)]
    candidates = [f"3.{minor}.{patch}" for minor in range(8, 14) for patch in range(0, 20)]
    lowest = next(v for v in candidates if v in ours)
    refusing = []
    for name, _version in pins:
        spec = metadata.metadata(name).get("Requires-Python")
        if spec and lowest not in SpecifierSet(spec):
            refusing.append((name, spec))
    assert not refusing, f"requires-python admits {lowest}, which these pins refuse: {refusing}"
    # and it is the lowest that is true: one patch release less, and some pin refuses it
    minor, patch = map(int, lowest.split(".")[1:])
    below = f"3.{minor}.{patch - 1}" if patch else f"3.{minor - 1}.99"
    assert any(metadata.metadata(n).get("Requires-Python")
               and below not in SpecifierSet(metadata.metadata(n)["Requires-Python"]) for n, _v in pins)


def test_pip_install_of_the_wheel_gives_a_working_library(wheel, tmp_path):
    """A fresh environment, the wheel and its declared dependencies, run from outside the repository."""
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True)
    python = venv / "bin" / "python"
    constraints = tmp_path / "constraints.txt"   # the course's pins, so the test installs what CI has
    constraints.write_text("\n".join(ln for ln in (ROOT / "requirements.txt").read_text().splitlines()
                                     if "==" in ln))
    # --no-compile: Python compiles what it imports anyway; byte-compiling every installed
    # package up front took half of this test's time
    install = subprocess.run([str(python), "-m", "pip", "install", "-q", "--no-compile",
                              "--disable-pip-version-check", str(wheel), "-c", str(constraints)],
                             capture_output=True, text=True)
    assert install.returncode == 0, install.stderr[-3000:]
    code = ("import railvib_lib as rv, railvib_lib.exercises as ex, railvib_lib.export, railvib_lib.explorer, "
            "railvib_lib.grading, railvib_lib.student; import numpy as np\n"
            "assert 'site-packages' in rv.__file__, rv.__file__\n"
            "assert len(ex.EXERCISES) >= 38 and ex.check('03.3', ex.solution('03.3'))\n"
            "e = railvib_lib.explorer.Explorer(); assert 'render' in e.view._esm, 'live_curves.js'\n"
            "print(float(rv.force_transmissibility(rv.paper_track(), 100.0)))")
    run = subprocess.run([str(python), "-c", code], cwd=tmp_path, capture_output=True, text=True,
                         env={"MPLBACKEND": "Agg", "PATH": "/usr/bin:/bin", "HOME": str(tmp_path),
                              "OPENBLAS_NUM_THREADS": "1"})  # one BLAS thread, as in the session (conftest)
    assert run.returncode == 0, run.stderr[-3000:]
    assert 0 < float(run.stdout.splitlines()[-1]) < 10
    check = subprocess.run([str(python), "-m", "pip", "check"], capture_output=True, text=True)
    assert check.returncode == 0, check.stdout
