"""The control stack: a controller as named parts, each a filter around the next, outermost first.

    watchdog → joined_shadow → guard → rim_entry → policy

The policy ("paper" or "eyels+") decides; each filter may change the frame it passes inward or the
decision it passes back (:class:`~app.control.base.Filter`). The watchdog (perception lost: hold,
then retract) and the retina guard are safety and always there; ``rim_entry`` and ``joined_shadow``
are parts of "paper" that can be switched off (:mod:`app.control.parts`). The session's retina
shield judges what comes out of the stack, on the raw features (:mod:`app.control.shield`).

Callers name the part they read: ``stack.policy``, ``stack.guard``, ``stack.part("joined_shadow")``.
"""

from __future__ import annotations

from collections.abc import Iterable

from app.control.base import (
    CONTROLLERS,
    Adopted,
    Controller,
    ControllerHooks,
    Decision,
    Filter,
    adopt,
)
from app.control.config import ControllerConfig
from app.control.parts import ALL, label, parse_parts
from app.perception.features import Features
from app.sim.state import NeedleCommand

POLICY = "policy"
GUARD = "guard"
WATCHDOG = "watchdog"


class ControlStack(ControllerHooks):
    """A controller made of named parts; it decides, resets and passes the hooks through the
    outermost one. ``parts``: the policy parts that ran (:mod:`app.control.parts`)."""

    def __init__(self, outer: Controller, parts: Iterable[str] = ()) -> None:
        self.outer = adopt(outer)
        self.name = outer.name
        self.parts = frozenset(parts)
        self._by_name: dict[str, Controller] = {}
        node = self.outer
        while isinstance(node, Filter):
            self._by_name[node.part] = node
            node = node.inner
        self._by_name[POLICY] = node

    @classmethod
    def of(cls, controller) -> ControlStack:
        """``controller`` itself if it is a stack, else a stack of that one part (the policy)."""
        return controller if isinstance(controller, ControlStack) else cls(controller)

    @property
    def names(self) -> tuple[str, ...]:
        """The stack's parts, outermost first (the policy last)."""
        return tuple(self._by_name)

    def part(self, name: str) -> Controller:
        """The part called ``name``; ValueError naming the parts this stack has."""
        try:
            return self._by_name[name]
        except KeyError:
            raise ValueError(f"part: {name!r} is not in this stack (it has: {', '.join(self.names)})") from None

    def has(self, name: str) -> bool:
        return name in self._by_name

    @property
    def policy(self) -> Controller:
        """The controller that decides (without its :class:`~app.control.base.Adopted` shell)."""
        p = self._by_name[POLICY]
        return p.controller if isinstance(p, Adopted) else p

    @property
    def guard(self):
        """The retina guard (:class:`~app.control.guard.RetinaGuard`)."""
        return self.part(GUARD)

    @property
    def parts_label(self) -> str:
        return label(self.parts)

    def reset(self) -> None:
        self.outer.reset()

    def decide(self, f: Features) -> Decision:
        return self.outer.decide(f)

    def notify_sent(self, cmd: NeedleCommand) -> None:
        self.outer.notify_sent(cmd)

    def sent_instead(self, cmd: NeedleCommand) -> None:
        self.outer.sent_instead(cmd)

    def safety_model(self, f: Features):
        return self.outer.safety_model(f)


def make_policy(name: str, config: ControllerConfig, parts: frozenset[str]) -> Controller:
    """The policy by name; "eyels+" always with every part. ValueError naming the allowed ones."""
    if name == "paper":
        from app.control.paper import PaperController

        return PaperController(config, parts)
    if name == "eyels+":
        from app.control.eyels_plus import EyeLSPlusController

        return EyeLSPlusController(config)
    raise ValueError(f"controller: unknown {name!r} (allowed: {', '.join(CONTROLLERS)})")


def make_controller(name: str, config: ControllerConfig | None = None, parts: Iterable[str] | str | None = None,
                    watchdog=None) -> ControlStack:
    """A fresh control stack by name ("paper" | "eyels+"); ValueError naming the allowed names.

    ``parts``: the parts of "paper" that run (:func:`~app.control.parts.parse_parts`; None or
    ``default``: all of them here, where the perception is not known; the session picks the
    perception's default). eyels+ runs with all. ``watchdog``: a
    :class:`~app.control.watchdog.WatchdogConfig` puts the perception watchdog outermost.

    The retina guard has the last word on each command inside the stack: no branch of any
    controller can command a motion onto the retina. Outside it, a floating target's shadow read
    as the needle's is told apart by how fast the gap closes (``joined_shadow``): the policy and
    the guard both see that frame so. Inside it, a needle that is only a stub at the view's rim is
    first inserted into view (``rim_entry``)."""
    from app.control.guard import RetinaGuard
    from app.control.joined_shadow import JoinedShadow
    from app.control.rim_entry import RimEntry
    from app.control.watchdog import Watchdog

    cfg = config or ControllerConfig()
    parsed = parse_parts(parts, "parts")
    chosen = ALL if name == "eyels+" or isinstance(parsed, str) else parsed
    node: Controller = make_policy(name, cfg, chosen)
    if "rim_entry" in chosen:
        node = RimEntry(node, cfg)
    node = RetinaGuard(node, cfg)
    if "joined_shadow" in chosen:
        node = JoinedShadow(node)
    if watchdog is not None:
        node = Watchdog(node, cfg.step_r_mm, watchdog)
    return ControlStack(node, chosen)
