"""Beyond the paper (4b): the wheel flat in the time domain (issue 23, items 3-4).

The paper's wheel/rail model (Eqs. 14-17) is linear and in the frequency domain. A wheel
flat makes the wheel drop into a dip of a millimetre or so in a few milliseconds: the force
is an impact, the Hertzian contact is far from linear and the wheel may leave the rail. This
module integrates the same model in time:

* the rail at the contact point is its impulse response, the inverse FFT of the receptance
  ``rail_receptance(track, f)`` (Eqs. 9-10), convolved with the contact force;
* the wheel and its bogie on the primary suspension (the model behind Eq. 16,
  ``wheel_receptance``) are integrated as their 2-DOF ordinary differential equation, exactly
  (a matrix exponential per step, the force linear within a step). An impulse response of the
  wheel would not do: a free wheel has no static receptance (alpha^w -> infinity as f -> 0,
  a rigid-body mode), so its impulse response never decays and an FFT would wrap it round;
* the contact is Hertzian, F = C_H delta^(3/2) for a compression delta > 0 and 0 otherwise
  (the wheel may lose contact), with C_H from the paper's linearised k_H = 1140 MN/m at an
  assumed static wheel load P0 (``static_load``, default 70 kN: the paper gives none);
* the wheel flat is the rounded (haversine) dip r(x) = -(d/2)(1 - cos(2 pi x / l)),
  0 <= x <= l, in the paper's sign convention for r (Eq. 14: negative for a dip), moving
  under the standing wheel at the train speed, x = v t (the paper's Fig. 4);
* the force into the structure is the bearing force of the whole track, the transfer
  F_b/F of Eq. (12) (``force_ratios``) as an impulse response.

Causality. The paper's layers are hysteretic, k (1 + i eta) at every frequency. Such a
layer is not causal: its impulse response starts before the load (for the paper's tracks the
part at t < 0 reaches 7-8 % of the peak, and dropping it changes the contact force of Eq. 17
by 5-20 % between 20 Hz and 1 kHz). By default (``damping="viscous"``) each layer is replaced
by a causal one, :func:`causal_track`: the same stiffness k and a viscous damper c with the
same loss at the layer's resonance, eta k = c omega_0 (the pad at the upper two-mass
frequency, the bearing at the lower). Its contact force (Eq. 17) is within 0.5 dB of the
paper's in most one-third-octave bands from 10 Hz to 2 kHz (3.4 dB at most, at the 20 Hz
band on the booted sleeper); its force into the structure agrees to about 2 dB up to 100 Hz
but is too high above, by 10 dB at about 400 Hz and more above (a dashpot passes high
frequencies). ``damping="hysteretic"`` keeps the paper's layers and drops the response
before t = 0, a second, different approximation to compare with.

Units are SI, downward is positive, the model is per rail (one wheel on one rail). The
rail's E = 2.1e11 Pa and rho = 7850 kg/m^3 are assumed (:data:`railvib_lib.CHN60`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.linalg
import scipy.signal

from ._validation import check_positive, real_array, show
from .modes import two_mass_modes
from .parameters import Layer, Track
from .track import _check_track, force_ratios, rail_receptance
from .wheel import Wheel, _check_wheel, interaction_force

__all__ = [
    "DEFAULT_STATIC_LOAD",
    "hertz_constant",
    "causal_track",
    "impulse_response",
    "rail_impulse_response",
    "bearing_impulse_response",
    "contact_resonance",
    "flat_profile",
    "ImpactHistory",
    "contact_history",
    "impact_force",
    "peak_impact_force",
    "band_levels",
]

#: The assumed static wheel load P0, N (the paper gives none): 70 kN, a 14 t axle.
DEFAULT_STATIC_LOAD = 70e3
#: The shortest impulse-response window, s: long enough for the slab's 19 Hz mode to decay.
MIN_WINDOW = 1.0
#: Fewest time steps per period of the contact resonance, and over the flat.
MIN_STEPS_PER_PERIOD = 10
#: Default time steps per period of the contact resonance (and at least this many over the flat).
DEFAULT_STEPS_PER_PERIOD = 40
#: The most time steps of one history (memory and time).
MAX_STEPS = 2_000_000
#: The most samples of an impulse-response window (2^22: about 0.7 GB at the peak, 4 s, for the
#: rail's and the bearing's response; the window of dt = 0.24 us over the 1 s minimum).
MAX_WINDOW = 2**22
#: Periods of the track's lower two-mass mode the record must run on after the flat has passed.
DECAY_PERIODS = 2.0
_DAMPING = ("viscous", "hysteretic")
_CONTACT = ("hertz", "linear")


# --------------------------------------------------------------------------- the contact
def hertz_constant(contact_stiffness: float = 1.14e9,
                   static_load: float = DEFAULT_STATIC_LOAD) -> float:
    """The Hertz constant C_H of F = C_H delta^(3/2), from the linearised stiffness k_H.

    Linearising F = C_H delta^(3/2) about the static load P0 gives
    k_H = dF/d delta = (3/2) C_H^(2/3) P0^(1/3), so C_H = (2 k_H / 3)^(3/2) / sqrt(P0).

    Parameters
    ----------
    contact_stiffness : float, optional
        Linearised contact stiffness k_H, N/m (the paper, Sect. 4: 1140 MN/m).
    static_load : float, optional
        Static wheel load P0, N, at which k_H holds. The paper gives none; 70 kN (a 14 t
        axle) is assumed by default.

    Returns
    -------
    float
        C_H, N/m^(3/2) (about 7.9e10 for the defaults; the static compression is
        delta_0 = (P0 / C_H)^(2/3) = 3 P0 / (2 k_H), 92 um).
    """
    k_h = check_positive("contact_stiffness", contact_stiffness, "N/m")
    p0 = check_positive("static_load", static_load, "N")
    return (2.0 * k_h / 3.0) ** 1.5 / math.sqrt(p0)


# --------------------------------------------------------------------------- causal layers
def _viscous(layer: Layer, f0: float, role: str) -> Layer:
    if layer.stiffness_function is not None:
        raise ValueError(
            f"the {role} is given by a stiffness function of frequency; causal_track can only "
            f"convert a layer "
            "k (1 + i eta) + i omega c. Build the track with Layer(stiffness, loss_factor, "
            "viscous_damping)."
        )
    c = layer.viscous_damping + layer.loss_factor * layer.stiffness / (2.0 * math.pi * f0)
    return Layer(layer.stiffness, 0.0, c, label=layer.label)


def causal_track(track: Track, pad_frequency: float | None = None,
                 bearing_frequency: float | None = None) -> Track:
    """The track with each hysteretic layer replaced by its equivalent viscous layer.

    A layer k (1 + i eta) becomes k + i omega c with c = eta k / omega_0, the same loss at
    omega_0 = 2 pi f_0: the pad at its resonance (the upper two-mass frequency, the rail
    bouncing on the pad against the sleeper), the bearing at the sleeper/slab resonance
    (the lower two-mass frequency). A viscous layer is causal, so its impulse response
    vanishes before the load; the hysteretic one is not (see the module's notes). A
    viscous damping already in the layer is kept.

    Parameters
    ----------
    track : Track
        A track with plain layers (``Layer(stiffness, loss_factor, viscous_damping)``).
    pad_frequency, bearing_frequency : float, optional
        f_0 of the pad and of the bearing, Hz; default the upper and the lower two-mass
        frequency (``modes.two_mass_modes``): 225 Hz and 42 Hz for the paper's booted
        sleeper with the rail pad.

    Returns
    -------
    Track
        The same rail, mass and stiffnesses; loss factors 0, viscous dampings added.

    Raises
    ------
    ValueError
        For a track that is not a Track, a layer given by a stiffness function, a track
        without a mass layer or pad (no two-mass frequencies) when the frequencies are not
        given, or a frequency that is not a finite positive number.
    """
    _check_track(track)
    modes = two_mass_modes(track)
    if pad_frequency is None or bearing_frequency is None:
        if not (math.isfinite(modes["lower"]) and math.isfinite(modes["upper"])):
            raise ValueError(
                "causal_track needs the track's two-mass frequencies to place the equivalent "
                "dampers, but this "
                f"track has none (mass = {show(track.mass)} kg/m, pad stiffness = "
                f"{show(track.pad.stiffness)} "
                "N/m^2); give pad_frequency and bearing_frequency in Hz."
            )
    fp = modes["upper"] if pad_frequency is None else check_positive("pad_frequency",
                                                                      pad_frequency, "Hz")
    fb = modes["lower"] if bearing_frequency is None else check_positive("bearing_frequency",
                                                                          bearing_frequency, "Hz")
    name = (track.name + " " if track.name else "") + "(viscous equivalent)"
    return Track(track.rail, _viscous(track.pad, fp, "pad"), track.mass,
                 _viscous(track.bearing, fb, "bearing"), name)


# --------------------------------------------------------------------------- impulse responses
def impulse_response(receptance_fn, dt: float, n: int):
    """The impulse response of a receptance, by an inverse FFT.

    h(t) = integral alpha(f) e^(i 2 pi f t) df over all f (e^(i omega t), as in the paper),
    with alpha(-f) = conj(alpha(f)) for a real system, sampled at t = j dt on a periodic
    window of n dt: h_j = irfft(alpha(f_k)) / dt with f_k = k / (n dt), 0 <= k <= n/2. The
    imaginary part of alpha at 0 Hz (a hysteretic layer has one) is dropped: a real response
    has a real static value. The window must be long enough for h to decay, or the tail
    wraps round onto t < 0.

    Parameters
    ----------
    receptance_fn : callable
        ``alpha(f)``: f a 1-D array of frequencies, Hz, from 0 to 1 / (2 dt); returns the
        complex receptance (m/N, or any transfer function) of the same shape.
    dt : float
        Time step, s.
    n : int
        Number of samples of the window, even, from 4 to :data:`MAX_WINDOW` (2^22).

    Returns
    -------
    t : numpy.ndarray
        Times, s, from -n dt / 2 to (n/2 - 1) dt: the second half of the window is t >= 0,
        the first half is the response *before* the impulse, which a causal system has not.
    h : numpy.ndarray
        The impulse response, m/(N s) for a receptance: x(t) = integral h(tau) F(t - tau) d tau.

    Raises
    ------
    ValueError
        If dt is not a positive number, n not an even whole number from 4 to 2^22, or the
        function returns values of the wrong shape or not finite.
    """
    dt = check_positive("dt", dt, "s")
    if (isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 4 or n % 2
            or n > MAX_WINDOW):
        raise ValueError(f"n must be an even whole number of samples, at least 4 and at most "
                         f"{MAX_WINDOW} (memory); got n = {show(n)}.")
    n = int(n)
    f = np.fft.rfftfreq(n, dt)
    alpha = np.asarray(receptance_fn(f), dtype=complex)
    if alpha.shape != f.shape or not np.all(np.isfinite(alpha)):
        raise ValueError(
            f"receptance_fn must return one finite complex value per frequency (shape {f.shape}); "
            f"got an array of shape {alpha.shape}"
            + ("" if alpha.shape != f.shape else " with inf or NaN") + "."
        )
    alpha = alpha.copy()
    alpha[0] = alpha[0].real
    h = np.fft.irfft(alpha, n) / dt
    t = (np.arange(n) - n // 2) * dt
    return t, np.fft.fftshift(h)


def _window(dt: float, duration: float) -> int:
    """Samples of the impulse-response window: a power of 2, >= 2 records and >= MIN_WINDOW;
    a ValueError naming dt and duration if that is more than MAX_WINDOW."""
    window = max(2.0 * duration, MIN_WINDOW)
    need = window / dt
    if not need <= MAX_WINDOW:
        raise ValueError(
            f"dt = {show(dt)} s is too small for this record: the impulse response's window "
            f"({window:.4g} s: two records of duration = {show(duration)} s, and at least "
            f"{MIN_WINDOW:g} s) would take {need:.3g} samples, more than {MAX_WINDOW} (memory); "
            f"give dt >= {window / MAX_WINDOW:.3g} s.")
    return 1 << max(2, math.ceil(math.log2(need)))


def rail_impulse_response(track: Track, dt: float, duration: float):
    """The rail's impulse response at the contact point, from ``rail_receptance(track, f)``.

    Parameters
    ----------
    track : Track
        The track (use :func:`causal_track` for a causal response).
    dt : float
        Time step, s.
    duration : float
        The record the response is for, s; the window is at least 2 records and 1 s, and
        at most :data:`MAX_WINDOW` (2^22) steps dt: a ValueError names dt otherwise.

    Returns
    -------
    t, h : numpy.ndarray
        As :func:`impulse_response`: h in m/(N s), t from -window/2 to +window/2.
    """
    _check_track(track)
    duration = check_positive("duration", duration, "s")
    n = _window(check_positive("dt", dt, "s"), duration)
    return impulse_response(lambda f: rail_receptance(track, f), dt, n)


def bearing_impulse_response(track: Track, dt: float, duration: float):
    """The impulse response of the force into the structure, F_b/F of Eq. (12).

    Parameters
    ----------
    track, dt, duration
        As :func:`rail_impulse_response`.

    Returns
    -------
    t, h : numpy.ndarray
        h in 1/s: F_b(t) = integral h(tau) F(t - tau) d tau; its integral is 1 (statically
        the bearing carries the whole load).
    """
    _check_track(track)
    duration = check_positive("duration", duration, "s")
    return impulse_response(lambda f: force_ratios(track, f)[1], dt,
                            _window(check_positive("dt", dt, "s"), duration))


def _acausal(h_shifted: np.ndarray) -> float:
    """max |h(t < 0)| / max |h| of a response from :func:`impulse_response`."""
    n2 = len(h_shifted) // 2
    top = float(np.abs(h_shifted).max())
    return float(np.abs(h_shifted[:n2]).max()) / top if top > 0 else 0.0


def contact_resonance(track: Track, wheel: Wheel) -> float:
    """The contact resonance ("P1"), Hz: where |F/R| of Eq. (17) peaks above 300 Hz.

    The wheel and the rail bounce against each other on the contact spring k_H; about
    1,050 Hz for the paper's tracks. The time step must resolve it.
    """
    f = np.geomspace(300.0, 20000.0, 1200)
    return float(f[np.argmax(np.abs(interaction_force(track, wheel, f)))])


# --------------------------------------------------------------------------- the flat
def flat_profile(x, flat_depth: float, flat_length: float) -> np.ndarray:
    """The rounded (haversine) wheel flat, r(x) = -(d/2)(1 - cos(2 pi x / l)) for 0 <= x <= l.

    Negative: a dip, in the paper's sign convention for the roughness r (Eq. 14). Zero
    outside the flat.

    Parameters
    ----------
    x : float or array_like
        Distance rolled since the flat's leading edge reached the contact, m.
    flat_depth : float
        Depth d, m (e.g. 1e-3).
    flat_length : float
        Length l, m (e.g. 0.05).

    Returns
    -------
    numpy.ndarray
        r, m, the shape of x.
    """
    d = check_positive("flat_depth", flat_depth, "m")
    length = check_positive("flat_length", flat_length, "m")
    x = real_array("x", x, "m")
    on = (x >= 0) & (x <= length)
    return np.where(on, -0.5 * d * (1.0 - np.cos(2.0 * np.pi * x / length)), 0.0)


# --------------------------------------------------------------------------- the integration
@dataclass(frozen=True)
class ImpactHistory:
    """A contact-force history and the track's and wheel's response (per rail; downward positive).

    Attributes
    ----------
    t : numpy.ndarray
        Time, s (t = 0: the start; for :func:`impact_force`, the flat's leading edge).
    contact_force : numpy.ndarray
        Wheel/rail force F, N (P0 statically; 0 where the wheel has left the rail).
    bearing_force : numpy.ndarray
        Force into the structure F_b, N, the whole track's bearing force (Eq. 12); P0 statically.
    rail_displacement, wheel_displacement : numpy.ndarray
        x_r at the contact and x_w, m, from the unloaded position (the static part included).
    wheel_velocity, bogie_velocity : numpy.ndarray
        dx_w/dt and the bogie's velocity, m/s.
    roughness : numpy.ndarray
        r at each step, m.
    static_load : float
        P0, N.
    track : Track
        The track the history was computed on (the causal equivalent for ``damping="viscous"``).
    wheel : Wheel
        The wheel.
    dt : float
        Time step, s.
    acausal : float
        max |h(t<0)| / max |h| of the rail's impulse response before it was dropped (0 for a
        causal track, about 0.08 for the paper's hysteretic layers).
    """

    t: np.ndarray
    contact_force: np.ndarray
    bearing_force: np.ndarray
    rail_displacement: np.ndarray
    wheel_displacement: np.ndarray
    wheel_velocity: np.ndarray
    bogie_velocity: np.ndarray
    roughness: np.ndarray
    static_load: float
    track: Track
    wheel: Wheel
    dt: float
    acausal: float

    @property
    def peak_force(self) -> float:
        """The largest contact force, N."""
        return float(self.contact_force.max())

    @property
    def peak_bearing_force(self) -> float:
        """The largest force into the structure, N."""
        return float(self.bearing_force.max())

    @property
    def contact_lost(self) -> bool:
        """True if the wheel left the rail at some step (F = 0)."""
        return bool(np.any(self.contact_force <= 0.0))


def _wheel_steps(wheel: Wheel, dt: float):
    """Exact discrete wheel/bogie: y_{n+1} = Phi y_n + G0 u_n + G1 u_{n+1}, u the force on the rail.

    State y = (x_w, v_w[, x_B, v_B]) of the dynamic motion about the static state; the contact
    force F pushes the wheel up: M_w a_w = -u + suspension. The force is linear within a step
    (first-order hold); the matrix exponential of the augmented system (Van Loan) is exact.
    """
    mw, mb = wheel.mass, wheel.bogie_mass
    ks, cs = wheel.suspension_stiffness, wheel.suspension_damping
    if mb > 0:
        a = np.array([[0.0, 1.0, 0.0, 0.0],
                      [-ks / mw, -cs / mw, ks / mw, cs / mw],
                      [0.0, 0.0, 0.0, 1.0],
                      [ks / mb, cs / mb, -ks / mb, -cs / mb]])
        b = np.array([0.0, -1.0 / mw, 0.0, 0.0])
    else:  # the suspension has nothing above it (wheel_dynamic_stiffness drops it too)
        a = np.array([[0.0, 1.0], [0.0, 0.0]])
        b = np.array([0.0, -1.0 / mw])
    ns = len(b)
    big = np.zeros((ns + 2, ns + 2))
    big[:ns, :ns] = a * dt
    big[:ns, ns] = b * dt
    big[ns, ns + 1] = 1.0
    e = scipy.linalg.expm(big)
    phi, gam1, gam2 = e[:ns, :ns], e[:ns, ns], e[:ns, ns + 1]
    return phi, gam1 - gam2, gam2


def _solve_hertz(c: float, b: float, c_h: float, guess: float) -> float:
    """The total contact force s >= 0 with s = C_H (c - b s)^(3/2); 0 if c <= 0 (no contact)."""
    if c <= 0.0:
        return 0.0
    s = min(max(guess, 0.0), c_h * c ** 1.5)
    for _ in range(30):
        u = c - b * s
        if u <= 0.0:
            s = 0.5 * c / b
            continue
        root = math.sqrt(u)
        g = s - c_h * u * root
        step = g / (1.0 + 1.5 * b * c_h * root)
        s -= step
        if abs(step) <= 1e-12 * (abs(s) + 1.0):
            break
    return max(s, 0.0)


def contact_history(track: Track, wheel: Wheel, roughness, dt: float, *,
                    static_load: float = DEFAULT_STATIC_LOAD, damping: str = "viscous",
                    contact: str = "hertz") -> ImpactHistory:
    """The contact force under a standing wheel for a roughness moving under it, in time.

    At each step n: the rail at the contact is x_r = P0 alpha^r(0) + sum_j w_j dF_{n-j}, the
    convolution of the dynamic force dF = F - P0 with the rail's sampled impulse response
    (w = h dt from :func:`impulse_response`, the t >= 0 part); the wheel and bogie advance by
    their exact discrete ODE; the compression delta = delta_0 + x_w - x_r + r (Eq. 14's
    x_w - x_r + r, with the static compression delta_0) gives F = C_H delta^(3/2), solved with
    the step's own force (Newton). Both sides of the equation depend on F_n only through the
    instantaneous compliances, so the scheme is implicit in the contact and explicit elsewhere.
    Statically (r = 0) F = P0 for ever. The force into the structure is F_b = P0 + the
    convolution of dF with the impulse response of F_b/F (Eq. 12).

    Parameters
    ----------
    track : Track
        The track. With ``damping="viscous"`` it is replaced by :func:`causal_track` (track).
    wheel : Wheel
        The wheel and bogie (``PAPER_WHEEL``); ``wheel.contact_stiffness`` is k_H at P0.
    roughness : array_like
        r at t_n = n dt, m (Eq. 14: negative for a dip). r[0] should be 0 (the start is static).
    dt : float
        Time step, s; the impulse responses' window (at least 1 s and two records) must fit
        in :data:`MAX_WINDOW` (2^22) steps.
    static_load : float, optional
        P0, N (assumed, default 70 kN).
    damping : {"viscous", "hysteretic"}, optional
        The layers' damping in time (see the module's notes).
    contact : {"hertz", "linear"}, optional
        The non-linear Hertzian contact, or the paper's linearised spring k_H (which also
        pulls: for checks against Eq. 17).

    Returns
    -------
    ImpactHistory
    """
    _check_track(track)
    _check_wheel(wheel)
    dt = check_positive("dt", dt, "s")
    p0 = check_positive("static_load", static_load, "N")
    if damping not in _DAMPING:
        raise ValueError(f"damping must be one of {_DAMPING}; got damping = {show(damping)}.")
    if contact not in _CONTACT:
        raise ValueError(f"contact must be one of {_CONTACT}; got contact = {show(contact)}.")
    r = real_array("roughness", roughness, "m", "a 1-D array of the roughness at each time step")
    if r.ndim != 1 or r.size < 2 or not np.all(np.isfinite(r)):
        raise ValueError("roughness must be a 1-D array of at least 2 finite values (m), one "
                         "per time step; "
                         f"got roughness = {show(roughness)}.")
    n = r.size
    if n > MAX_STEPS:
        raise ValueError(f"the history would have {n} time steps, more than {MAX_STEPS}: use a "
                         f"larger dt or a "
                         "shorter record.")
    if damping == "viscous":
        track = causal_track(track)
    duration = n * dt
    _, h = rail_impulse_response(track, dt, duration)
    _, hb = bearing_impulse_response(track, dt, duration)
    acausal = _acausal(h)
    half = len(h) // 2
    w = h[half:half + n] * dt                # x_r dynamic = sum_j w_j dF_{n-j}, m/N
    wb = hb[half:half + n] * dt              # F_b dynamic = sum_j wb_j dF_{n-j}
    static_rail = p0 * float(np.real(rail_receptance(track, 0.0)))
    k_h = wheel.contact_stiffness
    c_h = hertz_constant(k_h, p0)
    delta0 = (p0 / c_h) ** (2.0 / 3.0)
    phi, g0, g1 = _wheel_steps(wheel, dt)
    ns = len(g0)

    wr = w[::-1].copy()                      # wr[n - 1 - j] = w[j]: the history in one dot
    w0 = float(w[0])
    b = w0 - float(g1[0])                    # d(x_r - x_w)/d dF within the step, m/N
    d_f = np.zeros(n)
    x_r = np.zeros(n)
    states = np.zeros((n, ns))
    y = np.zeros(ns)
    u_prev = 0.0
    total = p0
    hertz = contact == "hertz"
    rl = r.tolist()
    for i in range(n):
        if i:
            y_free = phi @ y + g0 * u_prev
            hist = float(np.dot(wr[n - 1 - i:n - 1], d_f[:i]))
        else:
            y_free = y
            hist = 0.0
        a_i = delta0 + float(y_free[0]) - hist + rl[i]      # compression if dF_n were 0
        if hertz:
            total = _solve_hertz(a_i + b * p0, b, c_h, total)
            u = total - p0
        else:
            u = k_h * (a_i - delta0) / (1.0 + k_h * b)
        d_f[i] = u
        x_r[i] = hist + w0 * u
        y = y_free + g1 * u
        states[i] = y
        u_prev = u
    force = p0 + d_f
    bearing = p0 + scipy.signal.fftconvolve(d_f, wb)[:n]
    return ImpactHistory(
        t=np.arange(n) * dt, contact_force=force, bearing_force=bearing,
        rail_displacement=static_rail + x_r, wheel_displacement=static_rail + delta0 + states[:, 0],
        wheel_velocity=states[:, 1], bogie_velocity=states[:, 3] if ns == 4 else np.zeros(n),
        roughness=r, static_load=p0, track=track, wheel=wheel, dt=dt, acausal=acausal)


# --------------------------------------------------------------------------- the wheel flat
def _decay_time(track: Track) -> float:
    """DECAY_PERIODS periods of the track's lower two-mass mode, s (the slowest part of F_b)."""
    lower = two_mass_modes(track)["lower"]
    return DECAY_PERIODS / lower if math.isfinite(lower) and lower > 0 else 0.01


