"""The within-scene spread of the gap-per-height gain and of the light's effective height."""

from app.control.descent import ratio_allowance
from app.control.shield import SHIELD_PRIOR_K_PX_PER_MM
from app.eval.gain_spread import descent_pairs, samples, within_scene_spread


def test_the_shield_prior_bounds_the_gain_and_the_light_height_varies_less_than_the_gain():
    rows = samples(range(12), per_scene=30)
    s = within_scene_spread(rows)
    assert s["scenes"] >= 8
    assert s["k_max_px_per_mm"] <= SHIELD_PRIOR_K_PX_PER_MM
    assert s["light_height_min_mm"] > 2.0
    assert s["light_height_rel_spread_median"] < 0.5 * s["k_rel_spread_median"]


def test_the_descent_tests_allowance_holds_for_exact_shadows():
    ratios, apart = descent_pairs(range(40))
    assert len(ratios) > 500
    assert (ratios <= ratio_allowance(apart)).all() and (1.0 / ratios <= ratio_allowance(apart)).all()
    assert ratios.max() > 1.02  # the light's effective height does change between the tips
