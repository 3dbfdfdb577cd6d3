"""The private drawing helpers that several rotlib.plot modules share (defined once, in core).

The unit sphere (04's and 07's figures), a frame's labels X_k Y_k Z_k (02's and 03's), the bare
panel and the tip dots of the demonstrations (02's, 03's and 07's); on the Agg backend.
"""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest

import rotlib as rl
import rotlib.plot as rp
from rotlib.plot import core

Q0 = rl.Quaternion.from_euler(np.radians([10.0, -20.0, 20.0]), "ZYX")
Q1 = rl.Quaternion.from_euler(np.radians([120.0, 50.0, -100.0]), "ZYX")


@pytest.fixture(autouse=True)
def _close():
    yield
    plt.close("all")


def _ax():
    return plt.figure().add_subplot(projection="3d")


def _lims(ax) -> list[tuple[float, float]]:
    return [ax.get_xlim(), ax.get_ylim(), ax.get_zlim()]


def test_sphere_is_the_unit_sphere_and_sets_the_axes_only_when_asked():
    ax = _ax()
    ax.set_xlim(-3.0, 3.0)
    core._sphere(ax)
    (wire,) = ax.collections
    pts = np.concatenate(wire._segments3d)
    np.testing.assert_allclose(np.linalg.norm(pts, axis=-1), 1.0, atol=1e-12)
    assert ax.get_xlim() == (-3.0, 3.0), "without lim the axes are left alone"
    core._sphere(ax, 1.05)
    assert _lims(ax) == [(-1.05, 1.05)] * 3


def test_the_sphere_figures_keep_their_limits():
    # 07 draws its spheres in equal axes of ±1.05 (04 sets its own limits around the sphere)
    ax, _ = rp.plot_body_axis_travel(Q0, Q1, n=5)
    assert _lims(ax) == [(-1.05, 1.05)] * 3
    (ax3d, _), _ = rp.plot_short_and_long_way(Q0, -Q1, n=21)
    assert _lims(ax3d) == [(-1.05, 1.05)] * 3


@pytest.mark.parametrize(
    ("k", "intrinsic", "labels"),
    [
        (0, True, ("$X_0$", "$Y_0$", "$Z_0$")),
        (2, True, ("$X_2$", "$Y_2$", "$Z_2$")),
        (0, False, ("$X_0$", "$Y_0$", "$Z_0$")),
        (1, False, ("$X'_1$", "$Y'_1$", "$Z'_1$")),
        (2, False, ("$X'_2$", "$Y'_2$", "$Z'_2$")),
        (3, False, ("$X_3$", "$Y_3$", "$Z_3$")),
    ],
)
def test_frame_labels_prime_only_the_extrinsic_intermediate_frames(k, intrinsic, labels):
    assert core._frame_labels(k, intrinsic) == labels


def test_bare_panel_fixes_the_view_and_hides_the_axes():
    ax = _ax()
    core._bare_panel(ax, 0.85, elev=20, azim=-60, zoom=1.5, lift=0.45)
    assert ax.get_xlim() == ax.get_ylim() == (-0.85, 0.85)
    np.testing.assert_allclose(ax.get_zlim(), (-0.4, 1.3))
    assert (ax.elev, ax.azim) == (20, -60) and not ax.axison


def test_tips_are_dots_at_the_frames_axes_with_their_gids():
    R = rl.euler_to_matrix([0.3, 0.5, 0.7], "ZXZ")
    dots = core._tips(_ax(), R, "body")
    assert [d.get_gid() for d in dots] == ["body-x", "body-y", "body-z"]
    got = np.column_stack([np.ravel(d.get_data_3d()) for d in dots])
    np.testing.assert_allclose(got, R)
    assert [d.get_color() for d in dots] == list(core.AXIS_COLORS)
