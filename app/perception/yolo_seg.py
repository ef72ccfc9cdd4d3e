"""The YOLO segmenter: trained weights → needle and shadow masks at the image's full resolution.

Two stages where a fine model is given (``fine_weights``): the coarse model on the whole frame,
downscaled to its input; then the fine model on a 1:1 crop of the frame round the needle tip and
the light ray beyond it (:func:`app.geometry.crop.fine_crop_box`), whose masks replace the coarse
ones inside the crop (the shadow only where the fine one goes on from the coarse one at the crop's
edge, :func:`continues_at_edge`). With tracked needle and shadow tips in the :class:`Focus`, the
crop is placed there and the coarse pass is skipped while the crop holds the tracked shadow tip
(:func:`_crop_holds_track`) and its pass sees both (:func:`_fine_sees_both`); otherwise the coarse
pass looks, and the fine pass runs once, on the crop the coarse masks place.

With ``fine_beside`` (the default; ``EYELS_SEG_FINE_BESIDE=off`` leaves it out), where the coarse
pass must look the fine pass on the crop the track places runs beside it on the helper thread (the
two models unpinned, so that the two cores share them); it is kept where that crop holds as much as
the one the coarse masks place (:func:`holds_as_much`), else the fine pass runs again there.
"""

from __future__ import annotations

from collections.abc import Mapping
from concurrent.futures import Future
from dataclasses import replace
from pathlib import Path

import numpy as np

from app.geometry.crop import (
    SHADOW_PAST_PX,
    CropBox,
    downscale,
    fine_crop_box,
    holds_as_much,
    paste,
    upscaled_above,
)
from app.perception.classical import ClassicalParams, ClassicalSegmenter
from app.perception.extract import extract_needle_and_shadow
from app.perception.frame_views import FrameViews, helper_thread
from app.perception.past_probe import cut_probe_from_needle
from app.perception.refine import refine
from app.perception.runtime import chosen_runtime
from app.perception.runtime import load as load_runtime
from app.perception.segmentation import SEG_CLASSES, Focus, Segmentation
from app.perception.yolo_env import set_cpu_threads, ultralytics

MIN_CONF = 0.25
FINE_CROP_PX = 320  # the fine model's input: a 1:1 crop of the 1024-px frame
# Where the coarse shadow runs into the fine crop, the fine shadow must meet at least this share of
# it at the crop's edge, else the crop's shadow stays the coarse one: pasting a fine pass that sees
# less there would cut the shadow at the crop's edge and put its end there.
EDGE_CONTINUED_SHARE = 0.5
EDGE_RING_PX = 2  # the crop's edge: this many px in from its border


def _device() -> str:
    import torch

    return "0" if torch.cuda.is_available() else "cpu"


