"""The closed forms of coulomb2d's reference library (reference/ in C++), with the keys of
`coulomb2d reference ... --json`. Parameters are keyword-only; mu_s defaults to mu_k. Numbers are
floats (NaN or inf where the command writes null). Bad parameters raise ValueError.

    den_hartog(beta, Omega, xi, mu_k, mu_s)        Den Hartog's non-stop steady state
    den_hartog_state(t, beta=..., ...)             its (x, x') at the times t (numpy arrays)
    den_hartog_boundary(Omega, xi)                 the largest mu/beta of the non-stop motion
    den_hartog_chart(Omegas=None, xis=None)        Den Hartog's chart, a list of rows
    undamped_turning_point_boundary(Omega)         condition (3) at xi = 0, closed form
    circle(beta, Omega, xi, mu_k, mu_s)            the exact circle under a rotating force
    circle_floquet(beta, Omega, xi, mu_k)          its Floquet multipliers (rotating frame)
    den_hartog_floquet(beta, Omega, xi, mu_k, mu_s)  the in-line multipliers of Den Hartog's orbit
    two_stop(beta, Omega, xi, mu_k, mu_s)          the symmetric two-stop orbit (shooting)
    two_stop_state(t, beta=..., ...)               its (x, x') at the times t
    free_decay(x0, xi, mu_k, mu_s)                 free decay: rest positions, half-swing time
"""

from ._core import _reference as _r

den_hartog = _r.den_hartog
den_hartog_state = _r.den_hartog_state
den_hartog_boundary = _r.den_hartog_boundary
den_hartog_chart = _r.den_hartog_chart
undamped_turning_point_boundary = _r.undamped_turning_point_boundary
circle = _r.circle
circle_floquet = _r.circle_floquet
den_hartog_floquet = _r.den_hartog_floquet
two_stop = _r.two_stop
two_stop_state = _r.two_stop_state
free_decay = _r.free_decay

__all__ = ["den_hartog", "den_hartog_state", "den_hartog_boundary", "den_hartog_chart",
           "undamped_turning_point_boundary", "circle", "circle_floquet", "den_hartog_floquet",
           "two_stop", "two_stop_state",
           "free_decay"]
