"""The student edition: no solutions, every check there and unanswered, and the solutions put back pass."""

import re
import subprocess
import sys

import nbformat
import pytest
from nbclient import NotebookClient

from railvib_lib.coursefiles import check_key, is_check, is_solution, notebooks, solution_code

FULL = [p for p in notebooks() if p.name != "00_index.ipynb"]


@pytest.fixture(scope="module")
def edition(tmp_path_factory):
    out = tmp_path_factory.mktemp("student")
    run = subprocess.run([sys.executable, "-m", "railvib_lib.student", "--out", str(out)],
                         capture_output=True, text=True, check=True)
    assert "notebooks" in run.stdout
    return out


def _execute(nb, cwd):
    NotebookClient(nb, timeout=600, kernel_name="python3", resources={"metadata": {"path": str(cwd)}}).execute()
    return nb


def _text(cell):
    return "".join(o.get("text", "") for o in cell.outputs if o.get("output_type") == "stream")


#: what a solution says it prints: the ``text`` fence of its markdown
TEXT_FENCE = re.compile(r"```text\n(.*?)```", re.S)
#: lectures whose every solution states what it prints ("It prints:" and a text fence)
STATES_EVERY_OUTPUT = {"02_rail_waves.ipynb", "05_pad_stiffness_explorer.ipynb"}


def _solutions(full) -> dict:
    """{exercise number: (the solution's markdown, its code)} of a full notebook."""
    solutions = {}
    for cell in full.cells:
        if is_solution(cell):
            code = solution_code(cell)
            m = re.search(r"\banswer_(\d+)\s*=", code)
            assert m, "a solution that sets no answer_K"
            solutions[m.group(1)] = (cell.source, code)
    return solutions


@pytest.mark.parametrize("path", FULL, ids=lambda p: p.name)
def test_student_notebook_runs_unanswered_then_with_its_solutions(edition, path):
    """The edition's notebook has every check and no solution. It runs once, in the edition's
    folder with the edition's package, each check twice: first as the student meets it, every
    answer still None ("not answered"), then after its solution's code ("correct"). Each
    solution prints what its markdown says it prints (its ``text`` fence)."""
    full = nbformat.read(path, as_version=4)
    student = nbformat.read(edition / path.name, as_version=4)
    assert not any(is_solution(c) for c in student.cells)
    assert not any("<details" in "".join(c.source) for c in student.cells if c.cell_type == "markdown")
    keys_full = [check_key(c) for c in full.cells if is_check(c)]
    keys_student = [check_key(c) for c in student.cells if is_check(c)]
    assert keys_student == keys_full and len(keys_full) >= 4
    assert all(not c.outputs for c in student.cells if is_check(c))

    solutions = _solutions(full)
    cells, runs = [], []
    for cell in student.cells:
        if is_check(cell):
            number = check_key(cell).split(".")[1]
            unanswered = nbformat.v4.new_code_cell(cell.source)
            solution = nbformat.v4.new_code_cell(solutions[number][1])
            cells += [unanswered, solution]
            runs.append((check_key(cell), unanswered, solution, cell))
        cells.append(cell)
    assert {key.split(".")[1] for key, *_ in runs} == set(solutions), (
        f"{path.name}: solutions without a check cell, or checks without a solution")
    student.cells = cells
    _execute(student, edition)
    for key, unanswered, solution, check in runs:
        assert "not answered" in _text(unanswered), (path.name, key, _text(unanswered))
        assert f"Exercise {key}: correct" in _text(check), (path.name, key, _text(check))
        markdown = solutions[key.split(".")[1]][0]
        stated = TEXT_FENCE.findall(markdown)
        if path.name in STATES_EVERY_OUTPUT:
            assert len(stated) == 1 and re.search(r"It prints:\s*```text", markdown), (
                f"{path.name}: solution {key} states no output ('It prints:' and a text fence)")
            assert "Exercise" not in _text(solution), (key, _text(solution))
        if stated:
            assert _text(solution).strip() == stated[-1].strip(), (key, stated[-1], _text(solution))


def test_edition_has_the_lecture_page_without_exercises(edition):
    app = nbformat.read(edition / "app" / "pad_stiffness_explorer.ipynb", as_version=4)
    assert any("Explorer()" in c.source for c in app.cells)
    assert not any(is_check(c) or is_solution(c) for c in app.cells)


def test_edition_has_every_lectures_cross_checks_so_its_link_works(edition):
    for path in FULL:
        companion = edition / "checks" / f"{path.stem}_checks.ipynb"
        assert companion.is_file(), companion.name
        nb = nbformat.read(companion, as_version=4)
        assert not any(is_check(c) or is_solution(c) for c in nb.cells)


def test_lecturers_copy_keeps_every_notebook_as_it_is(tmp_path):
    """--keep-solutions: the committed notebooks, solutions included, in a folder of their own."""
    run = subprocess.run([sys.executable, "-m", "railvib_lib.student", "--out", str(tmp_path), "--keep-solutions"],
                         capture_output=True, text=True, check=True)
    assert "notebooks" in run.stdout
    for path in notebooks():
        copy = nbformat.read(tmp_path / path.name, as_version=4)
        assert copy == nbformat.read(path, as_version=4), path.name
        assert (not any(is_solution(c) for c in copy.cells)) == (path.name == "00_index.ipynb")
    assert (tmp_path / "app" / "pad_stiffness_explorer.ipynb").exists()
