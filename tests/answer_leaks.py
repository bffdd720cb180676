"""Where a student edition shows an exercise's answer: ``python tests/answer_leaks.py [NN ...]``.

For every numeric exercise (and a design's model solution), the answer (the lecturer's reference and model solution) is written the
ways a page would print it: to 3 and 4 significant figures, also in the other units a page may use
(MN/m² for N/m², kN for N, mm for m, a percentage for a ratio, ...). Every text of the edition is searched for those forms: the notebooks' cells and
outputs (not images), the lecture page, the companions, the README and the package's source. The
exercise's own statement is not searched (it gives data, not the answer), nor are the answer cells.
"""

from __future__ import annotations

import json
import math
import re
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
STATEMENT = re.compile(r"\*\*Exercise (\d\d\.\d+) \(")


def _reference_values(key):
    """The numbers a numeric answer to ``key`` is, from the lecturer's answer key."""
    from railvib_lib.exercises import EXERCISES

    try:
        from railvib_lib.exercises import answer_key
        values = [answer_key.expected(key), answer_key.solution(key)]
    except ImportError:  # the registry before issue 21
        ex = EXERCISES[key]
        values = [ex.expected() if ex.expected else None, ex.solution()]
    values = [v for v in values if v is not None]
    out = []
    for value in values:
        for v in np.ravel(np.asarray(value, dtype=complex)):
            if v.imag == 0 and np.isfinite(v.real) and v.real != 0:
                out.append(abs(float(v.real)))
    return out


#: The other units a page may print an answer in, by the answer's unit: the scale factors.
#: A scaled form counts only when the page writes its unit after it ("74.3 Hz" is not 0.743 m).
SCALES = {"N/m²": ((1e-6, "MN"),), "N/m^2": ((1e-6, "MN"),), "N/m": ((1e-6, "MN"), (1e-3, "kN")),
          "N": ((1e-3, "kN"),), "m": ((1e3, "mm"), (1e2, "cm")), "kN m": ((1e3, "N"),),
          "m/N": ((1e9, "nm"), (1e6, "µm|um")), "": ((1e2, "%"),)}


#: Units a page writes after a number: a form followed by another unit than the answer's is
#: another quantity ("27.3 MN/m²" is not 27.33 Hz).
UNITS = ("Hz", "MN", "kN", "N", "dB", "mm", "cm", "m", "km/h", "kg", "s", "rad")


def other_units(unit):
    first = re.match(r"[^\s/]*", unit or "").group(0)
    return "|".join(re.escape(u) for u in UNITS if u != first)


def forms(value, unit=None):
    """The strings a page would print ``value`` as (3 and 4 significant figures, scaled).

    A form needs three significant digits that are not trailing zeros: "2500" or "1.00" is any
    round number, not an answer.
    """
    found = set()
    scales = [(1.0, "")] + ([(x, "") for x in (1e-6, 1e-3, 1e3, 1e6)] if unit is None
                            else list(SCALES.get(unit, ())))
    for scale, suffix in scales:
        v = value * scale
        if not 1e-3 <= v < 1e5:
            continue
        for sig in (3, 4):
            decimals = sig - 1 - math.floor(math.log10(v))
            if decimals < 0:
                continue
            text = f"{v:.{decimals}f}"
            digits = text.replace(".", "").strip("0")   # significant, trailing zeros not counted
            if len(digits) >= 3:
                found.add((text, suffix))
    return sorted(found)


def _texts(path):
    """(where, text) pairs of a file of the edition."""
    if path.suffix == ".ipynb":
        nb = json.loads(path.read_text(encoding="utf-8"))
        for i, cell in enumerate(nb["cells"]):
            tags = cell.get("metadata", {}).get("tags", [])
            if "answer" in tags:
                continue
            src = "".join(cell["source"])
            src = STATEMENT_BLOCK.sub("", src)
            yield f"cell {i} source", src
            for out in cell.get("outputs", []):
                text = "".join(out.get("text", ""))
                for kind, data in out.get("data", {}).items():
                    if kind.startswith("text/") or kind.endswith("json"):
                        text += data if isinstance(data, str) else json.dumps(data)
                yield f"cell {i} output", text
    else:
        yield "text", path.read_text(encoding="utf-8", errors="replace")


