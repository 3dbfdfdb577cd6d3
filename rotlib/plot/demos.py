r"""Interactive demonstrations (ipywidgets + matplotlib) and their kernel-free forms.

Four demonstrations, one call each in a notebook:

* :func:`euler_explorer` (notebooks 02, 03): three sliders α, β, γ turn a gimbal and a frame, with
  the gimbal lock in view (rings 1 and 2 coplanar) and a readout of how close it is, the
  smallest singular value of the map from angle rates to angular velocity;
* :func:`intrinsic_extrinsic_stepper` (02): a step slider 0 … 3, the intrinsic construction
  (about the moving axes) beside the extrinsic one (about the fixed axes, in reverse order);
* :func:`slerp_explorer` (07): a t slider, the frames of lerp, nlerp, slerp and notebook 04's
  axis-angle lerp and slerp at t, and a marker on each one's angular-speed curve;
* :func:`integrator_explorer` (08): a step-size slider for integrating a known angular velocity
  with explicit Euler, Euler renormalised, RK4 and the exponential map, the error against the
  exact solution and the drift of :math:`|q|`.

Each demonstration is built in three layers, so that its figure can be tested without a browser:

1. a pure *state* function (:func:`euler_explorer_state`, ...): numbers only, no drawing;
2. a *draw* function (:func:`draw_euler_explorer`, ...) that draws a state into an empty
   matplotlib ``Figure`` and returns what it drew (the artists and the data behind them);
3. an :class:`Explorer`: the sliders, wired with ``observe`` to :meth:`Explorer.update`, which
   computes the state, redraws the figure and shows it as a PNG in an ``ipywidgets.Image``. This
   works with ``%matplotlib inline`` (no ipympl), and the figure is not a pyplot figure, so
   ``plt.show()`` never prints it a second time.

An :class:`Explorer` displays as the live widget in JupyterLab; the same output also carries a
static PNG of its first figure, which GitHub, nbviewer, nbconvert's exports and any front end
without a widget manager show instead.

The **kernel-free forms** play in a slideshow and in an exported page without a kernel:
``*_animation(...)`` returns an ``IPython.display.HTML`` made with matplotlib's
``FuncAnimation.to_jshtml()`` (its own slider and play buttons, the frames embedded as PNG).
The HTML is made offline and deterministic: the link to Font Awesome on a CDN that matplotlib
puts in is removed and the buttons get plain-text symbols, the random element id becomes one
derived from the demonstration's name and its frames, the frames are reduced to a palette of
128 colours (about a third of the size) and the first frame is also the ``<img>``'s ``src``,
so the figure shows even where scripts do not run. It is accessible too: each animation
function writes a text alternative (its keyword-only ``alt`` replaces it), which is the
``<img>``'s ``alt`` and the description of the wrapper ``<div role="group">`` (a visually hidden
``<p class="rotlib-alt">``); the frame slider is named :data:`SLIDER_LABEL`, every button keeps
its name. An :class:`Explorer`'s static PNG carries its own ``alt`` in the output's metadata.
:func:`euler_frame_strip` and :func:`intrinsic_extrinsic_frame_strip` are static small multiples
of the same pictures.
"""

from __future__ import annotations

import base64
import functools
import hashlib
import html as _html
import io
import re
from collections.abc import Callable

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.figure import Figure
from matplotlib.ticker import NullFormatter

from .._conventions import parse_sequence
from ..axis_angle import axis_angle_to_matrix
from ..calculus import integrate_angular_velocity
from ..euler import euler_to_matrix
from ..interpolate import lerp
from ..quaternion import Quaternion
from .core import AXIS_COLORS, PALETTE, alt_text_problem, draw_arc, draw_frame, set_equal_3d
from .derivative import INTEGRATOR_STYLES, derivative_integration_errors
from .euler import LOCK_TOL, _axis_name, _frame_labels, _one_triple, euler_step_frames, plot_gimbal
from .interpolation import INTERPOLATION_SCHEME_STYLES, _one_unit, interpolation_scheme_paths
from .tait_bryan import draw_aircraft, gimbal_map

__all__ = [
    "Explorer",
    "draw_euler_explorer",
    "draw_integrator_explorer",
    "draw_intrinsic_extrinsic",
    "draw_slerp_explorer",
    "euler_animation",
    "euler_explorer",
    "euler_explorer_state",
    "euler_frame_strip",
    "integrator_animation",
    "integrator_explorer",
    "integrator_explorer_state",
    "intrinsic_extrinsic_animation",
    "intrinsic_extrinsic_frame_strip",
    "intrinsic_extrinsic_state",
    "intrinsic_extrinsic_stepper",
    "slerp_animation",
    "slerp_explorer",
    "slerp_explorer_state",
]

ANIMATION_DPI = 80
"""Resolution of the animations' frames (dots per inch)."""

ANIMATION_COLORS = 128
"""Palette size of the animations' frames (line drawings lose nothing visible)."""

NEAR_LOCK_SIGMA = 0.2
"""The readout says "near the lock" when the smallest singular value is below this."""

_DEFAULT_ANGLES = np.radians([40.0, 50.0, 30.0])
_GREY = ("0.6",) * 3
_STATE_COLORS = {"locked": PALETTE["vermillion"], "near": PALETTE["orange"], "free": "0.15"}
_STATE_MARKERS = {"locked": "X", "near": "D", "free": "o"}
"""The marker at the current β has its own shape per level, not only its own colour."""
SLIDER_LABEL = "frame of the animation"
"""The accessible name of the animations' frame slider (matplotlib leaves it unlabelled)."""
_HIDDEN = (
    "position:absolute;width:1px;height:1px;margin:-1px;padding:0;overflow:hidden;"
    "clip:rect(0,0,0,0);white-space:nowrap;border:0"
)
"""Visually hidden, read by screen readers: the text alternative takes no room on a slide."""


def _checked_alt(alt: object, what: str) -> str:
    problem = alt_text_problem(alt)
    if problem is not None:
        raise (TypeError if not isinstance(alt, str) else ValueError)(f"{what}: {problem}")
    return " ".join(alt.split())


# --- the widget -----------------------------------------------------------------------------------


def _png(fig: Figure) -> bytes:
    """The figure as PNG bytes, without the software tag (so equal figures give equal bytes)."""
    buf = io.BytesIO()
    fig.savefig(buf, format="png", metadata={"Software": None})
    return buf.getvalue()


