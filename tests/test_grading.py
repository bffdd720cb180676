"""The nbgrader course (issue 21, item 4): written by ``python -m railvib_lib.grading``, then run
through the real nbgrader command line, as a lecturer would: generate, two submissions,
autograde, the gradebook, the export."""

import csv
import re
import subprocess
import sys

import nbformat
import pytest

from railvib_lib.coursefiles import is_answer, is_check, is_written, notebooks
from railvib_lib.exercises import EXERCISES
from railvib_lib.grading import POINTS, WRITTEN_POINTS

ASSIGNMENT = "07_insertion_loss"   # the quickest lecture to run: the autograder runs it twice
STUB = "# YOUR CODE HERE\nraise NotImplementedError()"


def nbgrader(course, *args):
    run = subprocess.run([sys.executable, "-m", "nbgrader", *args], cwd=course, capture_output=True,
                         text=True, timeout=900)
    assert run.returncode == 0, run.stdout[-2000:] + run.stderr[-3000:]
    return run


@pytest.fixture(scope="module")
def course(tmp_path_factory):
    course = tmp_path_factory.mktemp("nbgrader") / "railvib-course"
    run = subprocess.run([sys.executable, "-m", "railvib_lib.grading", "--course", str(course)],
                         capture_output=True, text=True, check=True)
    assert "9 assignments" in run.stdout
    return course


def test_the_course_has_every_lecture_with_graded_cells(course):
    assert (course / "nbgrader_config.py").exists()
    lectures = [p for p in notebooks() if not p.name.startswith("00_")]
    for path in lectures:
        source = nbformat.read(course / "source" / path.stem / path.name, as_version=4)
        graded = [c for c in source.cells if c.metadata.get("nbgrader", {}).get("grade")]
        keys = sorted(k for k in EXERCISES if k.startswith(path.name[:2] + "."))
        checks = [c for c in graded if c.cell_type == "code"]
        assert sorted(re.search(r'"(\d\d\.\d+)"', c.source).group(1) for c in checks) == keys
        for cell in checks:
            key = re.search(r'"(\d\d\.\d+)"', cell.source).group(1)
            assert cell.source.startswith("assert check(")
            assert cell.metadata.nbgrader["points"] == POINTS[EXERCISES[key].level]
            assert cell.metadata.nbgrader["locked"]
        written = [k for k in keys if EXERCISES[k].written]
        manual = [c for c in graded if c.cell_type == "markdown"]
        assert len(manual) == len(written)
        assert all(c.metadata.nbgrader["points"] == WRITTEN_POINTS for c in manual)
        answers = [c for c in source.cells if c.metadata.get("nbgrader", {}).get("solution")
                   and c.cell_type == "code"]
        assert len(answers) == len(keys)
        assert all("### BEGIN SOLUTION" in c.source and "### END SOLUTION" in c.source for c in answers)
        assert not any("<details" in c.source for c in source.cells)


def _submit(course, student, release, source, right):
    """The released notebook, answered: with the model solutions where ``right(number)``, else wrong."""
    nb = nbformat.from_dict(release)
    for cell, original in zip(nb.cells, source.cells):
        meta = cell.metadata.get("nbgrader", {})
        if meta.get("solution") and cell.cell_type == "code":
            number = re.match(r"answer_(\d+)", cell.source).group(1)
            assert STUB in cell.source
            cell.source = (original.source if right(number)
                           else cell.source.replace(STUB, f"answer_{number} = 1.0"))
        elif meta.get("solution"):
            cell.source = "The pad is soft, so the rail moves more."
    folder = course / "submitted" / student / ASSIGNMENT
    folder.mkdir(parents=True, exist_ok=True)
    nbformat.write(nb, folder / f"{ASSIGNMENT}.ipynb")


def test_a_class_of_two_is_generated_autograded_and_exported(course):
    nbgrader(course, "generate_assignment", ASSIGNMENT, "--force")
    release = nbformat.read(course / "release" / ASSIGNMENT / f"{ASSIGNMENT}.ipynb", as_version=4)
    text = "\n".join(c.source for c in release.cells)
    assert "### BEGIN SOLUTION" not in text and text.count(STUB) == 5
    source = nbformat.read(course / "source" / ASSIGNMENT / f"{ASSIGNMENT}.ipynb", as_version=4)
    _submit(course, "alice", release, source, right=lambda n: True)
    _submit(course, "bob", release, source, right=lambda n: n == "1")
    nbgrader(course, "autograde", ASSIGNMENT, "--force")

    from nbgrader.api import Gradebook

    keys = [k for k in EXERCISES if k.startswith(ASSIGNMENT[:2] + ".")]
    full = sum(POINTS[EXERCISES[k].level] for k in keys)
    with Gradebook(f"sqlite:///{course / 'gradebook.db'}") as gb:
        alice = gb.find_submission(ASSIGNMENT, "alice")
        bob = gb.find_submission(ASSIGNMENT, "bob")
        scores = {s: (x.code_score, x.max_code_score) for s, x in (("alice", alice), ("bob", bob))}
        assert scores["alice"] == (full, full)
        assert scores["bob"] == (POINTS[EXERCISES[f"{ASSIGNMENT[:2]}.1"].level], full)
        assert alice.max_written_score == WRITTEN_POINTS * sum(EXERCISES[k].written for k in keys)

    nbgrader(course, "export")
    rows = {r["student_id"]: r for r in csv.DictReader(open(course / "grades.csv"))}
    assert float(rows["alice"]["raw_score"]) == full
    assert float(rows["bob"]["raw_score"]) < full


def test_every_lecture_has_written_cells_exactly_for_its_written_exercises():
    for path in notebooks():
        if path.name.startswith("00_"):
            continue
        nb = nbformat.read(path, as_version=4)
        keys = sorted(k for k in EXERCISES if k.startswith(path.name[:2] + "."))
        cells = [(i, c) for i, c in enumerate(nb.cells) if is_written(c)]
        assert sorted(re.search(r"\((\d\d\.\d+)\)", c.source).group(1) for _, c in cells) == \
            [k for k in keys if EXERCISES[k].written], path.name
        for i, cell in cells:   # right after its check cell
            assert is_check(nb.cells[i - 1]) and is_answer(nb.cells[i - 2]), (path.name, i)


WHY = re.compile(r"\b(why|explain|predict|what does .* tell|in words|good enough|do you expect)\b", re.I)


def test_every_prompt_that_asks_why_has_a_written_answer():
    for path in notebooks():
        if path.name.startswith("00_"):
            continue
        for cell in nbformat.read(path, as_version=4).cells:
            m = re.search(r"\*\*Exercise (\d\d\.\d+) \(", cell.source) if cell.cell_type == "markdown" else None
            if m and WHY.search(cell.source):
                assert EXERCISES[m.group(1)].written, f"{m.group(1)} asks for reasons but has no written answer"
