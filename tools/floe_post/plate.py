"""Linear hydroelastic plate: a floe in regular waves, and where it bends most.

A free thin elastic plate of length L floats on water of depth h (its draft neglected) in a
regular incident wave. Linear potential flow with the plate's dispersion relation, solved by
eigenfunction matching at the two edges (Fox & Squire 1994; Kohout & Meylan 2008). Unlike the
free beam of `floecoupler check` (incident pressure only), this keeps the wave the floe
reflects and the waves it radiates, so its bending envelope need not be symmetric about the
floe's middle. `floecoupler check` prints the same model's numbers
(ice_service/src/hydroelastic_plate.cpp; a test holds the two to each other).

Conventions: x from the up-wave edge, z up from the still water level, Phi = Re(phi e^{-i w t}).
Open water: phi_z = K phi at z = 0, K = w^2 / g. Under the plate:
(beta d_x^4 + 1 - gamma K) phi_z = K phi, beta = E' I / (rho_w g), gamma = rho_I th / rho_w,
E' = E / (1 - nu^2) (plane strain, as the SPH floe and check's beam).
"""
import math

import numpy as np

from floe_post.run_folder import CaseReader
from floe_post.waves import wavenumber

TOOL = "hydroelastic_floe"


def open_water_roots(K, h, modes):
    """k0 > 0 with k tanh(kh) = K, then i kappa_n with kappa tan(kappa h) = -K, n = 1..modes."""
    roots = [complex(wavenumber(math.sqrt(K), h, 1.0), 0.0)]  # K = omega^2 / g: g = 1, omega^2 = K
    for n in range(1, modes + 1):
        roots.append(1j * _evanescent(n, h, lambda q: K / q))
    return np.array(roots)


def plate_roots(K, h, beta, gamma, modes):
    """The plate-covered roots with Im >= 0: the travelling k0, the two complex roots a + ib and
    -a + ib, then i kappa_n (n = 1..modes). f(k) = k tanh(kh) (beta k^4 + 1 - gamma K) - K."""
    c = 1.0 - gamma * K
    if c <= 0:
        raise ValueError(f"the plate's mass per area {gamma:.4g} rho_w m is at or past its heave resonance "
                         f"(1 - gamma K = {c:.3g}); expected a floe lighter than that at this frequency")
    f = lambda k: k * np.tanh(k * h) * (beta * k**4 + c) - K

    def df(k):
        e = np.exp(-2.0 * k * h if k.real >= 0 else 2.0 * k * h)
        sech2 = 4.0 * e / (1.0 + e) ** 2
        return (np.tanh(k * h) + k * h * sech2) * (beta * k**4 + c) + k * np.tanh(k * h) * 4.0 * beta * k**3

    # f rises monotonically on k > 0: bracket the travelling root and bisect it.
    hi = 1.0 / h
    while f(hi).real < 0:
        hi *= 2.0
    k0 = complex(_bisect(lambda k: f(k).real, 0.0, hi), 0.0)
    kc = _complex_root(f, df, K, beta, c, k0)
    roots = [k0, kc, -np.conj(kc)]
    for n in range(1, modes + 1):
        roots.append(1j * _evanescent(n, h, lambda q: K / (q * (beta * q**4 + c))))
    roots = np.array(roots)
    residual = np.abs(f(roots[:3])) / K
    if residual.max() > 1e-9:
        raise RuntimeError(f"plate dispersion: roots not converged (residual {residual.max():.2e})")
    return roots


def _complex_root(f, df, K, beta, c, k0):
    """The one root of the plate dispersion in the open first quadrant. The roots come as +-k and
    +-conj(k), so each Newton result is folded into the first quadrant. Newton starts from the
    deep-water quintic's root (tanh = 1: beta k^5 + c k - K = 0) and from a spread of points
    around the flexural wavenumber (c / beta)^(1/4); every distinct root it finds is kept, and
    exactly one must be found."""
    starts = [r for r in np.roots([beta, 0, 0, 0, c, -K]) if r.real > 0 and r.imag > 0]
    scale = (c / beta) ** 0.25
    starts += [scale * m * np.exp(1j * a) for m in (0.3, 1.0, 3.0) for a in (0.2, 0.4, 0.6, 0.8, 1.0, 1.2, 1.4)]
    found = []
    for z in starts:
        try:
            k = _newton(f, df, complex(z))
        except (RuntimeError, ZeroDivisionError, OverflowError, FloatingPointError):
            continue
        k = complex(abs(k.real), abs(k.imag))
        if k.imag <= 1e-6 * abs(k) or k.real <= 1e-6 * abs(k) or abs(k - k0) <= 1e-6 * abs(k0):
            continue
        if not any(abs(k - q) <= 1e-8 * abs(q) for q in found):
            found.append(k)
    if len(found) != 1:
        raise RuntimeError(f"plate dispersion: expected one complex root in the first quadrant, found {found}")
    return found[0]