class Explorer:
    """An interactive demonstration: sliders, a figure, and the callback between them.

    Made by :func:`euler_explorer`, :func:`intrinsic_extrinsic_stepper`, :func:`slerp_explorer`
    and :func:`integrator_explorer`; a notebook displays it as the last expression of a cell.

    Parameters
    ----------
    name : str
        A short identifier, e.g. ``"euler"``; the widget gets the CSS classes ``rotlib-demo`` and
        ``rotlib-demo-<name>`` (what a browser test looks for).
    controls : dict
        Slider name -> ipywidgets control; the names are the keywords of :meth:`update`.
    state : callable
        ``state(**values) -> dict``: the pure figure state for the controls' values.
    draw : callable
        ``draw(fig, state) -> dict``: draws the state into the empty figure, returns what it drew.
    figsize : (float, float)
        Inches; the figure is drawn at `dpi`.
    alt : str, keyword-only
        The text alternative of the static picture (a sentence on what the figure shows, checked
        with :func:`rotlib.plot.alt_text_problem`), carried in the output's metadata
        (``image/png`` -> ``alt``) like :func:`rotlib.plot.show`'s.

    Attributes
    ----------
    figure : matplotlib.figure.Figure
        Not a pyplot figure: it is shown only through the widget (and the static PNG).
    controls : dict
        The sliders by name.
    image : ipywidgets.Image
        The figure as PNG, replaced on every change.
    widget : ipywidgets.VBox
        The sliders above the image.
    drawn : dict
        What the last :meth:`update` drew.
    """

    def __init__(
        self,
        name: str,
        controls: dict,
        state: Callable[..., dict],
        draw: Callable[[Figure, dict], dict],
        figsize: tuple[float, float],
        dpi: float = 100,
        *,
        alt: str,
    ):
        import ipywidgets as widgets

        self.alt = _checked_alt(alt, f"the {name} explorer's alt")
        self.name = name
        self.controls = dict(controls)
        self._state = state
        self._draw = draw
        self.figure = Figure(figsize=figsize, dpi=dpi)
        self.image = widgets.Image(format="png")
        row = widgets.HBox(list(self.controls.values()))
        self.widget = widgets.VBox([row, self.image])
        self.widget.add_class("rotlib-demo")
        self.widget.add_class(f"rotlib-demo-{name}")
        self.png = b""
        self.drawn: dict = {}
        self.update()
        for control in self.controls.values():
            control.observe(self._on_change, names="value")

    @property
    def values(self) -> dict:
        """The controls' current values by name."""
        return {key: control.value for key, control in self.controls.items()}

    def update(self, **values) -> dict:
        """Redraw the figure for these control values (the others keep the sliders' values).

        The sliders call this on every change; a test calls it directly. The sliders themselves
        are not moved.

        Returns
        -------
        dict
            What the draw function drew; its ``"state"`` entry is the figure state.
        """
        unknown = sorted(set(values) - set(self.controls))
        if unknown:
            raise TypeError(
                f"{self.name} explorer has no control {unknown[0]!r}; "
                f"its controls are {sorted(self.controls)}"
            )
        state = self._state(**{**self.values, **values})
        self.figure.clear()
        self.drawn = self._draw(self.figure, state)
        self.png = _png(self.figure)
        self.image.value = self.png
        return self.drawn

    def _on_change(self, change) -> None:
        self.update()

    def _repr_mimebundle_(self, **kwargs) -> tuple[dict, dict]:
        # the widget for JupyterLab, the static figure (with its alt) for every reader without
        # widgets; IPython takes (data, metadata)
        bundle = dict(self.widget._repr_mimebundle_(**kwargs))
        bundle["image/png"] = base64.b64encode(self.png).decode("ascii")
        bundle["text/plain"] = (
            f"<rotlib {self.name} explorer: run the notebook in JupyterLab to move its sliders>"
        )
        return bundle, {"image/png": {"alt": self.alt}}


def _slider(widgets, description, value, lo, hi, step, fmt=".0f"):
    return widgets.FloatSlider(
        value=round(float(np.clip(value, lo, hi)), 6),
        min=lo,
        max=hi,
        step=step,
        description=description,
        readout_format=fmt,
        continuous_update=False,
        style={"description_width": "3.5em"},
        layout=widgets.Layout(width="32%"),
    )


# --- the kernel-free form -------------------------------------------------------------------------

_ICONS = {
    "fa fa-minus": "&minus;",
    "fa fa-fast-backward": "&#8676;",
    "fa fa-step-backward": "&lsaquo;",
    "fa fa-play fa-flip-horizontal": "&#9664;&#xFE0E;",
    "fa fa-pause": "&#10074;&#10074;",
    "fa fa-play": "&#9654;&#xFE0E;",
    "fa fa-step-forward": "&rsaquo;",
    "fa fa-fast-forward": "&#8677;",
    "fa fa-plus": "+",
}
"""Plain-text symbols for the Font Awesome icons of matplotlib's animation buttons."""

_FRAME = re.compile(r'(frames\[(\d+)\] = "data:image/png;base64,)((?:[^"\\]|\\\n)*)"')


def _quantized(png64: str) -> str:
    """A base64 PNG frame reduced to a palette of ANIMATION_COLORS colours, base64 again."""
    from PIL import Image

    with Image.open(io.BytesIO(base64.b64decode(png64))) as im:
        small = im.convert("RGB").quantize(ANIMATION_COLORS, method=Image.Quantize.FASTOCTREE)
    buf = io.BytesIO()
    small.save(buf, format="png", optimize=True)
    return base64.b64encode(buf.getvalue()).decode("ascii")


def _offline_html(html: str, name: str, alt: str) -> str:
    """matplotlib's jshtml made offline, deterministic and accessible (see the module docstring).

    The frame slider gets an accessible name (:data:`SLIDER_LABEL`), every button whose text is
    a symbol an ``aria-label`` (its title), the first frame's ``<img>`` the text alternative
    `alt`, and the wrapper ``role="group"`` with a name and `alt` as its description (a visually
    hidden ``<p class="rotlib-alt">``)."""
    found = re.search(r'id="_anim_img([0-9a-f]+)"', html)
    if found is None:  # pragma: no cover - matplotlib changed its template
        raise RuntimeError("unexpected animation HTML: no _anim_img element")
    uid = found.group(1)
    html = re.sub(r"<link[^>]*font-awesome[^>]*>\s*", "", html)
    for icon, text in _ICONS.items():
        html = html.replace(f'<i class="{icon}"></i>', text)
    frames: list[str] = []

    def shrink(m: re.Match) -> str:
        frames.append(_quantized(m.group(3).replace("\\\n", "")))
        return f'{m.group(1)}{frames[-1]}"'

    html = _FRAME.sub(shrink, html)
    stable = f"{name}_{hashlib.sha256(html.replace(uid, '').encode()).hexdigest()[:12]}"
    html = html.replace(uid, stable)
    first = f'src="data:image/png;base64,{frames[0]}"' if frames else ""
    said = _html.escape(alt, quote=True)
    html = html.replace(
        f'<img id="_anim_img{stable}">', f'<img id="_anim_img{stable}" {first} alt="{said}">'
    )
    html = html.replace('type="range"', f'type="range" aria-label="{SLIDER_LABEL}"')
    html = re.sub(
        r'<button title="([^"]*)"(?! aria-label)', r'<button title="\1" aria-label="\1"', html
    )
    n = len(frames)
    return (
        f'<div class="rotlib-animation rotlib-animation-{name}" data-frames="{n}" role="group" '
        f'aria-label="animation, {n} frames, with a frame slider and play buttons" '
        f'aria-describedby="rotlib-alt-{stable}">\n'
        f'<p class="rotlib-alt" id="rotlib-alt-{stable}" style="{_HIDDEN}">{said}</p>\n'
        f"{html}\n</div>"
    )


