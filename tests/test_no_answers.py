"""The student edition holds no answer: not in its package, not in any notebook it ships, and
writing it again keeps the student's work (issue 21, items 1 and 2)."""

import json
import subprocess
import sys
import textwrap
from pathlib import Path

import nbformat
import pytest

from railvib_lib.coursefiles import is_lecturer, is_solution, notebooks
from railvib_lib.student import MANIFEST, write_student_edition

sys.path.insert(0, str(Path(__file__).parent))
from answer_leaks import formula_leaks, leaks  # noqa: E402


@pytest.fixture(scope="module")
def edition(tmp_path_factory):
    out = tmp_path_factory.mktemp("edition") / "course"
    subprocess.run([sys.executable, "-m", "railvib_lib.student", "--out", str(out)],
                   capture_output=True, text=True, check=True)
    return out


def _in_edition(edition, code, timeout=900):
    """Run ``code`` with the edition's own railvib_lib (the one its notebooks import)."""
    run = subprocess.run([sys.executable, "-c", textwrap.dedent(code)], cwd=edition, capture_output=True,
                         text=True, timeout=timeout, env={"PYTHONPATH": str(edition), "MPLBACKEND": "Agg",
                                                          "PATH": "/usr/bin:/bin", "HOME": str(edition),
                                                          # one BLAS thread, as in the session (conftest)
                                                          "OPENBLAS_NUM_THREADS": "1"})
    assert run.returncode == 0, run.stderr[-3000:]
    return run.stdout


def test_the_edition_has_no_answer_key(edition):
    out = _in_edition(edition, """
        import importlib.util, railvib_lib, railvib_lib.exercises as ex
        from railvib_lib.exercises import _core
        print(railvib_lib.__file__)
        print(importlib.util.find_spec("railvib_lib.exercises.answer_key") is None)
        print(hasattr(ex, "expected"), hasattr(ex, "solution"), len(_core._REFERENCES))
        print(sorted(vars(ex.EXERCISES["03.3"])))
    """)
    lines = out.splitlines()
    assert lines[0].startswith(str(edition))
    assert lines[1:3] == ["True", "False False 0"]
    assert not {"solution", "expected", "wrong", "reference"} & set(eval(lines[3]))
    assert not (edition / "railvib_lib" / "exercises" / "answer_key").exists()


def test_nothing_the_edition_exposes_returns_a_passing_answer(edition):
    """Call every callable of the edition's exercise package, with no argument and with each key,
    and check what comes back against every exercise: none may pass."""
    out = _in_edition(edition, """
        import contextlib, importlib, inspect, io, pkgutil, types
        import numpy as np, sympy as sp
        import railvib_lib.exercises as pkg
        from railvib_lib.exercises import EXERCISES

        modules = [pkg] + [importlib.import_module(f"{pkg.__name__}.{m.name}")
                           for m in pkgutil.iter_modules(pkg.__path__)]
        found = {}
        for mod in modules:
            for name, obj in vars(mod).items():
                if callable(obj) and not isinstance(obj, type):
                    found[f"{mod.__name__}.{name}"] = obj
        for key, ex in EXERCISES.items():
            for i, (wrong, _msg) in enumerate(getattr(ex.judge, "mistakes", ())):
                found[f"{key}.mistake{i}"] = wrong
        results = []
        for name, fn in found.items():
            for args in [()] + [(k,) for k in EXERCISES]:
                try:
                    with contextlib.redirect_stdout(io.StringIO()):
                        r = fn(*args)
                except Exception:
                    continue
                if r is None or isinstance(r, (bool, str, types.ModuleType, tuple, dict)) \\
                        or callable(r):
                    continue
                results.append((name, args, r))
        passed = []
        for name, args, r in results:
            symbolic = isinstance(r, sp.Basic) and not r.is_number
            for key, ex in EXERCISES.items():
                if symbolic != (ex.kind in ("symbolic", "derivation")):
                    continue
                with contextlib.redirect_stdout(io.StringIO()):
                    try:
                        ok = ex.judge(r)[0]
                    except Exception:
                        ok = False
                if ok:
                    passed.append((name, args, key))
        print(len(found), len(results))
        print(passed)
    """)
    n_callables, n_results = map(int, out.splitlines()[0].split())
    assert n_callables > 50 and n_results > 10   # the search found what there is to call
    assert out.splitlines()[1] == "[]", out


def test_no_answer_is_printed_anywhere_in_the_edition(edition):
    hits = leaks(edition)
    assert not hits, "\n".join(f"{k}: {form!r} in {path} ({where}): ...{ctx}..."
                               for k, form, path, where, ctx in hits[:20])


def test_no_formula_answer_is_in_the_editions_source(edition):
    assert not formula_leaks(edition)


