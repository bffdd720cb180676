"""Write the student edition of the course: ``python -m railvib_lib.student --out DIR``.

The student edition has every notebook with the solution cells and the lecturer's cells (those
that state an answer) removed and the outputs of the check cells cleared, the lectures'
cross-checks (``checks/``) and the lecture page (``app/``), likewise, next to a copy of
``railvib_lib`` so that the notebooks run from DIR. That copy has **no answer key**: the checks
compare a number with the library when they run, and a formula with reference values at sample
points drawn with a salt of this edition's own (``exercises/fingerprints.json``).

Writing into an existing edition keeps the student's work. A notebook the student has changed
is never overwritten: with ``--update`` the new version is written beside it
(``NN_name.updated.ipynb``); without ``--update`` the command refuses (exit status 2) and
writes nothing. New notebooks are added; unchanged ones are brought up to date.

``--keep-solutions`` writes the lecturer's copy instead: the notebooks as they are, solutions
(folded) and answer key included, to demonstrate in and save.
"""

from __future__ import annotations

import hashlib
import json
import secrets
import shutil
import tempfile
from pathlib import Path

import nbformat

from .coursefiles import NOTEBOOK_DIR, for_students, is_check, notebooks, output_folder

__all__ = ["student_notebook", "write_student_edition", "EditionError", "MANIFEST"]

PACKAGE = Path(__file__).resolve().parent
#: The record of what the edition wrote, to tell a student's edits from the course's files.
MANIFEST = ".railvib-edition.json"

README = """# railvib: student edition

Work in these notebooks; they are yours to change and save. Open them with

    python -m jupyter lab

from this folder (install the course's requirements first: `python -m pip install -r
requirements.txt` in the course repository). Each exercise has an answer cell
(`answer_K = None`): replace `None` with your answer and run the check cell below it.
The check tells you "correct" or gives a hint; it never shows the answer. Where a question
asks you to explain or predict, write in the cell marked **Your answer**.

When your lecturer gives you a new version of the course, it is written with `--update`:
a notebook you have changed is kept as it is, and the new version goes beside it as
`NN_name.updated.ipynb`.
"""


class EditionError(ValueError):
    """Writing the edition would overwrite a student's work."""


def student_notebook(nb):
    """A copy of notebook ``nb`` (nbformat node) without solutions and lecturer's cells.

    The check cells' outputs are cleared, so no verdict is shown before the student answers.
    """
    out = nbformat.from_dict(nb)
    cells = []
    for cell in out.cells:
        if not for_students(cell):
            continue
        if is_check(cell):
            cell.outputs = []
            cell.execution_count = None
        cells.append(cell)
    out.cells = cells
    return out