def _animation(
    name: str, states: list, draw, figsize, fps: float, dpi: float = ANIMATION_DPI, *, alt: str
):
    """FuncAnimation over the states, drawn by `draw`, as offline, deterministic HTML; `alt` is
    its text alternative (a sentence on what the animation shows)."""
    from IPython.display import HTML
    from matplotlib.animation import FuncAnimation

    alt = _checked_alt(alt, f"the {name} animation's alt")
    fig = Figure(figsize=figsize, dpi=dpi)

    def frame(k):
        fig.clear()
        draw(fig, states[k])
        return []

    anim = FuncAnimation(
        fig, frame, frames=len(states), init_func=lambda: [], interval=1000.0 / fps
    )
    return HTML(_offline_html(anim.to_jshtml(fps=fps, default_mode="loop"), name, alt))


def _bare(ax, lim=1.05, elev=18, azim=-60, zoom=1.3, lift=0.0) -> None:
    """Equal scale, a fixed view, no panes or ticks: the world frame drawn grey is the reference
    (and a bare 3-D panel draws in about a third of the time); `zoom` fills the panel, `lift`
    moves the box up (frames mostly point up)."""
    set_equal_3d(ax, lim)
    ax.set_zlim(-lim + lift, lim + lift)
    ax.set_box_aspect((1, 1, 1), zoom=zoom)
    ax.view_init(elev=elev, azim=azim)
    ax.set_axis_off()


def _tips(ax, R: np.ndarray, gid: str) -> list:
    """A dot at the tip of each axis of the frame R (gids ``<gid>-x``, ``-y``, ``-z``): the data of
    a drawn frame, readable with ``get_data_3d``."""
    out = []
    for c in range(3):
        (dot,) = ax.plot(*R[:, c : c + 1], "o", ms=3.5, color=AXIS_COLORS[c])
        dot.set_gid(f"{gid}-{'xyz'[c]}")
        out.append(dot)
    return out


# --- 1. Euler / Tait-Bryan explorer ---------------------------------------------------------------


def _rate_map(ang: np.ndarray, sq) -> np.ndarray:
    """J with ω = J (α̇, β̇, γ̇): columns the world axes the three angles currently turn about."""
    if sq.intrinsic:
        return gimbal_map(ang, sq.name)
    # 'abc' with (α, β, γ) is 'CBA' with (γ, β, α): the same map, its columns reversed
    return gimbal_map(ang[::-1], sq.name[::-1].upper())[:, ::-1]


def _beta_range(sq) -> tuple[float, float]:
    """The middle angle's range of rotlib.matrix_to_euler: [0, π] or [-π/2, π/2]."""
    return (0.0, np.pi) if sq.proper else (-np.pi / 2, np.pi / 2)


def euler_explorer_state(angles: object, seq: str = "ZXZ") -> dict:
    r"""The numbers behind :func:`euler_explorer`: frames, the rate map and the lock readout.

    Parameters
    ----------
    angles : array_like, shape (3,)
        :math:`(\alpha, \beta, \gamma)` in radians.
    seq : str
        One of :data:`rotlib.EULER_SEQUENCES` (proper Euler or Tait-Bryan, either case).

    Returns
    -------
    dict
        ``"seq"``, ``"angles"``; ``"R"`` = ``euler_to_matrix(angles, seq)``; ``"frames"`` of
        :func:`euler_step_frames`; ``"J"`` (3, 3), the map :math:`\omega = J\,(\dot\alpha,
        \dot\beta, \dot\gamma)^T` (world coordinates); ``"sigma"``, its singular values in
        decreasing order, and ``"sigma_min"``; ``"closeness"``, :math:`|\sin\beta|` (proper
        Euler) or :math:`|\cos\beta|` (Tait-Bryan), named in ``"closeness_name"``;
        ``"lock_betas"`` and ``"lock_name"``, where the lock is; ``"level"``: ``"locked"``
        (closeness below :data:`rotlib.plot.euler.LOCK_TOL`), ``"near"`` (σ_min below
        :data:`NEAR_LOCK_SIGMA`) or ``"free"``; ``"locked"`` (bool); ``"combination"``, at the
        lock the one combination of α and γ that still counts (``"α + γ"`` or ``"α − γ"``),
        else None; ``"status"`` (what that means, in words), ``"measure"`` (the numbers) and
        ``"readout"``, both in one line.

    Notes
    -----
    The columns of J are the axes the angles turn about, in the world: for intrinsic ``'ZXZ'``
    :math:`Z_0, X_1, Z_2`. Its smallest singular value is
    :math:`\sqrt{1 - |\cos\beta|}` for proper Euler angles and :math:`\sqrt{1 - |\sin\beta|}`
    for Tait-Bryan angles (notebooks 02, 03): zero exactly at the lock, where the first and third
    axes coincide.

    Examples
    --------
    >>> import numpy as np, rotlib.plot as rp
    >>> s = rp.euler_explorer_state(np.radians([40, 0, 30]), "ZXZ")
    >>> s["level"], s["combination"], round(float(s["sigma_min"]), 12)
    ('locked', 'α + γ', 0.0)
    >>> rp.euler_explorer_state(np.radians([40, 30, 30]), "ZYX")["level"]
    'free'
    """
    sq = parse_sequence(seq)
    ang = _one_triple(angles)
    R = euler_to_matrix(ang, seq)
    frames, _ = euler_step_frames(ang, seq)
    J = _rate_map(ang, sq)
    sigma = np.linalg.svd(J, compute_uv=False)
    beta = ang[1]
    if sq.proper:
        closeness, cname = abs(np.sin(beta)), "|sin β|"
        lock_betas, lock_name = (0.0, np.pi), "β = 0° or 180°"
    else:
        closeness, cname = abs(np.cos(beta)), "|cos β|"
        lock_betas, lock_name = (-np.pi / 2, np.pi / 2), "β = ±90°"
    locked = bool(closeness < LOCK_TOL)
    level = "locked" if locked else ("near" if sigma[-1] < NEAR_LOCK_SIGMA else "free")
    combination = None
    if locked:
        # at the lock R depends on one combination only: which one keeps R fixed?
        d = 0.25
        same_sum = np.allclose(euler_to_matrix(ang + [d, 0.0, -d], seq), R, atol=1e-9)
        combination = "α + γ" if same_sum else "α − γ"
    measure = f"σ_min(J) = {sigma[-1]:.2f}, {cname} = {closeness:.2f}"
    if level == "locked":
        status = (
            f"GIMBAL LOCK at β = {np.degrees(beta):.0f}°: rings 1 and 2 coplanar, "
            f"only {combination} counts"
        )
    elif level == "near":
        status = f"near the gimbal lock ({lock_name})"
    else:
        status = f"three independent axes (the lock is at {lock_name})"
    readout = f"{status}; {measure}"
    return {
        "seq": seq,
        "angles": ang,
        "R": R,
        "frames": frames,
        "J": J,
        "sigma": sigma,
        "sigma_min": float(sigma[-1]),
        "closeness": float(closeness),
        "closeness_name": cname,
        "lock_betas": lock_betas,
        "lock_name": lock_name,
        "level": level,
        "locked": locked,
        "combination": combination,
        "status": status,
        "measure": measure,
        "readout": readout,
    }


