"""Lecture 09 (the moving wheel and the wheel flat): its helpers and figures.

Everything is computed from the library's public functions (:mod:`railvib_lib.moving`,
:mod:`railvib_lib.impact`). Nothing here holds an exercise's answer.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

import railvib_lib as rv

__all__ = ["P0", "FLAT", "SHORT", "STYLE", "paper_tracks", "impact_sweep", "peaks_of", "fig_phase_speed",
           "fig_moving_load", "fig_band_differences", "fig_history", "fig_peaks",
           "fig_bearing_bands", "fig_reason"]

#: The static wheel load, N (assumed: the paper gives none).
P0 = 70e3
#: The wheel flat: depth and length, m.
FLAT = (1e-3, 0.05)
#: Short names of the paper's four tracks, keyed by (support, fastener).
SHORT = {("booted_sleeper", "rail_pad"): "BS + pad", ("booted_sleeper", "super_elastic"): "BS + SE",
         ("floating_slab", "rail_pad"): "FST + pad", ("floating_slab", "super_elastic"): "FST + SE"}
#: Line style per track: colour by support, dashes by fastener.
STYLE = {(s, f): dict(color=c, ls=ls) for s, c in (("booted_sleeper", "C0"), ("floating_slab", "C3"))
         for f, ls in (("rail_pad", "-"), ("super_elastic", "--"))}


def paper_tracks():
    """The paper's four tracks, keyed by (support, fastener)."""
    return {(s, f): rv.paper_track(s, f) for s in rv.SUPPORTS for f in rv.FASTENERS}


def impact_sweep(tracks, kmh, duration=0.12):
    """Contact-force histories of the 1 mm x 50 mm flat, per speed and track.

    Parameters
    ----------
    tracks : dict
        Tracks keyed as :func:`paper_tracks`.
    kmh : array_like
        Train speeds, km/h.
    duration : float, optional
        Record, s (default 0.12: the slab rings down in it).

    Returns
    -------
    dict
        ``{(km/h, key): ImpactHistory}`` from :func:`railvib_lib.impact_force` (forces in N).
    """
    return {(float(s), key): rv.impact_force(t, rv.PAPER_WHEEL, s / 3.6, *FLAT, duration)
            for s in np.asarray(kmh, dtype=float) for key, t in tracks.items()}


def peaks_of(hists, key, what="peak_force"):
    """One track's ``what`` (an ImpactHistory attribute, N) against speed, from
    :func:`impact_sweep`: (km/h, values) as arrays sorted by speed."""
    kmh = np.array(sorted(s for s, k in hists if k == key))
    return kmh, np.array([getattr(hists[s, key], what) for s in kmh])


def fig_phase_speed(tracks, f):
    """Phase speed of the undamped track's bending wave against frequency (m/s against Hz), with
    the upper band's minimum marked and three train speeds."""
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for key, t in tracks.items():
        ax.loglog(f, rv.phase_speed(t, f), label=SHORT[key], **STYLE[key])
        low = rv.minimum_phase_speed(t, band="upper")
        ax.plot(low.frequency, low.speed, "o", color=STYLE[key]["color"])
    for kmh in (80, 160, 300):
        ax.axhline(kmh / 3.6, color="0.5", lw=0.8, ls=":")
        ax.text(f[-1] / 1.05, kmh / 3.6 * 1.1, f"{kmh} km/h", color="0.3", ha="right")
    ax.set(xlabel="frequency (Hz)", ylabel="phase speed (m/s)", ylim=(1, 5e3),
           title="Undamped bending waves: o = the upper band's minimum")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(loc="lower center")
    return fig


def fig_moving_load(track, kmh_bowl, tracks, speeds):
    """Left: the rail's bowl under 1 N moving at a few speeds (mm/MN against m). Right: the dynamic
    amplification against speed (m/s) for the four tracks."""
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4.2))
    xi = np.linspace(-6.0, 6.0, 241)
    for kmh in kmh_bowl:
        a1.plot(xi, 1e9 * rv.moving_load_deflection(track, kmh / 3.6, xi), label=f"{kmh} km/h")
    a1.invert_yaxis()
    a1.set(xlabel="ξ = z − vt (m), ahead of the load > 0", ylabel="deflection (mm/MN)",
           title=f"{track.name}")
    a1.legend()
    for key, t in tracks.items():
        a2.plot(speeds, rv.dynamic_amplification(t, speeds), label=SHORT[key], **STYLE[key])
        a2.axvline(rv.minimum_phase_speed(t, band="upper").speed, lw=0.8, **STYLE[key])
    a2.set(xlabel="speed (m/s)", ylabel="x(0; v) / x(0; 0)",
           title="dynamic amplification (| = upper-band minimum)")
    a2.legend()
    for a in (a1, a2):
        a.grid(True, alpha=0.3)
    fig.tight_layout()
    return fig


def fig_band_differences(diffs):
    """Moving minus standing wheel, interaction force per 1/3-octave band (dB), at each speed.

    ``diffs``: per track key, the dict of :func:`railvib_lib.moving_band_differences`."""
    any_d = next(iter(diffs.values()))
    fig, axes = plt.subplots(1, len(any_d["speeds"]), figsize=(11, 4), sharey=True)
    for j, ax in enumerate(np.atleast_1d(axes)):
        for key, d in diffs.items():
            ax.semilogx(d["centres"], d["interaction"][j], marker="o", label=SHORT[key], **STYLE[key])
        ax.axhline(0.0, color="k", lw=0.8)
        ax.set(xlabel="1/3-octave band (Hz)", title=f"{3.6 * any_d['speeds'][j]:.0f} km/h")
        ax.set_xticks([20, 31.5, 50, 80, 125, 200], ["20", "31.5", "50", "80", "125", "200"])
        ax.minorticks_off()
        ax.grid(True, which="both", alpha=0.3)
    axes[0].set_ylabel("moving − standing wheel (dB)")
    axes[0].legend()
    fig.tight_layout()
    return fig


