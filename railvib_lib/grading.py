"""Write the course as an nbgrader course: ``python -m railvib_lib.grading --course DIR``.

`nbgrader <https://nbgrader.readthedocs.io>`_ is the Jupyter tool for graded assignments. This
command writes, for each lecture ``NN_name``, the instructor's version
``DIR/source/NN_name/NN_name.ipynb``, and ``DIR/nbgrader_config.py``:

* each answer cell keeps ``answer_K = None`` and gets the model solution in a
  ``### BEGIN SOLUTION`` / ``### END SOLUTION`` block (nbgrader replaces it in the students'
  copy with ``raise NotImplementedError()``);
* each check cell becomes an autograded test cell, ``assert check("NN.K", answer_K)``, locked,
  worth 1, 2 or 3 points (warm-up, core, stretch);
* each written-answer cell becomes a manually graded answer cell worth 1 point; the instructor's
  version holds the model answer (the ``**Written answer.**`` paragraph of the solution);
* the solution cells and the lecturer's cells (those that state an answer) are left out.

Then, in DIR, the lecturer's four commands (the README's classroom section)::

    nbgrader generate_assignment NN_name     # release/NN_name/: the students' copy
    (collect the students' notebooks into submitted/<student>/NN_name/)
    nbgrader autograde NN_name               # runs them and scores the test cells
    nbgrader export                          # grades.csv, the gradebook

The autograder runs the notebooks with the ``railvib_lib`` of the environment nbgrader runs in,
the lecturer's, which has the answer key; students run their copy with the student edition's.
"""

from __future__ import annotations

import re
from pathlib import Path

import nbformat

from .coursefiles import (NOTEBOOK_DIR, check_key, for_students, is_answer, is_check, is_solution,
                          is_written, notebooks, output_folder, solution_code, written_answer,
                          written_key)

__all__ = ["POINTS", "WRITTEN_POINTS", "grading_notebook", "write_course"]

#: Points of an autograded check, by level.
POINTS = {"warm-up": 1, "core": 2, "stretch": 3}
#: Points of a written answer (graded by hand).
WRITTEN_POINTS = 1

CONFIG = '''"""nbgrader's configuration for the railvib course (written by python -m railvib_lib.grading)."""

c = get_config()  # noqa: F821 - nbgrader provides it

c.CourseDirectory.course_id = "railvib"
c.CourseDirectory.db_assignments = [{assignments}]
c.ClearSolutions.code_stub = {{"python": "# YOUR CODE HERE\\nraise NotImplementedError()"}}
c.ClearSolutions.text_stub = "YOUR ANSWER HERE"
# a lecture runs in seconds; a student's notebook may loop: stop it after ten minutes
c.ExecutePreprocessor.timeout = 600
'''


def _meta(grade_id, *, solution, grade, points=None, locked=False):
    meta = {"grade": grade, "grade_id": grade_id, "locked": locked, "schema_version": 3,
            "solution": solution, "task": False}
    if points is not None:
        meta["points"] = points
    return meta


def grading_notebook(nb):
    """The instructor's nbgrader version of lecture ``nb`` (nbformat node); see the module."""
    from .exercises import EXERCISES

    nb = nbformat.from_dict(nb)
    solutions, written = {}, {}
    for cell in nb.cells:
        if is_solution(cell):
            code = solution_code(cell)
            m = re.search(r"\banswer_(\d+)\s*=", code)
            if m:
                solutions[m.group(1)] = code.rstrip()
                written[m.group(1)] = written_answer(cell)
    cells = []
    for cell in nb.cells:
        if not for_students(cell):
            continue
        cell = nbformat.from_dict(cell)
        if cell.cell_type == "code":
            cell.outputs, cell.execution_count = [], None
        if is_answer(cell):
            number = re.match(r"answer_(\d+)", cell.source).group(1)
            cell.source = (cell.source.rstrip() + "\n### BEGIN SOLUTION\n"
                           + solutions.get(number, "") + "\n### END SOLUTION")
            cell.metadata["nbgrader"] = _meta(f"answer_{number}", solution=True, grade=False)
        elif is_check(cell):
            key = check_key(cell)
            number = key.split(".")[1]
            cell.source = f'assert check("{key}", answer_{number})'
            cell.metadata["nbgrader"] = _meta(f"check_{number}", solution=False, grade=True,
                                              points=POINTS[EXERCISES[key].level], locked=True)
        elif is_written(cell):
            key = written_key(cell)
            number = key.split(".")[1]
            model = written.get(number) or "(the model answer is in the lecturer's solution)"
            cell.source = f"**Your answer ({key}):** {model}"
            cell.metadata["nbgrader"] = _meta(f"written_{number}", solution=True, grade=True,
                                              points=WRITTEN_POINTS)
        cells.append(cell)
    nb.cells = cells
    return nb


def write_course(course_dir, source_dir=None) -> list:
    """Write the nbgrader course into ``course_dir``; return the source notebooks written."""
    course = Path(course_dir)
    written = []
    names = []
    for path in notebooks(source_dir or NOTEBOOK_DIR):
        if path.name.startswith("00_"):
            continue
        nb = grading_notebook(nbformat.read(path, as_version=4))
        target = course / "source" / path.stem / path.name
        target.parent.mkdir(parents=True, exist_ok=True)
        nbformat.write(nb, target)
        written.append(target)
        names.append(path.stem)
    config = CONFIG.format(assignments=", ".join(f'{{"name": "{n}"}}' for n in names))
    (course / "nbgrader_config.py").write_text(config)
    return written


def main(argv=None) -> int:
    import argparse

    parser = argparse.ArgumentParser(prog="python -m railvib_lib.grading",
                                     description=__doc__.splitlines()[0])
    parser.add_argument("--course", required=True, help="folder to write the nbgrader course into")
    args = parser.parse_args(argv)
    course = output_folder(parser, args.course)
    try:
        written = write_course(course)
    except OSError as err:
        parser.error(f"--course {args.course}: cannot write the course there ({err.strerror or err})")
    print(f"wrote an nbgrader course of {len(written)} assignments into {args.course}; in that "
          f"folder: nbgrader generate_assignment {written[0].parent.name}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
