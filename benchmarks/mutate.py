"""Mutation testing by hand: plant realistic bugs in railvib_lib one at a time, see which unit test catches each.

Run by hand, not in CI (no test imports this file):

    python benchmarks/mutate.py                  # every mutant, the unit tests
    python benchmarks/mutate.py --list           # the mutants and what each plants
    python benchmarks/mutate.py --only density_kp_for_kb rail_loss_factor_sign
    python benchmarks/mutate.py --golden         # survivors also against the committed-figure hashes
    python benchmarks/mutate.py --overlay OLD/   # score older test files (OLD/test_*.py replace the copies)

How it works
------------
1. ``railvib_lib/`` and ``tests/`` are copied into a fresh temporary directory (never touching the
   working tree). ``PYTHONPATH`` points at that copy, and a small pytest plugin written there checks at
   start-up that ``import railvib_lib`` resolves to the copy, not to the editable install, and that the
   mutated text is what Python loaded; a run where it does not is reported as an ERROR, never as caught.
   Bytecode is neither written nor read from old caches (``PYTHONDONTWRITEBYTECODE``, caches removed).
2. A baseline run of the unmutated copy: any test that already fails there (e.g. because a file is being
   edited) is deselected for every mutant, so that it cannot count as catching one.
3. For each mutant: the pristine file is restored (from a snapshot of the copy, so that edits made in
   the working tree during a run never mix in), the mutation is applied (each edited text must occur
   exactly once, else the mutant is reported as "site not found": update its text here), and the unit
   tests run with ``-x`` (the first failure stops the run). The first failing test is reported.

The unit tests are the test files of the library, without the browser tests, the notebooks (nbval) and
the tests of stored outputs (``test_figures.py``: committed-figure hashes, notebooks' prose and structure,
README). A mutant they miss is a hole. With ``--golden`` a survivor is run against the committed-figure
hashes too, to tell "caught only by a golden output" from "caught by nothing".
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent

#: Not unit tests of the library: the browser tests, and tests of stored outputs, notebooks and prose.
NOT_UNIT_TESTS = {
    "tests/test_browser.py", "tests/test_browser_solutions.py",  # need a browser
    "tests/test_figures.py",  # committed-figure hashes: golden outputs (see --golden)
    "tests/test_notebooks_structure.py", "tests/test_prose_numbers.py", "tests/test_student_edition.py",
    "tests/test_html_export.py", "tests/test_readme.py",  # notebooks, prose and README
}
#: Run first (fast and targeted, so that a caught mutant stops early) ...
FIRST = ["tests/test_paper_claims.py", "tests/test_track.py", "tests/test_discrete.py", "tests/test_properties.py",
         "tests/test_wheel.py", "tests/test_bands.py", "tests/test_independent_routes.py", "tests/test_explorer.py"]
#: ... and last (slow: sympy, every exercise); every other tests/test_*.py runs in between.
LAST = ["tests/test_derivation.py", "tests/test_exercises.py"]


def unit_tests():
    """The unit-test files of the repository, in the order run."""
    every = sorted(str(p.relative_to(REPO)) for p in (REPO / "tests").glob("test_*.py"))
    middle = [f for f in every if f not in NOT_UNIT_TESTS and f not in FIRST and f not in LAST]
    return [f for f in FIRST + middle + LAST if f in every]


PRISTINE = "_pristine"

#: Golden outputs: they notice a change but cannot say which number is right.
GOLDEN_TESTS = ["tests/test_figures.py::test_committed_figures_are_what_the_command_produces"]


@dataclass(frozen=True)
class Mutant:
    name: str
    what: str
    edits: tuple  # ((path relative to the repository, old text, new text), ...)
    issue: str = ""  # the issue-15 item it stands for, if any


def m(name, what, *edits, issue=""):
    return Mutant(name, what, tuple(edits), issue)


P, T, B, W, D, BA, E = ("railvib_lib/parameters.py", "railvib_lib/track.py", "railvib_lib/beams.py",
                        "railvib_lib/wheel.py", "railvib_lib/discrete.py", "railvib_lib/bands.py",
                        "railvib_lib/modes.py")

MUTANTS = [
    # ------------------------------------------------------------------ parameters
    m("rail_loss_factor_sign", "E_r I_r (1 - i eta_r): the rail's loss factor with the wrong sign",
      (P, "return self.bending_stiffness * (1.0 + 1j * self.loss_factor)",
       "return self.bending_stiffness * (1.0 - 1j * self.loss_factor)"), issue="item 5"),
    m("rail_loss_factor_ignored", "E_r I_r without the rail's loss factor",
      (P, "return self.bending_stiffness * (1.0 + 1j * self.loss_factor)",
       "return self.bending_stiffness * (1.0 + 0j * self.loss_factor)")),
    m("layer_loss_factor_sign", "a layer's k (1 - i eta): an active pad and bearing",
      (P, "k0 = self.stiffness * (1.0 + 1j * self.loss_factor)",
       "k0 = self.stiffness * (1.0 - 1j * self.loss_factor)")),
    m("viscous_damping_in_hz", "i f c instead of i omega c for a layer's viscous damping",
      (P, "1j * (2.0 * np.pi * f1) * self.viscous_damping", "1j * f1 * self.viscous_damping", "all")),
    # ------------------------------------------------------------------ the continuous track
    m("kf_without_the_mass_layer", "a broken k_f: k_p k_b / D instead of k_p (k_b - rho_l w^2) / D (Eq. 4)",
      (T, "kp * num /", "kp * kb /", "all"), issue="broken k_f"),
    m("kf_sign_in_the_rail", "q = m_r w^2 + k_f: the foundation with the wrong sign in Eq. (8)",
      (T, "q = track.rail.mass_per_length * t.w2 - t.kf", "q = track.rail.mass_per_length * t.w2 + t.kf")),
    m("eq8_sign_in_wavenumbers", "wavenumbers() solves k^4 = (m_r w^2 + k_f)/EI (only that function)",
      (T, "lam = (track.rail.mass_per_length * t.w2 - t.kf)", "lam = (track.rail.mass_per_length * t.w2 + t.kf)")),
    m("point_receptance_factor_2", "the point receptance twice too large (F instead of F/2 on each side)",
      (T, "x = beam_green(track.rail, t.w2, np.where(t.blocked, -1.0, q), np.abs(z1), beam)",
       "x = 2.0 * beam_green(track.rail, t.w2, np.where(t.blocked, -1.0, q), np.abs(z1), beam)"),
      issue="factor 2 in the point receptance"),
    m("receptance_signed_z", "X_r(z) with z instead of |z|: grows on the negative side",
      (T, "x = beam_green(track.rail, t.w2, np.where(t.blocked, -1.0, q), np.abs(z1), beam)",
       "x = beam_green(track.rail, t.w2, np.where(t.blocked, -1.0, q), z1, beam)")),
    m("eq11_kb_for_kp", "X_s = k_b / D X_r (Eq. 11 with the wrong layer)",
      (T, "xs = (t.kp / t.d)[:, None] * x", "xs = (t.kb / t.d)[:, None] * x")),
    m("mass_array_z_ignores_mass", "mass_receptance with an array z returns X_r: the mass layer ignored there",
      (T, 'return _shaped(_mass(track, t, z1, "the mass-layer receptance"), f.shape + z.shape)',
       'return _shaped(_mass(track, t, z1, "the mass-layer receptance") if z.ndim == 0 else '
       '_rail(track, t, z1)[0], f.shape + z.shape)'), issue="item 3"),
    m("density_kp_for_kb", "Fig. 3's density |k_p X_s| instead of |k_b X_s|",
      (T, "dens = np.abs(t.kb[:, None] * xs)", "dens = np.abs(t.kp[:, None] * xs)"), issue="item 2"),
    m("density_of_the_rail", "Fig. 3's density from X_r instead of X_s",
      (T, "xs = _mass(track, t, z1, name)\n    with np.errstate(all=\"ignore\"):\n        dens",
       "xs = _rail(track, t, z1)[0]\n    with np.errstate(all=\"ignore\"):\n        dens")),
    m("eq12_delta_sign", "Delta = k_p (k_b - rho_l w^2) + m_r w^2 D (Eq. 12)",
      (T, "delta = t.kp * t.num - track.rail.mass_per_length * t.w2 * t.d",
       "delta = t.kp * t.num + track.rail.mass_per_length * t.w2 * t.d")),
    m("eq12_delta_without_mass_layer", "Delta with k_p + k_b in place of D (the mass layer forgotten there)",
      (T, "delta = t.kp * t.num - track.rail.mass_per_length * t.w2 * t.d",
       "delta = t.kp * t.num - track.rail.mass_per_length * t.w2 * (t.kp + t.kb)")),
    m("bearing_force_kp_kp", "F_b/F = k_p k_p / Delta",
      (T, "bearing = t.kp * t.kb / delta", "bearing = t.kp * t.kp / delta")),
    m("pad_force_kb", "F_pad/F = k_p k_b / Delta (the mass layer's inertia left out)",
      (T, "pad = t.kp * t.num / delta", "pad = t.kp * t.kb / delta")),
    m("pad_force_real_kp", "F_pad/F with the real part of k_p in the numerator: 3 % low, peaks where they were",
      (T, "pad = t.kp * t.num / delta", "pad = t.kp.real * t.num / delta")),
    m("paper_loss_factor_0_2", "the paper's tracks with eta = 0.2 instead of 0.25 (a typo in a constant)",
      (P, "PAPER_LOSS_FACTOR = 0.25", "PAPER_LOSS_FACTOR = 0.2")),
    m("natural_frequency_series", "f_n from the pad and bearing in series instead of the bearing alone",
      (T, "return math.sqrt(track.bearing.stiffness / track.mass) / (2.0 * math.pi)",
       "return math.sqrt(track.bearing.stiffness * track.pad.stiffness / (track.bearing.stiffness + "
       "track.pad.stiffness) / track.mass) / (2.0 * math.pi)")),
    # ------------------------------------------------------------------ beams
    m("root_growing_wave", "k2 = +i s: a wave growing away from the load",
      (B, "return -s, -1j * s", "return -s, 1j * s"), issue="wrong root choice"),
    m("root_wrong_branch", "p = sqrt(k^4) taken with Im p >= 0: the wrong pair of roots",
      (B, "p = np.where(p.imag > 0.0, -p, p)", "p = np.where(p.imag < 0.0, -p, p)"), issue="wrong root choice"),
    m("eq6_as_printed", "C1, C2 with the sign of the printed Eq. (6): the rail rises under the load",
      (B, "c1 = -1.0 / (2.0 * ei * k1 * (k2**2 - k1**2))", "c1 = 1.0 / (2.0 * ei * k1 * (k2**2 - k1**2))"),
      (B, "c2 = -1.0 / (2.0 * ei * k2 * (k1**2 - k2**2))", "c2 = 1.0 / (2.0 * ei * k2 * (k1**2 - k2**2))")),
    m("timoshenko_shear_sign", "the Timoshenko dispersion with q (rho I w^2 + kappa G A)",
      (B, "c = q * (ri * w2 - gak)", "c = q * (ri * w2 + gak)")),
    # ------------------------------------------------------------------ the wheel
    m("wheel_suspension_parallel", "the primary suspension and the bogie in parallel instead of in series",
      (W, "product, total = ks * kb, ks + kb", "product, total = (ks + kb) * (ks + kb), ks + kb")),
    m("contact_minus_rail", "Eq. (17) with alpha^c - alpha^r",
      (W, "alpha = 1.0 / wheel.contact_stiffness + alpha_r", "alpha = 1.0 / wheel.contact_stiffness - alpha_r")),
    m("transmitted_through_the_pad", "transmitted_force with F_pad/F instead of F_b/F",
      (W, "_, bearing = _ratios(track, t)", "bearing, _ = _ratios(track, t)")),
    # ------------------------------------------------------------------ bands
    m("interaction_times_fb", 'transfer_function(..., "interaction") multiplied by F_b/F',
      (BA, 'if quantity == "transmitted":', 'if quantity in ("transmitted", "interaction"):'), issue="item 1"),
    m("roughness_linear_in_lambda", "roughness interpolated linearly in lambda instead of log10(lambda)",
      (BA, "out = np.interp(xq, x, y, left=np.nan, right=np.nan)",
       "out = np.interp(10.0 ** xq, 10.0 ** x, y, left=np.nan, right=np.nan)"), issue="item 4"),
    # ------------------------------------------------------------------ discrete sleepers
    m("positions_off_by_half", "sleepers at (n - N/2) L: shifted by half a span",
      (D, "return (n - (self.n_sleepers - 1) / 2) * self.spacing", "return (n - self.n_sleepers / 2) * self.spacing")),
    m("support_without_sleeper_mass", "K_s = k_p k_b / (k_p + k_b - M w^2): the sleeper's inertia left out above",
      (D, "beta = kp * (d / nu)", "beta = kp * (kb / nu)")),
    m("superposition_sign", "w = G F + sum G K_s w_s: the support forces pushing the wrong way",
      (D, 'return gxa - np.einsum("fxn,fn->fx", gxs, beta[:, None] * y)',
       'return gxa + np.einsum("fxn,fn->fx", gxs, beta[:, None] * y)')),
    m("pinned_pinned_full_wave", "pinned-pinned with k = 2 pi / L (a full wave in a span)",
      (D, "wave = math.pi / L", "wave = 2 * math.pi / L")),
    m("smeared_mass_not_per_metre", "smeared(): the sleeper mass not divided by the spacing",
      (D, "track.sleeper_mass / L, per_metre", "track.sleeper_mass, per_metre")),
    m("free_beam_density_for_mass", "the free beam with rho instead of rho A",
      (D, "return beam_green(rail, w2, rail.mass_per_length * w2, ax, beam)",
       "return beam_green(rail, w2, rail.density * w2, ax, beam)")),
    # ------------------------------------------------------------------ the explorer
    m("explorer_transmitted_through_the_pad", "the explorer's Fig. 5 line |F| |F_pad/F| instead of |F| |F_b/F|",
      (E, '"transmitted": force * np.abs(bearing)', '"transmitted": force * np.abs(pad)')),
]

GUARD = '''"""pytest plugin of benchmarks/mutate.py: refuse to run unless railvib_lib is the mutated copy."""
import os
from pathlib import Path


def pytest_configure(config):
    import railvib_lib

    root = Path(os.environ["RAILVIB_MUTATION_ROOT"]).resolve()
    where = Path(railvib_lib.__file__).resolve()
    if root not in where.parents:
        raise SystemExit(f"MUTATION-GUARD: railvib_lib was imported from {where}, not from the copy in {root}")
    probe = os.environ.get("RAILVIB_MUTATION_PROBE")
    if probe:  # "module|text": the mutated text must be in the module Python loaded
        module, text = probe.split("|", 1)
        import importlib
        import inspect

        source = inspect.getsource(importlib.import_module(module))
        if text not in source:
            raise SystemExit(f"MUTATION-GUARD: {module} as loaded does not contain the mutation")
'''


@dataclass
class Result:
    name: str
    outcome: str  # "caught", "survived", "site not found", "error", "timeout"
    test: str = ""
    seconds: float = 0.0
    golden: str = ""
    detail: str = ""


def pytest_command(files, extra=()):
    return [sys.executable, "-m", "pytest", "-q", "-rfE", "-p", "no:randomly", "-p", "no:cacheprovider",
            "-p", "no:nbval", "-p", "_mutation_guard", "-o", "addopts=", "-W", "ignore::DeprecationWarning",
            *extra, *files]


def run(cmd, root, env, timeout):
    t0 = time.perf_counter()
    try:
        out = subprocess.run(cmd, cwd=root, env=env, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return None, time.perf_counter() - t0
    return out, time.perf_counter() - t0


def failures(text):
    """Test ids reported as FAILED or ERROR in pytest's short summary."""
    return [hit.group(2) for hit in re.finditer(r"^(FAILED|ERROR) (\S+)", text, flags=re.M)]


