"""Issue 24 (hardening, round 2): regression tests for the findings fixed here. Each failed on
the code before: an OverflowError, a RecursionError, a refusal of a Fraction, or a preset that
setflags(write=True) unlocked."""

from fractions import Fraction

import numpy as np
import pytest

import railvib_lib as rv
from railvib_lib import plotting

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
    with pytest.raises(ValueError, match="frequency"):
        fn(TRACK, f)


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
                                    plotting.PAPER_FREQUENCIES, *rv.ISO3095_ROUGHNESS_LIMIT],
                         ids=["EN15461_POSITIONS", "centres", "PAPER_FREQUENCIES", "ISO3095 lambda",
                              "ISO3095 level"])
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
