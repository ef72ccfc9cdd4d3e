"""Import Ultralytics strictly offline. Every use of ultralytics in EyeLS goes through :func:`ultralytics`.

Facts measured with ultralytics 8.4 on a machine without internet: ``YOLO_OFFLINE`` stops the
online probe, the pip-update check and telemetry; ``YOLO_AUTOINSTALL=0`` stops it pip-installing
export dependencies; training and validation look for ``Arial.ttf`` under the config dir and try to
download it even with ``plots=False``, so a local font is put there first. OpenVINO (the shipped
CPU runtime, :mod:`app.perception.runtime`) posts telemetry from a thread while a model loads
unless ``OPENVINO_TELEMETRY_OPTOUT=1``.
"""

from __future__ import annotations

import os
import shutil
from pathlib import Path
from types import ModuleType

PROJECT_ROOT = Path(__file__).resolve().parents[2]
CONFIG_DIR = PROJECT_ROOT / "runs" / "yolo_config"  # git-ignored, project-local
FONT_NAMES = ("Arial.ttf", "Arial.Unicode.ttf")

_module: ModuleType | None = None


def _install_font(config_dir: Path) -> None:
    import matplotlib

    src = Path(matplotlib.get_data_path()) / "fonts" / "ttf" / "DejaVuSans.ttf"
    for sub in (config_dir, config_dir / "Ultralytics"):
        sub.mkdir(parents=True, exist_ok=True)
        for name in FONT_NAMES:
            if not (sub / name).exists():
                shutil.copyfile(src, sub / name)


def configure_offline(config_dir: Path = CONFIG_DIR) -> None:
    """Set the environment ultralytics reads at import time (idempotent)."""
    os.environ["YOLO_OFFLINE"] = "1"
    os.environ["YOLO_AUTOINSTALL"] = "0"
    os.environ["OPENVINO_TELEMETRY_OPTOUT"] = "1"
    os.environ["YOLO_VERBOSE"] = os.environ.get("YOLO_VERBOSE", "False")
    os.environ["YOLO_CONFIG_DIR"] = str(config_dir)
    _install_font(config_dir)


def set_cpu_threads(n_threads: int) -> None:
    """Threads ultralytics gives torch on CPU; it resets them to cpu_count - 1 in every select_device.

    On a shared two-core machine one thread is the right number: with two, OpenMP's threads wait
    on each other whenever another process holds a core (measured: a forward pass 180 ms with one
    thread, 6.7 s with two, under load 8).
    """
    from ultralytics.utils import torch_utils

    torch_utils.NUM_THREADS = max(1, int(n_threads))


def ultralytics() -> ModuleType:
    """The ``ultralytics`` package, configured offline, with settings sync and hub off."""
    global _module
    if _module is None:
        configure_offline()
        import ultralytics as ul
        from ultralytics.utils import SETTINGS

        # Integrations that would phone home or log elsewhere; only keys this version knows.
        off = ("sync", "wandb", "mlflow", "clearml", "comet", "dvc", "neptune", "raytune", "tensorboard")
        SETTINGS.update({k: False for k in off if k in SETTINGS})
        SETTINGS.update({k: str(PROJECT_ROOT / "runs") for k in ("runs_dir",) if k in SETTINGS})
        _module = ul
    return _module
