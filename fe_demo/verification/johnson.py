"""Closed forms of plane-strain contact of a rigid cylinder on an elastic half-space
(K. L. Johnson, Contact Mechanics, CUP 1985: §5.2 for Hertz, §7.1 for Cattaneo–Mindlin).

All in SI units and per unit thickness: P and Q in N/m, pressures in Pa, lengths in m.
The indenter is rigid, so the contact modulus is that of the rubber alone,
E* = E/(1 - nu^2) = 2G/(1 - nu).
"""
import math


def contact_modulus(shear_modulus, poisson_ratio):
    return 2.0 * shear_modulus / (1.0 - poisson_ratio)


def hertz_half_width(load, radius, e_star):
    """a = sqrt(4 P R / (pi E*)), Johnson eq. (5.41) with 1/R* = 1/R for a flat body."""
    return math.sqrt(4.0 * load * radius / (math.pi * e_star))


def hertz_peak_pressure(load, radius, e_star):
    """p0 = 2P/(pi a) = sqrt(P E* / (pi R)), Johnson eq. (5.42)."""
    return 2.0 * load / (math.pi * hertz_half_width(load, radius, e_star))


def hertz_pressure(x, p0, a):
    """p(x) = p0 sqrt(1 - x^2/a^2) inside the contact, 0 outside."""
    return p0 * math.sqrt(1.0 - (x / a) ** 2) if abs(x) < a else 0.0


def stick_ratio(q_over_mu_p):
    """c/a = sqrt(1 - Q/(mu P)), Johnson eq. (7.10) (plane strain, uncoupled normal and
    tangential problems: exact for a rigid indenter only when the Dundurs constant
    beta = (1 - 2 nu)/(2 (1 - nu)) vanishes; 0.02 at nu = 0.49)."""
    return math.sqrt(max(0.0, 1.0 - q_over_mu_p))


def mindlin_traction(x, mu, p0, a, c):
    """q(x) = mu p0 sqrt(1 - x^2/a^2) - mu p0 (c/a) sqrt(1 - x^2/c^2) (the second term in |x| < c
    only), Johnson eqs. (7.7)-(7.9)."""
    q = mu * hertz_pressure(x, p0, a)
    if abs(x) < c:
        q -= mu * p0 * (c / a) * math.sqrt(1.0 - (x / c) ** 2)
    return q


def dundurs_beta(poisson_ratio):
    return (1.0 - 2.0 * poisson_ratio) / (2.0 * (1.0 - poisson_ratio))
