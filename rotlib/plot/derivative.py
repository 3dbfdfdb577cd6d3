r"""Figures for notebook 08 (the quaternion derivative).

* :func:`spinning_frame_data` / :func:`plot_spinning_frame`: the frame of the lecture's example, a
  frame spinning at a constant angular velocity ω: its axes at a few times, the circles their
  tips run on about :math:`\hat\omega`, and the tip velocities :math:`\omega\times e`;
* :func:`derivative_integration_errors` / :func:`plot_integration_errors`: the error of the
  integrators of :math:`\dot q = \frac12\omega q` against the step size, on a log-log plot;
* :func:`plot_norm_drift`: :math:`|q|` along an integration, for several integrators.

And the notebook's demonstration (the widget and animation machinery is in
:mod:`rotlib.plot._explorer`): :func:`integrator_explorer`, a step-size slider for integrating a
known angular velocity with explicit Euler, Euler renormalised, RK4 and the exponential map,
the error against the exact solution and the drift of :math:`|q|`
(:func:`integrator_explorer_state`, :func:`draw_integrator_explorer`), and
:func:`integrator_animation`, its kernel-free form.
"""

from __future__ import annotations

import functools
from collections.abc import Callable

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.figure import Figure
from matplotlib.ticker import NullFormatter
from numpy.typing import ArrayLike

from .. import _validate as v
from ..calculus import integrate_angular_velocity
from ..quaternion import Quaternion
from ._explorer import Explorer, _animation
from .core import AXIS_COLORS, CURVE_STYLES, PALETTE, draw_frame, draw_vector, new_axes
from .interpolation import _one_unit

__all__ = [
    "INTEGRATOR_STYLES",
    "derivative_integration_errors",
    "draw_integrator_explorer",
    "integrator_animation",
    "integrator_explorer",
    "integrator_explorer_state",
    "plot_integration_errors",
    "plot_norm_drift",
    "plot_spinning_frame",
    "spinning_frame_data",
]

INTEGRATOR_STYLES = {
    "Euler": {"color": PALETTE["vermillion"], "ls": "-", "marker": "o"},
    "Euler, renormalised": {"color": PALETTE["orange"], "ls": "--", "marker": "s"},
    "RK4": {"color": PALETTE["blue"], "ls": "-.", "marker": "^"},
    "exp": {"color": PALETTE["reddish purple"], "ls": ":", "marker": "D"},
}
"""Colour, line style and marker of the integrators in the figures (other names get those of
:data:`rotlib.plot.CURVE_STYLES`, in order)."""


def _integrator_style(label: str, n: int) -> dict:
    return INTEGRATOR_STYLES.get(label, CURVE_STYLES[n % len(CURVE_STYLES)])


def spinning_frame_data(q0, omega, t_now: float, n: int = 90) -> dict:
    r"""The curves of :func:`plot_spinning_frame`, computed from the exact solution.

    :math:`q(t) = (\cos\frac{|\omega|t}2, \sin\frac{|\omega|t}2\,\hat\omega)\,q_0` (ω in world
    coordinates). Returns a dict of arrays: ``times`` (n,), ``frames`` (n, 3, 3) (columns: the
    body axes in the world), ``velocities`` (3, 3) (row k: :math:`\omega\times e_k` at
    ``t_now``), ``omega`` (3,).

    Examples
    --------
    >>> import numpy as np, rotlib as rl, rotlib.plot as rp
    >>> d = rp.spinning_frame_data(rl.Quaternion.identity(), [0, 0, 1.0], np.pi / 2)
    >>> np.round(d["frames"][-1][:, 0], 12) + 0.0  # x has turned to y
    array([0., 1., 0.])
    """
    if not isinstance(q0, Quaternion) or q0.shape != ():
        raise TypeError("q0 must be one rotlib.Quaternion")
    w = v.as_vectors(omega, "omega")
    if w.shape != (3,) or not np.linalg.norm(w) > 0:
        raise ValueError("omega must be one non-zero 3-vector")
    times = np.linspace(0.0, float(t_now), n)
    rate = float(np.linalg.norm(w))
    steps = Quaternion.from_axis_angle(np.broadcast_to(w / rate, (n, 3)), rate * times)
    frames = (steps * q0).to_matrix()
    vel = np.cross(w, frames[-1].T)  # row k: omega x (axis k at t_now)
    return {"times": times, "frames": frames, "velocities": vel, "omega": w}


