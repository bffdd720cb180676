"""How the course's notebooks mark their exercises, shared by the student edition and the HTML export.

Cell tags (``cell.metadata.tags``):

* ``answer``: the student's cell, ``answer_K = None``;
* ``check``: ``_ = check("NN.K", answer_K)``;
* ``solution``: a markdown cell, the model answer folded in ``<details>``,
  its code in a ```` ```python ```` fence; a paragraph starting ``**Written answer.**`` is the
  model answer to the exercise's written part;
* ``written``: a markdown cell after the check, ``**Your answer (NN.K):** *...*``, where the
  student writes the answer to a "why / explain / predict" prompt;
* ``lecturer``: any cell that states an answer (a result printed after the exercise, a summary
  that quotes it). It stays in the lecturer's copy and leaves the student edition with the
  solutions.
"""

from __future__ import annotations

import re
from pathlib import Path

NOTEBOOK_DIR = Path(__file__).resolve().parent.parent / "notebooks"
SOLUTION_OPEN = "<details><summary>Solution (click to show)</summary>"
_FENCE = re.compile(r"```python\n(.*?)```", re.S)
CHECK_CALL = re.compile(r"""check\(\s*["'](\d\d\.\d+)["']""")
WRITTEN = re.compile(r"\*\*Your answer \((\d\d\.\d+)\):\*\*")
WRITTEN_ANSWER = re.compile(r"\*\*Written answer\.\*\*(.*?)(?=```|</details>|\n\n\*\*|$)", re.S)

__all__ = ["NOTEBOOK_DIR", "SOLUTION_OPEN", "notebooks", "tags", "is_solution", "is_check", "command_line",
           "is_answer", "solution_code", "check_key", "is_written", "is_lecturer", "written_key",
           "written_answer", "for_students"]


def notebooks(directory=None):
    """The course's numbered notebooks, sorted (00_index first)."""
    return sorted(Path(directory or NOTEBOOK_DIR).glob("[0-9][0-9]_*.ipynb"))


def tags(cell) -> list:
    return list(cell.get("metadata", {}).get("tags", []))


def _source(cell) -> str:
    src = cell.get("source", "")
    return "".join(src) if isinstance(src, list) else src


def is_solution(cell) -> bool:
    return "solution" in tags(cell)


def is_check(cell) -> bool:
    return cell.get("cell_type") == "code" and "check" in tags(cell)


def is_answer(cell) -> bool:
    return cell.get("cell_type") == "code" and "answer" in tags(cell)


def is_written(cell) -> bool:
    return cell.get("cell_type") == "markdown" and "written" in tags(cell)


def is_lecturer(cell) -> bool:
    return "lecturer" in tags(cell)


def for_students(cell) -> bool:
    """Whether a cell belongs in the student edition (not a solution, not a lecturer's cell)."""
    return not (is_solution(cell) or is_lecturer(cell))


def written_key(cell):
    """The exercise key ``"NN.K"`` of a written-answer cell, or None."""
    m = WRITTEN.search(_source(cell))
    return m.group(1) if m else None


def written_answer(cell) -> str:
    """The model written answer in a solution cell (its ``**Written answer.**`` paragraph), or ""."""
    m = WRITTEN_ANSWER.search(_source(cell))
    return m.group(1).strip() if m else ""


def solution_code(cell) -> str:
    """The code of a solution cell (the python fences inside its <details>, joined)."""
    return "\n".join(block.rstrip() for block in _FENCE.findall(_source(cell))) + "\n"


def check_key(cell):
    """The exercise key ``"NN.K"`` a check cell checks, or None."""
    m = CHECK_CALL.search(_source(cell))
    return m.group(1) if m else None


def output_folder(parser, value) -> Path:
    """The folder named by a command's ``--out``, created; or a one-line error (exit status 2).

    Refused: an empty name (it would silently mean the current folder), an existing file, a path
    through a file, and a folder that cannot be created (no permission, a read-only file system).
    """
    if not str(value).strip():
        parser.error("--out needs a folder name; got an empty one")
    out = Path(value)
    if out.exists() and not out.is_dir():
        parser.error(f"--out {value}: this is a file, not a folder")
    for parent in out.parents:
        if parent.exists() and not parent.is_dir():
            parser.error(f"--out {value}: {parent} is a file, so no folder can be made inside it")
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        parser.error(f"--out {value}: cannot create this folder ({exc.strerror or exc})")
    import os
    import tempfile

    try:  # an existing folder may still refuse files (permissions, a read-only file system)
        handle, probe = tempfile.mkstemp(dir=out, prefix=".railvib-write-test-")
        os.close(handle)
        os.remove(probe)
    except OSError as exc:
        parser.error(f"--out {value}: cannot write into this folder ({exc.strerror or exc})")
    return out


def command_line(argv, module: str, doc: str, out_help: str, write, written_what: str, flags=()) -> int:
    """The shared ``python -m railvib_lib.<module> --out DIR`` command of the student edition and the export.

    ``flags``: (name, help) pairs of on/off options, passed to ``write`` as keyword arguments.
    """
    import argparse

    parser = argparse.ArgumentParser(prog=f"python -m railvib_lib.{module}", description=doc.splitlines()[0])
    parser.add_argument("--out", required=True, help=out_help)
    for name, help_ in flags:
        parser.add_argument(f"--{name.replace('_', '-')}", dest=name, action="store_true", help=help_)
    args = parser.parse_args(argv)
    out = output_folder(parser, args.out)
    try:
        written = write(out, **{name: getattr(args, name) for name, _help in flags})
    except OSError as exc:  # e.g. the disk filled up, or a file in the folder is read-only
        parser.error(f"--out {args.out}: cannot write the {written_what} there "
                     f"({exc.strerror or exc}: {exc.filename or ''})")
    print(f"wrote {len(written)} {written_what} into {args.out}")
    return 0