def _flat_inputs(track, wheel, speed, flat_depth, flat_length, duration, dt):
    """Checked (speed, depth, length, duration, dt), with the default dt where dt is None."""
    _check_track(track)
    _check_wheel(wheel)
    if not (isinstance(speed, (int, float, np.integer, np.floating)) and not isinstance(speed, bool)
            and math.isfinite(float(speed)) and float(speed) > 0):
        raise ValueError(
            "speed must be a finite train speed greater than zero, in m/s (e.g. 80 / 3.6 for 80 "
            "km/h; the flat "
            f"must roll under the wheel); got speed = {show(speed)}.")
    speed = float(speed)
    depth = check_positive("flat_depth", flat_depth, "m")
    length = check_positive("flat_length", flat_length, "m")
    if depth > length:
        raise ValueError(
            f"the flat is deeper than it is long: flat_depth = {show(depth)} m, flat_length = "
            f"{show(length)} m. "
            "A wheel flat is a shallow dip (typically 0.1-2 mm deep and 20-100 mm long); are "
            "the two swapped, "
            "or is one in mm?")
    duration = check_positive("duration", duration, "s")
    passage = length / speed
    need = passage + _decay_time(track)
    if duration < need:
        raise ValueError(
            f"the record is too short: duration = {show(duration)} s, but the flat takes l / v "
            f"= {passage:.4g} s "
            f"to pass and the track needs {need - passage:.3g} s more to ring down "
            f"({DECAY_PERIODS:g} periods of its "
            f"lower natural frequency): give duration >= {need:.3g} s.")
    f_c = contact_resonance(track, wheel)
    limit = min(1.0 / (MIN_STEPS_PER_PERIOD * f_c), passage / MIN_STEPS_PER_PERIOD)
    if dt is None:
        dt = min(1.0 / (DEFAULT_STEPS_PER_PERIOD * f_c), passage / DEFAULT_STEPS_PER_PERIOD)
    else:
        dt = check_positive("dt", dt, "s")
        if dt > limit:
            raise ValueError(
                f"dt = {show(dt)} s is too large: the contact resonance (the wheel bouncing on "
                f"the rail on the "
                f"contact spring) is at {f_c:.0f} Hz and the flat passes in {passage:.3g} s, "
                f"and both need at least "
                f"{MIN_STEPS_PER_PERIOD} steps: give dt <= {limit:.3g} s (or leave dt=None for "
                f"{DEFAULT_STEPS_PER_PERIOD} steps).")
    return speed, depth, length, duration, dt


