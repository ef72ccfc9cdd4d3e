"""Export of an Ultralytics segmentation dataset rendered from the simulator.

Layout (fixed; the perception engineer trains on it)::

    DIR/images/{train,val}/NNNNNN.jpg   DIR/labels/{train,val}/NNNNNN.txt   DIR/data.yaml
    DIR/manifest.jsonl   one line per image: file, split, scenario_seed, phase (and crop)

With ``crop_px`` each image is a square crop of the full-resolution frame, 1:1, round the needle
tip and the light ray beyond it (:func:`app.geometry.crop.training_crop_box`), for the segmenter's
fine pass; its manifest line carries the box, ``crop: [x0, y0, x1, y1]`` px in the frame.

Labels: one line per connected component of a class mask, ``class x1 y1 x2 y2 ...`` normalised
to [0, 1]; classes 0 = needle, 1 = needle_shadow.
"""

from __future__ import annotations

import json
from collections.abc import Iterator
from dataclasses import dataclass, replace
from functools import partial
from pathlib import Path

import cv2
import numpy as np
import yaml

from app.config import CameraConfig, LightConfig, ScenarioConfig
from app.errors import UserError
from app.geometry.crop import crop, downscale, training_crop_box
from app.sim.approach import sample_approach_state
from app.sim.render import MicroscopeFrame, cached_renderer
from app.sim.sampling import sample_scenario
from app.sim.state import reset