def fig_history(hist, title, zoom=8.0):
    """Contact force (zoomed to the first ``zoom`` ms, the impact) and force into the structure
    (0-60 ms) of one impact against time (kN against ms)."""
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(9, 6))
    t = 1e3 * hist.t
    a1.plot(t, hist.contact_force / 1e3, label="contact force F")
    a1.fill_between(t, 0, hist.contact_force.max() / 1e3, where=hist.contact_force == 0,
                    color="C3", alpha=0.25, label="no contact")
    a1.axhline(hist.static_load / 1e3, color="0.5", ls=":", label="P0")
    a1.set(xlabel="time (ms)", ylabel="F (kN)", title=f"{title}: the impact, 0-{zoom:g} ms",
           xlim=(0, zoom))
    a1.legend(loc="upper right")
    a2.plot(t, hist.bearing_force / 1e3, color="C2", label="force into the structure F_b")
    a2.axhline(hist.static_load / 1e3, color="0.5", ls=":")
    a2.axvspan(0, zoom, color="0.5", alpha=0.12, label=f"0-{zoom:g} ms (above)")
    a2.set(xlabel="time (ms)", ylabel="F_b (kN)", xlim=(0, 60))
    a2.legend(loc="upper right")
    for a in (a1, a2):
        a.grid(True, alpha=0.3)
    fig.tight_layout()
    return fig


def contact_gaps(hist):
    """The intervals without contact of an :class:`~railvib_lib.impact.ImpactHistory`.

    Returns
    -------
    list of (float, float)
        Start and end, s, of each contiguous run of samples with zero contact force.
    """
    off = np.r_[0, (hist.contact_force == 0).astype(int), 0]
    starts, ends = np.flatnonzero(np.diff(off) == 1), np.flatnonzero(np.diff(off) == -1) - 1
    return [(float(hist.t[a]), float(hist.t[b])) for a, b in zip(starts, ends)]


def first_landing(hist):
    """The rail and the wheel when the wheel first lands again after losing contact.

    Returns
    -------
    dict
        ``rise``: how far the rail rises (m) from the first loss of contact to the landing;
        ``rail_up``: the rail's upward speed at the landing (m/s), from its displacement
        differentiated in time; ``wheel_down``: the wheel's downward speed there (m/s).
    """
    off = hist.contact_force == 0
    i0 = int(np.flatnonzero(off)[0])
    i1 = i0 + int(np.flatnonzero(~off[i0:])[0])
    rail_speed = np.gradient(hist.rail_displacement, hist.t)     # downward positive
    return dict(rise=float(hist.rail_displacement[i0] - hist.rail_displacement[i1]),
                rail_up=float(-rail_speed[i1]), wheel_down=float(hist.wheel_velocity[i1]))


def fig_peaks(hists, tracks):
    """Peak contact force and peak force into the structure over P0 against speed (km/h), from
    :func:`impact_sweep`."""
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4.2))
    for key in tracks:
        for ax, what in ((a1, "peak_force"), (a2, "peak_bearing_force")):
            kmh, peak = peaks_of(hists, key, what)
            slab = key[0] == "floating_slab"      # the slab's open squares show over the sleeper's
            ax.plot(kmh, peak / P0, marker="s" if slab else "o", ms=9 if slab else 5,
                    mfc="none" if slab else None, label=SHORT[key], **STYLE[key])
    a1.set(xlabel="speed (km/h)", ylabel="peak contact force / P0",
           title="1 mm × 50 mm flat: contact force")
    a2.set(xlabel="speed (km/h)", ylabel="peak force into the structure / P0",
           title="force into the structure")
    for a in (a1, a2):
        a.grid(True, alpha=0.3)
        a.legend()
    fig.tight_layout()
    return fig


def fig_bearing_bands(levels, centres):
    """Band levels of F_b − P0 (dB re 1 N² s) against the 1/3-octave band (Hz), per track."""
    fig, ax = plt.subplots(figsize=(8, 4.2))
    for key, lv in levels.items():
        ax.semilogx(centres, lv, marker="o", label=SHORT[key], **STYLE[key])
    ax.set_xticks([20, 31.5, 50, 80, 125, 200, 315, 500],
                  ["20", "31.5", "50", "80", "125", "200", "315", "500"])
    ax.minorticks_off()
    ax.set(xlabel="1/3-octave band (Hz)", ylabel="F_b − P0 (dB re 1 N² s)",
           title="Force into the structure, 1 mm flat at 80 km/h")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    return fig


def fig_reason(hists, speeds, keys):
    """Contact force while the flat passes and just after (kN against ms), at ``speeds``
    (km/h) for the tracks ``keys``, from :func:`impact_sweep`."""
    fig, axes = plt.subplots(1, len(speeds), figsize=(11, 4), sharey=True)
    for ax, kmh in zip(axes, speeds):
        for key in keys:
            h = hists[kmh, key]
            ax.plot(1e3 * h.t, h.contact_force / 1e3, label=SHORT[key], **STYLE[key])
        passage = 1e3 * FLAT[1] / (kmh / 3.6)
        ax.axvspan(0, passage, color="C1", alpha=0.15, label="flat under the wheel")
        ax.set(xlabel="time (ms)", title=f"{kmh:g} km/h", xlim=(0, max(5.0, 1.35 * passage)))
        ax.grid(True, alpha=0.3)
    axes[0].set_ylabel("contact force (kN)")
    axes[0].legend()
    fig.tight_layout()
    return fig
