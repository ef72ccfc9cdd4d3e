"""A batch run's output folder: its settings, written when it starts, its episode records, appended
and flushed one by one as they finish, and the wall and CPU time of each stretch of work.

``DIR/run.json`` holds the settings that decide the records (perception, controllers, faults, seeds,
...): a resume (``--resume DIR``) must give the same ones, or it is refused naming the first that
differs. ``DIR/episodes.jsonl`` is appended to as episodes finish and, once all are in, rewritten in
the run's own order (the same lines, atomically), so a resumed run's file equals an uninterrupted
one's. ``DIR/times.jsonl`` gets one line per controller and fault level per session (timing only:
it is what differs between two runs of the same records). Nothing a run wrote is ever overwritten
by another run: an ``--out`` folder holding any of a run's files is refused.
"""

from __future__ import annotations

import json
import os
from collections.abc import Iterable
from pathlib import Path

from app.errors import UserError

SETTINGS_FILE = "run.json"
# Settings a run made before they were recorded ran with: an older folder resumes with these.
BEFORE_RECORDED = {"parts": "all"}
EPISODES_FILE = "episodes.jsonl"
TIMES_FILE = "times.jsonl"


def _read_jsonl(path: Path) -> list[dict]:
    """The whole lines of a JSON-lines file; a last line cut short (a run killed mid-write) is dropped."""
    if not path.is_file():
        return []
    text = path.read_text()
    lines = text.split("\n")
    out = []
    for n, line in enumerate(lines, 1):
        if not line.strip():
            continue
        try:
            out.append(json.loads(line))
        except json.JSONDecodeError:
            if n == len(lines):  # no newline after it: the write was cut short
                continue
            raise UserError(f"{path}, line {n}: not a JSON record (the file was changed by hand?)") from None
    return out


class RunDir:
    """The folder of one run (``path`` None: a run that keeps its records in memory only)."""

    def __init__(self, path: Path | None, settings: dict, records: list[dict], times: list[dict]) -> None:
        self.path, self.settings = path, settings
        self.records, self.times = records, times  # what earlier sessions left, then this one's
        self._fh = None

    @classmethod
    def memory(cls, settings: dict) -> RunDir:
        return cls(None, settings, [], [])

    @classmethod
    def create(cls, out: Path, settings: dict, outputs: tuple[str, ...]) -> RunDir:
        """A new run in ``out`` (made already): refused if ``out`` holds any file a run writes."""
        held = held_files(out, (SETTINGS_FILE, EPISODES_FILE, TIMES_FILE, *outputs))
        if held:
            what = "the settings of a run" if held[0] == SETTINGS_FILE else held[0]
            raise UserError(f"--out: {out} already holds {what} ({held[0]}; a run's files are never overwritten: "
                            f"give --resume {out} to finish that run, or another folder)")
        settings = json.loads(json.dumps(settings))
        (out / SETTINGS_FILE).write_text(json.dumps(settings, indent=2) + "\n")
        return cls(out, settings, [], [])

    @classmethod
    def resume(cls, path: str, settings: dict, outputs: tuple[str, ...], flags: dict[str, str]) -> RunDir:
        """The run in ``path``, refused unless made with ``settings`` (``flags``: each setting's option)."""
        p = Path(path)
        if not (p / SETTINGS_FILE).is_file():
            raise UserError(f"--resume: {p} holds no run to resume (no {SETTINGS_FILE}; start one with --out)")
        try:
            saved = json.loads((p / SETTINGS_FILE).read_text())
        except json.JSONDecodeError:
            raise UserError(f"--resume: {p / SETTINGS_FILE} is not JSON (not written by a run?)") from None
        settings = json.loads(json.dumps(settings))
        for key, value in settings.items():
            made_with = saved.get(key, BEFORE_RECORDED.get(key))
            if made_with != value:
                raise UserError(f"--resume: {flags.get(key, key)} is {_show(value)} here, but the run in {p} was made "
                                f"with {_show(made_with)} (resume with its settings, or start another --out)")
        done = [f for f in outputs if (p / f).exists()]
        if done:
            raise UserError(f"--resume: the run in {p} is finished already ({done[0]} is written)")
        return cls(p, settings, _read_jsonl(p / EPISODES_FILE), _read_jsonl(p / TIMES_FILE))

    def append(self, record: dict) -> None:
        """One finished episode, on disk (flushed) before the next is taken."""
        self.records.append(record)
        if self.path is None:
            return
        if self._fh is None:
            f = self.path / EPISODES_FILE
            if f.is_file() and f.stat().st_size and not f.read_bytes().endswith(b"\n"):
                self._rewrite(EPISODES_FILE, self.records[:-1])  # drop a line a killed run cut short
            self._fh = f.open("a")
        self._fh.write(json.dumps(record) + "\n")
        self._fh.flush()

    def add_times(self, entry: dict) -> None:
        self.times.append(entry)
        if self.path is not None:
            with (self.path / TIMES_FILE).open("a") as fh:
                fh.write(json.dumps(entry) + "\n")

    def wall_s(self, **match) -> float:
        """Wall seconds summed over the sessions' stretches whose entries match (e.g. controller=...)."""
        return sum(t["wall_s"] for t in self.times if all(t.get(k) == v for k, v in match.items()))

    def cpu_s(self, **match) -> float:
        return sum(t["cpu_s"] for t in self.times if all(t.get(k) == v for k, v in match.items()))

    def finish(self, ordered: list[dict]) -> None:
        """All records in, in the run's order: ``episodes.jsonl`` rewritten so (the same lines)."""
        self.close()
        if self.path is not None:
            self._rewrite(EPISODES_FILE, ordered)

    def close(self) -> None:
        if self._fh is not None:
            self._fh.close()
            self._fh = None

    def _rewrite(self, name: str, records: list[dict]) -> None:
        tmp = self.path / f".{name}.tmp"
        tmp.write_text("".join(json.dumps(r) + "\n" for r in records))
        os.replace(tmp, self.path / name)


def held_files(out: Path, names: Iterable[str]) -> list[str]:
    """Those of ``names`` that the folder ``out`` holds already (a batch command's output files are
    never overwritten: one that finds any is refused)."""
    return [f for f in names if (out / f).exists()]


def _show(value) -> str:
    if isinstance(value, list) and len(value) > 6:
        return f"[{', '.join(map(repr, value[:3]))}, … {len(value)} in all]"
    return repr(value)
