"""Issue 24 (hardening, round 2): regression tests for the findings fixed here. Each failed on
the code before: an OverflowError, a RecursionError, a refusal of a Fraction, or a preset that
setflags(write=True) unlocked."""

from fractions import Fraction

import numpy as np
import pytest

import railvib_lib as rv
from railvib_lib import modes, plotting
from railvib_lib.explorer import DECAY_FREQUENCIES

TRACK = rv.paper_track()
HUGE = 10**400  # a Python int: float() of it overflows

# every public function that takes (track, f) or (track, wheel, f)
TRACK_F = [rv.foundation_stiffness, rv.wavenumbers, rv.rail_receptance, rv.mass_receptance,
           rv.force_ratios, rv.force_transmissibility, rv.pad_force_transmissibility,
           rv.track_decay_rate]
TRACK_WHEEL_F = [rv.interaction_force, rv.transmitted_force]


@pytest.mark.parametrize("make", [lambda: rv.Layer(HUGE), lambda: rv.Layer(1e8, HUGE),
                                  lambda: rv.Track(rv.CHN60, rv.Layer(1e8), HUGE, rv.Layer(1e7)),
                                  lambda: rv.Wheel(HUGE)])
def test_a_number_too_large_for_floating_point_is_a_value_error(make):
    with pytest.raises(ValueError, match="finite") as err:
        make()
    assert "1.000e+400" in str(err.value)  # named as a student would read it, not 401 digits


@pytest.mark.parametrize("fn", TRACK_F, ids=lambda fn: fn.__name__)
@pytest.mark.parametrize("f", [HUGE, [1.0, HUGE]])
def test_a_frequency_too_large_for_floating_point_is_a_value_error(fn, f):
    with pytest.raises(ValueError, match="frequency") as err:
        fn(TRACK, f)
    # shown as given, not as the inf it would become ("got inf Hz" before)
    assert "1.000e+400" in str(err.value) and "inf" not in str(err.value)


def test_a_huge_fraction_is_shown_as_a_number():
    with pytest.raises(ValueError, match="3.333e\\+399"):
        rv.force_transmissibility(TRACK, Fraction(HUGE, 3))
    with pytest.raises(ValueError, match="3.333e\\+399"):
        rv.Layer(Fraction(HUGE, 3))


@pytest.mark.parametrize("fn", TRACK_WHEEL_F, ids=lambda fn: fn.__name__)
def test_a_frequency_too_large_for_floating_point_is_a_value_error_with_a_wheel(fn):
    with pytest.raises(ValueError, match="frequency"):
        fn(TRACK, rv.PAPER_WHEEL, HUGE)


@pytest.mark.parametrize("args", [(np.ma.masked, 1000), (100, np.ma.masked),
                                  (np.ma.masked_array([100.0], mask=[1]), 1000)])
def test_masked_band_edges_are_refused_in_words(args):
    with pytest.raises(ValueError, match="masked"):
        rv.third_octave_bands(*args)


def test_a_fraction_is_a_roughness_as_everywhere_else():
    f = np.array([50.0, 100.0])
    np.testing.assert_array_equal(rv.interaction_force(TRACK, rv.PAPER_WHEEL, f, Fraction(1, 2)),
                                  rv.interaction_force(TRACK, rv.PAPER_WHEEL, f, 0.5))


@pytest.mark.parametrize("preset", [rv.EN15461_POSITIONS, rv.NOMINAL_THIRD_OCTAVE_CENTRES,
                                    plotting.PAPER_FREQUENCIES, *rv.ISO3095_ROUGHNESS_LIMIT,
                                    modes.DEFAULT_FREQUENCIES, DECAY_FREQUENCIES],
                         ids=["EN15461_POSITIONS", "centres", "PAPER_FREQUENCIES", "ISO3095 lambda",
                              "ISO3095 level", "DEFAULT_FREQUENCIES", "DECAY_FREQUENCIES"])
def test_a_preset_cannot_be_made_writeable_again(preset):
    for array in (preset, preset.base):
        if isinstance(array, np.ndarray):
            with pytest.raises(ValueError):
                array.setflags(write=True)
    with pytest.raises(ValueError):
        preset[0] = 0.0


