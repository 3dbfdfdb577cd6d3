r"""The machinery of the interactive demonstrations: the widget, and its kernel-free form.

The demonstrations themselves live in their notebooks' modules: :func:`euler_explorer`,
:func:`euler_animation`, :func:`intrinsic_extrinsic_stepper` and
:func:`intrinsic_extrinsic_animation` in :mod:`rotlib.plot.euler` (notebooks 02, 03);
:func:`slerp_explorer` and :func:`slerp_animation` in :mod:`rotlib.plot.interpolation` (07);
:func:`integrator_explorer` and :func:`integrator_animation` in :mod:`rotlib.plot.derivative`
(08). This module holds only what they share, and nothing here knows about rotations.

Each demonstration is built in three layers, so that its figure can be tested without a browser:

1. a pure *state* function (``euler_explorer_state``, ...): numbers only, no drawing;
2. a *draw* function (``draw_euler_explorer``, ...) that draws a state into an empty
   matplotlib ``Figure`` and returns what it drew (the artists and the data behind them);
3. an :class:`Explorer`: the sliders, wired with ``observe`` to :meth:`Explorer.update`, which
   computes the state, redraws the figure and shows it as a PNG in an ``ipywidgets.Image``. This
   works with ``%matplotlib inline`` (no ipympl), and the figure is not a pyplot figure, so
   ``plt.show()`` never prints it a second time.

An :class:`Explorer` displays as the live widget in JupyterLab; the same output also carries a
static PNG of its first figure, which GitHub, nbviewer, nbconvert's exports and any front end
without a widget manager show instead.

The **kernel-free forms** play in a slideshow and in an exported page without a kernel:
``*_animation(...)`` returns an ``IPython.display.HTML`` made by :func:`_animation` with
matplotlib's ``FuncAnimation.to_jshtml()`` (its own slider and play buttons, the frames embedded
as PNG). The HTML is made offline and deterministic: the link to Font Awesome on a CDN that
matplotlib puts in is removed and the buttons get plain-text symbols, the random element id
becomes one derived from the demonstration's name and its frames, the frames are reduced to a
palette of 128 colours (about a third of the size) and the first frame is also the ``<img>``'s
``src``, so the figure shows even where scripts do not run. It is accessible too: each animation
function writes a text alternative (its keyword-only ``alt`` replaces it), which is the
``<img>``'s ``alt`` and the description of the wrapper ``<div role="group">`` (a visually hidden
``<p class="rotlib-alt">``); the frame slider is named :data:`SLIDER_LABEL`, every button keeps
its name. An :class:`Explorer`'s static PNG carries its own ``alt`` in the output's metadata.
"""

from __future__ import annotations

import base64
import hashlib
import html as _html
import io
import re
from collections.abc import Callable

import numpy as np
from matplotlib.figure import Figure

from .core import alt_text_problem

__all__ = ["Explorer"]

ANIMATION_DPI = 80
"""Resolution of the animations' frames (dots per inch)."""

ANIMATION_COLORS = 128
"""Palette size of the animations' frames (line drawings lose nothing visible)."""

SLIDER_LABEL = "frame of the animation"
"""The accessible name of the animations' frame slider (matplotlib leaves it unlabelled)."""
_HIDDEN = (
    "position:absolute;width:1px;height:1px;margin:-1px;padding:0;overflow:hidden;"
    "clip:rect(0,0,0,0);white-space:nowrap;border:0"
)
"""Visually hidden, read by screen readers: the text alternative takes no room on a slide."""


def _checked_alt(alt: str, what: str) -> str:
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


def _frame_count(n: int, least: int = 2) -> int:
    """`n`, the number of frames of an animation, checked: an integer of at least `least`."""
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < least:
        raise ValueError(f"n_frames must be an integer >= {least}, got {n!r}")
    return int(n)
