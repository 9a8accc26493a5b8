"""A floe's linear response in time to an incident wave of many regular components, and where
it breaks first.

The incident elevation along the whole floe (x from its up-wave edge, tau a time of the wave's
own) is eta(x, tau) = Re sum_n A_n exp(i k_n x - i w_n tau): A_n is each component's complex
amplitude at the floe's up-wave edge, k_n the open-water wavenumber of w_n. The floe, or a piece
of it starting at `start`, is a free thin elastic plate (floe_post.plate); each component is
solved with the waves the plate reflects and radiates, and the curvatures are summed in time.
Used by floe_post.focused (Fig. 22) and floe_post.solitary (Fig. 19).

The breaking cascade, under stated assumptions: the floe breaks where and when a piece first
reaches the strength, and each part goes on as a free plate of its own in the same incident
wave. The neighbours' scattering is left out, and each new piece takes its steady
(frequency-domain) answer at once, with no transient. A break closer than `margin` to a piece's
end would cut off a chip (floe::ice::kChipMarginSpacings) and is not looked for.
"""
import math
import sys

import numpy as np

from floe_post import plate
from floe_post.waves import wavenumber

CHIP_MARGIN_SPACINGS = 4.0  # floe::ice::kChipMarginSpacings


class Spectrum:
    """The incident wave's components: w [rad/s], k [1/m] and the complex amplitude [m] of each
    at the floe's up-wave edge."""

    def __init__(self, omega, amplitude, h, g):
        self.omega = np.asarray(omega, float)
        self.amplitude = np.asarray(amplitude, complex)
        if self.omega.shape != self.amplitude.shape or self.omega.ndim != 1 or not len(self.omega):
            raise ValueError("expected one amplitude per frequency")
        self.k = np.array([wavenumber(w, h, g) for w in self.omega])

    def elevation(self, x, tau):
        """eta [m] at x [m] along the floe (open water: the floe left out) and times tau [s]:
        times x places."""
        x = np.atleast_1d(np.asarray(x, float))
        tau = np.atleast_1d(np.asarray(tau, float))
        at_x = self.amplitude[:, None] * np.exp(1j * np.outer(self.k, x))  # components x places
        return (np.exp(-1j * np.outer(tau, self.omega)) @ at_x).real


def particle_rows(reader):
    """The floe's particle spacing, rows through its thickness and strength reading, from a
    floe_post.run_folder.CaseReader: {"dx", "rows", "strength_at"}."""
    doc, tool, path = reader.doc, reader.tool, reader.path
    at = ((doc.get("ice") or {}).get("material") or {}).get("flexural_strength_at", "particles")
    if at not in ("particles", "surface"):
        sys.exit(f"{tool}: {path}: ice.material.flexural_strength_at = {at!r}: expected particles or surface")
    # The ice's own spacing where the case gives one, as the ice service builds the floe.
    dx = reader.length("ice.dx") if (doc.get("ice") or {}).get("dx") is not None else reader.length("fluid.dx")
    th = reader.length("ice.floe.thickness")
    return {"dx": dx, "rows": max(1, math.floor(th / dx + 0.5)), "strength_at": at,
            "tension_over_sigma_f": tensile_yield_over_sigma_f(doc.get("ice") or {})}


def tensile_yield_over_sigma_f(ice):
    """The 2D solver's uniaxial tensile yield over sigma_f for the case's Drucker-Prager fit
    (ice_service material.cpp, plane_strain_tensile_yield: sigma = diag(S, 0, nu S) on the
    surface of A.6 with A.9's c_0): 0.774 for the plane-strain fit at phi = 36 deg, 1.005 for
    the outer cone (A.4 as printed)."""
    m = ice.get("material") or {}
    phi = math.radians(float(m.get("friction_angle_deg", 36.0)))
    nu = float(m.get("poisson_ratio", 0.33))
    ratio = float(m.get("compressive_to_flexural", 3.0))
    fit = m.get("drucker_prager", "plane_strain")
    s, c, t = math.sin(phi), math.cos(phi), math.tan(phi)
    if fit == "outer_cone":
        eta, xi = 6 * s / (math.sqrt(3) * (3 - s)), 6 * c / (math.sqrt(3) * (3 - s))
    elif fit == "inner_cone":
        eta, xi = 6 * s / (math.sqrt(3) * (3 + s)), 6 * c / (math.sqrt(3) * (3 + s))
    elif fit == "plane_strain":
        eta, xi = 3 * t / math.sqrt(9 + 12 * t * t), 3 / math.sqrt(9 + 12 * t * t)
    else:
        sys.exit(f"ice.material.drucker_prager = {fit!r}: expected plane_strain, outer_cone or inner_cone")
    st = ratio * (1 - s) / (1 + s)  # A.9, in units of sigma_f
    c0 = ratio * st / (ratio - st) * t
    return xi * c0 / (math.sqrt((1 - nu + nu * nu) / 3) + eta * (1 + nu) / 3)


