r"""The quaternion derivative, angular velocity, and integrating orientation over time.

A frame spinning at angular velocity ω (a vector: axis ω/|ω|, rate |ω| in rad/s) has an
orientation q(t) that changes as

.. math:: \dot q = \tfrac12\,(0, \omega)\,q \quad\text{(ω in world coordinates)}, \qquad
          \dot q = \tfrac12\,q\,(0, \omega) \quad\text{(ω in body coordinates)}.

The lecture derives the first from :math:`q(t + \Delta t) = \Delta q(\Delta t)\,q(t)` with

.. math:: \Delta q(\Delta t) = \Big(\cos\frac{|\omega|\Delta t}2,
          \sin\frac{|\omega|\Delta t}2\,\hat\omega\Big).

Notebook 08_quaternion_derivative derives both and compares the integrators.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _kernels as kernels
from . import _validate as v
from .quaternion import Quaternion

__all__ = ["angular_velocity", "integrate_angular_velocity", "quaternion_derivative"]

FRAMES = ("world", "body")
METHODS = ("exp", "euler", "rk4")


def _pure(omega: NDArray[np.float64]) -> NDArray[np.float64]:
    """Return the pure quaternion (0, omega)."""
    out = np.zeros(omega.shape[:-1] + (4,))
    out[..., 1:] = omega
    return out


def _derivative_array(
    q: NDArray[np.float64], omega: NDArray[np.float64], frame: str
) -> NDArray[np.float64]:
    w = _pure(omega)
    return 0.5 * (kernels.mul(w, q) if frame == "world" else kernels.mul(q, w))


def _quaternion_arg(q: Quaternion, name: str) -> NDArray[np.float64]:
    """Return ``q.array``; TypeError naming `name` if `q` is no Quaternion (an untyped caller)."""
    if not isinstance(q, Quaternion):
        raise TypeError(f"{name} must be a rotlib.Quaternion, got {type(q).__name__}")
    return q.array


def quaternion_derivative(q: Quaternion, omega: ArrayLike, frame: str = "world") -> Quaternion:
    r"""Time derivative :math:`\dot q` of an orientation turning at angular velocity ω.

    Parameters
    ----------
    q : Quaternion
        Current orientation (unit quaternion).
    omega : array_like, shape (..., 3)
        Angular velocity in rad/s, broadcasting against q.
    frame : {"world", "body"}
        Whether ω is given in world coordinates (:math:`\dot q = \frac12\omega q`) or in the
        body's own coordinates (:math:`\dot q = \frac12 q\omega`).

    Returns
    -------
    Quaternion

    See Also
    --------
    angular_velocity : The way back, ω from q and :math:`\dot q`.
    integrate_angular_velocity : Solve :math:`\dot q = \frac12\omega q` over time.

    Notes
    -----
    .. math:: \dot q = \tfrac12\,(0, \omega)\,q \;\text{(world)}, \qquad
              \dot q = \tfrac12\,q\,(0, \omega) \;\text{(body)}

    Notebook 08_quaternion_derivative derives it.

    Examples
    --------
    >>> import numpy as np, rotlib as rl
    >>> q = rl.Quaternion.identity()
    >>> rl.quaternion_derivative(q, [0, 0, 2.0])  # at the identity both frames agree
    Quaternion(s=0, u=(0, 0, 1))
    """
    a = _quaternion_arg(q, "q")
    w = v.as_vectors(omega, "omega")
    v.check_choice(frame, "frame", FRAMES)
    v.batch_shape(q=a.shape[:-1], omega=w.shape[:-1])
    return Quaternion._wrap(_derivative_array(a, w, frame))


def angular_velocity(q: Quaternion, q_dot: Quaternion, frame: str = "world") -> NDArray[np.float64]:
    r"""Angular velocity ω of an orientation q changing at rate :math:`\dot q`.

    The inverse of :func:`quaternion_derivative`: :math:`\omega = 2\,\dot q\,q^{-1}` (world) or
    :math:`2\,q^{-1}\dot q` (body), vector part.

    Parameters
    ----------
    q, q_dot : Quaternion
        Orientation (non-zero) and its time derivative.
    frame : {"world", "body"}
        The coordinates ω is returned in, as in :func:`quaternion_derivative`.

    Returns
    -------
    ndarray, shape (..., 3)

    See Also
    --------
    quaternion_derivative : The way back, :math:`\dot q` from q and ω.

    Notes
    -----
    .. math:: (0, \omega) = 2\,\dot q\,q^{-1} \;\text{(world)}, \qquad
              (0, \omega) = 2\,q^{-1}\dot q \;\text{(body)}

    Notebook 08_quaternion_derivative derives it.

    Examples
    --------
    >>> import numpy as np, rotlib as rl
    >>> q = rl.Quaternion.random(rng=1)
    >>> q_dot = rl.quaternion_derivative(q, [0.1, -0.2, 0.3], frame="body")
    >>> np.round(rl.angular_velocity(q, q_dot, frame="body"), 12)
    array([ 0.1, -0.2,  0.3])
    """
    a = _quaternion_arg(q, "q")
    d = _quaternion_arg(q_dot, "q_dot")
    v.check_choice(frame, "frame", FRAMES)
    v.batch_shape(q=a.shape[:-1], q_dot=d.shape[:-1])
    inv = q.inverse().array
    prod = kernels.mul(d, inv) if frame == "world" else kernels.mul(inv, d)
    return 2.0 * prod[..., 1:]


def _sample_omega(
    omega: Callable[[float], ArrayLike], times: NDArray[np.float64]
) -> NDArray[np.float64]:
    """Evaluate omega at each of `times`: shape (len(times), ..., 3)."""
    values = [v.as_vectors(omega(float(t)), "omega(t)") for t in times]
    try:
        return np.stack(np.broadcast_arrays(*values))
    except ValueError:
        raise ValueError("omega(t) must return arrays of one shape (..., 3) at every t") from None


def integrate_angular_velocity(
    q0: Quaternion,
    omega: Callable[[float], ArrayLike] | ArrayLike,
    t: ArrayLike,
    method: str = "exp",
    frame: str = "world",
    normalize: bool = False,
) -> Quaternion:
    r"""Integrate :math:`\dot q = \frac12\omega q` from ``q0`` at ``t[0]`` over the times `t`.

    Parameters
    ----------
    q0 : Quaternion
        Orientation at ``t[0]`` (a batch integrates many bodies at once).
    omega : callable or array_like
        Angular velocity (rad/s): a function ``omega(t) -> (..., 3)`` called with a float, or
        samples of shape ``(len(t), ..., 3)``, one per time in `t`.
    t : array_like, shape (T,)
        Non-decreasing times; the result has one orientation per time.
    method : {"exp", "euler", "rk4"}
        * ``"exp"``: each step multiplies by the exact rotation
          :math:`\exp(\frac12\omega_k h)` with ω held at its value at the start of the step.
          Exact for piecewise-constant ω and always unit. The product of the steps is computed
          as a parallel prefix scan (log2 T vectorised rounds), not a Python loop.
        * ``"euler"``: explicit Euler, :math:`q_{k+1} = q_k + h\dot q_k`; first order, and
          :math:`|q|` grows every step.
        * ``"rk4"``: classical Runge-Kutta, fourth order; ω at mid-steps is ``omega(t + h/2)``
          for a callable and the mean of neighbouring samples for samples.
    frame : {"world", "body"}
        Coordinates of ω, as in :func:`quaternion_derivative`.
    normalize : bool, default False
        Renormalise after every step of ``"euler"`` / ``"rk4"`` (``"exp"`` needs none). Off by
        default, so that the drift of the plain methods is visible.

    Returns
    -------
    Quaternion, shape (T, ...)

    See Also
    --------
    quaternion_derivative : The right-hand side :math:`\dot q` that is integrated.
    rotlib.Quaternion.exp : The exact step of ``"exp"``.

    Notes
    -----
    .. math:: q_{k+1} = \exp\!\big(\tfrac{h_k}2 (0, \omega_k)\big)\,q_k
              = \Big(\cos\frac{|\omega_k| h_k}2, \sin\frac{|\omega_k| h_k}2\,\hat\omega_k\Big)\,q_k

    Notebook 08_quaternion_derivative derives it.

    Examples
    --------
    Spinning at 1 rad/s about z for π/2 seconds turns x into y:

    >>> import numpy as np, rotlib as rl
    >>> t = np.linspace(0.0, np.pi / 2, 101)
    >>> q = rl.integrate_angular_velocity(rl.Quaternion.identity(), lambda s: [0, 0, 1.0], t)
    >>> np.round(q[-1].rotate([1, 0, 0]), 12)
    array([0., 1., 0.])
    """
    a0 = _quaternion_arg(q0, "q0")
    q0._require_nonzero("integrate from q0")
    v.check_choice(method, "method", METHODS)
    v.check_choice(frame, "frame", FRAMES)
    normalize = v.check_flag(normalize, "normalize")
    times = v.as_float_array(t, "t")
    if times.ndim != 1 or times.size == 0:
        raise ValueError(f"t must be a non-empty 1-D array of times, got shape {times.shape}")
    h = np.diff(times)
    if np.any(h < 0):
        raise ValueError("t must be non-decreasing")
    n = times.size
    if callable(omega):
        w = _sample_omega(omega, times)
        w_mid = _sample_omega(omega, times[:-1] + 0.5 * h) if method == "rk4" and n > 1 else None
    else:
        w = v.as_float_array(omega, "omega")
        if w.ndim == 0 or w.shape[-1] != 3 or w.shape[0] != n:
            raise ValueError(
                f"omega samples must have shape (len(t), ..., 3) = ({n}, ..., 3), got {w.shape}"
            )
        w_mid = 0.5 * (w[:-1] + w[1:]) if method == "rk4" else None

    batch = v.batch_shape(q0=a0.shape[:-1], **{"omega (per time)": w.shape[1:-1]})
    out = np.empty((n,) + batch + (4,))
    out[0] = a0
    if n == 1:
        return Quaternion._wrap(out)
    if method == "exp":
        # q_{k+1} = exp(h_k/2 (0, ω_k)) q_k, all steps at once (a prefix scan of the products)
        kernels.integrate_exp(out, a0, w, h, frame == "world")
        return Quaternion._wrap(out)

    def f(q: NDArray[np.float64], wk: NDArray[np.float64]) -> NDArray[np.float64]:
        return _derivative_array(q, wk, frame)

    q = np.broadcast_to(a0, batch + (4,)).copy()
    for k in range(n - 1):
        hk = h[k]
        if method == "euler":
            q = q + hk * f(q, w[k])
        else:
            assert w_mid is not None  # rk4 sampled the mid-steps above
            k1 = f(q, w[k])
            k2 = f(q + 0.5 * hk * k1, w_mid[k])
            k3 = f(q + 0.5 * hk * k2, w_mid[k])
            k4 = f(q + hk * k3, w[k + 1])
            q = q + (hk / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
        if normalize:
            q = kernels.unit(q)
        out[k + 1] = q
    return Quaternion._wrap(out)
