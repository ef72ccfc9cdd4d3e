"""The rules added to the paper's Algorithm 1, each a named part that can be switched off.

"paper" with no part is Algorithm 1 as the paper writes it (Method, Decision Making): one fixed step
a move, the priority order landing → safety → horizontal alignment → shadow enabling → shadow
alignment, and a stop for the light in its Fig. diffcase (light, needle and shadow in line, the
shadow under the needle, the target's shadow unlit). The retina guard, the session's retina shield
and the perception watchdog are safety, not parts: they are always on. eyels+ always runs with
every part (its records do not depend on this choice).

Default: none with the oracle, so that the 1926-target study measures the paper's method. With
image perception, where they were traced, every part but those of :data:`IMAGE_OFF`: a part stays
on if taking it out of all changes the figures of test-split episodes it was never traced on
(``benchmarks/parts_ablation.py``), or if all it adds is caution (a safety retreat, finer steps, a
stop for the surgeon or the light).
"""

from __future__ import annotations

from collections.abc import Iterable

from app.errors import UserError

# name → what it adds, one line each (the order is the order they are listed and reported in).
PARTS: dict[str, str] = {
    "step_tuning": "a frame seen again (a limit cycle) halves every step, down to 1/16 (the paper tuned its "
                   "stuck cases' steps by hand)",
    "handoff_widening": "a cycle at the finest step widens the hand-off's σ_app (up to 2×), then inserts while "
                        "rotating, then widens it up to 3×",
    "cycle_stop": "a two-frame cycle through a safety retreat that outlasts the tuning stops for the surgeon "
                  "after 100 periods (instead of running to the step limit)",
    "inferred_overlap": "a shadow that vanishes within 4 σ_app of the tip is taken as met with it (safety "
                        "fires); after 8 such frames the light is asked for",
    "phantom_shadow": "such a shadow, with the retina under the tip too dark and the target far, is forgotten "
                      "instead of asking for the light",
    "maybe_met": "a shadow end within 2 σ_app that perception says may not be the tip's counts as met "
                 "(safety fires)",
    "angle_minimising": "an angle-based heading correction goes on until the angle is within half a Δ_H step "
                        "(or changes sign), not only into σ_align^ang",
    "dark_retina": "no shadow, the tip near the target over retina too dark to show one: the light is asked for",
    "rim_entry": "a needle that is only a stub at the view's rim is inserted into view before it is steered",
    "joined_shadow": "a floating target's shadow read as joined to the needle's (the gap collapsing faster "
                     "than insertion closes it) is replaced by the gap the insertions leave",
    "hover_tuning": "100 frames no nearer the hand-off tune like a frame seen again; a halved step doubles "
                    "back each 20 px nearer",
}
ALL: frozenset[str] = frozenset(PARTS)
NONE: frozenset[str] = frozenset()
# Off by default with image perception: none. (hover_tuning was off until the retina shield refused
# a shadow end that stood still while the needle came down, docs/shield.md; phantom_shadow, off after
# 30 test-split episodes, is on again: 6 of 200 stopped for the light without it, docs/closed-loop.md.)
IMAGE_OFF: frozenset[str] = frozenset()
IMAGE_DEFAULT: frozenset[str] = ALL - IMAGE_OFF
DEFAULT = "default"
WORDS = ("all", "none", DEFAULT)


def ordered(parts: Iterable[str]) -> list[str]:
    """``parts`` in the registry's order."""
    chosen = set(parts)
    return [p for p in PARTS if p in chosen]


def default_parts(perception: str) -> frozenset[str]:
    """The parts on by default: none with the oracle (the paper's method), :data:`IMAGE_DEFAULT`
    with image perception."""
    return NONE if perception == "oracle" else IMAGE_DEFAULT


def parse_parts(text: str | Iterable[str] | None, field: str = "--parts") -> str | frozenset[str]:
    """``all``, ``none``, ``default`` (None too) or a comma list of part names; the word ``default``
    stays unresolved (it depends on the perception: :func:`resolve_parts`). An unknown name raises
    :class:`UserError` naming ``field`` and the allowed names."""
    if text is None:
        return DEFAULT
    if not isinstance(text, str):
        names = [str(t) for t in text]
    elif text.strip() in WORDS:
        word = text.strip()
        return DEFAULT if word == DEFAULT else (ALL if word == "all" else NONE)
    else:
        names = [t.strip() for t in text.split(",") if t.strip()]
    unknown = next((n for n in names if n not in PARTS), None)
    if unknown is not None or (isinstance(text, str) and not names):
        what = f"unknown part {unknown!r}" if unknown is not None else f"{text!r} names no part"
        raise UserError(f"{field}: {what} (allowed: {', '.join(WORDS)}, or a comma list of: {', '.join(PARTS)})")
    return frozenset(names)


def resolve_parts(spec: str | Iterable[str] | None, perception: str) -> frozenset[str]:
    """The parts that run: ``spec`` (see :func:`parse_parts`) with ``default`` resolved for ``perception``."""
    parsed = parse_parts(spec)
    return default_parts(perception) if parsed == DEFAULT else parsed


def label(parts: Iterable[str]) -> str:
    """How a report names a choice of parts: ``all``, ``none`` or the names, comma-separated."""
    chosen = frozenset(parts)
    if chosen == ALL:
        return "all"
    return "none" if not chosen else ",".join(ordered(chosen))
