"""The linear PKMs of docs/method.md §1 written again in NumPy, apart from
models/ (no code shared): the reference the tests compare Scenario.eval
with, and the baseline bench/python_eval_bench.py times it against.

Leg i: carriage direction e_i, q_i = p + o_i - a0_i, q_i_perp its part
across e_i, eta_i = sqrt(L^2 - |q_i_perp|^2), u_i = q_i_perp + eta_i e_i,
rho_i = q_i . e_i - eta_i; A has rows u_i, B = diag(eta_i), J = A^-1 B and
psi are J's singular values, ascending.
"""
from fractions import Fraction

import numpy as np


def _real(literal):
    return float(Fraction(str(literal)))


def legs(scenario_dict):
    """(e, offsets, L) arrays of shape (3, 3), (3, 3), (3,) for the
    Orthoglide and UraneSX presets, from the scenario's literals."""
    m = scenario_dict["mechanism"]
    L = _real(m["leg_length"])
    if m["preset"] == "orthoglide":
        return np.eye(3), np.zeros((3, 3)), np.full(3, L)
    if m["preset"] == "uranesx":
        R, r = _real(m["base_radius"]), _real(m["platform_radius"])
        t = np.array([0.0, 2.0 * np.pi / 3.0, 4.0 * np.pi / 3.0])
        offsets = (r - R) * np.stack([np.cos(t), np.sin(t), np.zeros(3)], axis=1)
        return np.tile([0.0, 0.0, 1.0], (3, 1)), offsets, np.full(3, L)
    raise ValueError("numpy_model: only the orthoglide and uranesx presets")


def evaluate(scenario_dict, points, psi_min, psi_max):
    """psi (n, 3), kappa, rho (n, 3), clearance (n, 3), margins at points
    (n, d); NaN outside a leg cylinder."""
    e, offsets, L = legs(scenario_dict)
    p = np.zeros((len(points), 3))
    p[:, : points.shape[1]] = points
    q = p[:, None, :] + offsets[None, :, :]               # (n, 3 legs, 3)
    along = np.einsum("nij,ij->ni", q, e)                  # q_i . e_i
    perp = q - along[:, :, None] * e[None, :, :]
    clearance = L[None, :] ** 2 - np.einsum("nij,nij->ni", perp, perp)
    inside = np.all(clearance > 0.0, axis=1)
    # outside a cylinder any value keeps the SVD defined; masked below
    eta = np.sqrt(np.where(inside[:, None], np.abs(clearance), 1.0))
    u = perp + eta[:, :, None] * e[None, :, :]            # rows of A
    rho = along - eta
    J = np.linalg.solve(u, eta[:, :, None] * np.eye(3)[None, :, :])  # A^-1 B
    psi = np.sort(np.linalg.svd(J, compute_uv=False), axis=1)
    psi[~inside] = np.nan
    rho[~inside] = np.nan
    rho = np.where(inside[:, None], rho, np.nan)
    return {
        "psi": psi,
        "kappa": psi[:, 2] / psi[:, 0],
        "joints": rho,
        "clearance": clearance,
        "in_cylinders": inside,
        "margin_psi_min": psi[:, 0] - psi_min,
        "margin_psi_max": psi_max - psi[:, 2],
    }
