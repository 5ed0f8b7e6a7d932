#!/usr/bin/env python3
"""Decay rates of the lattice's plane waves against transport theory's.

A 6-direction lattice relaxes, per axis, the flux J = f_+ - f_- by (1 - s)
and the axis's excess S - F/3 (S = f_+ + f_-, F = sum_i f_i) by (1 - sq),
then multiplies by the survival a = exp(-sigma_a h); one hop per step;
s = 2 tau / (2 + tau). The kernel (Device/Kernels/rsLattice.cl, rs_collide)
uses one relaxation time, sq = s. It
carries a steady mode exp(-kappa z + i k x) where the 6 x 6 map of one step
has the eigenvalue 1. Transport theory's isotropic kernel depends on the
wavevector's square only: kappa = sqrt(K0^2 + k^2) with 1 = c atanh(K0) / K0
(c the albedo). Rates per sigma_t.

Three collisions: one relaxation time (sq = s); the isotropic quadrupole
relaxation sq = 6 (2 - s) / (6 - s), which makes the conservative lattice's
kappa = k (1 + O(k^4)) (printed: beta of kappa = k (1 + beta k^2), fitted at
k = 0.05); and that value held at 3 s / 2 ("held"), where the collision stops
being a map with non-negative entries (Documentation/lattice-boltzmann.md).

Usage: /usr/bin/python3 lattice_dispersion.py   (numpy, scipy)
"""
import numpy as np
from scipy.optimize import brentq


def collision(s, sq):
    """6 x 6 matrix of the collision; directions +z, -z, +x, -x, +y, -y."""
    C = np.zeros((6, 6))
    for j in range(6):
        f = np.zeros(6)
        f[j] = 1.0
        S = f[0::2] + f[1::2]
        J = f[0::2] - f[1::2]
        third = f.sum() / 3
        S2 = third + (1 - sq) * (S - third)
        J2 = (1 - s) * J
        C[0::2, j] = 0.5 * (S2 + J2)
        C[1::2, j] = 0.5 * (S2 - J2)
    return C


def step_minus_one(kappa, k, tau, c, sq_rule):
    s = 2 * tau / (2 + tau)
    a = np.exp(-(1 - c) * tau)
    # f_d(r) = g_d(r - c_d): the factor exp(-i q . c_d), q = (k, 0, i kappa)
    fac = np.array([np.exp(kappa), np.exp(-kappa), np.exp(-1j * k), np.exp(1j * k), 1, 1])
    m = a * collision(s, sq_rule(s)) @ np.diag(fac)
    return np.linalg.det(m - np.eye(6)).real


def lattice_kappa(k, tau, c, sq_rule, lo=1e-4, hi=None, n=1500):
    hi = 3 * tau if hi is None else hi
    xs = np.linspace(lo, hi, n)
    d = [step_minus_one(x, k * tau, tau, c, sq_rule) for x in xs]
    for i in range(len(xs) - 1):
        if d[i] * d[i + 1] < 0:
            return brentq(step_minus_one, xs[i], xs[i + 1], args=(k * tau, tau, c, sq_rule),
                          xtol=1e-14) / tau
    return float('nan')


def transport_k0(c):
    return brentq(lambda x: 1 - c * np.arctanh(x) / x, 1e-9, 1 - 1e-12)


RULES = {
    "one time": lambda s: s,
    "isotropic": lambda s: 6 * (2 - s) / (6 - s),
    "held": lambda s: min(6 * (2 - s) / (6 - s), 1.5 * s),
}

if __name__ == "__main__":
    print("beta of the conservative lattice, kappa = k (1 + beta k^2) at k = 0.05 sigma_t:")
    for tau in (0.25, 0.5, 1.0, 2.0, 4.0):
        k = 0.05
        row = []
        for name, rule in RULES.items():
            kap = lattice_kappa(k, tau, 1.0, rule, lo=0.5 * k * tau, hi=1.5 * k * tau + 1e-3, n=400)
            row.append("%s %+.3f" % (name, (kap / k - 1) / k ** 2))
        print("  tau_t %.2f: %s" % (tau, ", ".join(row)))
    print()
    print("albedo  tau_t  k/sigma_t  one time  isotropic    held  transport")
    for c in (0.95, 0.99, 0.999):
        k0 = transport_k0(c)
        for tau in (0.25, 0.5, 1.0, 2.0):
            for k in (0.0, 0.154, 0.25):
                print("%6.3f  %5.2f  %9.3f  %8.4f  %9.4f  %6.4f  %9.4f" % (
                    c, tau, k, lattice_kappa(k, tau, c, RULES["one time"]),
                    lattice_kappa(k, tau, c, RULES["isotropic"]),
                    lattice_kappa(k, tau, c, RULES["held"]), np.sqrt(k0 ** 2 + k ** 2)))
    print()
    print("relative error of kappa against transport over albedo 0.9-0.999, tau_t 0.25-1, "
          "k 0-0.3 sigma_t:")
    for name, rule in RULES.items():
        errs = []
        for c in (0.9, 0.95, 0.99, 0.999):
            k0 = transport_k0(c)
            for tau in (0.25, 0.5, 1.0):
                for k in (0.0, 0.1, 0.2, 0.3):
                    errs.append(lattice_kappa(k, tau, c, rule, n=300) / np.sqrt(k0 ** 2 + k ** 2) - 1)
        e = np.array(errs)
        print("  %-9s rms %.4f, worst %.4f" % (name, np.sqrt((e ** 2).mean()), np.abs(e).max()))
