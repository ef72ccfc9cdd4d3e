import json

import cv2
import numpy as np
import pytest
import yaml

from app.cli import main
from app.geometry.crop import CropBox, crop
from app.sim.dataset import (
    DATASET_CLASSES,
    downscale,
    generate,
    label_lines,
    mask_polygons,
    scenario_seed,
    write_dataset,
)


def test_polygons_one_per_component():
    m = np.zeros((100, 100), bool)
    m[10:20, 10:40] = True
    m[60:90, 50:60] = True
    m[95, 95] = True  # a speck below the minimum area is no instance
    polys = mask_polygons(m)
    assert len(polys) == 2
    lines = label_lines({"needle": m, "needle_shadow": np.zeros_like(m)})
    assert len(lines) == 2 and all(line.startswith("0 ") for line in lines)


def test_scenario_seeds_are_distinct_and_deterministic():
    seeds = [scenario_seed(3, i) for i in range(2000)]
    assert len(set(seeds)) == 2000
    assert seeds == [scenario_seed(3, i) for i in range(2000)]
    assert not set(seeds) & {scenario_seed(4, i) for i in range(2000)}


def test_dataset_export_is_consistent(tmp_path):
    out = tmp_path / "ds"
    assert main(["dataset", "--n", "6", "--seed", "5", "--out", str(out), "--imgsz", "320"]) == 0
    data = yaml.safe_load((out / "data.yaml").read_text())
    assert data["names"] == {0: "needle", 1: "needle_shadow"} and data["train"] == "images/train"
    rows = [json.loads(line) for line in (out / "manifest.jsonl").read_text().splitlines()]
    assert len(rows) == 6
    assert [r["scenario_seed"] for r in rows] == [scenario_seed(5, i) for i in range(6)]
    n_instances = 0
    for r in rows:
        img = out / r["file"]
        assert img.is_file() and r["file"].startswith(f"images/{r['split']}/")
        label = out / r["file"].replace("images/", "labels/").replace(".jpg", ".txt")
        for line in label.read_text().splitlines():
            cls, *coords = line.split()
            xy = np.array(coords, float)
            assert int(cls) in range(len(DATASET_CLASSES)) and len(xy) >= 6 and len(xy) % 2 == 0
            assert np.all((xy >= 0) & (xy <= 1))
            n_instances += 1
    assert n_instances >= 6  # the needle is in view in every image
    assert len(list((out / "images").rglob("*.jpg"))) == 6


def test_same_seed_same_dataset(tmp_path):
    a = [s.image for s in generate(2, 9, imgsz=128)]
    b = [s.image for s in generate(2, 9, imgsz=128)]
    assert all(np.array_equal(x, y) for x, y in zip(a, b, strict=True))
    write_dataset(tmp_path / "x", generate(1, 9, imgsz=128))
    assert (tmp_path / "x" / "data.yaml").is_file()


def test_bad_fundus_dir_is_refused(tmp_path, capsys):
    assert main(["dataset", "--n", "2", "--out", str(tmp_path / "d"), "--fundus-dir", str(tmp_path / "none")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--fundus-dir" in err[0]


@pytest.mark.parametrize("extra", [["--n", "0"], ["--imgsz", "40"], ["--out", "/proc/no/such/dir"]])
def test_bad_dataset_arguments_are_one_line_errors(tmp_path, capsys, extra):
    args = ["dataset", "--n", "1", "--out", str(tmp_path / "d"), *extra]
    assert main(args) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("eyels dataset: error: --")


def test_small_images_are_downscaled_full_renders():
    # The segmenter downscales full-resolution frames; training images must be made the same way.
    full = next(generate(1, 4)).image
    small = next(generate(1, 4, imgsz=256))
    assert full.shape == (1024, 1024, 3) and small.image.shape == (256, 256, 3)
    assert np.array_equal(small.image, downscale(full, 256))
    assert small.labels == next(generate(1, 4)).labels  # labels come from the full-resolution masks


def test_crops_are_one_to_one_round_the_tip_with_cropped_labels(tmp_path):
    out = tmp_path / "crops"
    assert main(["dataset", "--n", "8", "--seed", "33", "--crop", "320", "--out", str(out)]) == 0
    rows = [json.loads(line) for line in (out / "manifest.jsonl").read_text().splitlines()]
    assert len(rows) == 8
    offsets = []
    for r in rows:
        x0, y0, x1, y1 = r["crop"]
        assert x1 - x0 == y1 - y0 == 320 and min(x0, y0) >= 0 and max(x1, y1) <= 1024
        assert cv2.imread(str(out / r["file"])).shape == (320, 320, 3)  # 1:1, not resized
    # The same frame through the renderer: the crop is its pixels and its masks' polygons.
    smp = next(generate(1, 33, crop_px=320))
    assert smp.crop == rows[0]["crop"]
    full = next(generate(1, 33))  # the full frame of the same scenario, downscaled by nothing
    x0, y0, x1, y1 = smp.crop
    assert np.array_equal(smp.image, full.image[y0:y1, x0:x1])
    for s in generate(8, 33, crop_px=320):
        offsets.append(s.crop[:2])
        assert any(line.startswith("0 ") for line in s.labels)  # the needle tip is always in the crop
    assert len({tuple(o) for o in offsets}) == 8  # placed per image, not fixed


def test_crop_labels_are_the_cropped_masks():
    m = np.zeros((1024, 1024), bool)
    m[500:520, 100:700] = True  # a bar that runs out of the crop on its left
    box = CropBox(400, 400, 320)
    lines = label_lines({"needle": crop(m, box), "needle_shadow": np.zeros((320, 320), bool)})
    assert len(lines) == 1
    xy = np.array(lines[0].split()[1:], float).reshape(-1, 2) * 320
    assert xy[:, 0].min() < 1 and 299 <= xy[:, 0].max() <= 320  # x 400..700 of the frame → 0..300
    assert 99 <= xy[:, 1].min() <= 101 and 119 <= xy[:, 1].max() <= 121


@pytest.mark.parametrize("extra", [["--crop", "32"], ["--crop", "320", "--imgsz", "320"]])
def test_bad_crop_arguments_are_one_line_errors(tmp_path, capsys, extra):
    assert main(["dataset", "--n", "1", "--out", str(tmp_path / "d"), *extra]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--crop" in err[0]
    assert not (tmp_path / "d").exists()