UNDAMPED = rv.Track(rv.CHN60, rv.Layer(1e8), 300.0, rv.Layer(2.5e7))
BLOCKED = np.sqrt((1e8 + 2.5e7) / 300.0) / (2 * np.pi)  # sqrt((k_p + k_b)/rho_l)/2pi, typed here


@pytest.mark.parametrize("name", ["rail_receptance", "mass_receptance", "pad_force", "bearing_force",
                                  "interaction_force"])
def test_evaluate_never_returns_nan_silently(name):
    """issue 24, item 7: derivation.evaluate gave NaN at 1e300 Hz and at the undamped blocked
    resonance; now a ValueError that names the frequency, or a finite number."""
    from railvib_lib import derivation

    with pytest.raises(ValueError, match="not finite at f = 1e"):
        derivation.evaluate(name, TRACK, 1e300, wheel=rv.PAPER_WHEEL)
    try:
        value = derivation.evaluate(name, UNDAMPED, [50.0, BLOCKED], wheel=rv.PAPER_WHEEL)
    except ValueError as err:
        assert "not finite" in str(err) and "resonance" in str(err)
    else:
        assert np.all(np.isfinite(value))


def _refuse_files(*_args, **_kwargs):
    raise PermissionError(13, "Permission denied")


@pytest.mark.parametrize("module", ["export", "figures", "student"])
def test_a_folder_that_refuses_files_is_one_line_and_status_2(module, tmp_path, monkeypatch, capsys):
    """issue 24, item 6: an existing folder that cannot be written gave a PermissionError
    traceback and status 1 (export, figures). The probe file is refused here as the OS would."""
    import importlib
    import tempfile

    main = importlib.import_module(f"railvib_lib.{module}").main
    monkeypatch.setattr(tempfile, "mkstemp", _refuse_files)
    with pytest.raises(SystemExit) as exit_:
        main(["--out", str(tmp_path / "out")])
    assert exit_.value.code == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert "cannot write into this folder (Permission denied)" in err[-1]
    assert not any("Traceback" in line for line in err)


def test_a_file_that_cannot_be_written_midway_is_one_line_and_status_2(tmp_path, monkeypatch, capsys):
    from railvib_lib import figures

    monkeypatch.setattr(figures, "make_all", lambda out: _refuse_files())
    with pytest.raises(SystemExit) as exit_:
        figures.main(["--out", str(tmp_path)])
    assert exit_.value.code == 2
    assert "cannot write the figures there (Permission denied" in capsys.readouterr().err


# issue 24, item 3: memory
def _peak_mb(code: str) -> float:
    """Peak resident memory of a fresh Python running ``code`` (MB)."""
    import subprocess
    import sys

    run = subprocess.run([sys.executable, "-c", "import resource\n" + code + "\nprint(resource.getrusage("
                          "resource.RUSAGE_SELF).ru_maxrss / 1024)"], capture_output=True, text=True, check=True)
    return float(run.stdout.split()[-1])


def test_the_decay_rate_and_the_noise_change_work_in_blocks():
    """10^6 frequencies took 2.6 GB (decay rate) and 3 GB (rail sound power change); now about 100 MB.
    Each result against the same computed in pieces of 1,000 (independent of the block size)."""
    setup = ("import numpy as np, railvib_lib as rv, dataclasses\n"
             "tr = dataclasses.replace(rv.paper_track(), rail=dataclasses.replace(rv.CHN60, loss_factor=0.02))\n"
             "soft = rv.paper_track('booted_sleeper', 'super_elastic')\n"
             "f = np.linspace(1.0, 5000.0, 400_000)\n")
    base = _peak_mb(setup)
    assert _peak_mb(setup + "rv.track_decay_rate(tr, f)") - base < 250
    assert _peak_mb(setup + "rv.rail_sound_power_change(tr, soft, rv.PAPER_WHEEL, f)") - base < 250
    import dataclasses

    tr = dataclasses.replace(rv.paper_track(), rail=dataclasses.replace(rv.CHN60, loss_factor=0.02))
    soft = rv.paper_track("booted_sleeper", "super_elastic")
    f = np.linspace(1.0, 5000.0, 40_000)
    pieces = np.concatenate([rv.track_decay_rate(tr, f[i:i + 1000]) for i in range(0, f.size, 1000)])
    np.testing.assert_allclose(rv.track_decay_rate(tr, f), pieces, rtol=1e-12)
    change = np.concatenate([rv.rail_sound_power_change(tr, soft, rv.PAPER_WHEEL, f[i:i + 1000])
                             for i in range(0, f.size, 1000)])
    np.testing.assert_allclose(rv.rail_sound_power_change(tr, soft, rv.PAPER_WHEEL, f), change, rtol=1e-12)


