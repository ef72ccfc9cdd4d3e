import json

import numpy as np
import pytest
import yaml

from app.cli import main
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
