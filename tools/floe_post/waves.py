"""Linear water waves: the dispersion relation omega^2 = g k tanh(k D) (the one place it is
solved for k), the group velocity, Stokes' bound second harmonic, and the complex amplitude of
a harmonic in a record."""
import math

import numpy as np

SAMPLES_PER_PERIOD = 256


def wavenumber(omega, depth, gravity):
    """The travelling root k > 0 of omega^2 = g k tanh(k D) (Newton, from the larger of the
    deep- and shallow-water guesses)."""
    k = max(omega * omega / gravity, omega / math.sqrt(gravity * depth))
    for _ in range(100):
        t = math.tanh(k * depth)
        step = (gravity * k * t - omega * omega) / (gravity * (t + k * depth * (1.0 - t * t)))
        k -= step
        if abs(step) < 1e-14 * k:
            break
    return k


def group_velocity(omega, depth, gravity):
    k = wavenumber(omega, depth, gravity)
    kd2 = 2.0 * k * depth
    return 0.5 * (omega / k) * (1.0 + (kd2 / math.sinh(kd2) if kd2 < 700.0 else 0.0))


def stokes_bound_ratio(k, a, depth):
    """a_2 / a of the Stokes second-order bound harmonic (Dean & Dalrymple, Eq. 11.27)."""
    s = math.tanh(k * depth)
    return k * a * (3.0 - s * s) / (4.0 * s**3)


def harmonic(t, eta, t0, period, order=1, periods=1):
    """Complex amplitude B of eta's n-th harmonic over [t0, t0 + periods * period],
    eta ~ Re(B exp(i n omega t)), from the record eta(t) interpolated at even times."""
    n = SAMPLES_PER_PERIOD * periods
    ts = t0 + period * periods * np.arange(n) / n
    e = np.interp(ts, t, eta)
    return 2.0 / n * np.sum(e * np.exp(-2j * np.pi * order * ts / period))
