"""Target generators of Table 5.2 and Eqs. 5.18-5.20."""

import numpy as np
import pytest

from origami_mj.reservoir import tasks
from origami_mj.reservoir.sheet import emulation_input


def crossings(x):
    return np.flatnonzero((x[:-1] < 0) & (x[1:] >= 0))


def test_van_der_pol_limit_cycle_amplitude_is_two_for_small_mu():
    t = tasks.sample_times(200.0, 0.01)
    x = tasks.van_der_pol(t, mu=0.1, x0=(0.5, 0.0))[-5000:]
    assert np.max(np.abs(x[:, 0])) == pytest.approx(2.0, rel=0.01)
    period = np.mean(np.diff(crossings(x[:, 0]))) * 0.01
    assert period == pytest.approx(2 * np.pi, rel=0.01)
    # mu = 1 (Eq. 5.19): amplitude 2.0086, period 6.6633 from any start
    for x0 in [(0.5, 0.5), (3.0, -1.0)]:
        y = tasks.van_der_pol(tasks.sample_times(80.0, 0.001), x0=x0)[-20000:]
        assert np.max(np.abs(y[:, 0])) == pytest.approx(2.00862, abs=2e-4)
        assert np.mean(np.diff(crossings(y[:, 0]))) * 0.001 == pytest.approx(6.6633, abs=2e-3)


def test_quadratic_limit_cycle_radius():
    t = tasks.sample_times(60.0, 0.001)
    cycles = [tasks.quadratic_limit_cycle(t, x0=x0)[-10000:] for x0 in [(0.5, 0.5), (0.05, 0.0),
                                                                       (2.0, -2.0)]]
    r = [np.hypot(c[:, 0], c[:, 1]) for c in cycles]
    # one attracting cycle from inside and outside, radius between 0.87 and 1.12
    for ri in r[1:]:
        assert ri.min() == pytest.approx(r[0].min(), abs=1e-5)
        assert ri.max() == pytest.approx(r[0].max(), abs=1e-5)
    assert 0.8 < r[0].min() < 0.9 and 1.1 < r[0].max() < 1.2
    # d(r^2)/dt / 2 = r^2 (1 - r^2) - x1 x2 (eps = 1): zero where the radius is extremal
    c = cycles[0]
    r2 = r[0] ** 2
    j = np.argmax(r2)
    assert r2[j] * (1 - r2[j]) == pytest.approx(c[j, 0] * c[j, 1], abs=1e-4)
    # a larger epsilon shrinks x1
    small = tasks.quadratic_limit_cycle(t, epsilon=3.0)[-10000:]
    assert np.ptp(small[:, 0]) < np.ptp(c[:, 0])
    # epsilon may be a function of time (the modulation task)
    varying = tasks.quadratic_limit_cycle(t[:2000], epsilon=lambda tt: 1.0 + 0 * tt)
    np.testing.assert_allclose(varying, tasks.quadratic_limit_cycle(t[:2000]), atol=1e-9)


def test_lissajous_frequency_ratio_and_phase():
    t = tasks.sample_times(8.0, 0.001)
    x = tasks.lissajous(t)
    f = np.fft.rfftfreq(len(t), 0.001)
    p1 = f[np.argmax(np.abs(np.fft.rfft(x[:, 0])))]
    p2 = f[np.argmax(np.abs(np.fft.rfft(x[:, 1])))]
    assert p1 / p2 == pytest.approx(0.5)
    assert (p1, p2) == (pytest.approx(1.0), pytest.approx(2.0))
    np.testing.assert_allclose(x[0], [1.0, 0.0], atol=1e-12)          # delta = pi / 2
    assert np.max(np.abs(tasks.lissajous(t, amplitude=2.0))) == pytest.approx(2.0, rel=1e-4)


def test_emulation_targets_follow_the_recursions():
    t = tasks.sample_times(20.0)
    u, Z = tasks.emulation_targets(t)
    np.testing.assert_allclose(u, emulation_input(t))
    z1, z2, z3 = Z.T
    j = np.arange(1, len(t) - 1)
    np.testing.assert_allclose(z1[j + 1], 0.4 * z1[j] + 0.4 * z1[j] * z1[j - 1]
                               + 0.6 * u[j] ** 3 + 0.1)
    j = 15
    np.testing.assert_allclose(z2[j + 1], 0.3 * z2[j - 1] + 0.05 * z2[j - 1] * z2[j - 10:j].sum()
                               + 1.5 * u[j - 10] * u[j - 1] + 0.1)
    narma = tasks.tenth_order_system(u, variant="narma10")
    np.testing.assert_allclose(narma[j + 1], 0.3 * narma[j] + 0.05 * narma[j] * narma[j - 9:j + 1].sum()
                               + 1.5 * u[j - 9] * u[j] + 0.1)
    # the separable Volterra evaluation equals the double sum of Table 5.2
    dt, T = 0.01, 30
    tau = np.arange(T + 1) * dt
    h = np.exp(-(tau[:, None] - 0.1) ** 2 / (2 * 0.05 ** 2) - (tau[None, :] - 0.1) ** 2 / (2 * 0.05 ** 2))
    for j in (5, 40, 333):
        uu = np.array([u[j - k] if j - k >= 0 else 0.0 for k in range(T + 1)])
        assert z3[j] == pytest.approx(100 * uu @ h @ uu, rel=1e-10, abs=1e-12)
    assert np.all(np.isfinite(Z)) and np.all(np.std(Z[200:], axis=0) > 0)


@pytest.mark.parametrize("call, name", [
    (lambda: tasks.van_der_pol([0, 1], mu=-1), "mu"),
    (lambda: tasks.quadratic_limit_cycle([0, 1], epsilon=0), "epsilon"),
    (lambda: tasks.quadratic_limit_cycle([0, 1], x0=(1, 2, 3)), "x0"),
    (lambda: tasks.lissajous([0, 1], f1=0), "f1"),
    (lambda: tasks.lissajous([0, 1], f2=-2), "f2"),
    (lambda: tasks.lissajous([0, 1], amplitude=0), "amplitude"),
    (lambda: tasks.lissajous([0, 1], delta=np.nan), "delta"),
    (lambda: tasks.van_der_pol([1, 0]), "t"),
    (lambda: tasks.tenth_order_system([0.1, 0.2], variant="x"), "variant"),
    (lambda: tasks.volterra_series([0.1, 0.2], dt=0), "dt"),
    (lambda: tasks.volterra_series([0.1, 0.2], sigma=(0.05, 0)), "sigma"),
    (lambda: tasks.volterra_series([0.1, 0.2], lags=-1), "lags"),
    (lambda: tasks.sample_times(0), "seconds"),
    (lambda: tasks.sample_times(1, 0), "sample_period"),
    (lambda: tasks.emulation_targets([0, 0.01, 0.03]), "t"),
    (lambda: tasks.second_order_system([]), "u"),
])
def test_invalid_parameters_raise_naming_them(call, name):
    with pytest.raises(ValueError, match=name):
        call()
