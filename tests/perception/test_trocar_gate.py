"""The trocar estimate keeps to the lines that agree with it (see app.perception.trocar)."""

from __future__ import annotations

import numpy as np

from app.perception.features import Line2D
from app.perception.trocar import MAX_REJECTED_RUN, TrocarEstimator

TROCAR = np.array([1120.0, 164.0])


def _line(angle_deg: float, through: np.ndarray = TROCAR, offset_px: float = 0.0) -> Line2D:
    d = np.array([np.cos(np.radians(angle_deg)), np.sin(np.radians(angle_deg))])
    normal = np.array([-d[1], d[0]])
    return Line2D(through - 300.0 * d + offset_px * normal, d)


def _noisy_lines(n: int, rng: np.random.Generator, start_deg: float = 167.0) -> list[Line2D]:
    """Lines through TROCAR turning 0.2° a frame, each off by ~0.15 px (a mask's scatter)."""
    return [_line(start_deg + 0.2 * i, offset_px=rng.normal(0.0, 0.15)) for i in range(n)]


def test_a_line_far_off_the_others_does_not_move_the_estimate() -> None:
    est = TrocarEstimator()
    for line in _noisy_lines(10, np.random.default_rng(0)):
        est.add(line)
    before = est.estimate_px
    assert np.linalg.norm(before - TROCAR) < 15.0
    est.add(_line(167.4, offset_px=3.5))  # a blob merged with the probe's glow: 3.5 px off
    assert est.rejected == 1
    assert np.array_equal(est.estimate_px, before)
    # Taken in, the same line would have moved the plain least-squares point by over 20 px.
    lines = _noisy_lines(10, np.random.default_rng(0)) + [_line(167.4, offset_px=3.5)]
    normals = np.array([[-ln.direction[1], ln.direction[0]] for ln in lines])
    offsets = np.array([n @ ln.point_px for n, ln in zip(normals, lines, strict=True)])
    plain = np.linalg.lstsq(normals, offsets, rcond=None)[0]
    assert np.linalg.norm(plain - before) > 20.0


def test_lines_that_agree_are_all_kept_and_exact_ones_locate_the_trocar_exactly() -> None:
    est = TrocarEstimator()
    for line in _noisy_lines(40, np.random.default_rng(1)):
        est.add(line)
    assert est.rejected == 0 and est.n_lines == 40
    exact = TrocarEstimator()
    for i in range(12):
        exact.add(_line(160.0 + 0.5 * i))
    assert exact.rejected == 0
    assert np.linalg.norm(exact.estimate_px - TROCAR) < 1e-6


def test_a_long_run_of_disagreeing_lines_starts_the_estimate_again() -> None:
    est = TrocarEstimator()
    for line in _noisy_lines(10, np.random.default_rng(2)):
        est.add(line)
    elsewhere = np.array([900.0, 400.0])  # an estimate that was wrong all along
    for i in range(MAX_REJECTED_RUN + 12):
        est.add(_line(150.0 + 0.3 * i, through=elsewhere))
    assert est.rejected >= MAX_REJECTED_RUN
    assert np.linalg.norm(est.estimate_px - elsewhere) < 1e-6
