"""User-facing errors: a one-line reason, exit status 2 on the command line, nothing changed."""

from app.config import ScenarioError


class UserError(ValueError):
    """A bad value given by the user (CLI flag, file, dashboard field)."""


USER_ERRORS: tuple[type[Exception], ...] = (UserError, ScenarioError)