def plot_spinning_frame(q0, omega, t_now: float, n_ghosts: int = 3, elev=20, azim=-35):
    r"""The frame of the slide's example: spinning at constant ω (world coordinates), one panel.

    The world frame thin and grey, the body frame at ``t = 0`` and a few later times faint, at
    ``t_now`` bold; dotted, the circles its axis tips have run on about :math:`\hat\omega`; black,
    ω; at each tip, thin, its velocity :math:`\omega\times e_k` (the derivative of the axis).

    Returns
    -------
    ax, data
        The 3-D Axes and the dict of :func:`spinning_frame_data`.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import numpy as np, rotlib as rl, rotlib.plot as rp
    >>> ax, d = rp.plot_spinning_frame(rl.Quaternion.identity(), [0, 0.5, 1.0], 1.0)
    >>> d["frames"].shape
    (90, 3, 3)
    """
    d = spinning_frame_data(q0, omega, t_now)
    _, ax = new_axes(1, lim=1.25, size=4.4, elev=elev, azim=azim)
    draw_frame(ax, None, labels=None, colors=("0.6",) * 3, lw=1.0, alpha=0.8)
    n = len(d["times"])
    for g in np.linspace(0, n - 1, n_ghosts + 1, dtype=int)[:-1]:
        draw_frame(ax, d["frames"][g], labels=None, lw=1.2, alpha=0.25)
    R = d["frames"][-1]
    draw_frame(ax, R, labels=("$x(t)$", "$y(t)$", "$z(t)$"))
    for k in range(3):
        tips = d["frames"][:, :, k]
        ax.plot(*tips.T, ":", color=AXIS_COLORS[k], lw=1.2)
        draw_vector(ax, 0.35 * d["velocities"][k], origin=R[:, k], color=AXIS_COLORS[k], lw=1.0)
    w_hat = d["omega"] / np.linalg.norm(d["omega"])
    draw_vector(ax, 1.15 * w_hat, color="k", label=r"$\hat\omega$", lw=2.0)
    ax.set_title(
        rf"spinning at $|\omega|$ = {np.linalg.norm(d['omega']):.2f} rad/s, "
        rf"$t$ = 0 … {float(t_now):.2f} s",
        fontsize=10,
    )
    return ax, d


def derivative_integration_errors(
    q0,
    omega: Callable[[float], ArrayLike],
    exact: Callable[[np.ndarray], Quaternion],
    t_end: float,
    n_steps,
    methods: dict,
) -> dict:
    r"""The largest error of each integrator over ``[0, t_end]``, for each number of steps.

    Parameters
    ----------
    q0 : Quaternion
    omega : callable ``omega(t) -> (3,)``, world coordinates
    exact : callable ``exact(times) -> Quaternion (T,)``, the exact solution
    t_end : float
    n_steps : sequence of int
        Numbers of equal steps; the step sizes are ``t_end / n``.
    methods : dict
        ``{label: (method, normalize)}`` for :func:`rotlib.integrate_angular_velocity`.

    Returns
    -------
    dict
        ``{"h": array of step sizes, label: array of largest errors}``; the error is the largest
        component difference up to the sign q ≡ −q.

    Examples
    --------
    >>> import numpy as np, rotlib as rl, rotlib.plot as rp
    >>> w = np.array([0, 0, 1.0])
    >>> ex = lambda t: rl.Quaternion.from_axis_angle(np.broadcast_to(w, (len(t), 3)), t)
    >>> e = rp.derivative_integration_errors(rl.Quaternion.identity(), lambda t: w, ex, 1.0,
    ...                                      [10, 20], {"exp": ("exp", False)})
    >>> bool(e["exp"].max() < 1e-14)
    True
    """
    out = {"h": np.array([t_end / n for n in n_steps])}
    for label, (method, normalize) in methods.items():
        errs = []
        for n in n_steps:
            t = np.linspace(0.0, t_end, n + 1)
            q = integrate_angular_velocity(q0, omega, t, method=method, normalize=normalize)
            ref = exact(t).array
            diff = np.minimum(np.abs(q.array - ref).max(-1), np.abs(q.array + ref).max(-1))
            errs.append(diff.max())
        out[label] = np.array(errs)
    return out


