"""EyeLS: shadow-guided needle landing for eye surgery (simulator, perception, control, benchmark).

The names a user needs, imported on first use (so that ``import app.perception`` stays light)::

    from app import EyeLSEnv, Perceiver, ScenarioConfig, Session, make_controller, render

See docs/api.md.
"""

from app.lazy import lazy_getattr

_EXPORTS = {
    "Session": "app.eval.session",
    "EyeLSEnv": "app.env",  # importing app.env registers EyeLS/TargetApproach-v0
    "ControllerPolicy": "app.env",
    "make_controller": "app.control.stack",
    "Perceiver": "app.perception.pipeline",
    "Marks": "app.perception.marks",
    "render": "app.sim.render",
    "ScenarioConfig": "app.config",
}
__all__ = sorted(_EXPORTS)
__getattr__ = lazy_getattr("app", _EXPORTS)
