"""The interactive demonstrations draw what they claim, and their kernel-free forms play offline.

The widgets are built without a kernel (ipywidgets falls back to a dummy comm); each test calls
the update callback with slider values and reads the figure's artists back.
"""

from __future__ import annotations

import base64
import re
from html import unescape

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest
from matplotlib.figure import Figure

import rotlib as rl
import rotlib.plot as rp
from rotlib.plot import _explorer, derivative, euler, interpolation

INTRINSIC = tuple(s for s in rl.EULER_SEQUENCES if s.isupper())
ANGLES = np.radians([50.0, 40.0, 35.0])
PUBLIC = (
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
)


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


def _xyz(line) -> np.ndarray:
    x, y, z = line.get_data_3d()
    return np.column_stack([x, y, z])


def _tip_matrix(dots) -> np.ndarray:
    """The columns of the frame whose tip dots are `dots` (x, y, z)."""
    return np.column_stack([_xyz(d)[0] for d in dots])


def _ring_normal(line) -> np.ndarray:
    pts = _xyz(line)
    return np.linalg.svd(pts - pts.mean(0))[2][-1]


def _home(name: str):
    """The module a demonstration lives in: its notebook's (the machinery in _explorer)."""
    if name == "Explorer":
        return _explorer
    if "slerp" in name:
        return interpolation  # 07
    if "integrator" in name:
        return derivative  # 08
    return euler  # 02, 03


def test_exported_without_clashes():
    for name in PUBLIC:
        home = _home(name)
        assert name in home.__all__, f"{name} is not in {home.__name__}.__all__"
        assert getattr(home, name).__module__ == home.__name__, f"{name} is only imported there"
        assert name in rp.__all__ and getattr(rp, name) is getattr(home, name)
    assert _explorer.__all__ == ["Explorer"], "_explorer holds the machinery, no demonstration"
    assert len(rp.__all__) == len(set(rp.__all__)), "two rotlib.plot modules export one name"


# --- 1. Euler / Tait-Bryan explorer ------------------------------------------------------------


def _vee(W):
    return np.array([W[2, 1], W[0, 2], W[1, 0]])


@pytest.mark.parametrize("seq", rl.EULER_SEQUENCES)
def test_rate_map_turns_angle_rates_into_angular_velocity(seq):
    s = rp.euler_explorer_state(ANGLES, seq)
    assert np.allclose(s["R"], rl.euler_to_matrix(ANGLES, seq), atol=1e-15)
    rates, h = np.array([0.3, -0.7, 1.1]), 1e-6
    R_dot = (
        rl.euler_to_matrix(ANGLES + h * rates, seq) - rl.euler_to_matrix(ANGLES - h * rates, seq)
    ) / (2 * h)
    assert np.allclose(s["J"] @ rates, _vee(R_dot @ s["R"].T), atol=1e-8)
    beta = ANGLES[1]
    expected = (
        np.sqrt(1 - abs(np.cos(beta))) if seq[0] == seq[2] else np.sqrt(1 - abs(np.sin(beta)))
    )
    assert np.isclose(s["sigma_min"], expected, atol=1e-12)
    assert s["level"] == "free" and not s["locked"] and s["combination"] is None


@pytest.mark.parametrize("seq", INTRINSIC)
def test_lock_readout_for_every_sequence(seq):
    proper = seq[0] == seq[2]
    lock = 0.0 if proper else np.pi / 2
    s = rp.euler_explorer_state([0.4, lock, 0.3], seq)
    assert s["locked"] and s["level"] == "locked" and s["sigma_min"] < 1e-12
    assert s["lock_name"] == ("β = 0° or 180°" if proper else "β = ±90°")
    assert s["closeness_name"] == ("|sin β|" if proper else "|cos β|")
    assert s["readout"].startswith("GIMBAL LOCK")
    # only the named combination counts: changing the other one leaves R as it is
    d = 0.3
    keep = [d, 0.0, -d] if s["combination"] == "α + γ" else [d, 0.0, d]
    other = [d, 0.0, d] if s["combination"] == "α + γ" else [d, 0.0, -d]
    R = rl.euler_to_matrix([0.4, lock, 0.3], seq)
    assert np.allclose(rl.euler_to_matrix(np.add([0.4, lock, 0.3], keep), seq), R)
    assert not np.allclose(rl.euler_to_matrix(np.add([0.4, lock, 0.3], other), seq), R)
    near = rp.euler_explorer_state([0.4, lock + np.radians(5.0), 0.3], seq)
    assert near["level"] == "near" and not near["locked"]