def plot_integration_errors(errors: dict, slopes: dict | None = None, ax=None, title=None):
    """Log-log plot of the largest error against the step size h, one line per integrator.

    Parameters
    ----------
    errors : dict
        As returned by :func:`derivative_integration_errors`.
    slopes : dict, optional
        ``{label: slope}`` written into the legend ("RK4, slope 4.0").

    Returns
    -------
    ax
    """
    if ax is None:
        _, ax = plt.subplots(figsize=(6.4, 4.0), layout="constrained")
    h = errors["h"]
    for n, (label, err) in enumerate((k, e) for k, e in errors.items() if k != "h"):
        name = label if not slopes or label not in slopes else f"{label}, slope {slopes[label]:.1f}"
        ax.loglog(h, err, label=name, lw=1.8, ms=5, **_integrator_style(label, n))
    ax.set_xticks(h, [f"{x:g}" for x in h])  # the step sizes themselves, not powers of ten
    ax.xaxis.set_minor_formatter(NullFormatter())
    ax.set_xlabel("step size h (s)")
    ax.set_ylabel("largest error of q")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=9)
    if title:
        ax.set_title(title, fontsize=10)
    return ax


def plot_norm_drift(t, norms: dict, title=None):
    r"""Two panels: :math:`|q|` along the integration (left) and :math:`\big||q| - 1\big|` on a
    log scale (right), one line per integrator (``norms``: ``{label: array like t}``).

    Returns
    -------
    (ax_left, ax_right)

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import numpy as np, rotlib.plot as rp
    >>> t = np.linspace(0, 1, 5)
    >>> left, right = rp.plot_norm_drift(t, {"Euler": 1 + t**2, "exp": np.ones(5)})
    >>> len(left.get_lines()), len(right.get_lines())
    (2, 1)
    """
    tt = v.as_float_array(t, "t")
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(9.6, 3.6), layout="constrained")
    for k, (label, n) in enumerate(norms.items()):
        nn = v.as_float_array(n, label)
        style = _integrator_style(label, k)
        a1.plot(tt, nn, label=label, lw=1.8, color=style["color"], ls=style["ls"])
        dev = np.abs(nn - 1.0)
        if np.any(dev > 0):  # exactly 1 everywhere has nothing to show on a log scale
            keep = dev > 0
            a2.semilogy(
                tt[keep],
                dev[keep],
                style["marker"],
                ms=3,
                ls="none",
                label=label,
                color=style["color"],
            )
    a1.set_ylabel("|q|")
    a2.set_ylabel("| |q| − 1 |")
    for a in (a1, a2):
        a.set_xlabel("t (s)")
        a.grid(alpha=0.3)
    a1.legend(fontsize=9)
    if title:
        fig.suptitle(title, fontsize=10)
    return a1, a2


# --- the integrator explorer ----------------------------------------------------------------------

INTEGRATOR_METHODS = {
    "Euler": ("euler", False),
    "Euler, renormalised": ("euler", True),
    "RK4": ("rk4", False),
    "exp": ("exp", False),
}
"""The integrators compared: label -> (method, normalize) of rl.integrate_angular_velocity."""

INTEGRATOR_STEPS = (4, 6, 8, 11, 16, 23, 32, 45, 64, 91, 128)
"""Numbers of steps over the interval offered by the step-size slider (about √2 apart)."""


def _precessing_spin(q0: Quaternion, precession: float, spin: float):
    """Notebook 08's test problem: ω(t) and the exact q(t) of a spin about a precessing axis."""

    def omega(t):
        c = precession * t
        return np.array([spin * np.cos(c), spin * np.sin(c), precession])

    def exact(t):
        tt = np.asarray(t, dtype=float)
        turn = Quaternion.from_axis_angle
        z = np.broadcast_to([0.0, 0.0, 1.0], tt.shape + (3,))
        x = np.broadcast_to([1.0, 0.0, 0.0], tt.shape + (3,))
        return turn(z, precession * tt) * turn(x, spin * tt) * q0

    return omega, exact


