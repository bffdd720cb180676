"""railvib_lib: the track and wheel/rail model of the railvib teaching notebooks.

The paper taught here models a rail on a rail pad (or a soft "super-elastic"
fastener), a sleeper or slab mass and an elastic bearing, in the frequency
domain. Units are SI; frequencies are in Hz at the API; the time dependence is
e^{i omega t}, downward is positive, and the model is per rail (half track).

The rail's Young's modulus (2.1e11 Pa) and density (7850 kg/m^3) are not in the
paper; they are assumed here (see :mod:`railvib_lib.parameters`).
"""

from .parameters import (
    CHN60,
    FASTENERS,
    STEEL_DENSITY,
    STEEL_YOUNGS_MODULUS,
    SUPPORTS,
    UIC60,
    Layer,
    Rail,
    Track,
    paper_track,
)
from .track import (
    foundation_stiffness,
    force_ratios,
    force_transmissibility,
    force_transmissibility_density,
    mass_receptance,
    natural_frequency,
    pad_force_transmissibility,
    rail_receptance,
    wavenumbers,
)
from .wheel import (
    PAPER_WHEEL,
    Wheel,
    contact_receptance,
    interaction_force,
    transmitted_force,
    wheel_dynamic_stiffness,
    wheel_receptance,
)
from .discrete import (
    DiscreteTrack,
    discrete_rail_receptance,
    discrete_transmitted_force,
    free_beam_green,
    periodic_transmitted_force,
    pinned_pinned_frequency,
    smeared,
    support_stiffness,
    timoshenko_wavenumbers,
)
from .bands import (
    ISO3095_ROUGHNESS_LIMIT,
    NOMINAL_THIRD_OCTAVE_CENTRES,
    band_force_levels,
    insertion_loss,
    roughness_band_levels,
    third_octave_bands,
    transfer_function,
)
from .decay import (
    EN15461_POSITIONS,
    band_decay_rate,
    rail_sound_power_change,
    track_decay_rate,
)

__version__ = "0.1.0"

#: Names of the moving-wheel and wheel-flat modules (beyond the paper). They need scipy, which
#: the rest of the package does not import, so they load on first use: ``rv.impact_force``
#: imports :mod:`railvib_lib.impact` then (a lecture page that never uses them starts faster).
_LAZY = {
    **dict.fromkeys(("PhaseSpeedMinimum", "phase_speed", "minimum_phase_speed",
                     "moving_load_deflection", "dynamic_amplification",
                     "moving_contact_receptance", "moving_interaction_force",
                     "moving_transmitted_force", "moving_band_differences"), "moving"),
    **dict.fromkeys(("DEFAULT_STATIC_LOAD", "hertz_constant", "causal_track", "impulse_response",
                     "rail_impulse_response", "bearing_impulse_response", "contact_resonance",
                     "flat_profile", "ImpactHistory", "contact_history", "impact_force",
                     "peak_impact_force"), "impact"),
}


def __getattr__(name):
    if name in _LAZY:
        import importlib

        return getattr(importlib.import_module(f".{_LAZY[name]}", __name__), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(_LAZY))

__all__ = [
    "CHN60",
    "UIC60",
    "STEEL_YOUNGS_MODULUS",
    "STEEL_DENSITY",
    "SUPPORTS",
    "FASTENERS",
    "Rail",
    "Layer",
    "Track",
    "paper_track",
    "foundation_stiffness",
    "wavenumbers",
    "rail_receptance",
    "mass_receptance",
    "force_ratios",
    "force_transmissibility",
    "pad_force_transmissibility",
    "force_transmissibility_density",
    "natural_frequency",
    "Wheel",
    "PAPER_WHEEL",
    "wheel_dynamic_stiffness",
    "wheel_receptance",
    "contact_receptance",
    "interaction_force",
    "transmitted_force",
    "DiscreteTrack",
    "discrete_rail_receptance",
    "discrete_transmitted_force",
    "periodic_transmitted_force",
    "free_beam_green",
    "pinned_pinned_frequency",
    "smeared",
    "support_stiffness",
    "timoshenko_wavenumbers",
    "third_octave_bands",
    "NOMINAL_THIRD_OCTAVE_CENTRES",
    "ISO3095_ROUGHNESS_LIMIT",
    "roughness_band_levels",
    "band_force_levels",
    "insertion_loss",
    "transfer_function",
    "EN15461_POSITIONS",
    "track_decay_rate",
    "band_decay_rate",
    "rail_sound_power_change",
    *_LAZY,
]
