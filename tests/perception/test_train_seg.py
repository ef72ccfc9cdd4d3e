"""`eyels train-seg`: a warm start from the shipped weights trains, offline, and writes loadable weights."""

from __future__ import annotations

import shutil

import pytest

from app.cli import main
from app.perception.segmentation import DEFAULT_WEIGHTS, SEG_CLASSES
from app.perception.train import train_seg
from app.sim.dataset import generate, write_dataset


def test_warm_start_one_epoch_writes_loadable_weights(tmp_path) -> None:
    write_dataset(tmp_path / "ds", generate(6, 31, imgsz=128))
    out = tmp_path / "w.pt"
    r = train_seg(tmp_path / "ds", out, epochs=1, imgsz=128, init=DEFAULT_WEIGHTS, batch=4,
                  name="pytest-train-seg", close_mosaic=1)
    try:
        assert r.epochs_done == 1 and out.is_file() and out.stat().st_size > 100_000
        from app.perception.yolo_seg import YoloSegmenter

        seg = YoloSegmenter(out)
        assert seg.imgsz == 128  # inference uses the training size recorded in the weights
        assert set(SEG_CLASSES) <= set(seg._class_of.values())
    finally:
        shutil.rmtree(r.run_dir, ignore_errors=True)


@pytest.mark.parametrize("flag, value", [("--close-mosaic", "-1"), ("--imgsz", "100"), ("--hours", "0")])
def test_bad_training_arguments_are_one_line_errors(tmp_path, capsys, flag, value) -> None:
    write_dataset(tmp_path / "ds", generate(1, 31, imgsz=64))
    args = ["train-seg", "--data", str(tmp_path / "ds"), "--out", str(tmp_path / "w.pt"), flag, value]
    assert main(args) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and flag in err[0]