def _sigma_min_curve(sq, n: int = 181) -> tuple[np.ndarray, np.ndarray]:
    lo, hi = _beta_range(sq)
    betas = np.linspace(lo, hi, n)
    ang = np.column_stack([np.zeros(n), betas, np.zeros(n)])
    # the singular values do not depend on α, γ, nor on the order of J's columns
    J = gimbal_map(ang, sq.name) if sq.intrinsic else gimbal_map(ang, sq.name[::-1].upper())
    return betas, np.linalg.svd(J, compute_uv=False)[:, -1]


def draw_euler_explorer(fig: Figure, state: dict) -> dict:
    """Draw :func:`euler_explorer_state` into an empty figure: gimbal, frame, lock readout.

    Left, the gimbal of :func:`plot_gimbal` (rings gid ``ring1`` … ``ring3``); middle, the body
    frame R bold over the world frame (tip dots gid ``body-x``, ``-y``, ``-z``); right, the
    smallest singular value of J against β, the locks marked and a marker (gid ``marker``) at
    the current β, the numbers (``state["measure"]``) above it; at the top, what they mean
    (``state["status"]``, gid ``readout``); red at the lock, orange near it.

    Returns
    -------
    dict
        ``"state"``, ``"rings"`` (three Line3D), ``"tips"`` (three Line3D), ``"marker"``
        (Line2D), ``"readout"`` (Text), ``"axes"`` (gimbal, frame, curve).

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import numpy as np, rotlib.plot as rp
    >>> from matplotlib.figure import Figure
    >>> drawn = rp.draw_euler_explorer(Figure(), rp.euler_explorer_state(np.radians([40, 0, 30])))
    >>> drawn["readout"].get_text()[:12]
    'GIMBAL LOCK '
    """
    sq = parse_sequence(state["seq"])
    ang, R = state["angles"], state["R"]
    # fixed margins, no layout engine: a constrained layout would double the drawing time
    gs = fig.add_gridspec(
        1,
        3,
        width_ratios=(1.0, 1.0, 0.95),
        left=0.0,
        right=0.985,
        bottom=0.15,
        top=0.84,
        wspace=0.12,
    )
    ax_g = fig.add_subplot(gs[0], projection="3d")
    ax_f = fig.add_subplot(gs[1], projection="3d")
    ax_s = fig.add_subplot(gs[2])
    degs = ", ".join(f"{n} = {np.degrees(x):.0f}°" for n, x in zip("αβγ", ang, strict=True))
    plot_gimbal(ang, state["seq"], ax=ax_g, titles=[f"'{state['seq']}': {degs}"])
    ax_g.title.set_fontsize(9)
    _bare(ax_g, 1.0)
    rings = [ln for ln in ax_g.lines if (ln.get_gid() or "").startswith("ring")]
    _bare(ax_f, 1.0)
    draw_frame(ax_f, None, labels=("x", "y", "z"), colors=_GREY, lw=1.0, alpha=0.8)
    draw_frame(ax_f, R, labels=("$X$", "$Y$", "$Z$"), lw=2.5)
    tips = _tips(ax_f, R, "body")
    ax_f.set_title("the body frame R", fontsize=9)
    betas, smin = _sigma_min_curve(sq)
    deg = np.degrees
    ax_s.plot(deg(betas), smin, color="0.3", lw=2.0, label="σ_min(J)")
    for b in state["lock_betas"]:
        ax_s.axvline(deg(b), color=PALETTE["vermillion"], lw=1.0, alpha=0.7, ls="--")
    color = _STATE_COLORS[state["level"]]
    (marker,) = ax_s.plot(
        [deg(ang[1])], [state["sigma_min"]], _STATE_MARKERS[state["level"]], ms=9, color=color
    )
    marker.set_gid("marker")
    lo, hi = deg(_beta_range(sq))
    ax_s.set_xlim(lo - 5, hi + 5)
    ax_s.set_ylim(0.0, 1.05)
    ax_s.set_xticks(np.linspace(lo, hi, 5))
    ax_s.set_xlabel("β (degrees)")
    ax_s.set_ylabel("smallest singular value of J")
    ax_s.grid(alpha=0.3)
    ax_s.set_title(state["measure"], fontsize=9, color=color)
    readout = fig.suptitle(state["status"], fontsize=10, color=color)
    readout.set_gid("readout")
    return {
        "state": state,
        "rings": rings,
        "tips": tips,
        "marker": marker,
        "readout": readout,
        "axes": (ax_g, ax_f, ax_s),
    }


def euler_explorer(seq: str = "ZXZ", angles: object = None) -> Explorer:
    r"""Sliders α, β, γ turning a gimbal and a frame, with the gimbal lock and a readout.

    Parameters
    ----------
    seq : str, default 'ZXZ'
        Any of the 12 proper Euler and Tait-Bryan sequences (upper case intrinsic; lower case
        extrinsic, drawn as the intrinsic gimbal with the angles reversed).
    angles : array_like, shape (3,), optional
        The start, in radians; default (40°, 50°, 30°).

    Returns
    -------
    Explorer
        Controls ``alpha``, ``gamma`` in degrees on [-180, 180] and ``beta`` on the range of
        :func:`rotlib.matrix_to_euler`, [0, 180] (proper Euler) or [-90, 90] (Tait-Bryan), so
        the locks are the ends (0 and 180) or the ends (±90). ``update(alpha=…, beta=…,
        gamma=…)`` (degrees) redraws with :func:`draw_euler_explorer`.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import rotlib.plot as rp
    >>> demo = rp.euler_explorer("ZXZ")
    >>> demo.controls["beta"].min, demo.controls["beta"].max
    (0.0, 180.0)
    >>> demo.update(beta=0.0)["state"]["level"]
    'locked'
    """
    import ipywidgets as widgets

    sq = parse_sequence(seq)
    ang = _DEFAULT_ANGLES if angles is None else _one_triple(angles)
    lo, hi = np.degrees(_beta_range(sq))
    deg = np.degrees(ang)
    controls = {
        "alpha": _slider(widgets, "α (°)", deg[0], -180.0, 180.0, 1.0),
        "beta": _slider(widgets, "β (°)", deg[1], lo, hi, 1.0),
        "gamma": _slider(widgets, "γ (°)", deg[2], -180.0, 180.0, 1.0),
    }

    def state(alpha, beta, gamma):
        return euler_explorer_state(np.radians([alpha, beta, gamma]), seq)

    lock = "β = 0° or 180°" if sq.proper else "β = ±90°"
    alt = (
        f"Explorer of the '{seq}' angles at α, β, γ = {deg[0]:.0f}°, {deg[1]:.0f}°, "
        f"{deg[2]:.0f}° (sliders in a live notebook): left the gimbal of three rings, middle the "
        f"body frame over the grey world frame, right the smallest singular value of the map "
        f"from angle rates to angular velocity against β, zero at the gimbal lock ({lock}), "
        f"with a marker at the current β and a readout of how close the lock is."
    )
    return Explorer(
        f"euler-{seq}", controls, state, draw_euler_explorer, figsize=(10.0, 3.8), alt=alt
    )


