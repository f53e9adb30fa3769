"""Finite, drawable windows for :func:`nsb.plot`, and the clipping of what is drawn.

The same rules as the SVG plots of ``nsb run``: axes show magnitudes up to
``LIMIT`` and ranges at least ``REL`` times their larger bound wide; a
trajectory window is the runs' bounding box plus whatever of the goal and the
detection zones lies within ``REACH`` of it; every line and patch is cut to a
box around the window before matplotlib sees it, so that no input (a
detection zone of radius 1e308, a start at -1e308) makes matplotlib compute
non-finite limits, singular transforms or overflowing pixel coordinates.
"""

from __future__ import annotations

from typing import Iterable, Optional, Tuple

import numpy as np

#: Largest magnitude drawn on any axis (cm, s, cm/s ...).
LIMIT = 1e15
#: Smallest width of an axis range relative to its larger bound.
REL = 1e-12
#: How far around the runs the goal and the zones are looked for, at least, cm.
REACH = 50.0

#: ``(x0, x1, y0, y1)``.
Box = Tuple[float, float, float, float]


def in_limit(a: np.ndarray) -> np.ndarray:
    """Elementwise: finite and within ±LIMIT."""
    a = np.asarray(a, dtype=float)
    with np.errstate(invalid="ignore"):
        return np.isfinite(a) & (np.abs(a) <= LIMIT)


def shown(a: np.ndarray) -> np.ndarray:
    """`a` with the values an axis cannot show replaced by NaN (gaps in a line)."""
    a = np.asarray(a, dtype=float)
    return np.where(in_limit(a), a, np.nan)


def drawable(lo: float, hi: float) -> bool:
    """Whether ``lo..hi`` is a range matplotlib can draw and label."""
    if not (np.isfinite(lo) and np.isfinite(hi)):
        return False
    scale = max(abs(lo), abs(hi))
    return bool(scale <= LIMIT and hi - lo > REL * scale)


def padded(lo: float, hi: float, frac: float, least: float) -> Optional[Tuple[float, float]]:
    """``lo..hi`` grown by ``frac`` of its width on each side (at least ``least``
    and enough to be drawable), clamped to ±LIMIT; None if not drawable."""
    if not (np.isfinite(lo) and np.isfinite(hi) and lo <= hi):
        return None
    mid = lo / 2 + hi / 2
    if abs(mid) > LIMIT:
        return None
    pad = max((hi - lo) * frac, least, 2 * REL * abs(mid))
    lo, hi = max(lo - pad, -LIMIT), min(hi + pad, LIMIT)
    return (lo, hi) if drawable(lo, hi) else None


def bounds(points: np.ndarray) -> Optional[Box]:
    """The bounding box of the rows of `points` (n × 2) an axis can show."""
    p = np.asarray(points, dtype=float).reshape(-1, 2)
    p = p[in_limit(p).all(axis=1)]
    if len(p) == 0:
        return None
    return (float(p[:, 0].min()), float(p[:, 0].max()), float(p[:, 1].min()), float(p[:, 1].max()))


def grown(box: Box, by: float) -> Box:
    """`box` grown by `by` on every side, clamped to ±LIMIT."""
    x0, x1, y0, y1 = box
    return (max(x0 - by, -LIMIT), min(x1 + by, LIMIT), max(y0 - by, -LIMIT), min(y1 + by, LIMIT))


def size(box: Box) -> float:
    """The larger of the width and the height."""
    return max(box[1] - box[0], box[3] - box[2])


def inside(box: Box, p: Iterable[float]) -> bool:
    """Whether point `p` lies in `box` (borders included)."""
    x, y = (float(v) for v in p)
    return bool(box[0] <= x <= box[1] and box[2] <= y <= box[3])


def _clip_segment(p: np.ndarray, q: np.ndarray, box: Box) -> Optional[Tuple[np.ndarray, np.ndarray]]:
    """Liang–Barsky; the ends are `p` and `q` themselves where those are inside."""
    if not (np.isfinite(p).all() and np.isfinite(q).all()):
        return None
    # Where it enters and leaves: the parameter and the border crossed there
    # (axis, value), which the point is put on exactly (t alone is too coarse
    # for a segment from -1e308 to 1e308).
    enter: Tuple[float, Optional[Tuple[int, float]]] = (0.0, None)
    leave: Tuple[float, Optional[Tuple[int, float]]] = (1.0, None)
    for axis, a, b, lo, hi in ((0, p[0], q[0], box[0], box[1]), (1, p[1], q[1], box[2], box[3])):
        d = b / 2 - a / 2  # halves: cannot overflow
        if d == 0:
            if a < lo or a > hi:
                return None
            continue
        t_lo, t_hi = (lo / 2 - a / 2) / d, (hi / 2 - a / 2) / d
        (t_in, b_in), (t_out, b_out) = ((t_lo, lo), (t_hi, hi)) if d > 0 else ((t_hi, hi), (t_lo, lo))
        if t_in > enter[0]:
            enter = (t_in, (axis, b_in))
        if t_out < leave[0]:
            leave = (t_out, (axis, b_out))
        if enter[0] > leave[0]:
            return None

    def at(t: float, border: Optional[Tuple[int, float]]) -> np.ndarray:
        if border is None:
            return p if t <= 0 else q
        r = p * (1 - t) + q * t
        r[border[0]] = border[1]
        return np.array([min(max(r[0], box[0]), box[1]), min(max(r[1], box[2]), box[3])])

    return at(*enter), at(*leave)