@pytest.mark.parametrize("seq", INTRINSIC)
def test_euler_figure_draws_the_frame_and_the_gimbal(seq):
    fig = Figure()
    drawn = rp.draw_euler_explorer(fig, rp.euler_explorer_state(ANGLES, seq))
    assert np.allclose(_tip_matrix(drawn["tips"]), rl.euler_to_matrix(ANGLES, seq), atol=1e-15)
    assert [r.get_gid() for r in drawn["rings"]] == ["ring1", "ring2", "ring3"]
    n1, n2 = (_ring_normal(r) for r in drawn["rings"][:2])
    assert abs(n1 @ n2) < 0.99  # free: rings 1 and 2 not coplanar
    x, y = drawn["marker"].get_data()
    assert np.isclose(x[0], np.degrees(ANGLES[1])) and np.isclose(y[0], drawn["state"]["sigma_min"])


def test_euler_explorer_update_at_the_lock():
    demo = rp.euler_explorer("ZXZ")
    free = demo.update(alpha=40, beta=50, gamma=30)
    assert "three independent axes" in free["readout"].get_text()
    png_free = demo.png
    drawn = demo.update(alpha=40, beta=0, gamma=30)
    assert drawn["state"]["locked"]
    assert drawn["readout"].get_text().startswith("GIMBAL LOCK at β = 0°")
    assert "only α + γ counts" in drawn["readout"].get_text()
    assert drawn["readout"].get_color() == rp.PALETTE["vermillion"]
    n1, n2 = (_ring_normal(r) for r in drawn["rings"][:2])
    assert abs(n1 @ n2) > 1 - 1e-12  # the lock is visible: rings 1 and 2 coplanar
    R = rl.euler_to_matrix(np.radians([40, 0, 30]), "ZXZ")
    assert np.allclose(_tip_matrix(drawn["tips"]), R, atol=1e-15)
    assert demo.png != png_free and demo.image.value == demo.png
    assert demo.png.startswith(b"\x89PNG")
    with pytest.raises(TypeError, match="no control 'delta'"):
        demo.update(delta=1.0)


@pytest.mark.parametrize(("seq", "lo", "hi"), [("ZXZ", 0.0, 180.0), ("ZYX", -90.0, 90.0)])
def test_euler_explorer_sliders(seq, lo, hi):
    demo = rp.euler_explorer(seq, np.radians([10.0, 20.0, 30.0]))
    c = demo.controls
    assert list(c) == ["alpha", "beta", "gamma"]
    assert (c["alpha"].min, c["alpha"].max) == (-180.0, 180.0)
    assert (c["gamma"].min, c["gamma"].max) == (-180.0, 180.0)
    assert (c["beta"].min, c["beta"].max) == (lo, hi)
    assert [c[k].value for k in c] == [10.0, 20.0, 30.0]
    assert all(k.step == 1.0 and not k.continuous_update for k in c.values())
    assert "rotlib-demo" in demo.widget._dom_classes
    # moving a slider (as the browser does) redraws through observe
    c["beta"].value = 90.0 if seq == "ZYX" else 180.0
    assert demo.drawn["state"]["locked"] and demo.image.value == demo.png