def _newton(f, df, k):
    with np.errstate(all="ignore"):
        for _ in range(200):
            step = f(k) / df(k)
            if not np.isfinite(step):
                break
            k = k - step
            if abs(step) < 1e-14 * abs(k):
                return complex(k)
    raise RuntimeError(f"Newton did not converge from {k}")


def _bisect(g, lo, hi):
    """A root of g in [lo, hi], g(lo) < 0 < g(hi)."""
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if g(mid) < 0:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def _evanescent(n, h, tan_delta):
    """kappa = (n pi - delta) / h with tan(delta) = tan_delta(kappa) > 0: the n-th root of
    kappa tan(kappa h) = -(...), found by bisection on the offset delta in (0, pi/2), where
    tan(delta) - tan_delta rises from below zero to infinity (a bisection on kappa itself loses
    the digits where tan is steep)."""
    g = lambda d: math.tan(d) - tan_delta((n * math.pi - d) / h)
    delta = _bisect(g, 0.0, 0.5 * math.pi - 1e-12)
    return (n * math.pi - delta) / h


def _depth_products(p, q, h):
    """int_{-h}^0 cosh(p (z+h)) cosh(q (z+h)) dz / (cosh(ph) cosh(qh)), for every pair, written
    in decaying exponentials so that no cosh of a large argument is formed (the integrand is
    even in p and in q, so both are first turned to Re >= 0)."""
    p = np.where(np.real(p) < 0, -p, p)
    q = np.where(np.real(q) < 0, -q, q)
    P, Q = np.meshgrid(p, q, indexing="ij")
    eP, eQ = np.exp(-2.0 * P * h), np.exp(-2.0 * Q * h)
    s, d = P + Q, P - Q
    same = np.abs(d) * h < 1e-10
    d_safe = np.where(same, 1.0, d)
    diff = np.where(same, 2.0 * h * eP, (eQ - eP) / d_safe)
    return ((1.0 - eP * eQ) / s + diff) / ((1.0 + eP) * (1.0 + eQ))


