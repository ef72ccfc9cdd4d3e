import numpy as np

from app.perception.pixels import max_channel, min_max_channel


def test_channel_reductions_equal_numpys_on_a_strided_crop() -> None:
    image = np.random.default_rng(3).integers(0, 256, (64, 80, 3), dtype=np.uint8)
    crop = image[5:50, 7:71]  # rows strided: the segmenters pass crops of the frame
    assert np.array_equal(max_channel(crop), crop.max(axis=2))
    r, g, b, lo, hi = min_max_channel(crop)
    assert np.array_equal(lo, crop.min(axis=2)) and np.array_equal(hi, crop.max(axis=2))
    assert np.array_equal(np.stack([r, g, b], axis=2), crop)
    grey = image[..., 0]
    assert max_channel(grey) is grey
