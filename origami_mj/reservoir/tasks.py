"""Target generators of Section 5.3 (Table 5.2, Eqs. 5.18-5.20) in SI time (s).

Emulation targets are discrete maps driven by the input sampled every ``dt`` seconds
(Table 5.2's Delta t, read as 10 ms: the "Delta t = 10" of the OCR'd table and the
sample period of the reservoir states); pattern-generation targets are functions of time
sampled at the given instants (ODEs integrated by ``scipy.integrate.solve_ivp``, DOP853,
rtol = atol = 1e-11; C.2 uses ode45 at 1e-12).

Readings of the OCR-damaged Table 5.2 (stated, since the numbers depend on them):

* 2nd-order system: z1(j+1) = 0.4 z1(j) + 0.4 z1(j) z1(j-1) + 0.6 u(j dt)^3 + 0.1
  (clean in the OCR; the system of Hauser et al. 2011 / Nakajima et al. 2015).
* 10th-order system, ``variant='table'`` (default, the table as printed):
  z2(j+1) = 0.3 z2(j-1) + 0.05 z2(j-1) sum_{i=1..10} z2(j-i) + 1.5 u((j-10) dt) u((j-1) dt) + 0.1;
  ``variant='narma10'`` gives the usual NARMA-10 the table is a one-step-shifted copy of:
  z2(j+1) = 0.3 z2(j) + 0.05 z2(j) sum_{i=0..9} z2(j-i) + 1.5 u((j-9) dt) u(j dt) + 0.1.
* Discrete Volterra series: z3(j) = scale * sum_{t1,t2=0..T} h(t1, t2) u(j-t1) u(j-t2)
  with the Gaussian kernel h = exp(-(t1 dt - mu1)^2 / (2 sigma1^2) - (t2 dt - mu2)^2 / (2 sigma2^2)),
  mu1 = mu2 = 0.1 s, sigma1 = sigma2 = 0.05 s, scale = 100. The OCR lost the minus
  sign and the sigma^2 of the exponent (without them the kernel grows without bound and
  the printed sigmas are unused) and prints "u(nj - tau2)" for u(j - tau2); the "j+1"
  on the left is read as j (the sum already has the lag-0 term). T is not legible:
  default T dt = mu + 4 sigma = 0.3 s (the kernel is < 4e-4 of its peak beyond).
* Lissajous (Eq. 5.20): x1 = A sin(2 pi f1 t + delta), x2 = A sin(2 pi f2 t), f1/f2 = 0.5,
  delta = pi/2. The equation prints no 2 pi and no amplitude; C.2's (commented) code
  uses 2 pi f t with f1 = 1 Hz, f2 = 2 Hz and amplitude f2 = 2; the default here is
  A = 1 (the equation).
"""

from __future__ import annotations

import math

import numpy as np
from scipy.integrate import solve_ivp

from .sheet import emulation_input

__all__ = [
    "PATTERN_TASKS",
    "emulation_targets",
    "lissajous",
    "modulation_epsilon",
    "pattern_target",
    "quadratic_limit_cycle",
    "sample_times",
    "second_order_system",
    "switching_epsilon",
    "tenth_order_system",
    "van_der_pol",
    "volterra_series",
]

_RTOL = 1e-11
_ATOL = 1e-11


def _finite_positive(name, value):
    if not np.isfinite(value) or value <= 0:
        raise ValueError(f"{name}={value!r} is invalid: must be > 0 and finite")


def _signal(u, name="u") -> np.ndarray:
    u = np.asarray(u, dtype=float)
    if u.ndim != 1 or len(u) == 0:
        raise ValueError(f"{name} has shape {u.shape}: must be a non-empty 1-D array")
    if not np.all(np.isfinite(u)):
        raise ValueError(f"{name} must be finite")
    return u


def _times(t) -> np.ndarray:
    t = np.atleast_1d(np.asarray(t, dtype=float))
    if t.ndim != 1 or len(t) == 0 or not np.all(np.isfinite(t)):
        raise ValueError("t is invalid: must be a non-empty 1-D array of finite times (s)")
    if len(t) > 1 and np.any(np.diff(t) <= 0):
        raise ValueError("t is invalid: must be strictly increasing")
    return t


def sample_times(seconds: float, sample_period: float = 0.01) -> np.ndarray:
    """0, dt, 2 dt, ... for ``seconds`` of samples (round(seconds / dt) of them)."""
    _finite_positive("seconds", seconds)
    _finite_positive("sample_period", sample_period)
    return np.arange(int(round(seconds / sample_period))) * sample_period


# -- emulation (Table 5.2) ----------------------------------------------------------------
def second_order_system(u) -> np.ndarray:
    """z1(j+1) = 0.4 z1(j) + 0.4 z1(j) z1(j-1) + 0.6 u(j)^3 + 0.1, z1 = 0 before j = 1."""
    u = _signal(u)
    z = np.zeros(len(u))
    for j in range(len(u) - 1):
        zm1 = z[j - 1] if j >= 1 else 0.0
        z[j + 1] = 0.4 * z[j] + 0.4 * z[j] * zm1 + 0.6 * u[j] ** 3 + 0.1
    return z


