"""A crude procedural stand-in for microscope renders, used only to pre-train the YOLO model.

Training from scratch on two CPU cores is slow to get past the stage where the network learns
what a thin bright bar and a soft dark band are. These images (an orange disc with vessels, a
silver shaft entering from the rim, a blurred dark band on the fundus) teach that much; the model
is then fine-tuned on real ``eyels dataset`` renders. Run: ``python -m app.perception.proxy_dataset
--n 800 --imgsz 320 --out datasets/proxy``.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import cv2
import numpy as np


def _polygons(mask: np.ndarray) -> list[np.ndarray]:
    contours, _ = cv2.findContours(mask.astype(np.uint8), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
    return [c.reshape(-1, 2) for c in contours if cv2.contourArea(c) >= 4]


def _fundus(rng: np.random.Generator, size: int) -> tuple[np.ndarray, np.ndarray]:
    img = np.zeros((size, size, 3), np.float32)
    c = size / 2 + rng.normal(0, size * 0.02, 2)
    rad = size * rng.uniform(0.4, 0.5)
    window = np.zeros((size, size), np.uint8)
    cv2.circle(window, tuple(int(v) for v in c), int(rad), 1, -1)
    base = np.array([rng.uniform(150, 240), rng.uniform(60, 120), rng.uniform(20, 60)])  # RGB
    yy, xx = np.mgrid[:size, :size]
    fall = 1.0 - 0.5 * (((xx - c[0]) ** 2 + (yy - c[1]) ** 2) / rad**2)
    img[:] = base * fall[..., None]
    for _ in range(rng.integers(4, 10)):  # vessels: random smooth curves from the optic disc
        p = rng.uniform(size * 0.3, size * 0.7, 2)
        pts = [p]
        ang = rng.uniform(0, 2 * np.pi)
        for _ in range(12):
            ang += rng.normal(0, 0.3)
            p = p + size * 0.04 * np.array([np.cos(ang), np.sin(ang)])
            pts.append(p)
        col = base * rng.uniform(0.4, 0.7)
        cv2.polylines(img, [np.int32(pts)], False, col.tolist(), int(rng.integers(1, 4)), cv2.LINE_AA)
    od = rng.uniform(size * 0.3, size * 0.7, 2)
    cv2.circle(img, tuple(int(v) for v in od), int(size * rng.uniform(0.04, 0.07)), (250, 220, 170), -1, cv2.LINE_AA)
    img = cv2.GaussianBlur(img, (0, 0), 1.0)
    return img, window.astype(bool)


def proxy_image(rng: np.random.Generator, size: int) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    """One RGB uint8 image and its boolean masks for ``needle`` and ``needle_shadow``."""
    img, window = _fundus(rng, size)
    entry = np.array([size * rng.uniform(0.75, 1.05), size * rng.uniform(-0.05, 0.3)])
    if rng.random() < 0.3:
        entry = np.array([size * rng.uniform(-0.05, 0.3), size * rng.uniform(-0.05, 0.3)])
    tip = rng.uniform(size * 0.25, size * 0.75, 2)
    width = max(2, int(size * rng.uniform(0.02, 0.04)))
    # Shadow: a band from somewhere toward a tip near the needle tip, only on the lit fundus.
    sh_tip = tip + rng.normal(0, size * 0.08, 2)
    sh_dir = (tip - entry) / np.linalg.norm(tip - entry)
    rot = rng.normal(0, 0.35)
    R = np.array([[np.cos(rot), -np.sin(rot)], [np.sin(rot), np.cos(rot)]])
    sh_back = sh_tip - R @ sh_dir * size * rng.uniform(0.4, 0.9)
    shadow = np.zeros((size, size), np.uint8)
    cv2.line(shadow, tuple(int(v) for v in sh_back), tuple(int(v) for v in sh_tip), 1,
             max(2, int(width * rng.uniform(0.8, 1.6))), cv2.LINE_AA)
    shadow = shadow.astype(bool) & window
    soft = cv2.GaussianBlur(shadow.astype(np.float32), (0, 0), rng.uniform(0.5, 2.0))
    img *= (1.0 - rng.uniform(0.45, 0.8) * soft)[..., None]
    needle = np.zeros((size, size), np.uint8)
    cv2.line(needle, tuple(int(v) for v in entry), tuple(int(v) for v in tip), 1, width, cv2.LINE_AA)
    needle = needle.astype(bool)
    across = np.array([-sh_dir[1], sh_dir[0]])
    yy, xx = np.mgrid[:size, :size]
    t = ((xx - tip[0]) * across[0] + (yy - tip[1]) * across[1]) / (width / 2)
    shade = 0.55 + 0.45 * np.cos(np.clip(t, -1, 1) * 1.4 + rng.normal(0, 0.3))  # cylinder highlight
    grey = rng.uniform(150, 230)
    img[needle] = (grey * shade[needle])[:, None] * np.array([1.0, 1.0, rng.uniform(0.95, 1.1)])
    img[~window & ~needle] = 0
    shadow &= ~needle
    img += rng.normal(0, rng.uniform(1, 6), img.shape)
    return np.clip(img, 0, 255).astype(np.uint8), {"needle": needle, "needle_shadow": shadow}


def write_dataset(out: Path, n: int, size: int, seed: int, val_fraction: float = 0.15) -> None:
    rng = np.random.default_rng(seed)
    for i in range(n):
        split = "val" if i < int(n * val_fraction) else "train"
        img, masks = proxy_image(rng, size)
        (out / "images" / split).mkdir(parents=True, exist_ok=True)
        (out / "labels" / split).mkdir(parents=True, exist_ok=True)
        cv2.imwrite(str(out / "images" / split / f"{i:05d}.png"), cv2.cvtColor(img, cv2.COLOR_RGB2BGR))
        rows = [f"{cls} " + " ".join(f"{v / size:.5f}" for v in poly.ravel())
                for cls, name in enumerate(("needle", "needle_shadow")) for poly in _polygons(masks[name])]
        (out / "labels" / split / f"{i:05d}.txt").write_text("\n".join(rows))
    (out / "data.yaml").write_text(f"path: {out.resolve()}\ntrain: images/train\nval: images/val\n"
                                   "names:\n  0: needle\n  1: needle_shadow\n")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=800)
    ap.add_argument("--imgsz", type=int, default=320)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--out", type=Path, default=Path("datasets/proxy"))
    a = ap.parse_args()
    write_dataset(a.out, a.n, a.imgsz, a.seed)


if __name__ == "__main__":
    main()