class YoloSegmenter:
    name = "yolo"
    # Shipped weights, `eyels feat-eval --n 600 --seed 9003 --phase near_shadow --segmenter yolo`: the
    # near-retina gap excess with the shadow tip in view reads p95 3.12 px single stage (n 212, median
    # -1.67) and 2.35 px two-stage, but a shadow tip hidden under the needle needs more: at 6.0 px, 7 of
    # the 314 reported read unflagged beyond σ_app single stage and 8 of 318 two-stage (single stage: 9
    # at 5.5 px; 8 at 7.3 px with the tip estimate before the shadow's axis,
    # app.perception.extract.on_light_ray, whose in-view p95 was 7.28 px). The figure is the larger of
    # the two (models/README.md); other weights need their own.
    gap_excess_px = 6.0

    def __init__(self, weights: str | Path, imgsz: int | None = None, conf: float = MIN_CONF,
                 threads: int = 1, refine_edges: bool = True, needle_fallback: bool = True,
                 fine_weights: str | Path | None = None, skip_coarse_when_tracked: bool = True,
                 fine_beside: bool = True,
                 runtime: str | None = None, cut_probe: bool = True) -> None:
        ultralytics()  # configured offline before anything of it is imported
        set_cpu_threads(threads)
        self.weights = Path(weights)
        pinned = not (fine_beside and fine_weights is not None)  # pinned models share one core
        self.model, self.imgsz, self.runtime = load_model(self.weights, imgsz, runtime, threads, pinned)
        # The fine pass (None: single stage): its crop is its input, 1:1.
        self.fine_weights = None if fine_weights is None else Path(fine_weights)
        self.fine = None if self.fine_weights is None else load_model(self.fine_weights, FINE_CROP_PX, runtime,
                                                                        threads, pinned)[0]
        self.skip_coarse_when_tracked = skip_coarse_when_tracked
        self.fine_beside = fine_beside
        self.last_crop: CropBox | None = None  # the last frame's fine crop (None: single stage)
        self.coarse_skipped = False  # whether the last frame's coarse pass was skipped
        self.conf = conf
        self._helper = helper_thread()  # the thread a frame's image-only work runs on (None: in line)
        self.refine_edges = refine_edges
        self.cut_probe = cut_probe
        # Where the model sees no needle at all, the thresholds are asked for one: the model misses
        # a stub seen end-on at the window's rim (yolo seed 483628757, lost from its first frame),
        # which the grey-steel test finds (IoU 0.94). A frame with any needle pixels is the model's.
        # Failing that, a stubbier grey blob will do (281451238: a ring round the dark bore, 1.6
        # times as long as wide); the needle's own shape limits then want it on the window's rim.
        self.needle_fallbacks = (ClassicalSegmenter(), ClassicalSegmenter(ClassicalParams(min_elongation=1.2))
                                 ) if needle_fallback else ()
        self.device = _device()
        self._class_of = class_names(self.model, self.weights)
        if self.fine is not None and class_names(self.fine, self.fine_weights) != self._class_of:
            raise ValueError(f"fine weights {fine_weights} have other classes than {weights}")

    @property
    def two_stage(self) -> bool:
        return self.fine is not None

    def segment(self, image: np.ndarray, truth: Mapping[str, np.ndarray] | None = None,
                focus: Focus | None = None) -> Segmentation:
        views = FrameViews(image, self._helper)  # found while the model runs
        if self.fine is not None and focus is not None:
            seg = self._two_stage_masks(image, focus)
        else:
            self.last_crop, self.coarse_skipped = None, False
            seg = self._model_masks(image)
        seg = self._finish(seg, image, views)
        for fallback in self.needle_fallbacks:
            if seg.masks["needle"].any():
                break
            needle, conf = fallback.needle_mask(image, views.work())
            seg = replace(seg, masks={**seg.masks, "needle": needle}, confidence={**seg.confidence, "needle": conf})
        return seg

    def _two_stage_masks(self, image: np.ndarray, focus: Focus) -> Segmentation:
        """Coarse masks with the fine pass's pasted in its crop (raw, before the redraw); the coarse
        ones alone where they show no needle to place the crop on, or the fine pass sees none there."""
        hw = image.shape[:2]
        tried: tuple[CropBox, Segmentation | Future] | None = None  # a pass on the crop the track places
        if self.skip_coarse_when_tracked and focus.needle_tip_px is not None:
            box = fine_crop_box(focus.needle_tip_px, focus.light_px, hw, FINE_CROP_PX, focus.shadow_tip_px,
                                focus.needle_dir)
            # Where the crop cannot hold the tracked shadow tip, the coarse pass must look whatever the
            # fine one sees: the crop is segmented beside it (fine_beside), or not at all.
            if _crop_holds_track(box, focus):
                fine = self._predict(self.fine, image[box.slices], FINE_CROP_PX)
                if _fine_sees_both(fine):  # no coarse pass
                    self.last_crop, self.coarse_skipped = box, True
                    return pasted(Segmentation.empty(hw), fine, box)
                tried = (box, fine) if self.fine_beside else None
            elif self.fine_beside:
                tried = box, self._helper.submit(self._predict, self.fine, image[box.slices], FINE_CROP_PX)
        self.coarse_skipped, self.last_crop = False, None
        coarse = self._model_masks(image)
        needle, shadow = extract_needle_and_shadow(coarse, None, light_tip_px=focus.light_px, image=image)
        if needle is None:
            return coarse
        shadow_tip = None if shadow is None else shadow.tip_px
        box = fine_crop_box(needle.tip_px, focus.light_px, hw, FINE_CROP_PX, shadow_tip, needle.line.direction)
        if tried is not None and holds_as_much(tried[0], box, needle.tip_px, needle.line.direction, shadow_tip):
            box, fine = tried[0], tried[1] if isinstance(tried[1], Segmentation) else tried[1].result()
        else:
            fine = self._predict(self.fine, image[box.slices], FINE_CROP_PX)
        if not fine.masks["needle"].any():
            return coarse  # the fine model sees no needle where the coarse one put it: keep the coarse
        taken = SEG_CLASSES
        if not continues_at_edge(coarse.masks["needle_shadow"], fine.masks["needle_shadow"], box):
            taken = tuple(c for c in SEG_CLASSES if c != "needle_shadow")
        self.last_crop = box
        return pasted(coarse, fine, box, taken)

    def _model_masks(self, image: np.ndarray) -> Segmentation:
        """The coarse model's masks at full resolution, before the redraw.

        Downscale as the training images were made (INTER_AREA), predict at that size, and
        scale the masks back: thin needles alias less, and the model sees fewer pixels."""
        return self._predict(self.model, downscale(image, self.imgsz), self.imgsz, image.shape[:2])

    def _predict(self, model, image: np.ndarray, imgsz: int, out_hw: tuple[int, int] | None = None) -> Segmentation:
        """``model``'s masks of ``image``, at ``out_hw`` (default: the image's own size)."""
        h, w = out_hw or image.shape[:2]
        bgr = np.ascontiguousarray(image[..., ::-1])  # ultralytics reads numpy images as BGR
        r = model.predict(bgr, imgsz=imgsz, conf=self.conf, retina_masks=True, verbose=False,
                          device=self.device)[0]
        out = Segmentation.empty((h, w))
        if r.masks is None or r.boxes is None or len(r.boxes) == 0:
            return out
        soft = r.masks.data.cpu().numpy().astype(np.float32)
        cls = r.boxes.cls.cpu().numpy().astype(int)
        conf = r.boxes.conf.cpu().numpy()
        for i in np.argsort(-conf):  # union of the instances of a class; confidence of the best
            name = self._class_of.get(int(cls[i]))
            if name not in out.masks:
                continue
            # one instance at a time, over its box: a stack of full-resolution float masks costs ~1 ms a frame
            out.masks[name] |= soft[i] > 0.5 if soft.shape[1:] == (h, w) else upscaled_above(soft[i], (h, w))
            out.confidence[name] = max(out.confidence[name], float(conf[i]))
        return out

    def _finish(self, out: Segmentation, image: np.ndarray, views: FrameViews) -> Segmentation:
        # The masks come from prototypes at 1/4 of the model's input (~13 px cells here): their
        # edges are redrawn on the image's pixels (app.perception.refine). Then the probe's glowing
        # end, which the model takes in with a needle tip beside it, is cut out (after the redraw,
        # which would grow the needle back into the grey glow).
        out = refine(out, image, hull=views.hull) if self.refine_edges else out
        out = cut_probe_from_needle(out, image, work=views.work()) if self.cut_probe else out
        # The rim is found already: the features ask for it where the redraw did not (no masks).
        return out if out.window_hull is not None else replace(out, window_hull=views.hull())