def tenth_order_system(u, variant: str = "table") -> np.ndarray:
    """The 10th-order (NARMA-like) system of Table 5.2; see the module docstring."""
    u = _signal(u)
    if variant not in ("table", "narma10"):
        raise ValueError(f"variant={variant!r} is invalid: must be 'table' or 'narma10'")
    n = len(u)
    z = np.zeros(n)

    def zz(k):
        return z[k] if k >= 0 else 0.0

    def uu(k):
        return u[k] if k >= 0 else 0.0

    for j in range(n - 1):
        if variant == "table":
            hist = sum(zz(j - i) for i in range(1, 11))
            z[j + 1] = 0.3 * zz(j - 1) + 0.05 * zz(j - 1) * hist + 1.5 * uu(j - 10) * uu(j - 1) + 0.1
        else:
            hist = sum(zz(j - i) for i in range(10))
            z[j + 1] = 0.3 * z[j] + 0.05 * z[j] * hist + 1.5 * uu(j - 9) * u[j] + 0.1
    if not np.all(np.isfinite(z)):
        raise ValueError("the 10th-order system diverged for this input: reduce |u|")
    return z


def volterra_series(u, dt: float = 0.01, mu=(0.1, 0.1), sigma=(0.05, 0.05),
                    lags: int | None = None, scale: float = 100.0) -> np.ndarray:
    """Discrete Volterra series of Table 5.2 with the Gaussian kernel (module docstring).

    Args:
        u: input samples, every ``dt`` s (zero before the first).
        dt: sample period, s. mu, sigma: kernel centres and widths, s.
        lags: T, the largest lag in samples (default ceil((max mu + 4 max sigma) / dt)).
        scale: the 100 of the table.
    """
    u = _signal(u)
    _finite_positive("dt", dt)
    mu = np.broadcast_to(np.asarray(mu, dtype=float), (2,))
    sigma = np.broadcast_to(np.asarray(sigma, dtype=float), (2,))
    if not np.all(np.isfinite(mu)) or np.any(mu < 0):
        raise ValueError(f"mu={mu.tolist()!r} is invalid: must be >= 0 and finite")
    for s in sigma:
        _finite_positive("sigma", s)
    if not np.isfinite(scale):
        raise ValueError(f"scale={scale!r} is invalid: must be finite")
    if lags is None:
        lags = int(math.ceil((mu.max() + 4 * sigma.max()) / dt - 1e-9))
    if int(lags) != lags or lags < 0:
        raise ValueError(f"lags={lags!r} is invalid: must be an integer >= 0")
    tau = np.arange(int(lags) + 1) * dt
    g1 = np.exp(-(tau - mu[0]) ** 2 / (2 * sigma[0] ** 2))
    g2 = np.exp(-(tau - mu[1]) ** 2 / (2 * sigma[1] ** 2))
    # the kernel is separable: sum h u u = (sum g1 u(j - t1)) (sum g2 u(j - t2))
    a = np.convolve(u, g1)[:len(u)]
    b = np.convolve(u, g2)[:len(u)]
    return scale * a * b


def emulation_targets(t, u=None, variant: str = "table") -> tuple[np.ndarray, np.ndarray]:
    """(u, Z) for the emulation task at the sample times ``t`` (uniformly spaced, s).

    ``u`` defaults to :func:`origami_mj.reservoir.sheet.emulation_input` at ``t``; Z has
    columns (2nd-order, 10th-order, Volterra).
    """
    t = _times(t)
    if len(t) < 2:
        raise ValueError("t is invalid: needs at least two samples")
    dt = float(t[1] - t[0])
    if not np.allclose(np.diff(t), dt, rtol=1e-6, atol=1e-12):
        raise ValueError("t is invalid: must be uniformly spaced")
    u = emulation_input(t) if u is None else _signal(u)
    if len(u) != len(t):
        raise ValueError(f"u has {len(u)} samples and t {len(t)}: they must match")
    z = np.column_stack([second_order_system(u), tenth_order_system(u, variant),
                         volterra_series(u, dt=dt)])
    return u, z


# -- pattern generation (Eqs. 5.18-5.20) ---------------------------------------------------
def _integrate(rhs, t, x0) -> np.ndarray:
    t = _times(t)
    x0 = np.asarray(x0, dtype=float)
    if x0.shape != (2,) or not np.all(np.isfinite(x0)):
        raise ValueError(f"x0={x0.tolist()!r} is invalid: must be two finite numbers")
    if len(t) == 1:
        return x0[None].copy()
    sol = solve_ivp(rhs, (t[0], t[-1]), x0, method="DOP853", t_eval=t,
                    rtol=_RTOL, atol=_ATOL)
    if not sol.success:  # pragma: no cover - scipy failure
        raise RuntimeError(f"solve_ivp failed: {sol.message}")
    return sol.y.T


