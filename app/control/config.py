"""Controller parameters: the paper's thresholds and step sizes, validated.

Defaults are the paper's simulation values; :data:`MODEL_TEST` holds its model-test values.
Every refusal names the field (pydantic's message goes through
:func:`app.config.describe_validation_error`).
"""

from __future__ import annotations

from pydantic import BaseModel, ConfigDict, Field, ValidationError

from app.config import ScenarioError, describe_validation_error


class ControllerConfig(BaseModel):
    model_config = ConfigDict(frozen=True, extra="forbid")

    sigma_align_ang_deg: float = Field(3.0, gt=0, le=45, description="Angle-based horizontal alignment.")
    sigma_align_dis_px: float = Field(2.0, gt=0, le=100, description="Distance-based horizontal alignment.")
    sigma_close_px: float = Field(100.0, gt=0, le=2000, description="Switch to distance-based alignment.")
    sigma_app_px: float = Field(15.0, gt=0, le=500, description="Overlap threshold (iOCT hand-off, safety).")
    step_v_deg: float = Field(0.2, gt=0, le=10, description="Δ_V: vertical rotation step.")
    step_h_deg: float = Field(0.2, gt=0, le=10, description="Δ_H: horizontal rotation step.")
    step_r_mm: float = Field(0.167, gt=0, le=2, description="Δ_R: axial insertion step.")
    # eyels+ only ------------------------------------------------------------------------------
    sigma_app_fine_px: float = Field(1.5, gt=0, le=500, description="eyels+: final overlap threshold.")
    standoff_mm: float = Field(
        0.14, ge=0, le=3, description="eyels+: needle-surface clearance kept above a retinal target."
    )
    needle_radius_mm: float = Field(0.32, gt=0, le=1, description="eyels+: the instrument's radius.")
    image_px_per_mm: float = Field(
        53.5, gt=0, le=10000, description="eyels+: calibrated image scale near the fundus."
    )
    eye_radius_mm: float = Field(12.0, gt=1, le=30, description="eyels+: the retina's radius (calibration).")
    eye_centre_px: tuple[float, float] = Field(
        (512.0, 512.0), description="eyels+: where the eye's vertical axis meets the image (calibration)."
    )
    camera_height_mm: float = Field(
        50.0, gt=0, le=1000, description="eyels+: the microscope's optical centre above the eye centre (calibration)."
    )
    stuck_steps: int = Field(150, gt=0, le=100000, description="eyels+: steps without progress = stuck.")
    max_escapes: int = Field(3, ge=0, le=1000, description="eyels+: escapes tried before giving up.")
    collinear_sin: float = Field(
        0.05, gt=0, lt=1, description="Below this sine, light→target and shadow lines are too collinear."
    )


PAPER_SIMULATION = ControllerConfig()
MODEL_TEST = ControllerConfig(sigma_app_px=45.0, step_v_deg=0.05, step_h_deg=0.05, step_r_mm=0.01)
PRESETS: dict[str, ControllerConfig] = {"simulation": PAPER_SIMULATION, "model-test": MODEL_TEST}


def parse_controller_config(data: object) -> ControllerConfig:
    """Validate user-given controller parameters; raises :class:`ScenarioError` naming the field."""
    try:
        return ControllerConfig.model_validate(data)
    except ValidationError as e:
        raise ScenarioError(f"controller.{describe_validation_error(e)}") from None
