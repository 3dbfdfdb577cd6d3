"""Every figure of rotlib.plot draws in the Okabe-Ito palette and greys, and never by colour alone.

Each public figure function is drawn with small arguments under Agg; the colours of its lines,
collections, patches and texts must be palette colours (``rp.PALETTE``, the cell tints
``rp.PALETTE_LIGHT``) or greys, a colour map only a colour-vision-safe one; and in every Axes the
curves a legend names differ pairwise in line style or marker, not in colour alone. A scan of the
source keeps matplotlib's colour names ("tab:red", "C0") out of rotlib/plot.
"""

from __future__ import annotations

import itertools
import re
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest
from matplotlib.colors import to_rgba, to_rgba_array
from matplotlib.container import BarContainer
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Patch

import rotlib as rl
import rotlib.plot as rp

PLOT_DIR = Path(rp.__file__).resolve().parent
ALLOWED = [to_rgba(c)[:3] for c in (*rp.PALETTE.values(), *rp.PALETTE_LIGHT.values())]
SAFE_CMAPS = {"viridis", "cividis"}  # perceptually uniform, readable with every common CVD

ANG = np.radians([50.0, 40.0, 35.0])
R = rl.euler_to_matrix(ANG, "ZXZ")
Q0 = rl.Quaternion.from_euler(np.radians([10.0, -20.0, 20.0]), "ZYX")
Q1 = rl.Quaternion.from_euler(np.radians([120.0, 50.0, -100.0]), "ZYX")
A, PHI, B, PSI = [0.0, 0.0, 1.0], 0.4, [1.0, 0.0, 0.0], 1.2
OMEGA = np.array([0.0, 0.35, 1.0])


def _ax3d():
    return plt.figure().add_subplot(projection="3d")


def _integration_errors():
    exact = lambda t: rl.Quaternion.from_axis_angle(  # noqa: E731
        np.broadcast_to([0.0, 0.0, 1.0], np.shape(t) + (3,)), np.asarray(t)
    )
    methods = {"Euler": ("euler", False), "RK4": ("rk4", False), "exp": ("exp", False)}
    return rp.derivative_integration_errors(
        rl.Quaternion.identity(), lambda t: [0.0, 0.0, 1.0], exact, 1.0, (4, 8), methods
    )


def _explorer(draw, state):
    fig = Figure()
    draw(fig, state)
    return fig