def impact_force(track: Track, wheel: Wheel, speed: float, flat_depth: float, flat_length: float,
                 duration: float = 0.2, *, static_load: float = DEFAULT_STATIC_LOAD,
                 dt: float | None = None, damping: str = "viscous",
                 contact: str = "hertz") -> ImpactHistory:
    """The contact force of a wheel flat rolling under the standing wheel, in time.

    The flat, :func:`flat_profile` r(x) = -(d/2)(1 - cos(2 pi x / l)), moves under the wheel
    at the speed v, x = v t, from t = 0 (the wheel in static equilibrium). The contact is
    Hertzian, F = C_H delta^(3/2) with C_H = (2 k_H / 3)^(3/2) / sqrt(P0) (the paper's
    k_H = 1140 MN/m, Sect. 4, linearised at the assumed static load P0), 0 when the wheel
    leaves the rail. See :func:`contact_history` for the scheme (Eqs. 9-10, 12, 14, 16).

    Parameters
    ----------
    track : Track
        The track (``paper_track(...)``); by default its causal equivalent is used.
    wheel : Wheel
        The wheel, e.g. ``PAPER_WHEEL`` (M_w = 700 kg on its suspension under an 800 kg bogie).
    speed : float
        Train speed v, m/s (> 0).
    flat_depth, flat_length : float
        The flat's depth d and length l, m (e.g. 1e-3 and 0.05), d <= l.
    duration : float, optional
        The record, s (default 0.2), at least l / v plus two periods of the track's lower
        natural frequency (0.05 s on the booted sleeper, 0.1 s on the slab).
    static_load : float, optional
        Static wheel load P0, N. **Assumed** (the paper gives none): 70 kN by default.
    dt : float, optional
        Time step, s. Default: 40 steps per period of the contact resonance
        (:func:`contact_resonance`, about 1 kHz, so 24 us) and at least 40 over the flat.
    damping : {"viscous", "hysteretic"}, optional
        See the module's notes: the causal viscous equivalent of each layer (default), or
        the paper's hysteretic layers with their response before t = 0 dropped.
    contact : {"hertz", "linear"}, optional
        The Hertzian contact (default) or the paper's linear spring k_H.

    Returns
    -------
    ImpactHistory
        t, the contact force, the bearing force (into the structure), the rail's and the
        wheel's displacement, ...; ``peak_force`` and ``peak_bearing_force``.

    Raises
    ------
    ValueError
        For a speed that is negative, zero or NaN; a flat deeper than it is long or not a
        positive size; a record too short for the flat to pass and the track to ring down;
        a dt too large for the contact resonance or the flat, or so small that the
        impulse response's window would exceed 2^22 samples; bad damping or contact.
    """
    speed, depth, length, duration, dt = _flat_inputs(track, wheel, speed, flat_depth, flat_length,
                                                      duration, dt)
    n = int(math.ceil(duration / dt)) + 1
    if n > MAX_STEPS:
        raise ValueError(f"duration / dt = {show(duration)} s / {show(dt)} s is more than "
                         f"{MAX_STEPS} steps; use a "
                         "larger dt or a shorter record.")
    t = np.arange(n) * dt
    r = flat_profile(speed * t, depth, length)
    return contact_history(track, wheel, r, dt, static_load=static_load, damping=damping,
                           contact=contact)