# an exercise statement, up to the end of its cell: it states the data of the exercise
STATEMENT_BLOCK = re.compile(r"\*\*Exercise \d\d\.\d+ \(.*", re.S)


def leaks(edition, numbers=None, files=None):
    """Every (key, form, file, where) at which ``edition`` shows a numeric answer.

    A design's model solution counts as its answer: it passes, so printing it hands it over.
    """
    from railvib_lib.exercises import EXERCISES

    edition = Path(edition)
    keys = [k for k in sorted(EXERCISES) if EXERCISES[k].kind in ("numeric", "design")
            and (numbers is None or k[:2] in numbers)]
    if files is None:
        files = [p for p in edition.rglob("*") if p.is_file()
                 and p.suffix in (".ipynb", ".md", ".py", ".txt", ".json")
                 and ".ipynb_checkpoints" not in p.parts and p.name != ".railvib-edition.json"]
    texts = [(p, where, text) for p in files for where, text in _texts(p)]
    found = []
    for key in keys:
        for value in _reference_values(key):
            for form, suffix in forms(value, EXERCISES[key].unit):
                other = other_units(EXERCISES[key].unit)
                after = (r"\s*(?:" + suffix + ")" if suffix
                         else r"(?!\s*(?:" + other + r")(?![A-Za-z]))")
                pattern = re.compile(r"(?<![\w.])" + re.escape(form) + r"(?![\d])" + after)
                for p, where, text in texts:
                    for m in pattern.finditer(text):
                        context = text[max(0, m.start() - 50):m.end() + 30].replace("\n", " ")
                        found.append((key, form, str(p.relative_to(edition)), where, context))
    return found


def formula_leaks(edition):
    """Every (key, file) where the edition's source holds a symbolic exercise's answer as text.

    The lectures show the paper's equations on purpose (a derivation exercise asks the student to
    obtain one); the package's source must not hold a reference or a model solution.
    """
    import sympy as sp

    from railvib_lib.exercises import EXERCISES, answer_key

    sources = [(p, re.sub(r"\s", "", p.read_text(encoding="utf-8")))
               for p in Path(edition).rglob("*.py")] + \
              [(p, re.sub(r"\s", "", p.read_text(encoding="utf-8")))
               for p in Path(edition).rglob("*.json")]
    found = []
    for key, ex in sorted(EXERCISES.items()):
        if ex.kind not in ("symbolic", "derivation"):
            continue
        for value in (answer_key.expected(key), answer_key.solution(key)):
            expr = value.rhs if isinstance(value, sp.Equality) else sp.sympify(value)
            for text in {str(expr), str(sp.simplify(expr)), sp.srepr(expr)}:
                text = re.sub(r"\s", "", text)
                if len(text) < 12:   # "k_b" or "k_p + k_b" is any formula's part, not an answer
                    continue
                found += [(key, str(p.relative_to(edition))) for p, src in sources if text in src]
    return found


def main(argv):
    import tempfile

    from railvib_lib.student import write_student_edition

    numbers = argv or None
    with tempfile.TemporaryDirectory() as tmp:
        write_student_edition(Path(tmp) / "edition")
        hits = leaks(Path(tmp) / "edition", numbers)
        for key, form, path, where, context in hits:
            print(f"{key}: {form!r} in {path} ({where}): ...{context}...")
        formulas = [h for h in formula_leaks(Path(tmp) / "edition") if not numbers or h[0][:2] in numbers]
        for key, path in formulas:
            print(f"{key}: the answer's formula is in {path}")
        hits += formulas
    print(f"{len(hits)} places show an answer")
    return 1 if hits else 0


if __name__ == "__main__":
    sys.path.insert(0, str(ROOT))
    raise SystemExit(main(sys.argv[1:]))