@functools.lru_cache(maxsize=8)
def _sweep(q0: tuple, precession: float, spin: float, t_end: float, steps: tuple) -> dict:
    """The largest errors against h (the same for every position of the slider: computed once)."""
    start = Quaternion.from_array(q0)
    omega, exact = _precessing_spin(start, precession, spin)
    out = derivative_integration_errors(start, omega, exact, t_end, steps, INTEGRATOR_METHODS)
    for a in out.values():
        a.flags.writeable = False
    return out


def _default_q0() -> Quaternion:
    return Quaternion.from_euler([0.3, -0.4, 0.5], "ZYX")


def integrator_explorer_state(
    n_steps: int,
    q0: Quaternion | None = None,
    precession: float = 1.0,
    spin: float = 3.0,
    t_end: float = 2.0,
    steps=INTEGRATOR_STEPS,
) -> dict:
    r"""The numbers behind :func:`integrator_explorer`, for one number of steps.

    The body spins at `spin` about its x axis while that axis precesses at `precession` about
    the world z (notebook 08): :math:`\omega(t) = \Omega_1 e_z + \Omega_2(\cos\Omega_1 t,
    \sin\Omega_1 t, 0)`, exactly :math:`q(t) = (\cos\frac{\Omega_1 t}2, \sin\frac{\Omega_1 t}2
    e_z)(\cos\frac{\Omega_2 t}2, \sin\frac{\Omega_2 t}2 e_x)\,q_0`. Each of
    :data:`INTEGRATOR_METHODS` integrates it with :func:`rotlib.integrate_angular_velocity` in
    `n_steps` equal steps of :math:`h` = `t_end` / `n_steps`.

    Returns
    -------
    dict
        ``"h"``, ``"n_steps"``, ``"t"`` (n_steps + 1,); ``"error"``: label -> the error at each
        time, :math:`\min(|q - q_{exact}|_\infty, |q + q_{exact}|_\infty)`; ``"norm"``: label ->
        :math:`|q|` at each time; ``"largest"``: label -> the largest error; ``"sweep"``: the
        largest errors for every number of steps in `steps` (the dict of
        :func:`derivative_integration_errors`, ``"h"`` included); ``"omega_norm"``
        :math:`|\omega| = \sqrt{\Omega_1^2 + \Omega_2^2}` (constant).

    Examples
    --------
    >>> import rotlib.plot as rp
    >>> s = rp.integrator_explorer_state(16)
    >>> s["h"], bool(s["largest"]["RK4"] < s["largest"]["Euler"])
    (0.125, True)
    """
    n = int(n_steps)
    if n < 1:
        raise ValueError(f"n_steps must be a positive integer, got {n_steps!r}")
    q0 = _default_q0() if q0 is None else _one_unit(q0, "q0")
    omega, exact = _precessing_spin(q0, float(precession), float(spin))
    t = np.linspace(0.0, float(t_end), n + 1)
    ref = exact(t).array
    error, norm, largest = {}, {}, {}
    for label, (method, normalize) in INTEGRATOR_METHODS.items():
        q = integrate_angular_velocity(q0, omega, t, method=method, normalize=normalize).array
        err = np.minimum(np.abs(q - ref).max(-1), np.abs(q + ref).max(-1))
        error[label], norm[label], largest[label] = err, np.sqrt((q * q).sum(-1)), err.max()
    sweep = _sweep(tuple(q0.array), float(precession), float(spin), float(t_end), tuple(steps))
    return {
        "h": float(t_end) / n,
        "n_steps": n,
        "t": t,
        "error": error,
        "norm": norm,
        "largest": largest,
        "sweep": sweep,
        "omega_norm": float(np.hypot(precession, spin)),
        "t_end": float(t_end),
    }