def peak_impact_force(track: Track, wheel: Wheel, speeds, flat_depth: float, flat_length: float,
                      duration: float = 0.2, *, static_load: float = DEFAULT_STATIC_LOAD,
                      dt: float | None = None, damping: str = "viscous") -> dict:
    """The peak contact force and the peak force into the structure of a wheel flat, against speed.

    One :func:`impact_force` history per speed (each vectorised in itself).

    Parameters
    ----------
    track, wheel, flat_depth, flat_length, duration, static_load, dt, damping
        As :func:`impact_force`.
    speeds : float or array_like
        Train speeds, m/s (e.g. ``np.linspace(20, 200, 10) / 3.6``).

    Returns
    -------
    dict of str to numpy.ndarray
        ``"speed"`` (m/s); ``"peak_force"`` and ``"min_force"``, the largest and smallest
        contact force, N (0: the wheel left the rail); ``"peak_bearing_force"``, the largest
        force into the structure, N; ``"ratio"``, peak force / P0.
    """
    v = np.atleast_1d(real_array("speeds", speeds, "m/s", "a number or a 1-D array of speeds"))
    out = {key: np.zeros(v.size) for key in ("peak_force", "min_force", "peak_bearing_force")}
    for i, s in enumerate(v):
        hist = impact_force(track, wheel, float(s), flat_depth, flat_length, duration,
                            static_load=static_load,
                            dt=dt, damping=damping)
        out["peak_force"][i] = hist.peak_force
        out["min_force"][i] = float(hist.contact_force.min())
        out["peak_bearing_force"][i] = hist.peak_bearing_force
    out["speed"] = v.copy()
    out["ratio"] = out["peak_force"] / float(static_load)
    return out


