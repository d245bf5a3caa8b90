"""Measurements on the contact Gauss points of one step: the Hertz ellipse fitted to the
pressures, the contact edges, and the stick zone.

Why a fit for a and p0: penalty contact with quadratic faces lets the Gauss-point pressures
oscillate by several per cent next to the contact edge, and the edge itself is known only to
within a Gauss-point spacing. p^2 is a quadratic in x for the Hertz ellipse
(p^2 = p0^2 (1 - (x - x0)^2/a^2)), so a linear least-squares fit of p^2 against 1, x, x^2 over
the active points uses all of them and gives a, p0 and the centre x0 without iterations.
"""
import math


def _solve3(m, v):
    """Gaussian elimination with partial pivoting for the 3x3 normal equations."""
    a = [row[:] + [v[i]] for i, row in enumerate(m)]
    for col in range(3):
        pivot = max(range(col, 3), key=lambda r: abs(a[r][col]))
        a[col], a[pivot] = a[pivot], a[col]
        if a[col][col] == 0.0:
            raise ValueError("singular fit: fewer than three distinct contact points")
        for r in range(col + 1, 3):
            f = a[r][col] / a[col][col]
            for k in range(col, 4):
                a[r][k] -= f * a[col][k]
    x = [0.0] * 3
    for r in (2, 1, 0):
        x[r] = (a[r][3] - sum(a[r][k] * x[k] for k in range(r + 1, 3))) / a[r][r]
    return x


def fit_ellipse(xs, ps):
    """a, p0, x0 of p^2 = c0 + c1 x + c2 x^2 fitted to the points (xs, ps)."""
    if len(xs) < 3:
        raise ValueError(f"only {len(xs)} active contact points: too few to fit the ellipse")
    m = [[0.0] * 3 for _ in range(3)]
    v = [0.0] * 3
    for x, p in zip(xs, ps):
        basis = (1.0, x, x * x)
        for i in range(3):
            v[i] += basis[i] * p * p
            for j in range(3):
                m[i][j] += basis[i] * basis[j]
    c0, c1, c2 = _solve3(m, v)
    if not c2 < 0.0:
        raise ValueError("the fitted p^2 does not fall off with x: no contact ellipse")
    x0 = -c1 / (2.0 * c2)
    peak = c0 - c1 * c1 / (4.0 * c2)
    return math.sqrt(-peak / c2), math.sqrt(peak), x0


def mirrored(xs, values):
    """A half model's points (x >= 0) with their mirror images, so that the same symmetric fit
    and edge search serve half and full models."""
    pts = sorted(zip(xs, values))
    mirror = [(-x, v) for x, v in pts if x > 0.0]
    full = sorted(mirror + pts)
    return [x for x, _ in full], [v for _, v in full]


def edges(points, inside):
    """Left and right edge of the run of points (sorted by x, each (x, ...)) that satisfy
    `inside` and contains the one nearest x = 0: each edge is the midpoint between the last
    point inside and the first outside (the point itself at the end of the list). None when
    the point nearest x = 0 is not inside."""
    if not points:
        return None
    centre = min(range(len(points)), key=lambda i: abs(points[i][0]))
    if not inside(points[centre]):
        return None
    lo = centre
    while lo > 0 and inside(points[lo - 1]):
        lo -= 1
    hi = centre
    while hi < len(points) - 1 and inside(points[hi + 1]):
        hi += 1
    left = 0.5 * (points[lo][0] + points[lo - 1][0]) if lo > 0 else points[lo][0]
    right = 0.5 * (points[hi][0] + points[hi + 1][0]) if hi < len(points) - 1 else points[hi][0]
    return left, right
