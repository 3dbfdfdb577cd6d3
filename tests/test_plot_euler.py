"""The figures of the Euler-angles notebook draw what they claim."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest

import rotlib as rl
import rotlib.plot as rp

ANGLES = np.radians([50.0, 40.0, 35.0])


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


def _lines(ax, gid):
    return [ln for ln in ax.lines if ln.get_gid() == gid]


def _xyz(line):
    x, y, z = line.get_data_3d()
    return np.column_stack([x, y, z])


def test_exported():
    for name in ("euler_step_frames", "plot_euler_steps", "plot_gimbal"):
        assert name in rp.__all__ and callable(getattr(rp, name))


@pytest.mark.parametrize("seq", rl.EULER_SEQUENCES)
def test_step_frames_end_in_the_rotation(seq):
    frames, axes = rp.euler_step_frames(ANGLES, seq)
    assert frames.shape == (4, 3, 3) and axes.shape == (3, 3)
    assert np.allclose(frames[0], np.eye(3))
    assert np.allclose(frames[3], rl.euler_to_matrix(ANGLES, seq), atol=1e-12)
    for k in range(3):
        # each step turns about its axis: the axis is fixed by the step
        step = rl.axis_angle_to_matrix(axes[k], ANGLES[k])
        assert np.allclose(step @ frames[k], frames[k + 1], atol=1e-12)


def test_step_frames_zxz_axes_are_the_lectures():
    _, axes = rp.euler_step_frames(ANGLES, "ZXZ")
    a, b, _ = ANGLES
    assert np.allclose(axes[0], [0, 0, 1])  # Z0 = z
    assert np.allclose(axes[1], rl.rot_z(a)[:, 0])  # X1
    assert np.allclose(axes[2], (rl.rot_z(a) @ rl.rot_x(b))[:, 2])  # Z2
    _, fixed = rp.euler_step_frames(ANGLES, "zxz")
    assert np.allclose(fixed, [[0, 0, 1], [1, 0, 0], [0, 0, 1]])


def test_step_frames_bad_input():
    with pytest.raises(ValueError):
        rp.euler_step_frames(ANGLES, "ZZX")
    with pytest.raises(TypeError):
        rp.euler_step_frames(ANGLES, 1)
    with pytest.raises(ValueError):
        rp.euler_step_frames(np.zeros((2, 3)), "ZXZ")


@pytest.mark.parametrize("start", [True, False])
def test_plot_euler_steps_panels_and_axes(start):
    fig, axes = rp.plot_euler_steps(ANGLES, "ZXZ", start=start)
    assert len(axes) == (4 if start else 3) and len(fig.axes) == len(axes)
    panels = axes[1:] if start else axes
    _, step_axes = rp.euler_step_frames(ANGLES, "ZXZ")
    for k, ax in enumerate(panels):
        (line,) = _lines(ax, "rotation-axis")
        pts = _xyz(line)
        assert np.allclose(pts[1] / np.linalg.norm(pts[1]), step_axes[k])
        assert np.allclose(pts[0], -pts[1])
        assert len(_lines(ax, "arc")) == 1
    assert "X_1" in panels[1].get_title() and "beta" in panels[1].get_title()
    if start:
        assert _lines(axes[0], "rotation-axis") == []


def test_plot_euler_steps_draws_previous_faint_and_new_bold():
    _, axes = rp.plot_euler_steps(ANGLES, "ZXZ", start=False)
    last = axes[2]
    quivers = [c for c in last.collections if c.__class__.__name__ == "Line3DCollection"]
    assert len(quivers) >= 6  # previous + new frame arrows
    alphas = sorted({round(q.get_alpha() or 1.0, 2) for q in quivers})
    assert alphas[0] < 0.5 and alphas[-1] == 1.0
    labels = {t.get_text() for t in last.texts}
    assert {"$X_3$", "$Y_3$", "$Z_3$"} <= labels


def test_plot_euler_steps_extrinsic_titles_and_zero_angle():
    _, axes = rp.plot_euler_steps([0.0, 0.5, 0.3], "zxz")
    assert "about $z$" in axes[1].get_title() and "about $x$" in axes[2].get_title()
    assert _lines(axes[1], "arc") == []  # zero turn: no arc


def test_plot_euler_steps_angle_names():
    _, axes = rp.plot_euler_steps(ANGLES[::-1], "zxz", names=(r"\gamma", r"\beta", r"\alpha"))
    assert r"\gamma" in axes[1].get_title() and r"\alpha" in axes[3].get_title()
    with pytest.raises(ValueError):
        rp.plot_euler_steps(ANGLES, "ZXZ", names=("a", "b"))


def test_plot_euler_steps_extrinsic_intermediate_frames_are_primed():
    _, axes = rp.plot_euler_steps(ANGLES[::-1], "zxz")
    labels = [{t.get_text() for t in ax.texts} for ax in axes]
    assert {"$X'_1$", "$Y'_1$", "$Z'_1$"} <= labels[1] and "$X_1$" not in labels[1]
    assert {"$X'_2$", "$Y'_2$", "$Z'_2$"} <= labels[2]
    assert {"$X_3$", "$Y_3$", "$Z_3$"} <= labels[3]  # the end frame XYZ is shared
    _, axes = rp.plot_euler_steps(ANGLES, "ZXZ")
    assert {"$X_1$", "$Y_1$", "$Z_1$"} <= {t.get_text() for t in axes[1].texts}


def _ring(ax, k):
    (line,) = _lines(ax, f"ring{k}")
    return _xyz(line)


def _normal(pts):
    centred = pts - pts.mean(axis=0)
    return np.linalg.svd(centred)[2][-1]


def _coplanar(p, q):
    n1, n2 = _normal(p), _normal(q)
    return abs(abs(n1 @ n2) - 1.0) < 1e-9


@pytest.mark.parametrize("seq", ["ZXZ", "YZY", "ZYX", "XYZ"])
def test_gimbal_rings_contain_their_axles(seq):
    _, ax = rp.plot_gimbal(ANGLES, seq)
    _, step_axes = rp.euler_step_frames(ANGLES, seq)
    radii = (1.0, 0.78, 0.56)
    for k in range(3):
        pts = _ring(ax, k + 1)
        assert np.allclose(np.linalg.norm(pts, axis=1), radii[k])
        assert abs(_normal(pts) @ step_axes[k]) < 1e-9  # the axle lies in the ring plane
        assert len(_lines(ax, f"axle{k + 1}")) == 2


@pytest.mark.parametrize(
    ("seq", "beta"), [("ZXZ", 0.0), ("ZXZ", np.pi), ("ZYX", np.pi / 2), ("XZY", -np.pi / 2)]
)
def test_gimbal_locked_rings_coplanar(seq, beta):
    _, axes = rp.plot_gimbal([[0.7, 0.9, 0.5], [0.7, beta, 0.5]], seq)
    assert len(axes) == 2
    normal, locked = axes
    assert not _coplanar(_ring(normal, 1), _ring(normal, 2))
    assert _coplanar(_ring(locked, 1), _ring(locked, 2))
    assert "gimbal lock" in locked.get_title() and "gimbal lock" not in normal.get_title()


def test_gimbal_extrinsic_is_the_reversed_intrinsic():
    _, ax1 = rp.plot_gimbal([0.3, 0.8, -0.6], "zyx")
    _, ax2 = rp.plot_gimbal([-0.6, 0.8, 0.3], "XYZ")
    for k in (1, 2, 3):
        assert np.allclose(_ring(ax1, k), _ring(ax2, k))


def test_gimbal_into_given_axes_and_titles():
    fig = plt.figure()
    ax = fig.add_subplot(projection="3d")
    out_fig, out_ax = rp.plot_gimbal(ANGLES, "ZXZ", ax=ax, titles=["mine"])
    assert out_ax is ax and out_fig is fig and ax.get_title() == "mine"


def test_gimbal_bad_input():
    with pytest.raises(ValueError):
        rp.plot_gimbal(np.zeros((2, 3)), "ZXZ", titles=["one"])
    with pytest.raises(ValueError):
        rp.plot_gimbal(np.zeros((2, 2, 3)), "ZXZ")
    with pytest.raises(ValueError):
        fig = plt.figure()
        rp.plot_gimbal(np.zeros((2, 3)), "ZXZ", ax=fig.add_subplot(projection="3d"))
    with pytest.raises(TypeError):
        rp.plot_gimbal("ZXZ", "ZXZ")


def _first_frame_size(html: str) -> tuple[int, int]:
    import base64
    import re

    png = base64.b64decode(re.search(r"data:image/png;base64,([A-Za-z0-9+/=]+)", html)[1])
    return int.from_bytes(png[16:20], "big"), int.from_bytes(png[20:24], "big")


def test_stepper_animation_dpi_sets_the_frame_size():
    # notebook 02 plays the stepper on a slide at dpi 120: 7.2 x 3.3 inches -> 864 x 396 pixels
    small = rp.intrinsic_extrinsic_animation(ANGLES, "ZXZ", frames_per_step=1).data
    large = rp.intrinsic_extrinsic_animation(ANGLES, "ZXZ", frames_per_step=1, dpi=120).data
    assert _first_frame_size(small) == (576, 264)
    assert _first_frame_size(large) == (864, 396)
    assert 'data-frames="5"' in large


@pytest.mark.parametrize("dpi", [0, 5, 1000, True, "120", float("nan")])
def test_stepper_animation_bad_dpi(dpi):
    with pytest.raises(ValueError, match="dpi"):
        rp.intrinsic_extrinsic_animation(ANGLES, "ZXZ", frames_per_step=1, dpi=dpi)