def test_explorer_display_carries_the_static_figure():
    demo = rp.euler_explorer("ZXZ")
    bundle, metadata = demo._repr_mimebundle_()
    assert bundle["application/vnd.jupyter.widget-view+json"]["model_id"] == demo.widget.model_id
    assert base64.b64decode(bundle["image/png"]) == demo.png
    assert "JupyterLab" in bundle["text/plain"]
    # the static picture's text alternative, as rp.show writes it
    assert metadata == {"image/png": {"alt": demo.alt}}
    assert rp.alt_text_problem(demo.alt) is None and "'ZXZ'" in demo.alt


def _explorers():
    return [
        rp.euler_explorer("ZXZ"),
        rp.euler_explorer("ZYX"),
        rp.intrinsic_extrinsic_stepper(),
        rp.intrinsic_extrinsic_stepper(seq="zxz"),
        rp.slerp_explorer(),
        rp.integrator_explorer(),
    ]


def test_every_explorer_has_its_own_alt_and_labelled_sliders():
    demos_ = _explorers()
    alts = [d.alt for d in demos_]
    assert all(rp.alt_text_problem(a) is None for a in alts)
    assert len(set(alts)) == len(alts), "one alt per explorer"
    for demo in demos_:
        for name, control in demo.controls.items():
            assert control.description.strip(), f"{demo.name}: slider {name!r} has no label"


@pytest.mark.parametrize("bad, error", [(None, TypeError), ("a frame", ValueError)])
def test_explorer_refuses_a_missing_alt(bad, error):
    import ipywidgets as widgets

    with pytest.raises(error, match="explorer's alt"):
        rp.Explorer(
            "x",
            {"t": widgets.FloatSlider(description="t")},
            lambda t: {},
            lambda fig, s: {},
            (2.0, 2.0),
            alt=bad,
        )


def test_euler_frame_strip():
    _fig, axes, states = rp.euler_frame_strip("ZYX")
    assert len(axes) == 4 and [s["level"] for s in states] == ["free", "free", "near", "locked"]
    assert axes[-1].title.get_color() == rp.PALETTE["vermillion"]


# --- 2. intrinsic and extrinsic step by step ---------------------------------------------------


@pytest.mark.parametrize("seq", ["ZXZ", "ZYX", "xyx", "yzx"])
def test_stepper_state_follows_both_constructions(seq):
    other = seq[::-1].swapcase()
    left_frames, _ = rp.euler_step_frames(ANGLES, seq)
    right_frames, _ = rp.euler_step_frames(ANGLES[::-1], other)
    for k in range(4):
        s = rp.intrinsic_extrinsic_state(ANGLES, seq, k)
        left, right = s["sides"]
        assert (left["seq"], right["seq"]) == (seq, other)
        assert np.allclose(left["frame"], left_frames[k]) and np.allclose(
            right["frame"], right_frames[k]
        )
        assert s["same"] == (k in (0, 3))
    R = rl.euler_to_matrix(ANGLES, seq)
    end = rp.intrinsic_extrinsic_state(ANGLES, seq, 3)["sides"]
    assert np.allclose(end[0]["frame"], R, atol=1e-14) and np.allclose(
        end[1]["frame"], R, atol=1e-14
    )


def test_stepper_fraction_turns_part_of_the_step():
    s = rp.intrinsic_extrinsic_state(ANGLES, "ZXZ", 1.5)
    left = s["sides"][0]
    frames, axes = rp.euler_step_frames(ANGLES, "ZXZ")
    assert left["active"] == 1 and np.isclose(left["turned"], 0.5 * ANGLES[1])
    assert np.allclose(left["frame"], rl.axis_angle_to_matrix(axes[1], 0.5 * ANGLES[1]) @ frames[1])
    with pytest.raises(ValueError, match="step must be in"):
        rp.intrinsic_extrinsic_state(ANGLES, "ZXZ", 3.5)


