"""The report's table cells: a digest's numbers as text."""


def fmt(v, digits=4):
    return "-" if v is None else f"{v:.{digits}g}"


def status_text(summary):
    """The summary's status, with how far a run got when it ended with no piece boundary."""
    status = summary.get("status") or "?"
    if summary.get("fracture_length_over_D") is None and summary.get("t_end_nd") is not None:
        status += f" to t = {summary['t_end_nd']:.3g} sqrt(D/g), no piece boundary"
    return status


def progress_text(digest):
    p = digest.get("progress") if digest else None
    if not p:
        return None
    return (f"in progress ({digest['digested']}): t = {p['t']:.3g}{p['unit']}, macro step {p['macro_step']}, "
            f"max plastic strain {p['max_plastic_strain']:.3g}")


def pieces_text(summary):
    """The pieces the separation test (Eq. 40) has parted, and, where the run wrote them, the
    pieces its cracks through the thickness make by the paper's strain indicator (0.1)."""
    by_cracks = summary.get("pieces_by_cracks")
    return f"{summary.get('pieces')}" + (f" ({by_cracks} by cracks)" if by_cracks is not None else "")


def parted_lengths(summary):
    """The lengths (m) of the pieces the separation test parted, along the floe as it lay at t = 0.
    A summary without floe_length_m was written before the coordinator's lengths partitioned the
    floe: each piece's span plus a spacing, which counts a slanted crack's overlap
    twice. Those are recomputed from the piece boundaries (fracture events) and the floe's length
    (the sum of the lengths by cracks, which always partitioned it)."""
    lengths = summary.get("piece_lengths_m") or []
    if summary.get("floe_length_m") is not None or len(lengths) < 2:
        return lengths
    bounds = sorted(e.get("along_m") for e in summary.get("fracture_events") or [] if e.get("along_m") is not None)
    floe = sum(summary.get("piece_lengths_by_cracks_m") or [])
    if len(bounds) != len(lengths) - 1 or not bounds or not floe > bounds[-1]:
        return lengths  # boundaries merged or not recorded: the lengths as written
    edges = [0.0] + bounds + [floe]
    return [b - a for a, b in zip(edges, edges[1:])]


def first_piece_length(summary):
    """(length / D of the up-wave piece, its kind): parted by the separation test, else cut off
    by the first crack through the thickness (" (through crack)"); (None, "") while the floe is whole."""
    depth = summary.get("depth_m") or 0.4
    parted = parted_lengths(summary)
    if len(parted) >= 2:
        return parted[0] / depth, ""
    by_cracks = summary.get("piece_lengths_by_cracks_m") or []
    if len(by_cracks) >= 2:
        return by_cracks[0] / depth, " (through crack)"
    return None, ""


def fracture_length(summary, d):
    """(fracture length / D, its kind): to the first piece boundary, else to the breaking point
    (the largest accumulated plastic strain once past 0.1), which is what the paper measures to
    (Section 5.1.2: the strain 'is a good indicator for the breaking point'). The summary's
    breaking point where the run wrote one, else the last snapshot's (runs before it)."""
    fl = summary.get("fracture_length_over_D")
    if fl is not None:
        return fl, ""
    bp = summary.get("breaking_point_over_D")
    if bp is None and d.get("crack"):
        bp = d["crack"][1]
    return (bp, " (crack)") if bp is not None else (None, "")


def first_fracture_time(summary):
    events = summary.get("fracture_events") or []
    if not events:
        return None
    t = min(e["t_s"] for e in events)
    if summary.get("t_end_nd") and summary.get("t_end_s"):  # the case's own sqrt(D/g), units.g included
        return t * summary["t_end_nd"] / summary["t_end_s"]
    d = summary.get("depth_m")
    return t / (d / 9.81) ** 0.5 if d else None


def size_text(d):
    """A run's resolution and tank, e.g. "D/80, 16 D"; "" when the digest has neither."""
    parts = []
    if d.get("dx_over_D"):
        parts.append(f"D/{1 / d['dx_over_D']:.0f}")
    if d.get("tank_over_D"):
        parts.append(f"{fmt(d['tank_over_D'])} D")
    return ", ".join(parts)


def incident_text(digest):
    iw = (digest or {}).get("incident_wave")
    if not iw:
        return "-"
    mean, lo, hi = iw["height_ratio"]
    return f"{mean:.3f} ({lo:.3f}-{hi:.3f}), {iw['reflection']:.3f}; {iw['periods']} from {fmt(iw['from_nd'], 3)}"


def yield_text(digest, experiment):
    """'first yield | peak tension before it | crack' cells."""
    def err(x):
        return f" ({abs(x - experiment) / experiment:.0%})" if experiment else ""
    cells = []
    parts = []
    if digest and digest.get("first_plastic"):
        t, x = digest["first_plastic"]
        parts.append(f"{x:.3g}{err(x)} at {fmt(t, 3)}")
    if digest and digest.get("first_yield"):
        t, sites = digest["first_yield"]
        sites = sites if isinstance(sites, list) else [sites]  # archives before the sites: one centre
        parts.append(f"past 0.1 at {fmt(t, 3)}: " + ", ".join(f"{x:.3g}{err(x)}" for x in sites))
    cells.append("; ".join(parts) or "-")
    if digest and digest.get("peak_tension"):
        t, x, sxx = digest["peak_tension"]
        cells.append(f"{x:.3g}{err(x)}, {sxx / 1e3:.3g} kPa at {fmt(t, 3)}")
    else:
        cells.append("-")
    cells.append(crack_text(digest, experiment))
    return " | ".join(cells)


def crack_text(digest, experiment=None):
    """Where the last snapshot's plastic strain is largest, once past 0.1: 'x / D (error), eps_p at t'."""
    if not (digest and digest.get("crack")):
        return "-"
    t, x, e = digest["crack"]
    err = f" ({abs(x - experiment) / experiment:.0%})" if experiment else ""
    return f"{x:.3g}{err}, {e:.3g} at {fmt(t, 3)}"


def focused_cells(summary, focus):
    """Piece lengths, the cracks through the thickness and the focus's place, all / D, and the
    crack nearest the focus (its distance, + down-wave), as the focused table's middle cells."""
    depth = summary.get("depth_m") or 0.4
    parted = parted_lengths(summary)
    lengths = parted if len(parted) >= 2 else summary.get("piece_lengths_by_cracks_m") or parted
    # As the coordinator counts them (CrackTracker::counts): dated through the thickness, not a
    # chip at the floe's ends.
    through = sorted(c["along_over_D"] for c in summary.get("cracks") or []
                     if c.get("through_t_s") is not None and not c.get("at_edge")
                     and c.get("along_over_D") is not None)
    nearest = min(through, key=lambda x: abs(x - focus)) if through and focus is not None else None
    return " | ".join([", ".join(f"{v / depth:.3g}" for v in lengths) or "-",
                       ", ".join(f"{x:.3g}" for x in through) or "-",
                       "-" if focus is None else f"{focus:.4g}",
                       "-" if nearest is None else f"{nearest - focus:+.3g}"])
