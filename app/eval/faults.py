"""Seeded fault injection: what goes wrong in perception and in the robot, and how often.

Perception faults act on :class:`Features` (so they hit every perception kind alike); robot
faults act on the commands the robot applies. One rng, passed in, drives them all, so a faulty
episode is as reproducible as a clean one.
"""

from __future__ import annotations

from collections import deque
from dataclasses import replace

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, ValidationError

from app.config import describe_validation_error
from app.control.gap import read_gap
from app.errors import UserError
from app.perception.features import Features, Line2D
from app.sim.robot import OffsetPivotRobot, SimRobot
from app.sim.state import NeedleCommand, SimState
from app.sim.world import SimWorld


class FaultConfig(BaseModel):
    """Fault levels; all zero means a clean episode."""

    model_config = ConfigDict(frozen=True, extra="forbid")

    dropout: float = Field(0.0, ge=0, le=1, description="chance per frame that needle and shadow are lost")
    jitter_px: float = Field(0.0, ge=0, le=100, description="std of Gaussian noise on the tips")
    false_positive: float = Field(0.0, ge=0, le=1, description="chance per frame of a spurious shadow blob")
    angle_deg: float = Field(0.0, ge=0, le=45, description="std of the noise on line directions")
    step_error: float = Field(0.0, ge=0, le=1, description="relative std of the applied motion")
    trocar_offset_mm: float = Field(0.0, ge=0, le=2, description="robot pivot offset from the trocar")
    latency_frames: int = Field(0, ge=0, le=20, description="frames between capture and decision")
    standing_shadow_px: float = Field(0.0, ge=0, le=200, description=(
        "a shadow end that stops shrinking: a gap shorter than this is read this long, along the light ray"))

    @property
    def clean(self) -> bool:
        return self == FaultConfig()

    def label(self) -> str:
        parts = [f"{k}={v:g}" for k, v in self.model_dump().items() if v]
        return ",".join(parts) or "none"


def parse_faults(spec: str | None) -> FaultConfig:
    """``"dropout=0.1,jitter_px=2"`` → :class:`FaultConfig`; a bad key or value names itself."""
    if not spec or spec == "none":
        return FaultConfig()
    values: dict[str, str] = {}
    for item in spec.split(","):
        key, sep, value = item.partition("=")
        if not sep:
            raise UserError(f"--faults: {item!r} is not KEY=VALUE (keys: {', '.join(FaultConfig.model_fields)})")
        values[key.strip()] = value.strip()
    unknown = set(values) - set(FaultConfig.model_fields)
    if unknown:
        raise UserError(f"--faults: unknown fault {sorted(unknown)[0]!r} (allowed: {', '.join(FaultConfig.model_fields)})")
    try:
        return FaultConfig.model_validate(values)
    except ValidationError as e:
        raise UserError(f"--faults: {describe_validation_error(e)}") from None


def _rotate(direction: np.ndarray, angle_rad: float) -> np.ndarray:
    c, s = np.cos(angle_rad), np.sin(angle_rad)
    return np.array([c * direction[0] - s * direction[1], s * direction[0] + c * direction[1]])


class PerceptionFaults:
    """Corrupts the features of each frame; keeps a queue for latency."""

    def __init__(self, config: FaultConfig, rng: np.random.Generator) -> None:
        self.config = config
        self.rng = rng
        self._queue: deque[Features] = deque()

    def reset(self) -> None:
        self._queue.clear()

    def _line(self, line: Line2D | None, tip: np.ndarray | None) -> Line2D | None:
        if line is None:
            return None
        d = line.direction
        if self.config.angle_deg:
            d = _rotate(d, np.deg2rad(self.rng.normal(0.0, self.config.angle_deg)))
        return Line2D(tip if tip is not None else line.point_px, d)

    def _tip(self, tip: np.ndarray | None) -> np.ndarray | None:
        if tip is None or not self.config.jitter_px:
            return tip
        return tip + self.rng.normal(0.0, self.config.jitter_px, 2)

    def _standing(self, f: Features) -> Features:
        """The shadow end read no nearer the tip than ``standing_shadow_px``, on the light ray beyond it."""
        reading = read_gap(f)
        if reading is None or reading.gap_px >= self.config.standing_shadow_px:
            return f
        tip = np.asarray(f.needle_tip_px, dtype=float)
        ray = tip - np.asarray(f.light_tip_px, dtype=float)
        end = tip + self.config.standing_shadow_px * ray / max(float(np.linalg.norm(ray)), 1e-9)
        return replace(f, needle_shadow_tip_px=end)

    def apply(self, f: Features) -> Features:
        cfg, rng = self.config, self.rng
        if cfg.clean:
            return f
        if cfg.standing_shadow_px:
            f = self._standing(f)
        if rng.random() < cfg.dropout:
            f = replace(f, needle_tip_px=None, needle_line=None, needle_shadow_tip_px=None,
                        needle_shadow_line=None, confidence={"needle": 0.0, "needle_shadow": 0.0})
        else:
            tip, shadow = self._tip(f.needle_tip_px), self._tip(f.needle_shadow_tip_px)
            f = replace(f, needle_tip_px=tip, needle_line=self._line(f.needle_line, tip),
                        needle_shadow_tip_px=shadow, needle_shadow_line=self._line(f.needle_shadow_line, shadow))
        if rng.random() < cfg.false_positive:
            # A dark blob somewhere in the view read as the needle shadow.
            blob = rng.uniform(200.0, 824.0, 2)
            angle = rng.uniform(0.0, 2 * np.pi)
            f = replace(f, needle_shadow_tip_px=blob,
                        needle_shadow_line=Line2D(blob, np.array([np.cos(angle), np.sin(angle)])))
        self._queue.append(f)
        if len(self._queue) > cfg.latency_frames:
            return self._queue.popleft()
        return self._queue[0]


def perturb_command(cmd: NeedleCommand, config: FaultConfig, rng: np.random.Generator) -> NeedleCommand:
    """The motion a robot with step error makes for a command (zero commands stay zero)."""
    if not config.step_error or cmd.is_zero():
        return cmd
    scale = 1.0 + rng.normal(0.0, config.step_error, 3)
    return NeedleCommand(cmd.dr_mm * scale[0], cmd.dh_deg * scale[1], cmd.dv_deg * scale[2])


class FaultInjector:
    """All the faults of one episode, seeded: perception faults, step error and the pivot offset.

    The pivot offset's direction is drawn once per episode (a fixed, loose initialisation); the
    per-frame faults come from their own stream so the two do not shift each other.
    """

    def __init__(self, config: FaultConfig | None = None, seed: int = 0) -> None:
        self.config = config or FaultConfig()
        self.seed = seed
        self.reset()

    def reset(self) -> None:
        pivot_rng, frame_rng = (np.random.default_rng(s) for s in np.random.SeedSequence(self.seed).spawn(2))
        direction = pivot_rng.normal(size=3)
        self.pivot_offset_mm = self.config.trocar_offset_mm * direction / np.linalg.norm(direction)
        self.rng = frame_rng
        self.perception = PerceptionFaults(self.config, frame_rng)

    def robot(self, world: SimWorld | SimState) -> SimRobot:
        """The simulated robot of this episode in ``world`` (pivot offset included)."""
        return OffsetPivotRobot(world, self.pivot_offset_mm) if self.config.trocar_offset_mm else SimRobot(world)

    def features(self, f: Features) -> Features:
        return self.perception.apply(f)

    def command(self, cmd: NeedleCommand) -> NeedleCommand:
        return perturb_command(cmd, self.config, self.rng)
