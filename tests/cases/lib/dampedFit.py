# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""Least-squares fits of damped oscillations (numpy only), for the wave
and oscillation tests:

    fit_damped_cosine(t, q, gamma0, omega0)
        q ~ c + exp(-gamma t) (A cos(omega t) + B sin(omega t))
    fit_damped_energy(t, e, Gamma0, omega0)
        e ~ c + exp(-Gamma t) (P + Q cos(2 omega t) + R sin(2 omega t))

Both return a dict of the parameters and the RMS residual over the RMS of
the data (rel_residual).  The nonlinear parameters (rates and frequency)
are found by Levenberg-Marquardt on the variable-projection residual (the
linear coefficients solved exactly for each trial), started from the
given estimates.
"""
import numpy as np


def _varpro(t, y, basis, theta0, scale):
    """Minimises |y - M(theta) c(theta)| over theta (c by linear least
    squares); basis(t, theta) -> (n, m) matrix."""
    def resid(th):
        M = basis(t, th)
        c, *_ = np.linalg.lstsq(M, y, rcond=None)
        return y - M @ c, c

    th = np.array(theta0, dtype=float)
    r, c = resid(th)
    lam = 1e-3
    for _ in range(200):
        J = np.empty((len(t), len(th)))
        for i in range(len(th)):
            d = np.zeros_like(th)
            d[i] = 1e-6*scale[i]
            J[:, i] = (resid(th + d)[0] - r)/d[i]
        A = J.T @ J
        g = J.T @ r
        improved = False
        for _ in range(20):
            step = np.linalg.solve(A + lam*np.diag(np.diag(A) + 1e-30), -g)
            rn, cn = resid(th + step)
            if (rn**2).sum() < (r**2).sum():
                th, r, c = th + step, rn, cn
                lam = max(lam/3, 1e-12)
                improved = True
                break
            lam *= 4
        if not improved or np.all(np.abs(step) < 1e-12*np.maximum(np.abs(th), scale)):
            break
    rel = np.sqrt(np.mean(r**2))/max(np.sqrt(np.mean(y**2)), 1e-300)
    return th, c, rel


def fit_damped_cosine(t, q, gamma0, omega0):
    t, q = np.asarray(t, float), np.asarray(q, float)

    def basis(t, th):
        e = np.exp(-th[0]*t)
        return np.column_stack([np.ones_like(t), e*np.cos(th[1]*t), e*np.sin(th[1]*t)])

    th, c, rel = _varpro(t, q, basis, (gamma0, omega0), (max(abs(gamma0), 1e-3*omega0), omega0))
    return {"gamma": th[0], "omega": th[1], "c": c[0], "A": c[1], "B": c[2], "rel_residual": rel}


def fit_damped_energy(t, e, Gamma0, omega0):
    t, e = np.asarray(t, float), np.asarray(e, float)

    def basis(t, th):
        d = np.exp(-th[0]*t)
        return np.column_stack([np.ones_like(t), d, d*np.cos(2*th[1]*t), d*np.sin(2*th[1]*t)])

    th, c, rel = _varpro(t, e, basis, (Gamma0, omega0), (max(abs(Gamma0), 1e-3*omega0), omega0))
    return {"Gamma": th[0], "omega": th[1], "c": c[0], "P": c[1], "Q": c[2], "R": c[3], "rel_residual": rel}


if __name__ == "__main__":
    t = np.linspace(0, 3, 61)
    q = 0.01 + np.exp(-0.15*t)*(0.9*np.cos(7.8*t) + 0.1*np.sin(7.8*t))
    f = fit_damped_cosine(t, q + 1e-4*np.random.default_rng(1).standard_normal(len(t)), 0.1, 7.5)
    print(f)
    assert abs(f["gamma"] - 0.15) < 1e-3 and abs(f["omega"] - 7.8) < 1e-3
    e = 0.5*np.exp(-0.3*t)*np.cos(7.8*t)**2
    f = fit_damped_energy(t, e, 0.2, 7.6)
    print(f)
    assert abs(f["Gamma"] - 0.3) < 1e-6 and abs(f["omega"] - 7.8) < 1e-6