def make_copy(root: Path, golden: bool):
    for part in ("railvib_lib", "tests") + (("figures",) if golden else ()):
        shutil.copytree(REPO / part, root / part, ignore=shutil.ignore_patterns("__pycache__", "*.pyc",
                                                                                 ".ipynb_checkpoints"))
    # a snapshot of the library as copied: mutations start from it and restore it, so that edits made in
    # the working tree during a run do not mix two versions of the library
    shutil.copytree(root / "railvib_lib", root / PRISTINE / "railvib_lib")
    (root / "pytest.ini").write_text("[pytest]\ntestpaths = tests\nnorecursedirs = _pristine\n")
    (root / "_mutation_guard.py").write_text(GUARD)


def environment(root: Path):
    env = dict(os.environ)
    env["PYTHONPATH"] = str(root) + (os.pathsep + env["PYTHONPATH"] if env.get("PYTHONPATH") else "")
    env["PYTHONDONTWRITEBYTECODE"] = "1"
    env["RAILVIB_MUTATION_ROOT"] = str(root)
    env["MPLBACKEND"] = "Agg"
    env.pop("RAILVIB_MUTATION_PROBE", None)
    return env


def apply(mutant: Mutant, root: Path):
    """Write the mutated files into the copy; None, or the reason it cannot be applied.

    An edit (path, old, new) needs ``old`` exactly once in the file; (path, old, new, "all") replaces
    every occurrence of ``old`` (at least one), for a formula written twice (e.g. a fast path and a
    guarded one).
    """
    texts = {}
    for path, old, new, *mode in mutant.edits:
        text = texts.get(path, (root / PRISTINE / path).read_text())
        count = text.count(old)
        if count == 0 or (count > 1 and mode != ["all"]):
            return f"{path}: the text to mutate occurs {count} times (expected once): {old[:60]!r}"
        texts[path] = text.replace(old, new)
    for path, text in texts.items():
        (root / path).write_text(text)
    return None


