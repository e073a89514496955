"""roughcontact: contact mechanics and thermal contact resistance of rough sphere-flat
contacts (Bahrami, Culham, Yovanovich and Schneider 2004), with the Rust engine.

Every case parameter is a keyword argument named as the command-line flag, in SI units as
a float or as a string with a unit: ``radius=0.025`` or ``radius="25mm"``, ``load="50N"``,
``roughness="1.41um"``, ``slope=0.107``, ``modulus="112.1GPa"``, ``hardness="3GPa"`` or
``vickers_c1="6.27GPa"`` with ``vickers_c2=-0.15``; per body ``modulus1``, ``poisson1``,
``radius1``, ``roughness1``, ``slope1``, ``conductivity1`` (and ``...2``); and
``body_radius``, ``out_of_flatness``, ``conductivity``, ``summit_radius``,
``summit_density``.

Invalid input raises ``ValueError`` (the message names the parameter and the rule);
a solver that does not converge raises :class:`ConvergenceError` (a ``RuntimeError``).
"""

from __future__ import annotations

import numpy as np

from . import _roughcontact
from ._roughcontact import ConvergenceError, Hertz, Profile, Result, Thermal

__all__ = [
    "ConvergenceError",
    "Hertz",
    "Profile",
    "Result",
    "Thermal",
    "hertz",
    "solve",
    "thermal",
    "sweep",
    "max_pressure_ratio",
    "macrocontact_radius_ratio",
    "improved_max_pressure_ratio",
    "improved_macrocontact_radius_ratio",
]

__version__ = "0.1.0"


# The case functions are the compiled ones themselves (no extra Python call per solve);
# their docstrings come from the Rust side.
hertz = _roughcontact.hertz
solve = _roughcontact.solve
thermal = _roughcontact.thermal


def _flat(*arrays):
    b = np.broadcast_arrays(*[np.asarray(a, dtype=np.float64) for a in arrays])
    return b[0].shape, [np.ascontiguousarray(x).ravel() for x in b]


def sweep(alpha, tau, modulus_to_hardness):
    """The full model (constant hardness) over arrays of the dimensionless groups.

    ``alpha`` (Eq. 22), ``tau`` (Eq. 23) and ``modulus_to_hardness`` (E'/H_mic) broadcast
    against each other. Solved in parallel without the GIL. Returns a dict of float64
    arrays of the broadcast shape: ``max_pressure_ratio`` (P0/P0_Hz),
    ``macrocontact_radius_ratio`` (a_L/a_Hz), ``gamma``, ``iterations``, the paper's
    correlations ``eq24_max_pressure_ratio``, ``eq26_...``, ``eq25_...``, the improved ones,
    ``hardness_to_hertz_pressure``; and ``errors`` (a list, ``None`` where solved; NaN in
    the arrays where not).
    """
    shape, (a, t, e) = _flat(alpha, tau, modulus_to_hardness)
    out, errors = _roughcontact._sweep(a, t, e)
    result = {k: v.reshape(shape) for k, v in out.items()}
    result["errors"] = errors
    return result


def _vectorised(which, x, y):
    shape, (a, b) = _flat(x, y)
    out = _roughcontact._correlation(which, a, b).reshape(shape)
    return out if out.shape else float(out)


def max_pressure_ratio(alpha, tau):
    """P0/P0_Hz by Eq. (24), element-wise over arrays (or scalars)."""
    return _vectorised("eq24", alpha, tau)


def macrocontact_radius_ratio(alpha, tau, correlation="eq26"):
    """a_L/a_Hz by Eq. (26) (default) or Eq. (25) with Eq. (24), element-wise."""
    if correlation not in ("eq26", "eq25"):
        raise ValueError(f"correlation = {correlation!r}: must be 'eq26' or 'eq25'")
    return _vectorised(correlation, alpha, tau)


def improved_max_pressure_ratio(alpha, hardness_to_hertz_pressure):
    """P0/P0_Hz by the improved correlation in (alpha, H_mic/P0_Hz), element-wise."""
    return _vectorised("improved_p", alpha, hardness_to_hertz_pressure)


def improved_macrocontact_radius_ratio(alpha, hardness_to_hertz_pressure):
    """a_L/a_Hz by the improved correlation in (alpha, H_mic/P0_Hz), element-wise."""
    return _vectorised("improved_a", alpha, hardness_to_hertz_pressure)