def _euler_path(sq, n: int) -> np.ndarray:
    """n angle triples: β from 50° (30° off the lock for Tait-Bryan) to the lock and back, α and
    γ turning a little; the middle frame is at the lock."""
    s = np.linspace(0.0, 1.0, n)
    lock = 0.0 if sq.proper else np.pi / 2
    start = np.radians(50.0) if sq.proper else np.radians(30.0)
    beta = lock + (start - lock) * np.abs(1.0 - 2.0 * s)
    alpha = np.radians(40.0) + np.radians(30.0) * np.sin(2.0 * np.pi * s)
    gamma = np.radians(30.0) - np.radians(40.0) * s
    return np.column_stack([alpha, beta, gamma])


def euler_animation(seq: str = "ZXZ", n_frames: int = 13, fps: float = 3.0, *, alt=None):
    r"""The Euler explorer without a kernel: β runs to the gimbal lock and back.

    An animation (HTML with its own slider and buttons) of :func:`draw_euler_explorer` along a
    path whose middle frame is at the lock (β = 0 for proper Euler, β = 90° for Tait-Bryan).

    Parameters
    ----------
    seq : str, default 'ZXZ'
    n_frames : int, default 13
        Odd numbers put one frame exactly at the lock.
    fps : float
        Frames per second when playing.
    alt : str, optional, keyword-only
        The text alternative (a sentence on what the animation shows); default one written for
        this animation, naming `seq` and where its lock is.

    Returns
    -------
    IPython.display.HTML
        Offline and deterministic (see the module docstring).

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import rotlib.plot as rp
    >>> html = rp.euler_animation("ZYX", n_frames=3).data
    >>> 'data-frames="3"' in html, "://" in html
    (True, False)
    """
    sq = parse_sequence(seq)
    n = _frame_count(n_frames)
    states = [euler_explorer_state(a, seq) for a in _euler_path(sq, n)]
    if alt is None:
        start, lock = ("50°", "β = 0°") if sq.proper else ("30°", "β = 90°")
        alt = (
            f"The '{seq}' gimbal (left), the body frame (middle) and the smallest singular value "
            f"of the map from angle rates to angular velocity against β (right), in {n} frames "
            f"as β runs from {start} to the gimbal lock at {lock} and back, α and γ turning a "
            f"little: at the lock rings 1 and 2 are coplanar, the smallest singular value falls "
            f"to zero and the readout above says GIMBAL LOCK."
        )
    return _animation(f"euler_{seq}", states, draw_euler_explorer, (8.0, 3.2), fps, alt=alt)


def _degrees(ang: np.ndarray) -> str:
    return ", ".join(f"{np.degrees(x):.0f}°" for x in ang)


def _sides_in_words(seq: str) -> str:
    """Which panel turns about which axes (an extrinsic `seq` is drawn on the left)."""
    twin = seq[::-1].swapcase()
    if parse_sequence(seq).intrinsic:
        return (
            f"on the left intrinsic about the moving axes, on the right the extrinsic '{twin}' "
            f"about the fixed axes with the angles in reverse order"
        )
    return (
        f"on the left extrinsic about the fixed axes, on the right the intrinsic '{twin}' about "
        f"the moving axes with the angles in reverse order"
    )


def _frame_count(n: object, least: int = 2) -> int:
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < least:
        raise ValueError(f"n_frames must be an integer >= {least}, got {n!r}")
    return int(n)


def euler_frame_strip(seq: str = "ZXZ", betas: object = None, alpha: float = 0.7, gamma=0.5):
    r"""Small multiples: the gimbal at a few β on the way to the lock, σ_min in each title.

    Parameters
    ----------
    seq : str, default 'ZXZ'
    betas : array_like, optional
        Middle angles in radians; default four steps to the lock (60°, 30°, 10°, 0° for proper
        Euler; 30°, 60°, 80°, 90° for Tait-Bryan).
    alpha, gamma : float
        The other two angles, radians.

    Returns
    -------
    fig, axes, states
        `states` are the :func:`euler_explorer_state` of the panels.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import rotlib.plot as rp
    >>> fig, axes, states = rp.euler_frame_strip("ZXZ")
    >>> [s["level"] for s in states]
    ['free', 'free', 'near', 'locked']
    """
    sq = parse_sequence(seq)
    if betas is None:
        betas = np.radians([60.0, 30.0, 10.0, 0.0] if sq.proper else [30.0, 60.0, 80.0, 90.0])
    bs = np.atleast_1d(np.asarray(betas, dtype=float))
    if bs.ndim != 1 or bs.size == 0:
        raise ValueError(f"betas must be a list of angles, got {betas!r}")
    ang = np.column_stack([np.full(bs.size, alpha), bs, np.full(bs.size, gamma)])
    states = [euler_explorer_state(a, seq) for a in ang]
    titles = []
    for s in states:
        word = {"locked": "locked", "near": "near the lock", "free": "free"}[s["level"]]
        titles.append(
            f"β = {np.degrees(s['angles'][1]):.0f}°: σ_min = {s['sigma_min']:.2f}\n{word}"
        )
    fig, axes = plot_gimbal(ang, seq, titles=titles, size=2.4)
    axes = list(np.atleast_1d(axes))
    for ax, s in zip(axes, states, strict=True):
        ax.title.set_color(_STATE_COLORS[s["level"]])
        _bare(ax, 1.0)
    return fig, axes, states


# --- 2. intrinsic and extrinsic, step by step -----------------------------------------------------


def intrinsic_extrinsic_state(angles: object, seq: str = "ZXZ", step: float = 3) -> dict:
    r"""The frames of the intrinsic construction and of the extrinsic one, after `step` steps.

    The intrinsic ``'ZXZ'`` with :math:`(\alpha, \beta, \gamma)` turns about the moving axes
    :math:`Z_0, X_1, Z_2`; the extrinsic ``'zxz'`` with :math:`(\gamma, \beta, \alpha)` turns
    about the fixed axes z, x, z, in the reverse order of the angles. After three steps both give
    ``euler_to_matrix(angles, seq)``; in between their frames differ.

    Parameters
    ----------
    angles : array_like, shape (3,)
        :math:`(\alpha, \beta, \gamma)` of `seq`, radians.
    seq : str
        Any of the 24 sequences; the other side is ``seq[::-1].swapcase()`` with the angles
        reversed (an extrinsic `seq` is drawn on the left, its intrinsic twin on the right).
    step : float in [0, 3]
        Steps done; a fraction turns the next step part of the way (for the animation).

    Returns
    -------
    dict
        ``"step"``; ``"sides"``: two dicts (left, right) with ``"seq"``, ``"angles"``,
        ``"names"`` (the lecture's letters of the angles in the order applied), ``"frames"``
        and ``"axes"`` of :func:`euler_step_frames`, ``"frame"`` (the frame after `step` steps),
        ``"before"`` (the frame before the current step), ``"active"`` (the index of the step
        being made or last made, None at step 0) and ``"turned"`` (its angle so far);
        ``"same"``: whether the two frames agree (at step 3 always).

    Examples
    --------
    >>> import numpy as np, rotlib as rl, rotlib.plot as rp
    >>> a = np.radians([50, 40, 35])
    >>> s = rp.intrinsic_extrinsic_state(a, "ZXZ", step=3)
    >>> s["sides"][1]["seq"], s["same"], bool(np.allclose(s["sides"][1]["frame"],
    ...                                                   rl.euler_to_matrix(a, "ZXZ")))
    ('zxz', True, True)
    >>> rp.intrinsic_extrinsic_state(a, "ZXZ", step=1)["same"]
    False
    """
    parse_sequence(seq)
    ang = _one_triple(angles)
    st = float(step)
    if not 0.0 <= st <= 3.0:
        raise ValueError(f"step must be in [0, 3], got {step!r}")
    done = int(np.floor(st))
    frac = st - done
    sides = []
    letters = ("α", "β", "γ")
    for s, a, names in ((seq, ang, letters), (seq[::-1].swapcase(), ang[::-1], letters[::-1])):
        frames, axes = euler_step_frames(a, s)
        if frac > 0.0:  # part of step done + 1: R(f θ, axis) applied to the frame before it
            k, turned = done, frac * a[done]
            frame = axis_angle_to_matrix(axes[k], turned) @ frames[k]
        else:
            k = done - 1 if done > 0 else None
            turned = a[k] if k is not None else 0.0
            frame = frames[done]
        before = frames[k] if k is not None else frames[0]
        sides.append(
            {
                "seq": s,
                "angles": a,
                "names": names,
                "frames": frames,
                "axes": axes,
                "frame": frame,
                "before": before,
                "active": k,
                "turned": float(turned),
            }
        )
    same = bool(np.allclose(sides[0]["frame"], sides[1]["frame"], atol=1e-12))
    return {"step": st, "sides": sides, "same": same}