def restore(mutant: Mutant, root: Path):
    for path, *_ in mutant.edits:
        shutil.copy2(root / PRISTINE / path, root / path)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--list", action="store_true", help="list the mutants and exit")
    parser.add_argument("--only", nargs="+", metavar="NAME", help="run only these mutants")
    parser.add_argument("--tests", nargs="+", metavar="FILE", help="test files to run (default: the unit tests)")
    parser.add_argument("--overlay", metavar="DIR", help="copy DIR/test_*.py over the copy's tests/ (e.g. an older "
                        "version of some test files, to score them)")
    parser.add_argument("--golden", action="store_true", help="run survivors against the committed-figure hashes")
    parser.add_argument("--no-baseline", action="store_true", help="skip the baseline run (no deselection)")
    parser.add_argument("--timeout", type=float, default=1800.0, help="seconds per run (default 1800)")
    parser.add_argument("--keep", action="store_true", help="keep the temporary copy")
    args = parser.parse_args(argv)

    mutants = MUTANTS
    if args.only:
        unknown = sorted(set(args.only) - {x.name for x in MUTANTS})
        if unknown:
            parser.error(f"unknown mutant(s): {', '.join(unknown)}")
        mutants = [x for x in MUTANTS if x.name in args.only]
    if args.list:
        for x in mutants:
            print(f"{x.name:40s} {x.what}" + (f"  [issue 15: {x.issue}]" if x.issue else ""))
        return 0

    files = [f for f in (args.tests or unit_tests()) if (REPO / f.split("::")[0]).exists()]
    root = Path(tempfile.mkdtemp(prefix="railvib-mutants-"))
    results = []
    try:
        make_copy(root, args.golden)
        if args.overlay:
            for path in sorted(Path(args.overlay).glob("test_*.py")):
                shutil.copy2(path, root / "tests" / path.name)
                print(f"overlay: tests/{path.name} from {path}")
        env = environment(root)
        where = subprocess.run([sys.executable, "-c", "import railvib_lib; print(railvib_lib.__file__)"],
                               cwd=root, env=env, capture_output=True, text=True, check=True).stdout.strip()
        if not Path(where).resolve().is_relative_to(root.resolve()):
            print(f"railvib_lib resolves to {where}, not to the copy in {root}: refusing to run.")
            return 2
        print(f"copy: {root}\nimport railvib_lib -> {where}\ntests: {' '.join(files)}\n", flush=True)

        deselect = []
        if not args.no_baseline:
            out, secs = run(pytest_command(files), root, env, args.timeout)
            if out is None:
                print(f"baseline timed out after {secs:.0f} s")
                return 2
            if "MUTATION-GUARD" in out.stdout + out.stderr:
                print(out.stdout[-2000:], out.stderr[-2000:])
                return 2
            deselect = failures(out.stdout)
            tail = out.stdout.strip().splitlines()[-1] if out.stdout.strip() else out.stderr[-500:]
            print(f"baseline ({secs:.0f} s): {tail}")
            for test in deselect:
                print(f"  already failing, deselected for every mutant: {test}")
            if out.returncode not in (0, 1):
                print(out.stdout[-3000:], out.stderr[-3000:])
                return 2
            print(flush=True)
        extra = ["-x"] + [f"--deselect={t}" for t in deselect]

        for x in mutants:
            why = apply(x, root)
            if why:
                results.append(Result(x.name, "site not found", detail=why))
                print(f"{x.name:40s} SITE NOT FOUND  {why}", flush=True)
                continue
            path, _, new, *_ = x.edits[0]
            module = path[:-3].replace("/", ".")
            menv = dict(env, RAILVIB_MUTATION_PROBE=f"{module}|{new}")
            out, secs = run(pytest_command(files, extra), root, menv, args.timeout)
            if out is None:
                r = Result(x.name, "timeout", seconds=secs)
            elif "MUTATION-GUARD" in out.stdout + out.stderr:
                r = Result(x.name, "error", seconds=secs, detail=(out.stdout + out.stderr)[-400:])
            elif out.returncode == 0:
                r = Result(x.name, "survived", seconds=secs)
            elif out.returncode == 1:
                failed = failures(out.stdout)
                r = Result(x.name, "caught", failed[0] if failed else "?", secs)
            else:
                r = Result(x.name, "error", seconds=secs, detail=(out.stdout + out.stderr)[-400:])
            if r.outcome == "survived" and args.golden:
                gout, _ = run(pytest_command(GOLDEN_TESTS, ["-x"]), root, menv, args.timeout)
                r.golden = ("caught by a golden output" if gout is not None and gout.returncode == 1
                            else "not caught by the golden outputs either")
            restore(x, root)
            results.append(r)
            print(f"{x.name:40s} {r.outcome.upper():9s} {r.seconds:6.0f} s  {r.test}{r.golden}{r.detail}",
                  flush=True)
    finally:
        if args.keep:
            print(f"\n(kept {root})")
        else:
            shutil.rmtree(root, ignore_errors=True)

    tried = [r for r in results if r.outcome in ("caught", "survived")]
    caught = [r for r in tried if r.outcome == "caught"]
    print(f"\n{len(caught)} of {len(tried)} mutants caught by the unit tests", end="")
    others = len(results) - len(tried)
    print(f" ({others} not run: site not found, error or timeout)" if others else "")
    for r in results:
        if r.outcome != "caught":
            print(f"  {r.outcome}: {r.name}" + (f" ({r.golden})" if r.golden else ""))
    return 0 if len(caught) == len(tried) and not others else 1


if __name__ == "__main__":
    sys.exit(main())