def test_the_formula_search_finds_a_reference_left_in_the_source(tmp_path):
    import sympy as sp

    from railvib_lib.exercises import answer_key

    (tmp_path / "x.py").write_text(f"ANSWER = {sp.sympify(answer_key.expected('01.1'))!s}\n")
    assert ("01.1", "x.py") in formula_leaks(tmp_path)


def test_the_answer_search_finds_an_answer_where_one_is_printed(tmp_path):
    """The search above can fail: a page that prints 03.3's answer is found."""
    from railvib_lib.exercises import answer_key

    value = float(answer_key.expected("03.3"))
    nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_markdown_cell(f"It isolates above {value:.1f} Hz.")])
    nbformat.write(nb, tmp_path / "99_x.ipynb")
    assert {h[0] for h in leaks(tmp_path, files=[tmp_path / "99_x.ipynb"])} == {"03.3"}


def test_lecturer_cells_and_solutions_stay_out_of_every_notebook_shipped(edition):
    for path in notebooks() + sorted((notebooks()[0].parent / "checks").glob("*.ipynb")):
        rel = path.relative_to(notebooks()[0].parent)
        shipped = nbformat.read(edition / rel, as_version=4)
        assert not any(is_solution(c) or is_lecturer(c) for c in shipped.cells), rel


# ----------------------------------------------------------------------------- updates
def _student(out, *flags):
    return subprocess.run([sys.executable, "-m", "railvib_lib.student", "--out", str(out), *flags],
                          capture_output=True, text=True)


@pytest.fixture()
def worked_in(tmp_path):
    """An edition in which the student has answered an exercise of notebook 03 and saved."""
    out = tmp_path / "mine"
    assert _student(out).returncode == 0
    path = out / "03_force_transmissibility.ipynb"
    nb = nbformat.read(path, as_version=4)
    nb.cells.append(nbformat.v4.new_markdown_cell("my notes: T_F falls above the crossing"))
    nbformat.write(nb, path)
    return out, path, path.read_bytes()


def test_a_bare_rerun_over_an_edited_edition_refuses_and_writes_nothing(worked_in):
    out, path, mine = worked_in
    manifest = (out / MANIFEST).read_bytes()
    run = _student(out)
    assert run.returncode == 2
    assert "--update" in run.stderr and "03_force_transmissibility.ipynb" in run.stderr
    assert path.read_bytes() == mine and (out / MANIFEST).read_bytes() == manifest
    assert not list(out.glob("*.updated.ipynb"))


def test_an_update_keeps_the_students_notebook_and_writes_the_new_one_beside_it(worked_in):
    out, path, mine = worked_in
    run = _student(out, "--update")
    assert run.returncode == 0, run.stderr
    assert path.read_bytes() == mine
    updated = out / "03_force_transmissibility.updated.ipynb"
    assert updated.exists() and "my notes" not in updated.read_text()
    assert "1 kept" in run.stdout and "03_force_transmissibility.ipynb" in run.stdout
    assert len(run.stdout.strip().splitlines()) == 1
    again = _student(out, "--update")   # still the student's own: kept again
    assert again.returncode == 0 and path.read_bytes() == mine


def test_an_update_adds_new_notebooks_and_refreshes_unchanged_ones(tmp_path):
    source = tmp_path / "course"
    source.mkdir()
    for p in notebooks()[:3]:
        (source / p.name).write_bytes(p.read_bytes())
    out = tmp_path / "edition"
    write_student_edition(out, source_dir=source)
    assert sorted(p.name for p in out.glob("*.ipynb")) == [p.name for p in notebooks()[:3]]
    newer = notebooks()[3]
    (source / newer.name).write_bytes(newer.read_bytes())
    first = source / notebooks()[1].name
    nb = nbformat.read(first, as_version=4)
    nb.cells.append(nbformat.v4.new_markdown_cell("an erratum from the lecturer"))
    nbformat.write(nb, first)
    write_student_edition(out, source_dir=source, update=True)
    report = write_student_edition.report
    assert report["new"] == [newer.name] and report["updated"] == [first.name] and not report["kept"]
    assert (out / newer.name).exists()
    assert "an erratum" in (out / first.name).read_text()


@pytest.mark.parametrize("target", ["notebooks", ".", "railvib_lib", "notebooks/checks"])
def test_the_edition_is_never_written_over_the_course_itself(target):
    root = Path(__file__).resolve().parent.parent
    before = {p: p.stat().st_mtime_ns for p in (root / "notebooks").rglob("*.ipynb")}
    run = subprocess.run([sys.executable, "-m", "railvib_lib.student", "--out", target], cwd=root,
                         capture_output=True, text=True)
    assert run.returncode == 2 and "overlaps the course" in run.stderr
    assert {p: p.stat().st_mtime_ns for p in (root / "notebooks").rglob("*.ipynb")} == before


def test_the_manifest_records_what_was_written(edition):
    files = json.loads((edition / MANIFEST).read_text())["files"]
    assert "01_track_model.ipynb" in files and "checks/01_track_model_checks.ipynb" in files