def test_stepper_update_draws_each_step():
    demo = rp.intrinsic_extrinsic_stepper(ANGLES, "ZXZ")
    step = demo.controls["step"]
    assert (step.min, step.max, step.step, step.value) == (0, 3, 1, 0)
    left_frames, _ = rp.euler_step_frames(ANGLES, "ZXZ")
    right_frames, _ = rp.euler_step_frames(ANGLES[::-1], "zxz")
    for k in range(4):
        drawn = demo.update(step=k)
        left, right = (_tip_matrix(t) for t in drawn["tips"])
        assert np.allclose(left, left_frames[k]) and np.allclose(right, right_frames[k])
        assert drawn["verdict"].get_text().startswith("the same frame") == (k == 3)
    axes = drawn["axes"]
    assert "intrinsic" in axes[0].get_title() and "extrinsic" in axes[1].get_title()
    assert "about $Z_2$" in axes[0].get_title() and "about $z$" in axes[1].get_title()


def test_stepper_frame_strip():
    _fig, axes, states = rp.intrinsic_extrinsic_frame_strip(ANGLES, "ZYX")
    assert axes.shape == (2, 4) and [s["same"] for s in states] == [True, False, False, True]


# --- 3. slerp explorer ----------------------------------------------------------------------------


def test_slerp_state_matches_rotlib():
    q0, q1 = interpolation._default_pair()
    for t in (0.0, 0.3, 0.75, 1.0):
        s = rp.slerp_explorer_state(q0, q1, t)
        m = s["matrices"]
        assert np.allclose(m["slerp"], rl.slerp(q0, q1, t).to_matrix(), atol=1e-14)
        assert np.allclose(m["nlerp"], rl.nlerp(q0, q1, t).to_matrix(), atol=1e-14)
        assert np.allclose(m["lerp"], rl.lerp(q0, q1, t).normalized().to_matrix(), atol=1e-14)
        assert np.isclose(s["lerp_norm"], rl.lerp(q0, q1, t).norm())
        a, phi = rl.matrix_to_axis_angle(q0.to_matrix())
        b, psi = rl.matrix_to_axis_angle(q1.to_matrix())
        for name, scheme in (
            ("axis-angle lerp", rl.axis_angle_lerp),
            ("axis-angle slerp", rl.axis_angle_slerp),
        ):
            axis, angle = scheme(a, phi, b, psi, t)
            assert np.allclose(m[name], rl.axis_angle_to_matrix(axis, angle), atol=1e-12)
        # slerp turns at the constant speed of the whole angle
        assert np.isclose(s["marker_speed"]["slerp"], q1.angle_to(q0), atol=1e-12)
    assert s["speeds"]["nlerp"].max() > 1.2 * s["speeds"]["nlerp"].min()


def test_slerp_explorer_update_puts_the_markers_at_t():
    demo = rp.slerp_explorer()
    c = demo.controls["t"]
    assert (c.min, c.max, c.step) == (0.0, 1.0, 0.01)
    q0, q1 = interpolation._default_pair()
    for t in (0.0, 0.42, 1.0):
        drawn = demo.update(t=t)
        tips = _tip_matrix(drawn["tips"]["slerp"]) / 0.8  # the frames are drawn at scale 0.8
        assert np.allclose(tips, rl.slerp(q0, q1, t).to_matrix(), atol=1e-14)
        for name, marker in drawn["markers"].items():
            x, y = marker.get_data()
            assert np.isclose(x[0], t) and np.isclose(y[0], drawn["state"]["marker_speed"][name])
        assert np.allclose(drawn["t_line"].get_xdata(), t)
    assert sorted(drawn["markers"]) == sorted(interpolation.SLERP_EXPLORER_SCHEMES)


def test_slerp_lerp_without_the_flip_goes_the_long_way():
    q0 = rl.Quaternion.identity()
    q1 = -rl.Quaternion.from_axis_angle([0, 0, 1], np.radians(120))  # q0 . q1 < 0
    s = rp.slerp_explorer_state(q0, q1, 0.5)
    long_way = rl.Quaternion.from_axis_angle([0, 0, 1], np.radians(-120.0))  # half of -240°
    assert np.allclose(s["matrices"]["lerp"], long_way.to_matrix(), atol=1e-12)
    assert np.allclose(s["matrices"]["nlerp"], rl.slerp(q0, q1, 0.5).to_matrix(), atol=1e-12)