DATASET_CLASSES = ("needle", "needle_shadow")  # class id = index; do not reorder
VAL_FRACTION = 0.2
MIN_AREA_PX = 12.0  # components smaller than this (at full resolution) are noise, not instances
PHOTO_SUFFIXES = (".png", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff")


def scenario_seed(dataset_seed: int, index: int) -> int:
    """The scenario seed of image ``index``: a 32-bit hash of (dataset seed, index)."""
    return int(np.random.SeedSequence([dataset_seed, index]).generate_state(1, np.uint32)[0])


def mask_polygons(mask: np.ndarray, min_area_px: float = MIN_AREA_PX) -> list[np.ndarray]:
    """One outer polygon ``(n, 2)`` px per connected component of a bool mask."""
    contours, _ = cv2.findContours(mask.astype(np.uint8), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
    polys = []
    for c in contours:
        if cv2.contourArea(c) < min_area_px:
            continue
        c = cv2.approxPolyDP(c, 0.7, True)
        if len(c) >= 3:
            polys.append(c[:, 0, :].astype(np.float64))
    return polys


def label_lines(masks: dict[str, np.ndarray]) -> list[str]:
    lines = []
    for cls, name in enumerate(DATASET_CLASSES):
        h, w = masks[name].shape
        for poly in mask_polygons(masks[name]):
            norm = np.clip((poly + 0.5) / [w, h], 0.0, 1.0)
            lines.append(f"{cls} " + " ".join(f"{v:.5f}" for v in norm.ravel()))
    return lines


@dataclass(frozen=True)
class Sample:
    index: int
    seed: int
    split: str
    phase: str
    image: np.ndarray
    labels: list[str]
    crop: list[int] | None = None  # [x0, y0, x1, y1] px of the frame, for a crop


def photos_in(fundus_dir: str | None) -> list[str]:
    if fundus_dir is None:
        return []
    d = Path(fundus_dir)
    if not d.is_dir():
        raise UserError(f"--fundus-dir: {d} is not a directory")
    photos = sorted(str(p) for p in d.iterdir() if p.suffix.lower() in PHOTO_SUFFIXES)
    if not photos:
        raise UserError(f"--fundus-dir: {d} holds no images (allowed: {', '.join(PHOTO_SUFFIXES)})")
    return photos


def scaled_camera(camera: CameraConfig, width_px: int | None) -> CameraConfig:
    """The same view at another resolution: rendering small beats rendering big and downscaling."""
    if width_px is None or width_px == camera.width_px:
        return camera
    k = width_px / camera.width_px
    return camera.model_copy(update={"width_px": width_px, "height_px": round(camera.height_px * k),
                                     "focal_px": camera.focal_px * k, "ortho_px_per_mm": camera.ortho_px_per_mm * k})


def generate(n: int, seed: int, imgsz: int | None = None, fundus_dir: str | None = None,
             crop_px: int | None = None, cluster=None) -> Iterator[Sample]:
    """Rendered, randomised, labelled samples, deterministic in ``seed``; ``imgsz`` gives
    ``imgsz``-wide images of the same view (labels are normalised, so they do not change);
    ``cluster`` (an :class:`app.eval.cluster.Cluster`): rendered on its workers, yielded in order.

    Frames are rendered at the camera's full resolution and downscaled, never rendered small:
    the renderer's blur and noise are in pixels, so a small render is blurrier and noisier than
    a downscaled full one, and the model would train on images unlike those it sees at run time.
    ``crop_px``: square crops of the full frame instead (``imgsz`` is then not used).
    """
    job = partial(render_sample, seed, imgsz, tuple(photos_in(fundus_dir)), crop_px)
    return map(job, range(n)) if cluster is None else cluster.map_ordered(job, range(n))


def render_sample(seed: int, imgsz: int | None, photos: tuple[str, ...], crop_px: int | None, i: int) -> Sample:
    """Image ``i`` of the set of ``seed`` (with this process's renderer, made once); ``crop_px``:
    a training crop of the full frame instead (see :func:`generate`)."""
    camera = CameraConfig()
    s = scenario_seed(seed, i)
    rng = np.random.default_rng([s, 1])
    base = ScenarioConfig(camera=camera, light=LightConfig(cone_half_angle_deg=float(rng.uniform(30.0, 50.0))))
    state, phase = sample_approach_state(reset(sample_scenario(s, base)), rng)
    # Photos from --fundus-dir for half the images, procedural fundi for the rest.
    photo = photos[int(rng.integers(len(photos)))] if photos and rng.random() < 0.5 else None
    frame = cached_renderer().render(state, rng, fundus_path=photo)
    split = "val" if (s % 1000) < VAL_FRACTION * 1000 else "train"
    if crop_px is None:
        return Sample(i, s, split, phase, downscale(frame.image, imgsz), label_lines(frame.masks))
    return cropped_sample(Sample(i, s, split, phase, frame.image, []), frame, crop_px)


def cropped_sample(smp: Sample, frame: MicroscopeFrame, crop_px: int) -> Sample:
    """``smp`` as a training crop of ``frame`` (its own generator, so the scene draws stay as they were)."""
    kps = frame.keypoints
    box = training_crop_box(kps["needle_tip"].px, kps["light_tip"].px, kps["needle_shadow_tip"].px,
                            frame.image.shape[:2], crop_px, np.random.default_rng([smp.seed, 2]))
    masks = {name: crop(m, box) for name, m in frame.masks.items()}
    return replace(smp, image=crop(frame.image, box), labels=label_lines(masks), crop=box.as_list())


def write_dataset(out_dir: str | Path, samples: Iterator[Sample]) -> dict[str, int]:
    """Write images, labels, data.yaml and manifest.jsonl; returns image counts per split."""
    out = Path(out_dir)
    for sub in ("images/train", "images/val", "labels/train", "labels/val"):
        (out / sub).mkdir(parents=True, exist_ok=True)
    counts = {"train": 0, "val": 0}
    with open(out / "manifest.jsonl", "w") as manifest:
        for smp in samples:
            name = f"{smp.index:06d}"
            img_rel = f"images/{smp.split}/{name}.jpg"
            cv2.imwrite(str(out / img_rel), cv2.cvtColor(smp.image, cv2.COLOR_RGB2BGR), [cv2.IMWRITE_JPEG_QUALITY, 92])
            (out / f"labels/{smp.split}/{name}.txt").write_text("".join(line + "\n" for line in smp.labels))
            row = {"file": img_rel, "split": smp.split, "scenario_seed": smp.seed, "phase": smp.phase}
            manifest.write(json.dumps(row if smp.crop is None else {**row, "crop": smp.crop}) + "\n")
            counts[smp.split] += 1
    data = {"path": str(out.resolve()), "train": "images/train", "val": "images/val",
            "names": dict(enumerate(DATASET_CLASSES))}
    (out / "data.yaml").write_text(yaml.safe_dump(data, sort_keys=False))
    return counts