# name -> a call drawing that figure; what it returns is searched for figures besides pyplot's
CASES = {
    "new_axes": lambda: rp.new_axes(2, titles=["a", "b"]),
    "draw_frame": lambda: rp.draw_frame(_ax3d(), R),
    "draw_frames": lambda: rp.draw_frames(_ax3d(), np.stack([R, R.T]), labels=[None, None]),
    "draw_vector": lambda: rp.draw_vector(_ax3d(), [1.0, 0.0, 0.0], label="$v$"),
    "draw_arc": lambda: rp.draw_arc(_ax3d(), [0.0, 0.0, 1.0], [1.0, 0.0, 0.0], 1.0),
    "plot_speed": lambda: rp.plot_speed(
        np.linspace(0, 1, 5), {"a": np.ones(5), "b": np.zeros(5), "c": np.full(5, 0.5)}
    ),
    "plot_body_coordinates": lambda: rp.plot_body_coordinates(R, [0.5, 0.3, 0.8]),
    "plot_columns_vs_rows": lambda: rp.plot_columns_vs_rows(R),
    "plot_frame_in_world": lambda: rp.plot_frame_in_world(R, title="T"),
    "plot_two_orders": lambda: rp.plot_two_orders(rl.rot_x(0.5), rl.rot_y(0.7)),
    "plot_euler_steps": lambda: rp.plot_euler_steps(ANG, "ZXZ"),
    "plot_gimbal": lambda: rp.plot_gimbal(ANG, "ZXZ"),
    "draw_aircraft": lambda: rp.draw_aircraft(_ax3d(), R),
    "draw_gimbal": lambda: rp.draw_gimbal(_ax3d(), ANG, "ZYX", names=("a", "b", "c")),
    "draw_line_of_nodes": lambda: rp.draw_line_of_nodes(_ax3d(), ANG, "ZYX"),
    "plot_gimbal_lock": lambda: rp.plot_gimbal_lock(0.6, 0.4, 0.45),
    "plot_gimbal_singular_values": lambda: rp.plot_gimbal_singular_values("ZYX", n=61),
    "plot_line_of_nodes": lambda: rp.plot_line_of_nodes(ANG, "ZYX"),
    "plot_tait_bryan_conventions": lambda: rp.plot_tait_bryan_conventions(ANG),
    "plot_yaw_pitch_roll": lambda: rp.plot_yaw_pitch_roll(0.6, 0.4, 0.3),
    "plot_axis_paths": lambda: rp.plot_axis_paths(A, PHI, B, PSI, n=5),
    "plot_euler_sphere_construction": lambda: rp.plot_euler_sphere_construction(
        rl.axis_angle_to_matrix([0.25, -0.15, 1.0], np.radians(110.0)), green_normal=[1, 0, 0.3]
    ),
    "plot_interpolation_speeds": lambda: rp.plot_interpolation_speeds(A, PHI, B, PSI, n=21),
    "plot_rodrigues": lambda: rp.plot_rodrigues([0.9, 0.2, 0.5], [0.0, 0.0, 1.0], 1.0),
    "plot_trace_formula_error": lambda: rp.plot_trace_formula_error(n=20),
    "plot_vector_slerp": lambda: rp.plot_vector_slerp([1.0, 0.0, 0.0], [0.0, 1.0, 0.3], 0.4),
    "plot_left_right_matrices": lambda: rp.plot_left_right_matrices(),
    "plot_unit_products": lambda: rp.plot_unit_products(),
    "plot_double_cover": lambda: rp.plot_double_cover(n=73),
    "plot_half_angle": lambda: rp.plot_half_angle([0.9, 0.0, 0.5], [0, 0, 1], 0.6),
    "plot_quaternion_from_matrix_error": lambda: rp.plot_quaternion_from_matrix_error(n=21),
    "plot_body_axis_travel": lambda: rp.plot_body_axis_travel(Q0, Q1, n=5),
    "plot_lerp_chord": lambda: rp.plot_lerp_chord(np.pi / 2, n=5),
    "plot_scheme_frame_strip": lambda: rp.plot_scheme_frame_strip(Q0, Q1, ts=(0.0, 1.0)),
    "plot_scheme_speeds": lambda: rp.plot_scheme_speeds(Q0, Q1, n=21),
    "plot_short_and_long_way": lambda: rp.plot_short_and_long_way(Q0, -Q1, n=21),
    "plot_integration_errors": lambda: rp.plot_integration_errors(
        _integration_errors(), {"Euler": 1.0, "RK4": 4.0}
    ),
    "plot_norm_drift": lambda: rp.plot_norm_drift(
        np.linspace(0, 1, 5),
        {"Euler": 1 + np.linspace(0, 1, 5), "exp": np.ones(5), "other": 1 + np.arange(5.0)},
    ),
    "plot_spinning_frame": lambda: rp.plot_spinning_frame(Q0, OMEGA, 1.6, n_ghosts=2),
    "plot_breaking_points": lambda: rp.plot_breaking_points(n=61),
    "plot_composition_drift": lambda: rp.plot_composition_drift(
        rp.composition_drift(n_steps=20, chains=2, rng=3, checkpoints=2)
    ),
    "plot_interpolation_by_representation": lambda: rp.plot_interpolation_by_representation(
        [0, 0.5, 0], [1, 0.7, 0.5], n=21
    ),
    "plot_operation_costs": lambda: rp.plot_operation_costs(
        {"compose": {"mul": 16, "add": 12, "trig": 1}, "rotate": {"mul": 9, "sqrt": 1, "div": 2}}
    ),
    "draw_euler_explorer": lambda: [
        _explorer(rp.draw_euler_explorer, rp.euler_explorer_state(np.radians(a), s))
        for a, s in (([40, 0, 30], "ZXZ"), ([40, 8, 30], "ZXZ"), ([40, 30, 30], "ZYX"))
    ],
    "draw_intrinsic_extrinsic": lambda: [
        _explorer(rp.draw_intrinsic_extrinsic, rp.intrinsic_extrinsic_state(ANG, "ZXZ", step))
        for step in (0, 1.5, 3)
    ],
    "draw_slerp_explorer": lambda: _explorer(
        rp.draw_slerp_explorer, rp.slerp_explorer_state(Q0, Q1, 0.3, n=21)
    ),
    "draw_integrator_explorer": lambda: _explorer(
        rp.draw_integrator_explorer, rp.integrator_explorer_state(8, steps=(4, 8, 16))
    ),
    "euler_frame_strip": lambda: rp.euler_frame_strip("ZXZ"),
    "intrinsic_extrinsic_frame_strip": lambda: rp.intrinsic_extrinsic_frame_strip(ANG, "ZYX"),
}


