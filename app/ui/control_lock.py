"""Who may steer: many browsers may watch, one holds control; anyone may press STOP.

Control is taken explicitly ("Take control"); a new holder replaces the old one (a surgeon can
always take over), and control is freed when its holder disconnects.
"""

from __future__ import annotations

import threading
import traceback
from collections.abc import Callable
from typing import Any

from app.errors import USER_ERRORS


class ControlLock:
    """The id of the client holding control (None = nobody)."""

    def __init__(self) -> None:
        self._holder: int | None = None
        self._mutex = threading.Lock()

    @property
    def holder(self) -> int | None:
        return self._holder

    def take(self, client_id: int) -> int | None:
        """Give control to ``client_id``; returns the previous holder (if another client)."""
        with self._mutex:
            previous, self._holder = self._holder, client_id
        return previous if previous != client_id else None

    def release(self, client_id: int) -> bool:
        """Drop control if ``client_id`` holds it (on "Release" or disconnect)."""
        with self._mutex:
            if self._holder == client_id:
                self._holder = None
                return True
        return False

    def allows(self, client_id: int | None) -> bool:
        """Whether this client may steer (server-side calls, client None, always may)."""
        return client_id is None or client_id == self._holder

    def refusal(self) -> str:
        if self._holder is None:
            return "Nobody holds control: press “Take control” first."
        return f"Client {self._holder} holds control: press “Take control” to take over."


def notify(client, title: str, body: str, color: str = "red") -> None:
    """A short message in one browser (refusals go only to whoever asked)."""
    client.add_notification(title, body, auto_close_seconds=6.0, color=color)


class Guard:
    """Wraps GUI callbacks: only browser events act, only the holder steers (unless ``anyone``),
    and a refused action leaves a notification instead of a traceback."""

    def __init__(self, lock: ControlLock) -> None:
        self.lock = lock

    def __call__(self, action: Callable[[Any], None], *, anyone: bool = False,
                 revert: Callable[[], None] | None = None) -> Callable[[Any], None]:
        """``revert`` puts a widget back to the true value after a refusal (a browser has
        already shown the new value to everyone)."""

        def callback(event: Any) -> None:
            client = event.client
            if client is None:  # a value the server itself just set: nothing to do
                return
            if not anyone and not self.lock.allows(event.client_id):
                notify(client, "Refused", self.lock.refusal())
            else:
                try:
                    action(event)
                    return
                except USER_ERRORS as e:
                    notify(client, "Refused", str(e))
                except Exception as e:  # a bug must not pass silently: tell the operator, log it
                    traceback.print_exc()
                    notify(client, "Error", f"{type(e).__name__}: {e} (details in the server log)")
            if revert is not None:
                revert()

        return callback