def particle_threshold(case):
    """The surface stress [Pa] at which the paper's particle reading (A.9) yields the floe: the
    outer particle row's centre lies half a spacing inside the built floe's surface, so it
    reaches the fit's tensile yield S_t when the surface is at about S_t / (1 - dx / th)."""
    st = case["sigma_f"] * case.get("tension_over_sigma_f", 1.0)
    return st / (1.0 - 1.0 / case["rows"]) if case["rows"] > 1 else math.inf


class PlateResponse:
    """The curvature of the piece [start, start + length] of the floe (m from its up-wave edge;
    the whole floe by default) in the incident spectrum; x along the piece."""

    def __init__(self, case, spectrum, start=0.0, length=None, samples=401, modes=40, hinges=()):
        self.spectrum, self.start = spectrum, start
        self.length = case["L"] if length is None else length
        self.hinges = tuple(hinges)  # m along the piece: cracks through it that carry shear
        self.x = np.linspace(0.0, self.length, samples)
        self.omega, self.k = spectrum.omega, spectrum.k
        rows = []
        for w, k, a in zip(self.omega, self.k, spectrum.amplitude):
            sol = plate.solve(self.length, case["h"], case["th"], case["E"], case["nu"],
                                          case["rho_i"], w, modes, g=case["g"], hinges=self.hinges)
            # plate.solve's deflection is per metre of the incident wave's real amplitude
            # omega / g of a unit potential, whose complex elevation is i omega / g (eta = -Phi_t
            # / g): / 1j makes it per metre of complex elevation e^{i k x - i w t} at the piece's
            # edge, where this component's amplitude is a e^{i k start}.
            rows.append(a * np.exp(1j * k * start) * sol["deflection"](self.x, 2) / 1j)
        self.curvature_amplitudes = np.array(rows)  # components x samples
        self.stress_per_curvature = sol["EI"] * 6.0 / case["th"] ** 2  # E' th / 2

    def curvature(self, tau):
        """w''(x, tau) for each tau [s]: times x samples."""
        phase = np.exp(-1j * np.outer(np.atleast_1d(tau), self.omega))
        return (phase @ self.curvature_amplitudes).real

    def curvature_in_time(self, tau_from, tau_to, steps_per_period=40):
        """(taus, w'' at them: times x samples) over [tau_from, tau_to] [s], in chunks of about
        200 times, steps_per_period samples to the shortest component's period."""
        dt = 2.0 * np.pi / self.omega.max() / steps_per_period
        taus = np.arange(tau_from, tau_to + 0.5 * dt, dt)
        for chunk in np.array_split(taus, max(1, len(taus) // 200)):
            yield chunk, self.curvature(chunk)

    def tension_envelope(self, tau_from, tau_to, steps_per_period=40):
        """The largest surface tension at each x over tau in [tau_from, tau_to] [Pa], and the
        tau [s] and fibre ('top' when hogging) of each."""
        best = np.zeros_like(self.x)
        when = np.zeros_like(self.x)
        top = np.zeros(self.x.shape, bool)
        columns = np.arange(len(self.x))
        for chunk, kappa in self.curvature_in_time(tau_from, tau_to, steps_per_period):
            i = np.abs(kappa).argmax(axis=0)
            value = self.stress_per_curvature * np.abs(kappa[i, columns])
            better = value > best
            best[better] = value[better]
            when[better] = chunk[i][better]
            top[better] = kappa[i, columns][better] < 0.0
        return best, when, top

    def first_over(self, threshold, tau_from, tau_to, where):
        """When and where the surface tension first reaches `threshold` [Pa] at the samples
        `where` (a mask over x), for tau in [tau_from, tau_to] [s]: (tau, x along the piece) or
        None."""
        if not where.any():
            return None
        for chunk, kappa in self.curvature_in_time(tau_from, tau_to):
            stress = self.stress_per_curvature * np.abs(kappa) * where
            over = np.nonzero(stress.max(axis=1) >= threshold)[0]
            if len(over):
                j = over[0]
                return float(chunk[j]), float(self.x[int(np.argmax(stress[j]))])
        return None


def first_exceedance(case, spectrum, start, length, threshold, tau_from, tau_to, margin, samples=201,
                     modes=40):
    """When and where the piece [start, start + length] of the floe (from its up-wave edge [m])
    first reaches `threshold` [Pa] of surface tension farther than `margin` [m] from its ends,
    for tau in [tau_from, tau_to] [s]: (tau, x along the whole floe) or None."""
    resp = PlateResponse(case, spectrum, start, length, samples, modes)
    hit = resp.first_over(threshold, tau_from, tau_to, (resp.x >= margin) & (resp.x <= length - margin))
    return None if hit is None else (hit[0], start + hit[1])


def cascade(case, spectrum, threshold, tau_from, tau_to, margin, most=24, modes=40):
    """Breaks the floe where and when a piece first reaches the threshold, then treats each part
    as a free plate of its own in the same incident wave (its neighbours' scattering left out)
    from that time on, until no piece reaches it by tau_to. Returns the breaks [(tau [s], x [m])],
    in time; raises RuntimeError past `most` breaks."""
    pieces = [(0.0, case["L"], tau_from)]  # start, length, the time it came to be
    breaks = []
    cache = {}
    while True:
        best = None
        for start, length, born in pieces:
            key = (start, length, born)
            if key not in cache:
                cache[key] = first_exceedance(case, spectrum, start, length, threshold, born, tau_to, margin,
                                              modes=modes)
            hit = cache[key]
            if hit and (best is None or hit[0] < best[0][0]):
                best = (hit, key)
        if best is None:
            break
        if len(breaks) == most:
            raise RuntimeError(f"the cascade passed {most} breaks: a strength or a wave far from the paper's?")
        (tau, x), (start, length, born) = best
        breaks.append((tau, x))
        pieces.remove((start, length, born))
        pieces += [(start, x - start, tau), (x, start + length - x, tau)]
    return sorted(breaks)


def hinged_cascade(case, spectrum, threshold, tau_from, tau_to, margin, most=24, samples=201, modes=40):
    """As cascade, but a break is a hinge (floe_post.plate: deflection and shear go on
    across it, no moment): the floe stays one plate, and the next break is where and when it first
    reaches the threshold farther than `margin` from its ends and from every hinge. The other
    limit of a crack through the thickness: the SPH's yielded section carries shear and some
    moment, the cascade's parts neither. Returns the breaks [(tau [s], x [m])], in time."""
    breaks = []
    t0 = tau_from
    while True:
        resp = PlateResponse(case, spectrum, samples=samples, modes=modes, hinges=[x for _, x in breaks])
        inner = (resp.x >= margin) & (resp.x <= case["L"] - margin)
        for _, x in breaks:
            inner &= np.abs(resp.x - x) >= margin
        hit = resp.first_over(threshold, t0, tau_to, inner)
        if hit is None:
            return breaks
        if len(breaks) == most:
            raise RuntimeError(f"the hinged cascade passed {most} breaks: a strength or a wave far from the paper's?")
        breaks.append(hit)
        t0 = hit[0]


def piece_lengths(case, breaks):
    """The pieces' lengths [m] that the breaks [(tau, x)] cut the floe into, from its up-wave edge."""
    edges = [0.0] + sorted(x for _, x in breaks) + [case["L"]]
    return [b - a for a, b in zip(edges, edges[1:])]


def breaks_summary(case, breaks):
    """The breaks [(tau [s], x [m])] as the tools print them: tau / sqrt(D/g), x / D, the pieces'
    lengths / D from the up-wave edge and their number."""
    D = case["D"]
    unit = math.sqrt(D / case["g"])
    lengths = piece_lengths(case, breaks)
    return {"pieces": len(breaks) + 1, "first_piece_over_D": round(lengths[0] / D, 4),
            "breaks": [[round(tau / unit, 3), round(x / D, 4)] for tau, x in breaks],
            "piece_lengths_over_D": [round(p / D, 4) for p in lengths]}


def zones(x, stress, threshold):
    """[(begin, end, peak x)] of the stretches where stress >= threshold [m]."""
    out, begin = [], None
    for j, above in enumerate(stress >= threshold):
        if above and begin is None:
            begin = j
        if begin is not None and (not above or j == len(x) - 1):
            end = j if above else j - 1
            peak = begin + int(np.argmax(stress[begin:end + 1]))
            out.append((float(x[begin]), float(x[end]), float(x[peak])))
            begin = None
    return out
