"""The figures of notebook 07 (quaternion interpolation) draw what they say."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest

import rotlib as rl
import rotlib.plot as rp

Q0 = rl.Quaternion.from_euler(np.radians([10, -20, 20]), "ZYX")
Q1 = rl.Quaternion.from_euler(np.radians([120, 50, -100]), "ZYX")


@pytest.fixture(autouse=True)
def _close():
    yield
    plt.close("all")


def _angle(p: np.ndarray, q: np.ndarray) -> np.ndarray:
    """Rotation angle between unit quaternions given as arrays (independent of rotlib)."""
    return 2 * np.arccos(np.clip(np.abs(np.sum(p * q, axis=-1)), 0, 1))


def test_scheme_paths_end_at_the_two_rotations():
    paths = rp.interpolation_scheme_paths(Q0, Q1, np.array([0.0, 1.0]))
    assert set(paths) == set(rp.INTERPOLATION_SCHEME_STYLES)
    for name, q in paths.items():
        assert _angle(q.array[0], Q0.array) < 1e-7, name
        assert _angle(q.array[1], Q1.array) < 1e-7, name


def test_scheme_paths_euler_is_linear_in_the_angles():
    t = np.linspace(0, 1, 7)
    q = rp.interpolation_scheme_paths(Q0, Q1, t)["Euler ZYX, linear"]
    e0, e1 = np.radians([10, -20, 20]), np.radians([120, 50, -100])
    expected = rl.euler_to_matrix((1 - t)[:, None] * e0 + t[:, None] * e1, "ZYX")
    assert np.allclose(q.to_matrix(), expected, atol=1e-12)


def test_scheme_paths_axis_angle_lerp_is_the_lectures():
    t = np.linspace(0, 1, 5)
    q = rp.interpolation_scheme_paths(Q0, Q1, t)["axis-angle lerp"]
    a, phi = rl.matrix_to_axis_angle(Q0.to_matrix())
    b, psi = rl.matrix_to_axis_angle(Q1.to_matrix())
    blend = (1 - t)[:, None] * a + t[:, None] * b
    blend /= np.linalg.norm(blend, axis=1, keepdims=True)
    expected = rl.axis_angle_to_matrix(blend, (1 - t) * phi + t * psi)
    assert np.allclose(q.to_matrix(), expected, atol=1e-12)


def test_speeds_slerp_constant_nlerp_as_derived():
    t_mid, w = rp.scheme_angular_speeds(Q0, Q1, n=401)
    total = _angle(Q0.array, Q1.array)
    assert np.allclose(w["slerp"], total, atol=1e-9)
    # nlerp: 2 sin(alpha) / |c(t)|^2 with cos(alpha) = |q0 . q1|, up to the finite difference
    c = abs(float(np.dot(Q0.array, Q1.array)))
    expected = 2 * np.sqrt(1 - c**2) / (1 - 2 * t_mid * (1 - t_mid) * (1 - c))
    assert np.allclose(w["nlerp"], expected, atol=1e-4)
    assert w["nlerp"].max() > 1.8 * w["nlerp"].min()
    # the three other schemes travel further than the angle between the ends
    dt = t_mid[1] - t_mid[0]
    for name in ("axis-angle lerp", "axis-angle slerp", "Euler ZYX, linear"):
        assert w[name].sum() * dt > 1.05 * total, name


def test_plot_scheme_speeds_draws_one_curve_per_scheme():
    ax, (_, w) = rp.plot_scheme_speeds(Q0, Q1, n=51)
    lines = ax.get_lines()
    assert len(lines) == 6  # five schemes and the horizontal line of the total angle
    for line, name in zip(lines, w, strict=False):
        assert line.get_label() == name
        assert np.allclose(line.get_ydata(), w[name])
    assert np.allclose(lines[5].get_ydata(), _angle(Q0.array, Q1.array))


def test_plot_scheme_speeds_draws_only_the_schemes_asked_for():
    ax, (_, w) = rp.plot_scheme_speeds(Q0, Q1, n=51, schemes=("slerp", "nlerp"))
    assert list(w) == ["slerp", "nlerp"]
    assert [line.get_label() for line in ax.get_lines()[:2]] == ["slerp", "nlerp"]
    assert len(ax.get_lines()) == 3  # the two curves and the line of the total angle
    for bad in (["slurp"], "slerp", []):
        with pytest.raises(ValueError, match="schemes"):
            rp.plot_scheme_speeds(Q0, Q1, schemes=bad)


def test_body_axis_travel_dots_are_the_rotated_x_axis():
    ax, drawn = rp.plot_body_axis_travel(Q0, Q1, n=5)
    t = np.linspace(0, 1, 5)
    slerp_R = rl.slerp(Q0, Q1, t).to_matrix()
    assert np.allclose(drawn["slerp"], slerp_R[:, :, 0], atol=1e-12)
    assert np.allclose(np.linalg.norm(drawn["Euler ZYX, linear"], axis=1), 1.0)
    # slerp's dots are equally spaced on the sphere
    gaps = np.linalg.norm(np.diff(drawn["slerp"], axis=0), axis=1)
    assert np.allclose(gaps, gaps[0])
    assert ax.name == "3d"


def test_body_axis_travel_rejects_unknown_schemes_and_axes():
    with pytest.raises(ValueError, match="unknown schemes"):
        rp.plot_body_axis_travel(Q0, Q1, schemes=["slurp"])
    with pytest.raises(ValueError, match="body_axis"):
        rp.plot_body_axis_travel(Q0, Q1, body_axis=3)
    with pytest.raises(TypeError, match=r"rotlib\.Quaternion"):
        rp.plot_body_axis_travel([1, 0, 0, 0], Q1)
    with pytest.raises(ValueError, match="unit quaternion"):
        rp.plot_body_axis_travel(Q0 * 2.0, Q1)


def test_frame_strip_draws_the_scheme_matrices():
    ts = (0.0, 0.5, 1.0)
    axes, mats = rp.plot_scheme_frame_strip(Q0, Q1, schemes=("slerp", "nlerp"), ts=ts)
    assert axes.shape == (2, 3)
    assert np.allclose(mats["slerp"], rl.slerp(Q0, Q1, np.array(ts)).to_matrix())
    assert np.allclose(mats["nlerp"][1], rl.nlerp(Q0, Q1, 0.5).to_matrix())
    # the aircraft in the middle panel is turned by the middle matrix
    coll = next(c for c in axes[0, 1].collections if hasattr(c, "rotlib_vertices"))
    nose = coll.rotlib_vertices[0][0]
    assert np.allclose(nose, mats["slerp"][1] @ rp.aircraft_polygons(0.6)[0][0])


def test_lerp_chord_points_and_norms():
    (_, ax2), pts = rp.plot_lerp_chord(np.pi / 2, n=5)
    t = np.linspace(0, 1, 5)
    # lerp on the chord from (1, 0) to (0, 1); nlerp its central projection; slerp evenly spaced
    assert np.allclose(pts["lerp"], np.stack([1 - t, t], axis=1))
    assert np.allclose(pts["nlerp"], pts["lerp"] / np.linalg.norm(pts["lerp"], axis=1)[:, None])
    angles = np.arctan2(pts["slerp"][:, 1], pts["slerp"][:, 0])
    assert np.allclose(angles, t * np.pi / 2)
    tf, n_pi = pts["norms"][float(np.pi)]
    assert np.isclose(n_pi[np.argmin(np.abs(tf - 0.5))], 0.0, atol=1e-12)
    tf, n60 = pts["norms"][float(np.pi / 3)]
    assert np.allclose(n60**2, 1 - 2 * tf * (1 - tf) * (1 - np.cos(np.pi / 3)))
    assert len(ax2.get_lines()) == 5


def test_lerp_chord_rejects_bad_alpha():
    with pytest.raises(ValueError, match="alpha"):
        rp.plot_lerp_chord(np.pi)


def test_short_and_long_way_turn_angles():
    q1 = -(rl.Quaternion.from_axis_angle([0.2, 0.4, 1], np.radians(140)) * Q0)
    assert q1.dot(Q0) < 0
    (_, ax2), data = rp.plot_short_and_long_way(Q0, q1, n=81)
    assert np.isclose(np.degrees(data["short"]["turned"][-1]), 140.0)
    assert np.isclose(np.degrees(data["long"]["turned"][-1]), 220.0)
    # both end at the same orientation of the body axis
    assert np.allclose(data["short"]["tip"][-1], data["long"]["tip"][-1])
    assert np.allclose(data["long"]["tip"][0], Q0.to_matrix()[:, 0])
    assert len(ax2.get_lines()) == 3


def test_scheme_paths_take_the_short_way_for_minus_q1():
    # -q1 is the same rotation: every scheme must give the same path of rotations
    t = np.linspace(0, 1, 9)
    plus = rp.interpolation_scheme_paths(Q0, Q1, t)
    minus = rp.interpolation_scheme_paths(Q0, -Q1, t)
    for name, q in plus.items():
        assert np.allclose(q.to_matrix(), minus[name].to_matrix(), atol=1e-12), name