def clip(path: np.ndarray, box: Box) -> np.ndarray:
    """The polyline `path` (n × 2) cut to `box`, NaN rows between the runs;
    returned unchanged when it lies wholly inside."""
    p = np.asarray(path, dtype=float).reshape(-1, 2)
    with np.errstate(invalid="ignore"):
        within = (
            np.isfinite(p).all(axis=1)
            & (p[:, 0] >= box[0]) & (p[:, 0] <= box[1])
            & (p[:, 1] >= box[2]) & (p[:, 1] <= box[3])
        )
    if within.all():
        return p
    rows: list[np.ndarray] = []
    last: Optional[np.ndarray] = None
    for i in range(len(p) - 1):
        cut = _clip_segment(p[i], p[i + 1], box)
        if cut is None:
            continue
        a, b = cut
        if last is None or not np.array_equal(last, a):
            if rows:
                rows.append(np.array([np.nan, np.nan]))
            rows.append(a)
        rows.append(b)
        last = b
    return np.array(rows, dtype=float).reshape(-1, 2)


def fill(polygon: np.ndarray, box: Box) -> Optional[np.ndarray]:
    """``polygon ∩ box`` (Sutherland–Hodgman; exact for a convex polygon),
    unchanged when wholly inside; None when nothing of it is inside."""
    poly = np.asarray(polygon, dtype=float).reshape(-1, 2)
    poly = poly[np.isfinite(poly).all(axis=1)]
    if all(inside(box, p) for p in poly):
        return poly if len(poly) >= 3 else None
    pts = [(float(p[0]), float(p[1])) for p in poly]
    for axis, bound, above in ((0, box[0], True), (0, box[1], False), (1, box[2], True), (1, box[3], False)):
        def keep(p: Tuple[float, float]) -> bool:
            return bool(p[axis] >= bound if above else p[axis] <= bound)

        def cross(p: Tuple[float, float], q: Tuple[float, float]) -> Tuple[float, float]:
            a, b = p[axis], q[axis]
            with np.errstate(invalid="ignore", divide="ignore"):
                t = (bound / 2 - a / 2) / (b / 2 - a / 2)
            t = 0.0 if not np.isfinite(t) else min(max(t, 0.0), 1.0)
            r = [p[0] * (1 - t) + q[0] * t, p[1] * (1 - t) + q[1] * t]
            r[axis] = bound
            return (r[0], r[1])

        out: list[Tuple[float, float]] = []
        for i, q in enumerate(pts):
            p = pts[i - 1]
            if keep(q):
                if not keep(p):
                    out.append(cross(p, q))
                out.append(q)
            elif keep(p):
                out.append(cross(p, q))
        pts = out
        if not pts:
            return None
    if len(pts) < 3:
        return None
    res = np.array(pts, dtype=float)
    res[:, 0] = np.clip(res[:, 0], box[0], box[1])
    res[:, 1] = np.clip(res[:, 1], box[2], box[3])
    return res


def value_range(values: Iterable[np.ndarray], lines: Iterable[float]) -> Optional[Tuple[float, float]]:
    """A y range for a time-series panel: the curves' values that an axis can
    show, plus the reference `lines` within ten times their scale (only the
    lines if no value can be shown), padded by 5 %; None if there is nothing."""
    parts = [np.asarray(v, dtype=float).ravel() for v in values]
    ys = np.concatenate(parts) if parts else np.empty(0)
    ys = ys[in_limit(ys)]
    marks = np.array([y for y in lines], dtype=float)
    marks = marks[in_limit(marks)]
    if len(ys) == 0:
        ys, marks = marks, np.empty(0)
    if len(ys) == 0:
        return None
    lo, hi = float(ys.min()), float(ys.max())
    scale = max(hi - lo, abs(lo), abs(hi), 1e-3)
    for y in marks:
        if lo - 10 * scale <= y <= hi + 10 * scale:
            lo, hi = min(lo, float(y)), max(hi, float(y))
    return padded(lo, hi, 0.05, max(1e-3, 1e-6 * max(abs(lo), abs(hi))))