def _digest(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def _course_files(source: Path, keep_solutions: bool) -> dict:
    """{relative path: bytes} of every notebook of the edition (lectures, checks/, app/)."""
    files = {}
    paths = list(notebooks(source))
    for folder in ("checks", "app"):
        paths += sorted((source / folder).glob("*.ipynb"))
    for path in paths:
        nb = nbformat.read(path, as_version=4)
        if not keep_solutions:
            nb = student_notebook(nb)
        files[path.relative_to(source).as_posix()] = nbformat.writes(nb).encode() + b"\n"
    for folder in ("checks", "app"):  # anything else those folders hold (pictures)
        for path in sorted((source / folder).rglob("*")) if (source / folder).is_dir() else []:
            rel = path.relative_to(source).as_posix()
            if path.is_file() and path.suffix != ".ipynb" and ".ipynb_checkpoints" not in rel:
                files[rel] = path.read_bytes()
    return files


def _write_package(out: Path, keep_solutions: bool):
    """The library beside the notebooks; without its answer key unless it is the lecturer's copy."""
    ignore = ["__pycache__", "*.pyc", ".ipynb_checkpoints", "fingerprints.json"]
    if not keep_solutions:
        ignore.append("answer_key")
    target = out / "railvib_lib"
    if target.exists():
        shutil.rmtree(target)
    shutil.copytree(PACKAGE, target, ignore=shutil.ignore_patterns(*ignore))
    if not keep_solutions:
        from .exercises import _core

        # the reference values of the formulas, at points drawn with this edition's own salt
        data = _core.fingerprints(salt=secrets.token_hex(16))
        (target / "exercises" / _core.FINGERPRINTS.name).write_text(json.dumps(data))


def _overlaps(a: Path, b: Path) -> bool:
    a, b = a.resolve(), b.resolve()
    return a == b or a in b.parents or b in a.parents


def write_student_edition(out_dir, source_dir=None, keep_solutions=False, update=False) -> list:
    """Write the student edition into ``out_dir``; return the paths of the notebooks written.

    Parameters
    ----------
    out_dir : path
        The edition's folder; made if missing.
    source_dir : path, optional
        The course's notebooks (default: the repository's ``notebooks/``).
    keep_solutions : bool
        The lecturer's copy: the notebooks as they are, with the answer key.
    update : bool
        Write into an edition whose notebooks the student has changed: those stay as they are,
        and the new version of each goes beside it as ``NN_name.updated.ipynb``.

    Raises
    ------
    EditionError
        A notebook in ``out_dir`` has been changed since the edition wrote it and ``update`` is
        not set (nothing is written), or ``out_dir`` overlaps the course's own notebooks or package.
    """
    out = Path(out_dir)
    source = Path(source_dir or NOTEBOOK_DIR)
    for course in (source, PACKAGE):
        if _overlaps(out, course):
            raise EditionError(f"--out {out_dir}: this folder overlaps the course's own files "
                               f"({course}); write the edition into a folder of its own")
    manifest_path = out / MANIFEST
    manifest = json.loads(manifest_path.read_text()) if manifest_path.exists() else {}
    known = manifest.get("files", {})
    files = _course_files(source, keep_solutions)

    edited = []
    for rel in files:
        target = out / rel
        if target.exists() and _digest(target.read_bytes()) != known.get(rel):
            edited.append(rel)
    if edited and not update:
        raise EditionError(
            f"{len(edited)} notebook(s) in {out_dir} were changed since the edition wrote them "
            f"({', '.join(edited[:3])}{', ...' if len(edited) > 3 else ''}); nothing was written. "
            f"Run again with --update to keep them and write each new version beside it "
            f"(NN_name.updated.ipynb)")

    fresh = not out.exists() or not any(out.iterdir())
    work = Path(tempfile.mkdtemp(prefix=".edition-", dir=out.parent if out.parent.exists() else None)) \
        if fresh else out
    report = {"new": [], "updated": [], "kept": [], "unchanged": []}
    written = []
    record = dict(known)
    for rel, data in files.items():
        target = work / rel
        target.parent.mkdir(parents=True, exist_ok=True)
        if rel in edited:
            target = target.with_name(target.stem + ".updated" + target.suffix)
            report["kept"].append(rel)
        elif (out / rel).exists():
            report["unchanged" if known.get(rel) == _digest(data) else "updated"].append(rel)
            record[rel] = _digest(data)
        else:
            report["new"].append(rel)
            record[rel] = _digest(data)
        target.write_bytes(data)
        if rel.endswith(".ipynb") and "/" not in rel:
            written.append(out / target.relative_to(work))
    _write_package(work, keep_solutions)
    (work / "README.md").write_text(README)
    (work / MANIFEST).write_text(json.dumps({"files": record}, indent=1, sort_keys=True))
    if fresh:  # written aside, then moved into place: an interrupted run leaves no half edition
        if out.exists():
            out.rmdir()
        out.parent.mkdir(parents=True, exist_ok=True)
        work.rename(out)
    write_student_edition.report = report
    return written


def _summary(report) -> str:
    parts = []
    if report["new"]:
        parts.append(f"{len(report['new'])} new")
    if report["updated"]:
        parts.append(f"{len(report['updated'])} updated")
    if report["unchanged"]:
        parts.append(f"{len(report['unchanged'])} unchanged")
    if report["kept"]:
        kept = ", ".join(Path(r).name for r in report["kept"])
        parts.append(f"{len(report['kept'])} kept as you changed them ({kept}; the new version of "
                     f"each is beside it as .updated.ipynb)")
    return ", ".join(parts)


def main(argv=None) -> int:
    import argparse

    parser = argparse.ArgumentParser(prog="python -m railvib_lib.student",
                                     description=__doc__.splitlines()[0])
    parser.add_argument("--out", required=True, help="folder to write the student edition into")
    parser.add_argument("--keep-solutions", action="store_true",
                        help="the lecturer's copy: notebooks as they are, with solutions")
    parser.add_argument("--update", action="store_true",
                        help="write into an edition the student has worked in, keeping their changes")
    args = parser.parse_args(argv)
    if str(args.out).strip():
        for course in (NOTEBOOK_DIR, PACKAGE):
            if _overlaps(Path(args.out), course):
                parser.error(f"--out {args.out}: this folder overlaps the course's own files "
                             f"({course}); write the edition into a folder of its own")
    out = output_folder(parser, args.out)
    try:
        written = write_student_edition(out, keep_solutions=args.keep_solutions, update=args.update)
    except EditionError as err:
        parser.error(str(err))
    except OSError as err:
        parser.error(f"--out {args.out}: cannot write the edition there ({err.strerror or err})")
    print(f"wrote {len(written)} notebooks and railvib_lib into {args.out}: "
          f"{_summary(write_student_edition.report)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