def solve(L, h, th, E, nu, rho_i, omega, modes=40, rho_w=1000.0, g=9.81, hinges=(), joint="hinge"):
    """Complex amplitudes for a unit incident potential at the surface. Returns a dict with the
    reflection R and transmission T of the travelling wave and a function of x for the plate's
    deflection derivatives per metre of incident wave amplitude.

    hinges: places [m from the up-wave edge, inside (0, L)] where the floe is cut through and
    pinned: the deflection and the shear go on across, the moment is zero on either side, the
    slope may jump (a crack through the thickness that still carries shear). joint="continuous"
    joins the parts as one plate instead (w and its first three derivatives go on), which must
    give the unbroken plate."""
    K = omega**2 / g
    EI = E / (1.0 - nu**2) * th**3 / 12.0
    beta, gamma = EI / (rho_w * g), rho_i * th / rho_w
    cuts = sorted(float(x) for x in hinges)
    if any(not 0.0 < x < L for x in cuts) or len(set(cuts)) != len(cuts):
        raise ValueError(f"hinges at {cuts}: expected distinct places inside the floe (0, {L:g}) m")
    if joint not in ("hinge", "continuous"):
        raise ValueError(f"joint {joint!r}: expected hinge or continuous")
    edges = np.array([0.0] + cuts + [L])
    S = len(edges) - 1  # segments
    k = open_water_roots(K, h, modes)          # M + 1
    kap = plate_roots(K, h, beta, gamma, modes)  # M + 3
    M1, P = len(k), len(kap)
    A = _depth_products(k, k, h).diagonal()    # open-water modes are orthogonal
    B = _depth_products(k, kap, h)             # (M+1) x (M+3)
    # Segment s: phi = sum (a e^{i kap (x - x_s)} + b e^{-i kap (x - x_{s+1})}) psi(z), each
    # term decaying away from its own end; E_s[s] = e^{i kap l_s}.
    E_s = [np.exp(1j * kap * (edges[s + 1] - edges[s])) for s in range(S)]
    iR, iT = 0, M1
    ia = [2 * M1 + 2 * P * s for s in range(S)]
    ib = [i + P for i in ia]
    n_unk = 2 * M1 + 2 * P * S
    Asys = np.zeros((n_unk, n_unk), complex)
    rhs = np.zeros(n_unk, complex)
    row = 0
    first, last = 0, S - 1
    for n in range(M1):  # phi continuous at x = 0
        Asys[row, iR + n] = A[n]
        Asys[row, ia[first]:ia[first] + P] = -B[n]
        Asys[row, ib[first]:ib[first] + P] = -B[n] * E_s[first]
        rhs[row] = -A[0] if n == 0 else 0.0
        row += 1
    for n in range(M1):  # phi_x continuous at x = 0
        Asys[row, iR + n] = -1j * k[n] * A[n]
        Asys[row, ia[first]:ia[first] + P] = -B[n] * 1j * kap
        Asys[row, ib[first]:ib[first] + P] = B[n] * 1j * kap * E_s[first]
        rhs[row] = -1j * k[0] * A[0] if n == 0 else 0.0
        row += 1
    for n in range(M1):  # phi continuous at x = L
        Asys[row, iT + n] = A[n]
        Asys[row, ia[last]:ia[last] + P] = -B[n] * E_s[last]
        Asys[row, ib[last]:ib[last] + P] = -B[n]
        row += 1
    for n in range(M1):  # phi_x continuous at x = L
        Asys[row, iT + n] = 1j * k[n] * A[n]
        Asys[row, ia[last]:ia[last] + P] = -B[n] * 1j * kap * E_s[last]
        Asys[row, ib[last]:ib[last] + P] = B[n] * 1j * kap
        row += 1
    for s in range(1, S):  # phi and phi_x of the water under the plate go on across each cut
        u, v = s - 1, s
        for n in range(M1):
            Asys[row, ia[u]:ia[u] + P] = B[n] * E_s[u]
            Asys[row, ib[u]:ib[u] + P] = B[n]
            Asys[row, ia[v]:ia[v] + P] = -B[n]
            Asys[row, ib[v]:ib[v] + P] = -B[n] * E_s[v]
            row += 1
            Asys[row, ia[u]:ia[u] + P] = B[n] * 1j * kap * E_s[u]
            Asys[row, ib[u]:ib[u] + P] = -B[n] * 1j * kap
            Asys[row, ia[v]:ia[v] + P] = -B[n] * 1j * kap
            Asys[row, ib[v]:ib[v] + P] = B[n] * 1j * kap * E_s[v]
            row += 1
    # w ~ sum kap t (a e^{i kap (x - x_s)} + b e^{-i kap (x - x_{s+1})}), t = tanh(kap h).
    wt = kap * np.tanh(kap * h)

    def put(s, d, at_end, sign=1.0):
        """Adds sign w^(d) of segment s at its down-wave (at_end) or up-wave end to this row."""
        ea, eb = (E_s[s], 1.0) if at_end else (1.0, E_s[s])
        Asys[row, ia[s]:ia[s] + P] += sign * wt * (1j * kap) ** d * ea
        Asys[row, ib[s]:ib[s] + P] += sign * wt * (-1j * kap) ** d * eb

    # Free edges: no moment (w'' = 0) and no shear (w''' = 0) at x = 0 and L.
    for d in (2, 3):
        put(first, d, False)
        row += 1
        put(last, d, True)
        row += 1
    for s in range(1, S):
        if joint == "hinge":  # no moment on either side; deflection and shear go on
            put(s - 1, 2, True)
            row += 1
            put(s, 2, False)
            row += 1
            orders = (0, 3)
        else:
            orders = (0, 1, 2, 3)
        for d in orders:
            put(s - 1, d, True)
            put(s, d, False, -1.0)
            row += 1
    sol = np.linalg.solve(Asys, rhs)
    R, T = sol[iR:iR + M1], sol[iT:iT + M1]
    coef = [(sol[ia[s]:ia[s] + P], sol[ib[s]:ib[s] + P]) for s in range(S)]
    amplitude = omega / g  # incident surface elevation of a unit surface potential

    def deflection(x, d=0):
        """d-th x derivative of the plate's deflection, per metre of incident amplitude; at a
        hinge, the down-wave segment's."""
        x = np.atleast_1d(np.asarray(x, float))
        seg = np.clip(np.searchsorted(edges, x, side="right") - 1, 0, S - 1)
        out = np.zeros(x.shape, complex)
        for s in range(S):
            here = seg == s
            if not here.any():
                continue
            xs = x[here][:, None]
            a, b = coef[s]
            terms = wt * ((1j * kap) ** d * a * np.exp(1j * kap * (xs - edges[s]))
                          + (-1j * kap) ** d * b * np.exp(-1j * kap * (xs - edges[s + 1])))
            out[here] = 1j * terms.sum(axis=1) / omega / amplitude  # w = i phi_z / omega
        return out

    return {"R": R[0], "T": T[0], "deflection": deflection, "EI": EI}


def bending_envelope(case, modes=40, samples=801):
    """The case's floe in its incident wave: surface stress amplitude along the floe."""
    L, h, th = case["L"], case["h"], case["th"]
    sol = solve(L, h, th, case["E"], case["nu"], case["rho_i"], case["omega"], modes, g=case["g"])
    x = np.linspace(0.0, L, samples)
    curvature = sol["deflection"](x, 2) * case["A"]
    stress = sol["EI"] * np.abs(curvature) * 6.0 / th**2
    i = int(np.argmax(stress))
    return x, stress, sol, i


def case_from_yaml(path):
    """The floe and wave of a regular-wave case file, in SI units. Exits naming the key that is
    missing, unreadable or not positive."""
    r = CaseReader(path, TOOL, "regular")
    case = r.floe()
    case["A"] = 0.5 * r.length("fluid.wavemaker.height")
    case["omega"] = 2.0 * math.pi / r.time("fluid.wavemaker.period")
    return case