@pytest.fixture(autouse=True)
def _close_figures():
    plt.close("all")
    yield
    plt.close("all")


def test_every_public_figure_function_is_checked():
    drawing = {
        name
        for name in rp.__all__
        if name.startswith(("plot_", "draw_", "new_axes")) or name.endswith("_frame_strip")
    }
    assert drawing - set(CASES) == set(), "add these figures to CASES"
    assert set(CASES) - drawing == set()


def _figures(made) -> list[Figure]:
    """pyplot's open figures and the Figures in what the call returned."""
    found = [plt.figure(n) for n in plt.get_fignums()]
    stack = [made]
    while stack:
        x = stack.pop()
        if isinstance(x, Figure) and x not in found:
            found.append(x)
        elif isinstance(x, (list, tuple)):
            stack.extend(x)
    return found


def _rgba(c) -> list:
    if c is None or (isinstance(c, str) and c.lower() == "none"):
        return []
    return [tuple(x) for x in to_rgba_array(c)]


def _texts(fig: Figure) -> list:
    out = list(fig.texts)
    for extra in ("_suptitle", "_supxlabel", "_supylabel"):
        if getattr(fig, extra, None) is not None:
            out.append(getattr(fig, extra))
    for ax in fig.axes:
        out += list(ax.texts) + [ax.title, ax._left_title, ax._right_title]
        out += [ax.xaxis.label, ax.yaxis.label]
        if hasattr(ax, "zaxis"):
            out.append(ax.zaxis.label)
    return out


def _colours(fig: Figure) -> list[tuple[str, tuple]]:
    """(what, rgba) of every colour drawn in the figure's lines, collections, patches and texts."""
    out = []
    for ax in fig.axes:
        for ln in ax.lines:
            what = f"line {ln.get_label()!r} in {ax.get_title()!r}"
            out += [(what, c) for c in _rgba(ln.get_color())]
            if ln.get_marker() not in ("None", "", " ", None):
                out += [(what + " (marker)", c) for c in _rgba(ln.get_markerfacecolor())]
                out += [(what + " (marker edge)", c) for c in _rgba(ln.get_markeredgecolor())]
        for coll in ax.collections:
            what = f"{type(coll).__name__} {coll.get_label()!r} in {ax.get_title()!r}"
            if coll.get_array() is not None:  # coloured by a colour map (faces and edges)
                cmap = coll.get_cmap().name
                if cmap not in SAFE_CMAPS:
                    out.append((f"{what}: colour map {cmap!r}", (1.0, 0.0, 0.0, 1.0)))
                continue
            out += [(what, c) for c in _rgba(coll.get_facecolor())]
            out += [(what + " (edge)", c) for c in _rgba(coll.get_edgecolor())]
        for p in ax.patches:
            what = f"{type(p).__name__} {p.get_label()!r} in {ax.get_title()!r}"
            out += [(what, c) for c in _rgba(p.get_facecolor())]
            out += [(what + " (edge)", c) for c in _rgba(p.get_edgecolor())]
    for t in _texts(fig):
        if t.get_text():
            out += [(f"text {t.get_text()!r}", c) for c in _rgba(t.get_color())]
            arrow = getattr(t, "arrow_patch", None)
            if arrow is not None:
                out += [(f"arrow of {t.get_text()!r}", c) for c in _rgba(arrow.get_edgecolor())]
    return out


def _allowed(rgba) -> bool:
    r, g, b, a = rgba
    if a == 0.0 or max(r, g, b) - min(r, g, b) < 1e-6:  # invisible, or a grey (black, white)
        return True
    return any(np.allclose((r, g, b), c, atol=1e-6) for c in ALLOWED)