def quadratic_limit_cycle(t, x0=(0.5, 0.5), epsilon=1.0) -> np.ndarray:
    """Eq. 5.18 at times ``t`` (s) from x(t[0]) = x0; shape (len(t), 2).

    x1' = x1 + x2 - eps(t) x1 (x1^2 + x2^2), x2' = -2 x1 + x2 - x2 (x1^2 + x2^2).
    ``epsilon`` is a number > 0 or a function of time (the modulation task). x0 defaults
    to C.2's [0.5 0.5].
    """
    if callable(epsilon):
        eps = epsilon
    else:
        _finite_positive("epsilon", epsilon)
        eps = lambda _t: epsilon

    def rhs(tt, x):
        r2 = x[0] ** 2 + x[1] ** 2
        return [x[0] + x[1] - eps(tt) * x[0] * r2, -2 * x[0] + x[1] - x[1] * r2]

    return _integrate(rhs, t, x0)


def van_der_pol(t, mu: float = 1.0, x0=(0.5, 0.5)) -> np.ndarray:
    """Eq. 5.19 (x1' = x2, x2' = -x1 + mu (1 - x1^2) x2; mu = 1 in the text) at ``t``."""
    if not np.isfinite(mu) or mu < 0:
        raise ValueError(f"mu={mu!r} is invalid: must be >= 0 and finite")

    def rhs(_t, x):
        return [x[1], -x[0] + mu * (1 - x[0] ** 2) * x[1]]

    return _integrate(rhs, t, x0)


def lissajous(t, f1: float = 1.0, f2: float = 2.0, delta: float = math.pi / 2,
              amplitude: float = 1.0) -> np.ndarray:
    """Eq. 5.20: (A sin(2 pi f1 t + delta), A sin(2 pi f2 t)); f in Hz, shape (len(t), 2)."""
    t = _times(t)
    _finite_positive("f1", f1)
    _finite_positive("f2", f2)
    _finite_positive("amplitude", amplitude)
    if not np.isfinite(delta):
        raise ValueError(f"delta={delta!r} is invalid: must be finite")
    return amplitude * np.column_stack([np.sin(2 * np.pi * f1 * t + delta),
                                        np.sin(2 * np.pi * f2 * t)])


def modulation_epsilon(t, f1: float = 2.11e-3, f2: float = 3.73e-3, f3: float = 4.33e-3):
    """C.2's slowly switching epsilon(t) of the output-modulation task (5.3.3).

    eps = 0.5 (0.1 s1 s2 + 2) sq(t pi/80) + 0.2 (0.2 s1 s3 + 2) sq(t pi/150)
          + 0.1 (0.1 s2 s3 + 2) sq(t pi/200) + 2, s_i = sin(2 pi f_i t), sq = square wave;
    the code's input is u = 0.5 eps. Frequencies as printed in C.2 (mHz).
    """
    t = np.asarray(t, dtype=float)
    s1, s2, s3 = (np.sin(2 * np.pi * f * t) for f in (f1, f2, f3))

    def sq(x):
        return np.where(np.mod(x, 2 * np.pi) < np.pi, 1.0, -1.0)

    return (0.5 * (0.1 * s1 * s2 + 2) * sq(t * np.pi / 80)
            + 0.2 * (0.2 * s1 * s3 + 2) * sq(t * np.pi / 150)
            + 0.1 * (0.1 * s2 * s3 + 2) * sq(t * np.pi / 200) + 2)


def switching_epsilon(t, period: float = 40.0, low: float = 1.0, high: float = 3.0):
    """A square-wave epsilon(t): ``high`` for the first half of each ``period`` s, else ``low``.

    A faster stand-in for :func:`modulation_epsilon` (whose levels switch every 80 s or
    more) for short modulation runs; both levels must be > 0 (Eq. 5.18 needs eps > 0).
    """
    _finite_positive("period", period)
    _finite_positive("low", low)
    _finite_positive("high", high)
    t = np.asarray(t, dtype=float)
    return np.where(np.mod(t, period) < 0.5 * period, float(high), float(low))


PATTERN_TASKS = ("quadratic", "vanderpol", "lissajous")


def pattern_target(name: str, t, x0=None) -> np.ndarray:
    """A pattern-generation target by name at times ``t`` (s), shape (len(t), 2).

    'quadratic' (Eq. 5.18, eps = 1) and 'vanderpol' (Eq. 5.19) start from ``x0`` at t[0]
    (default C.2's (0.5, 0.5)); 'lissajous' (Eq. 5.20) is a function of absolute time and
    ignores ``x0``. For the closed-loop MSE, C.2 restarts the ODE reference from the
    reservoir's first closed-loop output: ``pattern_target(name, t, x0=outputs[0])``.
    """
    x0 = (0.5, 0.5) if x0 is None else x0
    if name == "quadratic":
        return quadratic_limit_cycle(t, x0=x0)
    if name == "vanderpol":
        return van_der_pol(t, x0=x0)
    if name == "lissajous":
        return lissajous(t)
    raise ValueError(f"name={name!r} is invalid: must be one of {PATTERN_TASKS}")