def draw_integrator_explorer(fig: Figure, state: dict) -> dict:
    """Draw :func:`integrator_explorer_state`: error along t, |q| along t, error against h.

    Left, the error of each integrator along the interval (log scale, lines gid
    ``error-<label>``); middle, :math:`|q|` (gid ``norm-<label>``); right, the largest error
    against the step size for all the slider's steps, a marker (gid ``marker-<label>``) at the
    current h.

    Returns
    -------
    dict
        ``"state"``, ``"errors"``, ``"norms"``, ``"markers"`` (label -> Line2D), ``"readout"``
        (the suptitle, gid ``readout``), ``"axes"``.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import rotlib.plot as rp
    >>> from matplotlib.figure import Figure
    >>> drawn = rp.draw_integrator_explorer(Figure(), rp.integrator_explorer_state(8))
    >>> sorted(drawn["markers"])
    ['Euler', 'Euler, renormalised', 'RK4', 'exp']
    """
    ax_e, ax_n, ax_h = fig.subplots(
        1, 3, gridspec_kw={"left": 0.09, "right": 0.98, "bottom": 0.15, "top": 0.8, "wspace": 0.4}
    )
    t = state["t"]
    errors, norms, markers = {}, {}, {}
    for label in INTEGRATOR_METHODS:
        st = INTEGRATOR_STYLES[label]
        (e,) = ax_e.semilogy(
            t[1:], np.maximum(state["error"][label][1:], 1e-17), color=st["color"], ls=st["ls"]
        )
        e.set_gid(f"error-{label}")
        errors[label] = e
        (m,) = ax_n.plot(
            t, state["norm"][label], color=st["color"], ls=st["ls"], lw=1.8, label=label
        )
        m.set_gid(f"norm-{label}")
        norms[label] = m
        sweep = state["sweep"]
        ax_h.loglog(sweep["h"], sweep[label], color=st["color"], ls=st["ls"], lw=1.2, alpha=0.6)
        (mk,) = ax_h.loglog(
            [state["h"]],
            [max(state["largest"][label], 1e-17)],
            st["marker"],
            color=st["color"],
            ms=8,
            mec="k",
        )
        mk.set_gid(f"marker-{label}")
        markers[label] = mk
    floor = 10.0 ** (np.floor(np.log10(min(sweep[k].min() for k in INTEGRATOR_METHODS))) - 1)
    ax_e.set_ylim(floor, 10.0)
    ax_e.set_xlabel("t (s)")
    ax_e.set_ylabel("error of q")
    ax_e.set_title("error against the exact q(t)", fontsize=9)
    ax_n.set_xlabel("t (s)")
    ax_n.set_ylabel("|q|")
    ax_n.set_title("|q|: Euler grows by √(1 + h²|ω|²/4) a step", fontsize=9)
    ax_n.legend(fontsize=8, loc="upper left")
    ax_h.axvline(state["h"], color="0.4", lw=1.0)
    ax_h.set_ylim(floor, 10.0)
    ticks = sweep["h"][::4]
    ax_h.set_xticks(ticks, [f"{h:.3g}" for h in ticks])
    ax_h.xaxis.set_minor_formatter(NullFormatter())
    ax_h.set_xlabel("step size h (s)")
    ax_h.set_ylabel("largest error")
    ax_h.set_title("largest error against h", fontsize=9)
    for ax in (ax_e, ax_n, ax_h):
        ax.grid(alpha=0.3, which="major")
    big = ", ".join(f"{k} {v:.0e}" for k, v in state["largest"].items())
    readout = fig.suptitle(
        f"h = {state['h']:.3g} s ({state['n_steps']} steps over {state['t_end']:g} s); "
        f"largest error: {big}",
        fontsize=10,
    )
    readout.set_gid("readout")
    return {
        "state": state,
        "errors": errors,
        "norms": norms,
        "markers": markers,
        "readout": readout,
        "axes": (ax_e, ax_n, ax_h),
    }