def continues_at_edge(coarse: np.ndarray, fine: np.ndarray, box: CropBox) -> bool:
    """Whether ``fine`` (the crop's mask) goes on where ``coarse`` (the frame's) crosses the crop's
    edge: it covers at least :data:`EDGE_CONTINUED_SHARE` of the coarse mask's pixels in the ring
    :data:`EDGE_RING_PX` in from the crop's border (true where the coarse mask does not cross it)."""
    ring = np.ones((box.size_px, box.size_px), bool)
    ring[EDGE_RING_PX:-EDGE_RING_PX, EDGE_RING_PX:-EDGE_RING_PX] = False
    crossing = coarse[box.slices] & ring
    n = np.count_nonzero(crossing)
    return n == 0 or np.count_nonzero(crossing & fine) >= EDGE_CONTINUED_SHARE * n


def _crop_holds_track(box: CropBox, focus: Focus) -> bool:
    """Whether a crop placed on the tracked tips may stand for the whole frame, as far as known before
    its pass: the tracked shadow tip lies inside it, clear of its edge. Without a tracked shadow tip
    the shadow may be anywhere on the light ray beyond the crop, and a crop cuts a shadow running out
    of it, so the coarse pass must look."""
    return focus.shadow_tip_px is not None and box.contains(focus.shadow_tip_px, SHADOW_PAST_PX)


def _fine_sees_both(fine: Segmentation) -> bool:
    """And after it: the fine pass sees the needle and a shadow."""
    return bool(fine.masks["needle"].any() and fine.masks["needle_shadow"].any())


def load_model(weights: Path, imgsz: int | None, runtime: str | None = None, threads: int = 1, pinned: bool = True):
    """An Ultralytics model of ``weights`` (a ``.pt``) run by ``runtime`` (default: its export where
    one lies beside it, :func:`app.perception.runtime.chosen_runtime`), and its input size in px:
    ``imgsz``, else the size it was trained at (default 320); an export must have been made at it.
    ``pinned``: OpenVINO's threads pinned to cores (:func:`app.perception.runtime.load`)."""
    rt = chosen_runtime(weights, runtime)
    torch_model = load_runtime(weights, "torch", 0)
    train_args = (getattr(torch_model, "ckpt", None) or {}).get("train_args", {})
    size = int(imgsz or train_args.get("imgsz", 320))
    return (torch_model if rt == "torch" else load_runtime(weights, rt, size, threads, pinned)), size, rt


def class_names(model, weights: Path) -> dict[int, str]:
    """``model``'s class names by id; it must have every class of :data:`SEG_CLASSES`."""
    names = {int(i): str(n) for i, n in model.names.items()}
    missing = [c for c in SEG_CLASSES if c not in names.values()]
    if missing:
        raise ValueError(f"weights {weights} lack classes {missing} (have {sorted(names.values())})")
    return names


def pasted(coarse: Segmentation, fine: Segmentation, box: CropBox,
           classes: tuple[str, ...] = SEG_CLASSES) -> Segmentation:
    """``coarse`` with ``fine``'s masks (of the crop ``box``) in place of its own inside the box, for
    ``classes`` (the others stay ``coarse``'s); a class's confidence is the fine pass's, or the
    coarse one's where its mask reaches outside the box."""
    masks, conf = dict(coarse.masks), dict(coarse.confidence)
    for c in classes:
        masks[c] = paste(coarse.masks[c], fine.masks[c], box)
        outside = masks[c].any() and np.count_nonzero(masks[c]) > np.count_nonzero(fine.masks[c])
        conf[c] = max(fine.confidence[c], coarse.confidence[c] if outside else 0.0)
    return Segmentation(masks, conf)
