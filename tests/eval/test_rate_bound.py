import math

import pytest

from app.eval.rate_bound import _binom_cdf, rate_upper_bound


def test_zero_events_bound_is_about_three_over_n():
    for n in (90, 300, 1926):  # −ln 0.05 ≈ 3.0 once n is large
        u = rate_upper_bound(0, n)
        assert (1 - u) ** n == pytest.approx(0.05)  # the chance of seeing none at that rate
        assert 2.9 / n < u < 3.0 / n


def test_bound_is_the_rate_at_which_so_few_events_have_five_percent_chance():
    # Clopper–Pearson one-sided 95 %: 1 in 10 → 0.3942 (tables); 3 in 1926 → Poisson's 7.75 / n
    assert rate_upper_bound(1, 10) == pytest.approx(0.3942, abs=1e-4)
    assert rate_upper_bound(3, 1926) == pytest.approx(7.754 / 1926, rel=2e-3)
    for k, n in ((1, 10), (3, 1926), (7, 90)):
        assert _binom_cdf(k, n, rate_upper_bound(k, n)) == pytest.approx(0.05, abs=1e-9)


def test_bound_grows_with_events_and_confidence():
    bounds = [rate_upper_bound(k, 50) for k in range(51)]
    assert all(a < b for a, b in zip(bounds[:-1], bounds[1:], strict=True))
    assert bounds[-1] == 1.0
    assert rate_upper_bound(2, 50, 0.99) > rate_upper_bound(2, 50, 0.95) > rate_upper_bound(2, 50, 0.5)
    assert all(math.isfinite(b) and b >= k / 50 for k, b in enumerate(bounds))


@pytest.mark.parametrize("k, n, conf", [(-1, 10, 0.95), (11, 10, 0.95), (0, 0, 0.95), (1, 10, 1.0), (1, 10, 0.0)])
def test_bad_arguments_are_refused(k, n, conf):
    with pytest.raises(ValueError, match="need 0 ≤ k ≤ n|confidence must lie"):
        rate_upper_bound(k, n, conf)