# --- 4. integrator explorer -----------------------------------------------------------------------


def test_integrator_state_orders_the_methods():
    for n in derivative.INTEGRATOR_STEPS[::3]:
        s = rp.integrator_explorer_state(n)
        big = s["largest"]
        assert big["RK4"] < big["Euler"] and big["RK4"] < big["exp"]
        h, w = s["h"], s["omega_norm"]
        # explicit Euler grows |q| by sqrt(1 + h^2 |w|^2 / 4) a step; the others keep it
        assert np.isclose(s["norm"]["Euler"][-1], (1 + h**2 * w**2 / 4) ** (n / 2), rtol=1e-12)
        for label in ("Euler, renormalised", "exp"):
            assert np.abs(s["norm"][label] - 1).max() < 1e-12
    slope = np.polyfit(np.log(s["sweep"]["h"]), np.log(s["sweep"]["RK4"]), 1)[0]
    assert 3.5 < slope < 4.5


def test_integrator_explorer_update_draws_the_errors():
    demo = rp.integrator_explorer()
    c = demo.controls["h"]
    assert [v for _, v in c.options] == [2.0 / n for n in derivative.INTEGRATOR_STEPS]
    assert c.value == 0.125
    coarse, fine = demo.update(h=0.5), None
    assert coarse["state"]["n_steps"] == 4
    fine = demo.update(h=2.0 / 64)
    s = fine["state"]
    for label, line in fine["errors"].items():
        assert np.allclose(line.get_xdata(), s["t"][1:])
        assert np.allclose(line.get_ydata(), np.maximum(s["error"][label][1:], 1e-17))
        x, y = fine["markers"][label].get_data()
        assert np.isclose(x[0], s["h"]) and np.isclose(y[0], s["largest"][label])
    assert np.allclose(fine["norms"]["Euler"].get_ydata(), s["norm"]["Euler"])
    assert s["largest"]["RK4"] < coarse["state"]["largest"]["RK4"] / 1e4
    assert "64 steps" in fine["readout"].get_text()


# --- kernel-free forms ----------------------------------------------------------------------------


@pytest.fixture(scope="module")
def animations():
    out = {
        "euler": rp.euler_animation("ZXZ").data,
        "tait_bryan": rp.euler_animation("ZYX").data,
        "steps": rp.intrinsic_extrinsic_animation(ANGLES, "ZXZ").data,
        "slerp": rp.slerp_animation().data,
        "integrator": rp.integrator_animation().data,
    }
    plt.close("all")
    return out


EXPECTED_FRAMES = {"euler": 13, "tait_bryan": 13, "steps": 11, "slerp": 13, "integrator": 11}


# drawing the five animations takes about 20 s: not in `test --quick`, where the notebooks still
# draw them under strict nbval (which does not compare them: nbval-ignore-output)
@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(EXPECTED_FRAMES))
def test_animation_is_offline_small_and_complete(animations, name):
    html = animations[name]
    n = EXPECTED_FRAMES[name]
    assert f'data-frames="{n}"' in html
    frames = re.findall(r'frames\[(\d+)\] = "data:image/png;base64,', html)
    assert [int(k) for k in frames] == list(range(n))
    assert "://" not in html and "font-awesome" not in html and 'class="fa' not in html
    assert not re.search(r"[0-9a-f]{32}", html), "matplotlib's random id is left"
    assert len(html) < 600_000
    # the first frame is the image's own src, so it shows where scripts do not run
    img = re.search(r'<img id="(_anim_img[^"]+)" src="data:image/png;base64,([^"]+)"', html)
    assert img is not None
    assert f'frames[0] = "data:image/png;base64,{img.group(2)}"' in html
    assert html.count(img.group(1)) == 2  # the element and the script that drives it


