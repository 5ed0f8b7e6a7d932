#!/usr/bin/env python3
"""Decay rates of the lattice's plane waves against transport theory's.

The 6-direction lattice (Device/Kernels/rsLattice.cl: collision
a [(1 - s) f_i + s F / 6], s = 2 tau / (2 + tau), a = exp(-sigma_a h), one hop
per step) carries a steady mode exp(-kappa z + i k x) where the 6 x 6 map of
one step has the eigenvalue 1. Transport theory's isotropic kernel depends on
the wavevector's square only: kappa = sqrt(K0^2 + k^2) with
1 = c atanh(K0) / K0 (c the albedo). Rates per sigma_t.

Usage: /usr/bin/python3 lattice_dispersion.py   (numpy, scipy)
"""
import numpy as np
from scipy.optimize import brentq


def step_minus_one(kappa, k, tau, c):
    s = 2 * tau / (2 + tau)
    a = np.exp(-(1 - c) * tau)
    # f_d(r) = g_d(r - c_d): the factor exp(-i q . c_d), q = (k, 0, i kappa);
    # directions +z, -z, +x, -x, +y, -y
    fac = np.array([np.exp(kappa), np.exp(-kappa), np.exp(-1j * k), np.exp(1j * k), 1, 1])
    m = a * ((1 - s) * np.diag(fac) + s / 6 * np.tile(fac, (6, 1)))
    return np.linalg.det(m - np.eye(6)).real


def lattice_kappa(k, tau, c):
    xs = np.linspace(1e-4, 3 * tau, 3000)
    d = [step_minus_one(x, k * tau, tau, c) for x in xs]
    for i in range(len(xs) - 1):
        if d[i] * d[i + 1] < 0:
            return brentq(step_minus_one, xs[i], xs[i + 1], args=(k * tau, tau, c)) / tau
    return float('nan')


def transport_k0(c):
    return brentq(lambda x: 1 - c * np.arctanh(x) / x, 1e-9, 1 - 1e-12)


print("albedo  tau_t  k/sigma_t  lattice  transport  diffusion(k=0)")
for c in (0.95, 0.99, 0.999):
    k0 = transport_k0(c)
    for tau in (0.5, 1.0, 2.0):
        for k in (0.0, 0.154, 0.25):
            print("%6.3f  %5.2f  %9.3f  %7.4f  %9.4f  %7.4f" % (
                c, tau, k, lattice_kappa(k, tau, c), np.sqrt(k0 ** 2 + k ** 2),
                np.sqrt(3 * (1 - c))))
