"""Running episodes: the shared session loop, the benchmark, its metrics, report and plots."""

from app.eval.session import OUTCOMES, Session, StepRecord

__all__ = ["OUTCOMES", "Session", "StepRecord"]