def _draw_step_panel(ax, side: dict, step: float) -> dict:
    sq = parse_sequence(side["seq"])
    _bare(ax, 1.0, zoom=1.6, lift=0.45)
    draw_frame(ax, None, labels=("x", "y", "z"), colors=_GREY, lw=1.0, alpha=0.7)
    k = side["active"]
    if k is not None:
        u = side["axes"][k]
        color = AXIS_COLORS[sq.axes[k]]
        (line,) = ax.plot(
            *np.array([-0.5 * u, 1.1 * u]).T, color=color, lw=7, alpha=0.3, solid_capstyle="round"
        )
        line.set_gid("rotation-axis")
        ax.text(*(-0.62 * u), f"${_axis_name(sq, k)}$", color=color, fontsize=10)
        draw_frame(ax, side["before"], labels=None, lw=1.2, alpha=0.35, linestyle="--")
        other = (sq.axes[k] + 1) % 3
        start = side["before"][:, other] if sq.intrinsic else np.eye(3)[:, other]
        if abs(side["turned"]) > 1e-6:
            draw_arc(ax, u, 0.55 * start, side["turned"], color="k", lw=1.5)
    shown = int(np.ceil(step)) if step > 0 else 0
    draw_frame(ax, side["frame"], labels=_frame_labels(shown, sq.intrinsic), lw=2.5)
    tips = _tips(ax, side["frame"], "frame")
    kind = "intrinsic: moving axes" if sq.intrinsic else "extrinsic: fixed axes"
    if k is None:
        what = "start: $X_0Y_0Z_0 = xyz$"
    else:
        deg = np.degrees(side["angles"][k])
        what = f"step {k + 1}: {side['names'][k]} = {deg:.0f}° about ${_axis_name(sq, k)}$"
    ax.set_title(f"'{side['seq']}' ({kind})\n{what}", fontsize=10)
    return {"tips": tips}


def draw_intrinsic_extrinsic(fig: Figure, state: dict) -> dict:
    """Draw :func:`intrinsic_extrinsic_state`: two panels side by side, and what they share.

    Each panel shows the world frame grey, the frame before the current step dashed, the step's
    axis as a thick translucent line (gid ``rotation-axis``) with the arc turned so far, and the
    frame after it bold (tip dots gid ``frame-x``, ``-y``, ``-z``). The line below (gid
    ``verdict``) says whether the two frames agree.

    Returns
    -------
    dict
        ``"state"``, ``"tips"`` (two lists of three Line3D: left, right), ``"verdict"`` (Text),
        ``"axes"``.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import numpy as np, rotlib.plot as rp
    >>> from matplotlib.figure import Figure
    >>> s = rp.intrinsic_extrinsic_state(np.radians([50, 40, 35]), "ZXZ", 3)
    >>> rp.draw_intrinsic_extrinsic(Figure(), s)["verdict"].get_text()[:15]
    'the same frame:'
    """
    gs = fig.add_gridspec(1, 2, left=0.0, right=1.0, bottom=0.12, top=0.84, wspace=0.02)
    ax_l = fig.add_subplot(gs[0], projection="3d")
    ax_r = fig.add_subplot(gs[1], projection="3d")
    left = _draw_step_panel(ax_l, state["sides"][0], state["step"])
    right = _draw_step_panel(ax_r, state["sides"][1], state["step"])
    s0, s1 = (side["seq"] for side in state["sides"])
    if state["step"] >= 3.0:
        text, color = (
            f"the same frame: '{s0}' with (α, β, γ) = '{s1}' with (γ, β, α)",
            PALETTE["bluish green"],
        )
    elif state["step"] == 0.0:
        text, color = "both start at the world frame xyz", "0.3"
    elif state["same"]:
        text, color = "the frames agree here (not in general)", "0.3"
    else:
        text, color = "in between, the two frames differ; they meet at step 3", "0.3"
    verdict = fig.supxlabel(text, fontsize=10, color=color)
    verdict.set_gid("verdict")
    return {
        "state": state,
        "tips": [left["tips"], right["tips"]],
        "verdict": verdict,
        "axes": (ax_l, ax_r),
    }


def intrinsic_extrinsic_stepper(angles: object = None, seq: str = "ZXZ") -> Explorer:
    r"""A step slider 0 … 3: intrinsic about the moving axes beside extrinsic about the fixed ones.

    Parameters
    ----------
    angles : array_like, shape (3,), optional
        :math:`(\alpha, \beta, \gamma)` in radians; default (50°, 40°, 35°), notebook 02's.
    seq : str, default 'ZXZ'

    Returns
    -------
    Explorer
        One control, ``step`` (an integer slider 0 … 3); ``update(step=…)`` redraws with
        :func:`draw_intrinsic_extrinsic`.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import rotlib.plot as rp
    >>> demo = rp.intrinsic_extrinsic_stepper()
    >>> demo.controls["step"].max, demo.update(step=3)["state"]["same"]
    (3, True)
    """
    import ipywidgets as widgets

    ang = np.radians([50.0, 40.0, 35.0]) if angles is None else _one_triple(angles)
    parse_sequence(seq)
    step = widgets.IntSlider(
        value=0,
        min=0,
        max=3,
        step=1,
        description="step",
        continuous_update=False,
        style={"description_width": "3.5em"},
    )

    def state(step):
        return intrinsic_extrinsic_state(ang, seq, step)

    alt = (
        f"Stepper (a step slider 0 to 3 in a live notebook) at step 0: two panels show the world "
        f"frame xyz from which '{seq}' with (α, β, γ) = ({_degrees(ang)}) is built step by step, "
        f"{_sides_in_words(seq)}; after the third step both panels show the same frame."
    )
    return Explorer(
        f"steps-{seq}",
        {"step": step},
        state,
        draw_intrinsic_extrinsic,
        figsize=(8.0, 3.6),
        alt=alt,
    )


