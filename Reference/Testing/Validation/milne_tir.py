#!/usr/bin/env python3
"""Extrapolation length of a conservative half-space whose surface reflects
totally inside the critical cone: the Milne problem with total internal
reflection, the target of the lattice's vacuum rule (rs_milne_length in
Device/Kernels/rsLattice.cl).

Isotropic scattering, albedo 1, sigma_t = 1. The medium z > 0 has index n;
rays reaching z = 0 with |mu| < mu_c = sqrt(1 - 1/n^2) reflect specularly,
the others leave (no Fresnel reflection, as in the reference renderer). A
plane source at z = 25 in a slab of 30 mean free paths; between the surface
and the source, away from both, the scalar flux is linear, phi = A (z + lambda).

Discretisation: cells of 0.02 mean free paths, collision probabilities
between cells integrated exactly per direction, Gauss-Legendre quadrature
split at mu_c (32 nodes on each side). The collision densities solve
C = K C + K e_source directly. Checks: rows of K sum to 1 in the interior;
n = 1 gives 0.71037 (Milne's 0.71045); halving the cells and doubling the
nodes moves lambda by less than 1e-4 at n = 1.2, 1.5 and 2.

Usage: /usr/bin/python3 milne_tir.py [n ...]   (numpy)
"""
import sys

import numpy as np
from numpy.polynomial.legendre import leggauss


def milne_length(n, L=30.0, dz=0.02, nodes=32, source_z=25.0):
    N = int(round(L / dz))
    z = (np.arange(N) + 0.5) * dz
    mu_c = np.sqrt(1.0 - 1.0 / n ** 2) if n > 1.0 else 0.0
    x, w = leggauss(nodes)
    if mu_c > 0.0:
        mu = np.concatenate([0.5 * mu_c * (x + 1), mu_c + 0.5 * (1 - mu_c) * (x + 1)])
        wt = np.concatenate([0.5 * mu_c * w, 0.5 * (1 - mu_c) * w])
    else:
        mu, wt = 0.5 * (x + 1), 0.5 * w
    i = np.arange(N)
    sep = np.abs(i[:, None] - i[None, :])
    mirror = i[:, None] + i[None, :]
    # K[i, j]: probability that a particle emitted isotropically, uniformly in
    # cell j, has its next collision in cell i (half the particles per
    # hemisphere; wt sums to 1 over mu in (0, 1)).
    K = np.zeros((N, N))
    for m, wm in zip(mu, wt):
        g = (m / dz) * (1.0 - np.exp(-dz / m)) ** 2
        k = np.where(sep == 0, 1.0 - (m / dz) * (1.0 - np.exp(-dz / m)),
                     0.5 * g * np.exp(-(np.maximum(sep, 1) - 1) * dz / m))
        if m < mu_c:
            # headed for the surface, reflected, collides in cell i
            k = k + 0.5 * g * np.exp(-mirror * dz / m)
        K += wm * k
    js = int(source_z / dz)
    C = np.linalg.solve(np.eye(N) - K, K[:, js])
    phi = C / dz
    fit = (z > 5.0) & (z < 20.0)
    slope, icpt = np.polyfit(z[fit], phi[fit], 1)
    return icpt / slope


def marshak_milne(n):
    """Marshak's condition with total internal reflection plus Milne's
    correction over Marshak's 2/3 (the approximation it replaces)."""
    q2 = 1.0 / n ** 2 if n > 1.0 else 1.0
    c2 = 1.0 - q2
    return 2.0 * (1.0 + c2 ** 1.5) / (3.0 * q2) + 0.7104 - 2.0 / 3.0


if __name__ == "__main__":
    ns = [float(a) for a in sys.argv[1:]] or [1.0, 1.05, 1.1, 1.15, 1.2, 1.25, 1.3, 1.35, 1.4,
                                              1.45, 1.5, 1.6, 1.7, 1.8, 1.9, 2.0, 2.2, 2.4, 2.6,
                                              2.8, 3.0]
    print("   n   sigma_t lambda   Marshak + Milne   ratio")
    for n in ns:
        lam = milne_length(n)
        print("%5.2f   %10.5f   %12.4f   %8.4f" % (n, lam, marshak_milne(n), marshak_milne(n) / lam))
