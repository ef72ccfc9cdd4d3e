"""CPU runtimes for the YOLO segmenter: the PyTorch weights, or their Ultralytics exports.

An export lies beside its ``.pt``: ``NAME.onnx`` (onnxruntime) or ``NAME_openvino_model/``
(OpenVINO), made by :func:`export` at a fixed input size. Ultralytics loads and runs either (its
pre- and post-processing are the same as for the ``.pt``); here each is pinned to the thread count
the segmenter asks for, since both runtimes otherwise take every core of a shared machine.
``eyels seg-runtime`` exports and times them (``DEFAULT_RUNTIME`` is the faster one measured).
"""

from __future__ import annotations

import os
import shutil
from pathlib import Path

import numpy as np

from app.errors import UserError
from app.perception.yolo_env import ultralytics

RUNTIMES = ("torch", "onnx", "openvino")
# `eyels seg-runtime --n 40` on this project's 2-core CPU, one thread each: see docs/perception-v2.md.
DEFAULT_RUNTIME = "openvino"
RUNTIME_ENV = "EYELS_SEG_RUNTIME"  # torch | onnx | openvino | auto (the default)


def exported_path(weights: Path, runtime: str) -> Path:
    """Where ``runtime``'s export of ``weights`` lies (the ``.pt`` itself for torch)."""
    weights = Path(weights)
    if runtime == "torch":
        return weights
    if runtime == "onnx":
        return weights.with_suffix(".onnx")
    if runtime == "openvino":
        return weights.parent / f"{weights.stem}_openvino_model"
    raise UserError(f"runtime: unknown {runtime!r} (allowed: {', '.join(RUNTIMES)})")


def chosen_runtime(weights: Path, runtime: str | None = None) -> str:
    """``runtime``, else $EYELS_SEG_RUNTIME, else "auto": the default runtime where its export lies
    beside ``weights``, torch otherwise. A runtime named but not exported is an error."""
    runtime = runtime or os.environ.get(RUNTIME_ENV) or "auto"
    if runtime == "auto":
        return DEFAULT_RUNTIME if exported_path(weights, DEFAULT_RUNTIME).exists() else "torch"
    path = exported_path(weights, runtime)
    if not path.exists():
        raise UserError(f"runtime: no {runtime} export {path} (make it with `eyels seg-runtime --export`)")
    return runtime


def export(weights: Path, runtime: str, imgsz: int) -> Path:
    """Export ``weights`` for ``runtime`` at input ``imgsz`` px, beside it; returns the export."""
    if runtime == "torch":
        return Path(weights)
    fmt = {"onnx": "onnx", "openvino": "openvino"}[runtime]
    model = ultralytics().YOLO(str(weights), task="segment")
    made = Path(model.export(format=fmt, imgsz=imgsz, device="cpu", half=False, dynamic=False,
                             simplify=True, verbose=False))
    want = exported_path(weights, runtime)
    if made.resolve() != want.resolve():
        if want.is_dir():
            shutil.rmtree(want)
        shutil.move(str(made), str(want))
    return want


def load(weights: Path, runtime: str, imgsz: int, threads: int = 1, pinned: bool = True):
    """The Ultralytics model of ``weights`` run by ``runtime``, warmed up and pinned to ``threads``.
    ``pinned``: OpenVINO's threads pinned to cores, its own default (two models so pinned share one
    core; unpinned, two run beside each other on two cores)."""
    model = ultralytics().YOLO(str(exported_path(weights, runtime)), task="segment")
    if runtime == "torch":
        return model
    # The backend exists once the predictor does: one prediction builds it, then its session is
    # rebuilt with the thread count (neither runtime reads torch's).
    model.predict(np.zeros((imgsz, imgsz, 3), np.uint8), imgsz=imgsz, verbose=False, device="cpu")
    made_at = [int(v) for v in getattr(model.predictor.model, "imgsz", [imgsz, imgsz])]
    if made_at != [imgsz, imgsz]:
        raise UserError(f"runtime: {exported_path(weights, runtime)} was exported at {made_at} px, not {imgsz} "
                        "(export again with `eyels seg-runtime --export --imgsz PX`)")
    backend = model.predictor.model.backend
    if runtime == "onnx":
        import onnxruntime as ort

        opts = ort.SessionOptions()
        opts.intra_op_num_threads = opts.inter_op_num_threads = max(1, threads)
        backend.session = ort.InferenceSession(str(exported_path(weights, runtime)), opts,
                                               providers=["CPUExecutionProvider"])
    else:
        core = backend.ov.Core()
        xml = next(exported_path(weights, runtime).glob("*.xml"))
        config = {"PERFORMANCE_HINT": "LATENCY", "INFERENCE_NUM_THREADS": max(1, threads)}
        backend.ov_compiled_model = core.compile_model(core.read_model(str(xml)), "CPU",
                                                       config if pinned else {**config, "ENABLE_CPU_PINNING": False})
    return model


def time_runtimes(weights: Path, runtimes: list[str], images: list[np.ndarray], imgsz: int,
                  threads: int = 1, rounds: int = 40) -> dict[str, list[float]]:
    """Seconds per inference of each runtime on ``images`` (RGB, ``imgsz`` px), interleaved round by
    round so that the machine's load falls on all alike; one untimed warm-up each."""
    import time

    from app.perception.yolo_env import set_cpu_threads

    set_cpu_threads(threads)
    models = {rt: load(weights, rt, imgsz, threads) for rt in runtimes}
    bgr = [np.ascontiguousarray(im[..., ::-1]) for im in images]
    times: dict[str, list[float]] = {rt: [] for rt in runtimes}
    for k in range(rounds + 1):
        for rt, model in models.items():
            t0 = time.perf_counter()
            model.predict(bgr[k % len(bgr)], imgsz=imgsz, conf=0.25, retina_masks=True, verbose=False, device="cpu")
            if k:
                times[rt].append(time.perf_counter() - t0)
    return times
