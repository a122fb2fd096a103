# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""SPH kernels for the Python side of the tests (post-processing: Shepard
interpolation, packing criteria), one definition each.  The C++ kernels in
src/SPH/kernels are the solver's; these follow the same definitions.

    wendland_c2(r, h, dim=2)  Wendland C2, support 2h, normalised in 2D
                              (7/(4 pi h^2)) or 3D (21/(16 pi h^3))

Used by tests/cases/{hydrostaticTank,cavity,packing} and
tests/stability/{hydrostaticLong,rotatingPatch}.py and tests/study/study.py.
"""
import numpy as np

SUPPORT = {"wendlandC2": 2.0, "wendlandC4": 2.0, "cubicSpline": 2.0, "quinticSpline": 3.0, "gaussian": 3.0}


def wendland_c2_sigma(h, dim=2):
    """The normalisation of Wendland C2 with smoothing length h."""
    if dim == 2:
        return 7.0/(4.0*np.pi*h**2)
    if dim == 3:
        return 21.0/(16.0*np.pi*h**3)
    raise ValueError("wendland_c2: dim %r (2 or 3)" % (dim,))


def wendland_c2(r, h, dim=2):
    """Wendland C2 W(r, h) = sigma (1 - q/2)^4 (2q + 1) for q = r/h < 2, else 0
    (r: distances, any shape)."""
    q = np.array(r, dtype=float, ndmin=1)/h     # a new array: the steps below work in place
    w = 1.0 - 0.5*q
    np.maximum(w, 0.0, out=w)                   # 0 for q >= 2
    w *= w
    w *= w                                      # (1 - q/2)^4
    q *= 2.0
    q += 1.0
    w *= q
    w *= wendland_c2_sigma(h, dim)
    return w.reshape(np.shape(r))


if __name__ == "__main__":
    # self-check: unit integral in 2D and 3D
    h = 0.3
    r = np.linspace(0, 2*h, 200001)
    dr = r[1] - r[0]
    i2 = np.trapz(wendland_c2(r, h, 2)*2*np.pi*r, dx=dr)
    i3 = np.trapz(wendland_c2(r, h, 3)*4*np.pi*r**2, dx=dr)
    print("integral 2D %.8f, 3D %.8f" % (i2, i3))
    assert abs(i2 - 1) < 1e-6 and abs(i3 - 1) < 1e-6