# --------------------------------------------------------------------------- band levels
def band_levels(t, x, bands, reference: float = 1.0) -> np.ndarray:
    """One-third-octave band levels of a time history: its energy per band, dB.

    E_band = 2 integral_{f_1}^{f_2} |X(f)|^2 df with X(f) = integral x(t) e^(-i 2 pi f t) dt
    (so that the bands together hold integral x^2 dt, Parseval), from a zero-padded FFT fine
    enough for the narrowest band; level 10 log10(E_band / (reference^2 x 1 s)). For a force,
    dB re 1 N^2 s: subtract the static load first (the level of F - P0).

    Parameters
    ----------
    t : array_like
        Times, s, uniformly spaced (e.g. ``history.t``).
    x : array_like
        The history on t (e.g. ``history.bearing_force - history.static_load``), in any unit.
    bands : tuple
        (centres, lower, upper), Hz, as :func:`railvib_lib.third_octave_bands` returns.
    reference : float, optional
        The reference value (default 1, e.g. 1 N).

    Returns
    -------
    numpy.ndarray
        dB re reference^2 s, one per band (-inf for a band with no energy).
    """
    from .bands import _check_bands

    t = real_array("t", t, "s", "a 1-D array of uniformly spaced times")
    x = real_array("x", x, "", "a 1-D array of values, one per time")
    if t.ndim != 1 or t.size < 2 or x.shape != t.shape:
        raise ValueError(f"t and x must be 1-D arrays of one length, at least 2; got shapes "
                         f"{t.shape} and {x.shape}.")
    if not (np.all(np.isfinite(t)) and np.all(np.isfinite(x))):
        raise ValueError("t and x must be finite (no inf or NaN).")
    steps = np.diff(t)
    dt = float(steps.mean())
    if not dt > 0 or np.max(np.abs(steps - dt)) > 1e-6 * dt:
        raise ValueError(f"t must be uniformly spaced and increasing; its steps run from "
                         f"{steps.min():.6g} s to "
                         f"{steps.max():.6g} s.")
    ref = check_positive("reference", reference)
    _, lower, upper = _check_bands(bands)
    resolution = float(np.min(upper - lower)) / 50.0
    n_fft = 1 << max(1, math.ceil(math.log2(max(2 * x.size, 1.0 / (resolution * dt)))))
    spectrum = np.abs(np.fft.rfft(x, n_fft) * dt) ** 2
    df = 1.0 / (n_fft * dt)
    f = np.arange(spectrum.size) * df
    lo_edge, hi_edge = np.maximum(f - df / 2, 0.0), f + df / 2
    cum = np.concatenate([[0.0], np.cumsum(spectrum)])
    energy = np.zeros(lower.size)
    for i, (f1, f2) in enumerate(zip(lower, upper)):  # one slice per band: the bins are vectorised
        k1 = min(int(math.floor(f1 / df + 0.5)), spectrum.size - 1)
        k2 = min(int(math.floor(f2 / df + 0.5)), spectrum.size - 1)
        inner = cum[k2] - cum[k1 + 1] if k2 > k1 else 0.0
        if k2 > k1:
            part = (spectrum[k1] * (hi_edge[k1] - f1) + spectrum[k2] * (f2 - lo_edge[k2])) / df
        else:
            part = spectrum[k1] * (f2 - f1) / df
        energy[i] = 2.0 * df * (inner + part)
    with np.errstate(divide="ignore"):
        return 10.0 * np.log10(energy / ref**2)
