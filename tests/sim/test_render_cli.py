import cv2

from app.cli import main


def test_render_command_writes_image_and_overlay(tmp_path):
    out = tmp_path / "frame.png"
    assert main(["render", "--seed", "2", "--out", str(out), "--overlay"]) == 0
    img, ov = cv2.imread(str(out)), cv2.imread(str(tmp_path / "frame_overlay.png"))
    assert img.shape == (1024, 1024, 3) and ov.shape == img.shape
    assert (ov != img).any()  # the overlay draws something


def test_render_with_missing_fundus_is_one_line_error(tmp_path, capsys):
    code = main(["render", "--seed", "0", "--fundus", str(tmp_path / "missing.jpg"), "--out", str(tmp_path / "f.png")])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1 and "fundus" in err[0]
    assert not (tmp_path / "f.png").exists()
