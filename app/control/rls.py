"""Recursive least squares with forgetting, for the few image gains eyels+ learns online.

``y ≈ θ · x`` with a two-element x (e.g. ΔR and ΔV of the last step): each step's command and
the change it caused in the image refine θ; old steps fade by ``forget`` per step, because the
gains drift as the needle moves.
"""

from __future__ import annotations


class RLS2:
    def __init__(self, theta: tuple[float, float] = (0.0, 0.0), forget: float = 0.95,
                 prior_var: float = 100.0) -> None:
        self.forget = forget
        self.theta = list(theta)
        self.P = [[prior_var, 0.0], [0.0, prior_var]]
        self.n = 0

    def update(self, x0: float, x1: float, y: float) -> None:
        P, th, lam = self.P, self.theta, self.forget
        px0 = P[0][0] * x0 + P[0][1] * x1
        px1 = P[1][0] * x0 + P[1][1] * x1
        denom = lam + x0 * px0 + x1 * px1
        g0, g1 = px0 / denom, px1 / denom
        err = y - (th[0] * x0 + th[1] * x1)
        th[0] += g0 * err
        th[1] += g1 * err
        # P = (P − g xᵀP) / λ, with xᵀP = (px0, px1) since P is symmetric
        self.P = [[(P[0][0] - g0 * px0) / lam, (P[0][1] - g0 * px1) / lam],
                  [(P[1][0] - g1 * px0) / lam, (P[1][1] - g1 * px1) / lam]]
        self.n += 1