def test_a_discrete_track_too_long_for_memory_is_refused_by_name():
    """10,001 sleepers needed about 5.6 GB a frequency (180 GB at the default chunk): a raw
    MemoryError. Now a ValueError naming n_sleepers, before any large array is made."""
    long = rv.DiscreteTrack(rv.CHN60, rv.Layer(1e8 * 0.6, 0.25), 180.0, rv.Layer(2.5e7 * 0.6, 0.25), 0.6,
                            n_sleepers=10_001)
    for fn in (rv.discrete_rail_receptance, rv.discrete_transmitted_force):
        with pytest.raises(ValueError, match="n_sleepers = 10001 is too many"):
            fn(long, [100.0, 200.0])


def test_the_chunk_shrinks_to_fit_and_gives_the_same_answer():
    from railvib_lib import discrete

    assert discrete._fit_chunk(32, 241) == 32
    assert discrete._fit_chunk(32, 3001) < 32
    track = rv.DiscreteTrack(rv.CHN60, rv.Layer(6e7, 0.25), 180.0, rv.Layer(1.5e7, 0.25), 0.6, n_sleepers=61)
    f = np.linspace(50.0, 500.0, 9)
    np.testing.assert_allclose(rv.discrete_rail_receptance(track, f, chunk=1),
                               rv.discrete_rail_receptance(track, f, chunk=32), rtol=1e-12)


def test_the_public_functions_give_the_same_answers_from_8_threads_as_from_one():
    """Thread safety and purity: each call below runs alone first, then 8 of them at once (every
    function in every thread, in a different order per thread); the answers are identical. The
    checker's verdicts and messages too (04.3's mistakes are evaluated once, into a cache the
    threads share)."""
    import concurrent.futures

    from railvib_lib import exercises, impact, modes, moving
    from railvib_lib.exercises import answer_key

    f = np.linspace(0.0, 800.0, 161)
    slab = rv.paper_track("floating_slab", "super_elastic")
    calls = {
        "force_transmissibility": lambda: rv.force_transmissibility(slab, f),
        "rail_receptance": lambda: rv.rail_receptance(TRACK, f, [0.0, 0.6]),
        "interaction_force": lambda: rv.interaction_force(TRACK, rv.PAPER_WHEEL, f),
        "track_decay_rate": lambda: rv.track_decay_rate(TRACK, f[1:]),
        "band_force_levels": lambda: rv.band_force_levels(TRACK, rv.PAPER_WHEEL,
                                                          rv.third_octave_bands(50, 1000), 20.0),
        "modes.curves": lambda: modes.curves(slab)["pad"],
        "modes.rail_noise_level": lambda: modes.rail_noise_level(TRACK),
        "moving.dynamic_amplification": lambda: moving.dynamic_amplification(TRACK, [10.0, 50.0]),
        "impact.rail_impulse_response": lambda: impact.rail_impulse_response(TRACK, 1e-4, 0.05),
        # the verdicts and their messages (judge returns what check prints)
        "check 04.3": lambda: [exercises.EXERCISES["04.3"].judge(w) for w in answer_key.wrong("04.3")],
    }

    alone = {name: call() for name, call in calls.items()}
    orders = [list(calls)[k:] + list(calls)[:k] for k in range(8)]
    with concurrent.futures.ThreadPoolExecutor(8) as pool:
        together = list(pool.map(lambda order: {n: calls[n]() for n in order}, orders))
    for results in together:
        for name, value in results.items():
            expected = alone[name]
            if isinstance(expected, dict):
                assert expected.keys() == value.keys(), name
                for key in expected:
                    np.testing.assert_array_equal(np.asarray(value[key]), np.asarray(expected[key]))
            else:
                np.testing.assert_array_equal(np.asarray(value, dtype=object),
                                              np.asarray(expected, dtype=object), err_msg=name)