def intrinsic_extrinsic_animation(
    angles: object = None,
    seq: str = "ZXZ",
    frames_per_step: int = 3,
    fps: float = 3.0,
    dpi: float = ANIMATION_DPI,
    *,
    alt=None,
):
    r"""The stepper without a kernel: the three steps on both sides, turned gradually.

    ``3 * frames_per_step + 2`` frames: the start, each step in `frames_per_step` parts, and
    the end held once more. `dpi` sets the frames' resolution: the picture is 7.2 × 3.3 inches,
    so 120 gives 864 × 396 pixels, large enough to read on a slide. `alt` (keyword-only) is the
    text alternative; by default one written for this animation.

    Returns
    -------
    IPython.display.HTML

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import rotlib.plot as rp
    >>> html = rp.intrinsic_extrinsic_animation(frames_per_step=1).data
    >>> 'data-frames="5"' in html
    True
    """
    if isinstance(dpi, bool) or not isinstance(dpi, (int, float)) or not 20 <= dpi <= 300:
        raise ValueError(f"dpi must be a number in [20, 300], got {dpi!r}")
    ang = np.radians([50.0, 40.0, 35.0]) if angles is None else _one_triple(angles)
    m = _frame_count(frames_per_step, 1)
    steps = list(np.linspace(0.0, 3.0, 3 * m + 1)) + [3.0]
    states = [intrinsic_extrinsic_state(ang, seq, s) for s in steps]
    if alt is None:
        alt = (
            f"Two frames built side by side from the world frame xyz in {len(states)} frames: "
            f"'{seq}' with (α, β, γ) = ({_degrees(ang)}), {_sides_in_words(seq)}; each step "
            f"turns gradually about its axis, drawn as a thick line with the arc turned so far "
            f"and the frame before it dashed; in between the two frames differ, after the third "
            f"step they are the same frame."
        )
    return _animation(
        f"steps_{seq}", states, draw_intrinsic_extrinsic, (7.2, 3.3), fps, dpi, alt=alt
    )


def intrinsic_extrinsic_frame_strip(angles: object = None, seq: str = "ZXZ", size: float = 2.2):
    """Small multiples: steps 0 … 3 in columns, the intrinsic and the extrinsic row.

    Returns
    -------
    fig, axes, states
        `axes` is a (2, 4) array of 3-D Axes; `states` the four
        :func:`intrinsic_extrinsic_state`.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import rotlib.plot as rp
    >>> fig, axes, states = rp.intrinsic_extrinsic_frame_strip()
    >>> axes.shape, [s["same"] for s in states]
    ((2, 4), [True, False, False, True])
    """
    ang = np.radians([50.0, 40.0, 35.0]) if angles is None else _one_triple(angles)
    states = [intrinsic_extrinsic_state(ang, seq, k) for k in range(4)]
    fig = plt.figure(figsize=(4 * size, 2 * size + 0.2), layout="constrained")
    axes = np.empty((2, 4), dtype=object)
    for col, st in enumerate(states):
        for row in range(2):
            ax = fig.add_subplot(2, 4, row * 4 + col + 1, projection="3d")
            _draw_step_panel(ax, st["sides"][row], st["step"])
            ax.title.set_fontsize(8)
            axes[row, col] = ax
    return fig, axes, states


# --- 3. slerp explorer ----------------------------------------------------------------------------

SLERP_EXPLORER_SCHEMES = ("lerp", "nlerp", "slerp", "axis-angle lerp", "axis-angle slerp")
_LERP_STYLE = {"color": PALETTE["vermillion"], "ls": ":", "marker": "v"}


def _style(name: str) -> dict:
    return _LERP_STYLE if name == "lerp" else INTERPOLATION_SCHEME_STYLES[name]


def _scheme_quaternions(q0: Quaternion, q1: Quaternion, t: np.ndarray) -> dict:
    """The five schemes at the parameters t; lerp normalised (the same rotation as the chord)."""
    paths = interpolation_scheme_paths(q0, q1, t)
    chord = lerp(q0, q1, t)
    out = {"lerp": chord.normalized()}
    out.update({name: paths[name] for name in SLERP_EXPLORER_SCHEMES[1:]})
    return out


def slerp_explorer_state(q0: Quaternion, q1: Quaternion, t: float, n: int = 101) -> dict:
    r"""The numbers behind :func:`slerp_explorer`: the five schemes at t and their speeds.

    Parameters
    ----------
    q0, q1 : Quaternion
        Unit quaternions, one each.
    t : float in [0, 1]
    n : int
        Samples of t for the angular-speed curves.

    Returns
    -------
    dict
        ``"t"``; ``"quaternions"`` and ``"matrices"``: scheme -> the rotation at t (lerp
        normalised for drawing: :math:`(1-t)q_0 + tq_1` over its length, which does not flip
        :math:`q_1` when :math:`q_0\cdot q_1 < 0`, unlike nlerp); ``"lerp_norm"``
        :math:`|(1-t)q_0 + tq_1|`; ``"t_mid"`` (n - 1,) and ``"speeds"`` (scheme -> (n - 1,)),
        the angular speeds by finite differences; ``"marker_speed"``: scheme -> the speed at t
        (interpolated); ``"q0"``, ``"q1"``.

    Examples
    --------
    >>> import numpy as np, rotlib as rl, rotlib.plot as rp
    >>> q1 = rl.Quaternion.from_axis_angle([0, 0, 1], np.pi / 2)
    >>> s = rp.slerp_explorer_state(rl.Quaternion.identity(), q1, 0.5)
    >>> round(float(s["marker_speed"]["slerp"]), 6), round(float(s["lerp_norm"]), 6)
    (1.570796, 0.92388)
    """
    q0, q1 = _one_unit(q0, "q0"), _one_unit(q1, "q1")
    tt = float(t)
    if not 0.0 <= tt <= 1.0:
        raise ValueError(f"t must be in [0, 1], got {t!r}")
    at_t = _scheme_quaternions(q0, q1, np.array([tt]))
    grid = np.linspace(0.0, 1.0, int(n))
    paths = _scheme_quaternions(q0, q1, grid)
    dt = grid[1] - grid[0]
    t_mid = 0.5 * (grid[1:] + grid[:-1])
    speeds = {name: q[1:].angle_to(q[:-1]) / dt for name, q in paths.items()}
    return {
        "t": tt,
        "q0": q0,
        "q1": q1,
        "quaternions": {name: q[0] for name, q in at_t.items()},
        "matrices": {name: q[0].to_matrix() for name, q in at_t.items()},
        "lerp_norm": float(lerp(q0, q1, tt).norm()),
        "t_mid": t_mid,
        "speeds": speeds,
        "marker_speed": {name: float(np.interp(tt, t_mid, w)) for name, w in speeds.items()},
    }