def integrator_explorer(
    q0: Quaternion | None = None,
    precession: float = 1.0,
    spin: float = 3.0,
    t_end: float = 2.0,
    n_steps: int = 16,
) -> Explorer:
    r"""A step-size slider for integrating :math:`\dot q = \frac12\omega q` four ways.

    Explicit Euler, Euler renormalised, RK4 and the exponential map
    (:func:`rotlib.integrate_angular_velocity`) on notebook 08's precessing spin, against its
    exact solution (see :func:`integrator_explorer_state`).

    Parameters
    ----------
    q0 : Quaternion, optional
        The start; default the ZYX angles (0.3, −0.4, 0.5).
    precession, spin : float
        :math:`\Omega_1`, :math:`\Omega_2` in rad/s.
    t_end : float
        The interval [0, t_end] in seconds.
    n_steps : int
        The start value; one of :data:`INTEGRATOR_STEPS`.

    Returns
    -------
    Explorer
        One control, ``h``: a selection slider over the step sizes ``t_end / n`` for n in
        :data:`INTEGRATOR_STEPS`, largest first; ``update(h=…)`` redraws with
        :func:`draw_integrator_explorer`.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import rotlib.plot as rp
    >>> demo = rp.integrator_explorer()
    >>> demo.controls["h"].options[0], demo.update(h=0.25)["state"]["n_steps"]
    (('0.5 s', 0.5), 8)
    """
    import ipywidgets as widgets

    if n_steps not in INTEGRATOR_STEPS:
        raise ValueError(f"n_steps must be one of {INTEGRATOR_STEPS}, got {n_steps!r}")
    options = [(f"{t_end / n:.3g} s", t_end / n) for n in INTEGRATOR_STEPS]
    control = widgets.SelectionSlider(
        options=options,
        value=t_end / n_steps,
        description="step h",
        continuous_update=False,
        style={"description_width": "3.5em"},
        layout=widgets.Layout(width="60%"),
    )

    def state(h):
        n = round(t_end / h)
        return integrator_explorer_state(n, q0, precession, spin, t_end)

    alt = (
        f"Explorer of four integrators of the quaternion derivative (explicit Euler, Euler "
        f"renormalised, RK4, the exponential map) on a precessing spin over {t_end:g} s, at step "
        f"size h = {t_end / n_steps:.3g} s (a step-size slider in a live notebook): left each "
        f"one's error against the exact q(t) along t, middle |q| along t, where explicit Euler's "
        f"grows above 1, right the largest error against h with a marker at the current h."
    )
    return Explorer(
        "integrator",
        {"h": control},
        state,
        draw_integrator_explorer,
        figsize=(10.0, 3.6),
        alt=alt,
    )


def integrator_animation(
    q0: Quaternion | None = None,
    precession: float = 1.0,
    spin: float = 3.0,
    t_end: float = 2.0,
    steps=INTEGRATOR_STEPS,
    fps: float = 2.0,
    *,
    alt=None,
):
    r"""The integrator explorer without a kernel: one frame per step size, coarse to fine.

    Parameters are those of :func:`integrator_explorer_state`; `steps` are the numbers of steps
    of the frames (and of the error-against-h curves); `alt` (keyword-only) is the text
    alternative, by default one written for this animation.

    Returns
    -------
    IPython.display.HTML
        One frame per entry of `steps` (default :data:`INTEGRATOR_STEPS`, 11 frames).

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import rotlib.plot as rp
    >>> 'data-frames="2"' in rp.integrator_animation(steps=(4, 8)).data
    True
    """
    steps = tuple(int(n) for n in steps)
    states = [integrator_explorer_state(n, q0, precession, spin, t_end, steps) for n in steps]
    if alt is None:
        alt = (
            f"Four integrators of the quaternion derivative (explicit Euler, Euler renormalised, "
            f"RK4, the exponential map) on a precessing spin, one frame per step size from "
            f"h = {t_end / steps[0]:.3g} s down to {t_end / steps[-1]:.3g} s ({len(steps)} "
            f"frames): left each one's error against the exact q(t) along t, middle |q| along "
            f"t, right the largest error against h with a marker at the current h; the errors "
            f"shrink with h, and explicit Euler's |q| grows above 1."
        )
    return _animation("integrator", states, draw_integrator_explorer, (8.0, 3.2), fps, alt=alt)