@pytest.mark.parametrize("name", sorted(EXPECTED_FRAMES))
def test_animation_is_accessible(animations, name):
    html = animations[name]
    # the wrapper: a named group described by the text alternative
    wrapper = re.match(r"<div [^>]*>", html).group(0)
    assert 'role="group"' in wrapper and 'aria-label="animation, ' in wrapper
    described = re.search(r'aria-describedby="([^"]+)"', wrapper).group(1)
    alt = re.search(rf'<p class="rotlib-alt" id="{described}" style="[^"]*">([^<]+)</p>', html)
    assert alt is not None and rp.alt_text_problem(alt.group(1)) is None
    # the first frame's picture carries the same text alternative
    img = re.search(r"<img\b[^>]*>", html).group(0)
    assert f'alt="{alt.group(1)}"' in img
    # the slider has a name, every button one (symbols are not names), the radios their labels
    sliders = re.findall(r'<input\b[^>]*type="range"[^>]*>', html)
    assert len(sliders) == 1 and f'aria-label="{_explorer.SLIDER_LABEL}"' in sliders[0]
    buttons = re.findall(r"<button\b[^>]*>", html)
    assert len(buttons) == 9
    assert all(re.search(r'aria-label="[A-Z][a-z ]+"', b) for b in buttons), buttons
    for radio in re.findall(r'<input\b[^>]*type="radio"[^>]*>', html):
        rid = re.search(r'id="([^"]+)"', radio).group(1)
        assert re.search(rf'<label for="{rid}">\w+</label>', html), radio


@pytest.mark.slow  # the five animations (see above)
def test_animations_have_their_own_alts(animations):
    alts = {
        k: unescape(re.search(r'<p class="rotlib-alt"[^>]*>([^<]+)</p>', h).group(1))
        for k, h in animations.items()
    }
    assert len(set(alts.values())) == len(alts)
    assert "'ZXZ'" in alts["euler"] and "β = 0°" in alts["euler"]
    assert "'ZYX'" in alts["tait_bryan"] and "β = 90°" in alts["tait_bryan"]


def test_animation_alt_can_be_given_and_is_checked():
    mine = "The slerp explorer's frames, three of them, from t = 0 to t = 1."
    html = rp.slerp_animation(n_frames=3, alt=mine).data
    assert 'alt="The slerp explorer&#x27;s frames, three of them, from t = 0 to t = 1."' in html
    with pytest.raises(ValueError, match="animation's alt"):
        rp.slerp_animation(n_frames=2, alt="slerp")
    with pytest.raises(TypeError, match="animation's alt"):
        rp.euler_animation("ZXZ", n_frames=2, alt=3)


def test_animation_html_is_deterministic():
    a = rp.euler_animation("ZXZ", n_frames=3).data
    b = rp.euler_animation("ZXZ", n_frames=3).data
    assert a == b
    c = rp.euler_animation("ZXZ", n_frames=4).data
    ids = [re.search(r'id="_anim_img([^"]+)"', h).group(1) for h in (a, c)]
    assert ids[0].startswith("euler_ZXZ_") and ids[0] != ids[1]  # different frames, different id


def test_euler_animation_passes_through_the_lock():
    for seq in ("ZXZ", "ZYX"):
        path = euler._euler_path(euler.parse_sequence(seq), 15)
        levels = [rp.euler_explorer_state(a, seq)["level"] for a in path]
        assert levels[7] == "locked" and levels.count("locked") == 1
        assert levels[0] == "free" and levels[-1] == "free"


@pytest.mark.parametrize("bad", [0, 1, 2.5, True])
def test_animation_frame_count_is_checked(bad):
    with pytest.raises(ValueError, match="n_frames"):
        rp.euler_animation("ZXZ", n_frames=bad)