def draw_slerp_explorer(fig: Figure, state: dict) -> dict:
    """Draw :func:`slerp_explorer_state`: one small 3-D panel per scheme, the speeds below.

    Each panel shows the start and end frames faint, the aircraft and the frame at t bold (tip
    dots gid ``<scheme>-x``, ``-y``, ``-z``). Below, the angular speed of each scheme over t,
    a vertical line at t (gid ``t-line``) and a marker on each curve (gid ``marker-<scheme>``).

    Returns
    -------
    dict
        ``"state"``, ``"tips"`` (scheme -> three Line3D), ``"markers"`` (scheme -> Line2D),
        ``"t_line"``, ``"axes"`` (the five 3-D Axes and the speed Axes).

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import numpy as np, rotlib as rl, rotlib.plot as rp
    >>> from matplotlib.figure import Figure
    >>> q1 = rl.Quaternion.from_axis_angle([0, 0, 1], np.pi / 2)
    >>> s = rp.slerp_explorer_state(rl.Quaternion.identity(), q1, 0.25)
    >>> sorted(rp.draw_slerp_explorer(Figure(), s)["markers"])[:2]
    ['axis-angle lerp', 'axis-angle slerp']
    """
    names = SLERP_EXPLORER_SCHEMES
    gs = fig.add_gridspec(
        2,
        len(names),
        height_ratios=(1.3, 1.0),
        left=0.085,
        right=0.975,
        bottom=0.11,
        top=0.9,
        hspace=0.3,
        wspace=0.04,
    )
    R0 = state["q0"].to_matrix()
    tips, axes3d = {}, []
    for c, name in enumerate(names):
        ax = fig.add_subplot(gs[0, c], projection="3d")
        _bare(ax, 0.85, elev=20, azim=-60, zoom=1.5)
        R = state["matrices"][name]
        draw_frame(ax, R0, labels=None, lw=1.0, alpha=0.35, linestyle="--")
        draw_aircraft(ax, R, scale=0.55)
        draw_frame(ax, R, scale=0.8, labels=None, lw=2.2)
        tips[name] = _tips(ax, 0.8 * R, name)
        title = name if name != "lerp" else f"lerp (normalised)\n|q| = {state['lerp_norm']:.2f}"
        ax.set_title(title, fontsize=8.5, color=_style(name)["color"])
        axes3d.append(ax)
    ax_w = fig.add_subplot(gs[1, :])
    markers = {}
    for name in names:
        st = _style(name)
        ax_w.plot(state["t_mid"], state["speeds"][name], color=st["color"], ls=st["ls"], lw=2.0)
    for name in names:
        st = _style(name)
        (m,) = ax_w.plot(
            [state["t"]],
            [state["marker_speed"][name]],
            st["marker"],
            color=st["color"],
            ms=8,
            mec="k",
            label=name,
        )
        m.set_gid(f"marker-{name}")
        markers[name] = m
    t_line = ax_w.axvline(state["t"], color="0.4", lw=1.0)
    t_line.set_gid("t-line")
    ax_w.set_xlim(0.0, 1.0)
    ax_w.set_ylim(0.0, 1.15 * max(w.max() for w in state["speeds"].values()))
    ax_w.set_xlabel("t")
    ax_w.set_ylabel("rad / unit t")
    ax_w.grid(alpha=0.3)
    ax_w.legend(fontsize=7.5, loc="lower center", ncol=5)
    ax_w.set_title(
        f"t = {state['t']:.2f}; above, dashed, the start $q_0$; below, the angular speeds",
        fontsize=9,
    )
    return {
        "state": state,
        "tips": tips,
        "markers": markers,
        "t_line": t_line,
        "axes": (*axes3d, ax_w),
    }


def _default_pair() -> tuple[Quaternion, Quaternion]:
    """Notebook 07's two rotations: ZYX angles (10°, −20°, 20°) and (120°, 50°, −100°)."""
    return (
        Quaternion.from_euler(np.radians([10.0, -20.0, 20.0]), "ZYX"),
        Quaternion.from_euler(np.radians([120.0, 50.0, -100.0]), "ZYX"),
    )


def slerp_explorer(q0: Quaternion | None = None, q1: Quaternion | None = None, t: float = 0.3):
    r"""A t slider comparing lerp, nlerp, slerp and the axis-angle lerp and slerp of notebook 04.

    Parameters
    ----------
    q0, q1 : Quaternion, optional
        Default notebook 07's pair, ZYX angles (10°, −20°, 20°) and (120°, 50°, −100°).
    t : float
        The start value of the slider.

    Returns
    -------
    Explorer
        One control, ``t`` on [0, 1] in steps of 0.01; ``update(t=…)`` redraws with
        :func:`draw_slerp_explorer`.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import numpy as np, rotlib as rl, rotlib.plot as rp
    >>> demo = rp.slerp_explorer()
    >>> drawn = demo.update(t=0.5)
    >>> q0, q1 = rp.demos._default_pair()
    >>> bool(np.allclose(drawn["state"]["matrices"]["slerp"], rl.slerp(q0, q1, 0.5).to_matrix()))
    True
    """
    import ipywidgets as widgets

    if q0 is None or q1 is None:
        d0, d1 = _default_pair()
        q0 = d0 if q0 is None else q0
        q1 = d1 if q1 is None else q1
    q0, q1 = _one_unit(q0, "q0"), _one_unit(q1, "q1")
    control = _slider(widgets, "t", t, 0.0, 1.0, 0.01, fmt=".2f")
    control.layout.width = "60%"

    def state(t):
        return slerp_explorer_state(q0, q1, t)

    alt = (
        f"Explorer of five interpolations between two rotations at t = {control.value:.2f} (a t "
        "slider in a live notebook): above, lerp (normalised), nlerp, slerp, axis-angle lerp and "
        "axis-angle slerp each as an aircraft and its frame, the start frame dashed; below, each "
        "one's angular speed against t, with a marker on every curve at the current t: slerp's "
        "speed is constant, the others' vary."
    )
    return Explorer(
        "slerp", {"t": control}, state, draw_slerp_explorer, figsize=(9.6, 4.2), alt=alt
    )


def slerp_animation(
    q0: Quaternion | None = None,
    q1: Quaternion | None = None,
    n_frames: int = 13,
    fps=3.0,
    *,
    alt=None,
):
    r"""The slerp explorer without a kernel: t from 0 to 1 in `n_frames` equal steps.

    `alt` (keyword-only) is the text alternative; by default one written for this animation.

    Returns
    -------
    IPython.display.HTML

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import rotlib.plot as rp
    >>> 'data-frames="2"' in rp.slerp_animation(n_frames=2).data
    True
    """
    if q0 is None or q1 is None:
        d0, d1 = _default_pair()
        q0 = d0 if q0 is None else q0
        q1 = d1 if q1 is None else q1
    n = _frame_count(n_frames)
    states = [slerp_explorer_state(q0, q1, t) for t in np.linspace(0.0, 1.0, n)]
    if alt is None:
        alt = (
            f"Five interpolations from q0 to q1 as t runs from 0 to 1 in {n} frames: above, lerp "
            "(normalised), nlerp, slerp, axis-angle lerp and axis-angle slerp each as an aircraft "
            "and its frame turning from the dashed start frame to the end; below, each one's "
            "angular speed against t, with a marker on every curve moving with t: slerp's speed "
            "is constant, the others' vary."
        )
    return _animation("slerp", states, draw_slerp_explorer, (8.0, 3.6), fps, alt=alt)


# --- 4. integrator explorer -----------------------------------------------------------------------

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