def _style(handle):
    """What tells a legend entry apart besides its colour."""
    if isinstance(handle, Line2D):
        ls = handle.get_linestyle()
        ls = (
            "none"
            if ls in ("None", "", " ")
            else (ls, getattr(handle, "_unscaled_dash_pattern", None))
        )
        marker = handle.get_marker()
        marker = "none" if marker in ("None", "", " ", None) else str(marker)
        return ("line", str(ls), marker)
    if isinstance(handle, BarContainer):
        return ("bars", handle.patches[0].get_hatch() if handle.patches else None)
    if isinstance(handle, Patch):
        return ("patch", handle.get_hatch(), handle.get_linestyle())
    paths = handle.get_paths() if hasattr(handle, "get_paths") else []
    shape = tuple(np.round(paths[0].vertices, 3).ravel()) if paths else None
    return (type(handle).__name__, str(handle.get_linestyle()), shape)


def _clashes(fig: Figure) -> list[str]:
    out = []
    for ax in fig.axes:
        handles, labels = ax.get_legend_handles_labels()
        named = {}
        for h, lab in zip(handles, labels, strict=True):
            named.setdefault(lab, h)
        for (la, ha), (lb, hb) in itertools.combinations(named.items(), 2):
            if _style(ha) == _style(hb):
                out.append(f"{la!r} and {lb!r} in {ax.get_title()!r} differ only in colour")
    return out


@pytest.mark.parametrize("name", sorted(CASES))
def test_figure_draws_in_the_palette_and_not_by_colour_alone(name):
    figs = _figures(CASES[name]())
    assert figs, f"{name} drew no figure"
    wrong = sorted(
        {
            f"{what}: {matplotlib.colors.to_hex(c)}"
            for f in figs
            for what, c in _colours(f)
            if not _allowed(c)
        }
    )
    assert not wrong, f"{name} draws outside the palette and greys:\n  " + "\n  ".join(wrong)
    clashes = [c for f in figs for c in _clashes(f)]
    assert not clashes, f"{name}: " + "; ".join(clashes)


def test_the_check_sees_a_wrong_colour_and_a_clash():
    # the test above could fail: a tab: colour, and two curves told apart by colour only
    fig, ax = plt.subplots()
    ax.plot([0, 1], color="tab:red", label="a")
    ax.plot([1, 0], color=rp.PALETTE["blue"], label="b")
    assert [what for what, c in _colours(fig) if not _allowed(c)] == ["line 'a' in ''"]
    assert _clashes(fig) == ["'a' and 'b' in '' differ only in colour"]
    ax.lines[1].set_linestyle((0, (5, 1)))  # a dash pattern is a line style of its own
    assert _clashes(fig) == []


def test_palette_is_okabe_ito():
    assert {k: v.upper() for k, v in rp.PALETTE.items()} == {
        "black": "#000000",
        "orange": "#E69F00",
        "sky blue": "#56B4E9",
        "bluish green": "#009E73",
        "yellow": "#F0E442",
        "blue": "#0072B2",
        "vermillion": "#D55E00",
        "reddish purple": "#CC79A7",
    }
    assert rp.AXIS_COLORS == (
        rp.PALETTE["vermillion"],
        rp.PALETTE["bluish green"],
        rp.PALETTE["blue"],
    )
    styles = [(s["ls"], s["marker"]) for s in rp.CURVE_STYLES]
    assert len(set(map(str, styles))) == len(styles)
    assert all(s["color"] in rp.PALETTE.values() for s in rp.CURVE_STYLES)
    assert rp.PALETTE["yellow"] not in [s["color"] for s in rp.CURVE_STYLES]


MATPLOTLIB_COLOUR = re.compile(r"""["'](tab:[a-z]+|C[0-9])["']""")
HEX_COLOUR = re.compile(r"""["']#[0-9a-fA-F]{6}["']""")


def test_no_matplotlib_colour_names_left_in_the_source():
    found = [
        f"{path.name}:{n}: {line.strip()}"
        for path in sorted(PLOT_DIR.glob("*.py"))
        for n, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1)
        if MATPLOTLIB_COLOUR.search(line) or (path.name != "core.py" and HEX_COLOUR.search(line))
    ]
    assert not found, "use rp.PALETTE (core.py) or a grey:\n  " + "\n  ".join(found)
