"""The figures of notebook 09 (which representation to use) draw what they say."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest

import rotlib as rl
import rotlib.plot as rp


@pytest.fixture(autouse=True)
def _close():
    yield
    plt.close("all")


def test_operation_costs_bars_follow_tasks_and_kinds():
    costs = {"A": {"mul": 16, "add": 12}, "B": {"mul": 27, "add": 18, "trig": 6}}
    ax = rp.plot_operation_costs(costs, kinds=("trig", "mul", "add"))
    widths = [p.get_width() for p in ax.patches]
    assert widths == [0, 6, 16, 27, 12, 18]  # kind by kind, task by task
    assert [t.get_text() for t in ax.get_yticklabels()] == ["A", "B"]


def test_representation_colours_are_distinct_and_used():
    assert len(set(rp.REPRESENTATION_COLORS.values())) == 4
    ax, _ = rp.plot_interpolation_by_representation([0, 0.5, 0], [1, 0.7, 0.5], n=21)
    colors = [matplotlib.colors.to_hex(line.get_color()) for line in ax.get_lines()[:3]]
    assert colors == [
        matplotlib.colors.to_hex(rp.REPRESENTATION_COLORS[k])
        for k in ("Euler angles", "axis-angle", "quaternion")
    ]


def test_speeds_quaternion_constant_and_equal_to_the_angle():
    e0, e1 = [0.2, 0.3, 0.0], [2.8, 0.4, 2.6]
    t_mid, w = rp.representation_speeds(e0, e1, "ZXZ", n=101)
    direct = rl.Quaternion.from_euler(e1, "ZXZ").angle_to(rl.Quaternion.from_euler(e0, "ZXZ"))
    assert np.allclose(w["quaternion"], direct, atol=1e-9)
    assert len(t_mid) == 100 and np.isclose(t_mid[0], 0.005)
    # Euler angles: independently, the path of the interpolated angles, step by step
    t = np.linspace(0, 1, 101)
    R = rl.euler_to_matrix((1 - t)[:, None] * np.array(e0) + t[:, None] * np.array(e1), "ZXZ")
    steps = np.einsum("nij,nkj->nik", R[1:], R[:-1])
    ang = np.arccos(np.clip((np.trace(steps, axis1=1, axis2=2) - 1) / 2, -1, 1)) / 0.01
    assert np.allclose(w["Euler angles"], ang, atol=1e-5)
    assert w["Euler angles"].mean() > 3 * direct


def test_speeds_axis_angle_uses_angles_up_to_pi():
    # endpoints whose quaternions from Euler angles have s < 0 must not send axis-angle the long way
    _, w = rp.representation_speeds([0.1, 0.3, 0.2], [3.0, 0.5, 2.9], "ZXZ", n=51)
    assert w["axis-angle"].mean() < 2 * w["quaternion"].mean()


def test_interpolation_plot_draws_the_angle_turned_and_the_direct_angle():
    e0, e1 = [0.2, 0.3, 0.0], [2.8, 0.4, 2.6]
    ax, (_, w) = rp.plot_interpolation_by_representation(e0, e1, n=101)
    lines = ax.get_lines()
    assert len(lines) == 4  # three representations and the angle between the ends
    for line, key in zip(lines[:3], w, strict=True):
        assert np.allclose(line.get_xdata(), np.linspace(0, 1, 101))
        turned = line.get_ydata()
        assert turned[0] == 0 and np.all(np.diff(turned) >= 0)
        assert np.isclose(turned[-1], w[key].mean())  # t runs over [0, 1]: total = mean speed
    direct = rl.Quaternion.from_euler(e1, "ZXZ").angle_to(rl.Quaternion.from_euler(e0, "ZXZ"))
    assert np.allclose(lines[3].get_ydata(), direct)
    assert np.isclose(lines[2].get_ydata()[-1], direct)  # quaternion slerp: no detour
    assert lines[0].get_ydata()[-1] > 3 * direct  # linear Euler angles: a detour
    assert len({line.get_linestyle() for line in lines}) == 4  # told apart without colour


def test_gram_schmidt_gives_rotations_and_keeps_rotations():
    R = rl.Quaternion.random(20, rng=3).to_matrix()
    assert np.allclose(rp.gram_schmidt(R), R, atol=1e-14)
    noisy = R + 1e-3 * np.random.default_rng(4).standard_normal(R.shape)
    M = rp.gram_schmidt(noisy)
    assert np.allclose(np.swapaxes(M, 1, 2) @ M, np.eye(3), atol=1e-14)
    assert np.allclose(np.linalg.det(M), 1)
    assert np.allclose(M[:, :, 0], noisy[:, :, 0] / np.linalg.norm(noisy[:, :, 0], axis=1)[:, None])


def test_composition_drift_grows_and_repair_keeps_it_at_rounding():
    d = rp.composition_drift(n_steps=1000, chains=4, rng=5, checkpoints=4)
    assert d["steps"].tolist() == [1, 10, 100, 1000]
    assert d["matrix"][-1] > 10 * d["matrix"][0]
    assert d["quaternion"][-1] > 10 * max(d["quaternion"][0], 1e-16)
    assert max(d["matrix renormalised"].max(), d["quaternion renormalised"].max()) < 2e-15
    assert d["angle"] < 1e-12


def test_composition_drift_matches_a_plain_loop():
    d = rp.composition_drift(n_steps=50, chains=3, rng=7, checkpoints=2)
    gen = np.random.default_rng(7)
    axes = gen.standard_normal((3, 3))
    dq = rl.Quaternion.from_axis_angle(axes, gen.uniform(0.005, 0.02, 3))
    dR, R, q = dq.to_matrix(), np.eye(3), rl.Quaternion.identity(3)
    for _ in range(50):
        R, q = dR @ R, dq * q
    assert d["matrix"][-1] == np.abs(np.swapaxes(R, 1, 2) @ R - np.eye(3)).max()
    assert d["quaternion"][-1] == np.abs(q.norm() - 1).max()


def test_composition_drift_rejects_bad_steps():
    with pytest.raises(ValueError, match="positive integer"):
        rp.composition_drift(n_steps=0)


def test_drift_plot_draws_four_curves_of_the_data():
    d = rp.composition_drift(n_steps=10, chains=2, checkpoints=2)
    ax = rp.plot_composition_drift(d)
    lines = ax.get_lines()
    assert len(lines) == 4
    assert np.allclose(lines[0].get_ydata(), np.maximum(d["matrix"], 1e-17))


def test_breaking_points_data():
    _, axes, data = rp.plot_breaking_points(n=181)
    assert len(axes) == 3
    assert np.allclose(data["det"], np.abs(np.sin(data["beta"])), atol=1e-12)
    # the angle read back folds at pi and the axis flips sign past pi
    assert np.allclose(
        data["angle"], np.minimum(data["theta"], 2 * np.pi - data["theta"]), atol=1e-9
    )
    inner = (data["theta"] > 0.1) & (data["theta"] < 2 * np.pi - 0.1)
    below, above = inner & (data["theta"] < np.pi - 0.1), inner & (data["theta"] > np.pi + 0.1)
    assert np.allclose(data["axis_dot"][below], 1) and np.allclose(data["axis_dot"][above], -1)
    assert np.isclose(data["short"][-1], data["long"][-1])
    assert np.isclose(data["long"].max(), np.pi, atol=0.02)
    assert np.allclose(np.diff(data["short"]), np.diff(data["short"])[0])
