"""Corrective Memory as one Markdown file the operator can read and edit.

Format (``##`` a group, ``###`` an entry id, then one ``- field: value`` line per field; the
trigger and correction are JSON on their line)::

    # Corrective Memory

    ## verification_prompts

    ### m-1a2b3c
    - trigger: {"phase": "collect"}
    - correction: {"kind": "criterion", "phase": "collect", "containment": "partly"}
    - scope: collection verification
    - source: "an object counts as inside if any part of it is inside"
    - created: 2026-12-14T05:20:00Z
    - active: true

A trigger naming objects (``- trigger: {"objects": ["pepper"], "phase": "collect"}``) bounds a
containment correction to those objects: the pepper may hang over the edge, the others not.

Writes are atomic (temp file + rename) under an exclusive lock, so concurrent writers lose
nothing; every change is appended to ``<file>.history.jsonl`` for audit. A hand edit is picked
up on the next read (mtime); one that does not parse is reported with its line number and the
last good version stays in force.
"""

from __future__ import annotations

import contextlib
import datetime as dt
import fcntl
import json
import os
import uuid
from collections.abc import Iterator
from pathlib import Path

from pydantic import ValidationError

from schemas.memory import EntryEdit, MemoryEntry, NewEntry, Situation
from z2s.rules import matches

__all__ = ["CorrectiveMemory", "MemoryParseError", "parse_markdown", "render_markdown"]

HEADER = (
    "# Corrective Memory\n\n"
    "Edit freely: one `###` block per entry; set `active: false` to switch one off.\n"
)
FIELDS = ("trigger", "correction", "scope", "source", "created", "active")


class MemoryParseError(Exception):
    def __init__(self, line: int, message: str) -> None:
        super().__init__(f"line {line}: {message}")
        self.line = line


def render_markdown(entries: list[MemoryEntry]) -> str:
    out = [HEADER]
    groups: dict[str, list[MemoryEntry]] = {}
    for e in entries:
        groups.setdefault(e.group, []).append(e)
    for group in sorted(groups):
        out.append(f"\n## {group}\n")
        for e in groups[group]:
            out.append(
                f"\n### {e.id}\n"
                f"- trigger: {json.dumps(_compact(e.trigger.model_dump(mode='json')))}\n"
                f"- correction: {json.dumps(_compact(e.correction.model_dump(mode='json')))}\n"
                f"- scope: {e.scope}\n"
                f"- source: {json.dumps(e.source_utterance)}\n"
                f"- created: {e.created}\n"
                f"- active: {'true' if e.active else 'false'}\n"
            )
    return "".join(out)


def _compact(d: dict[str, object]) -> dict[str, object]:
    return {k: v for k, v in d.items() if v is not None and v != {} and v != []}


def parse_markdown(text: str) -> list[MemoryEntry]:
    entries: list[MemoryEntry] = []
    group: str | None = None
    current: dict[str, object] | None = None
    start = 0

    def close() -> None:
        if current is None:
            return
        missing = [f for f in FIELDS if f not in current]
        if missing:
            raise MemoryParseError(start, f"entry {current['id']} lacks {', '.join(missing)}")
        try:
            entries.append(
                MemoryEntry(
                    id=str(current["id"]),
                    group=str(current["group"]),
                    trigger=current["trigger"],
                    correction=current["correction"],
                    scope=str(current["scope"]),
                    source_utterance=str(current["source"]),
                    created=str(current["created"]),
                    active=current["active"] is True,
                )
            )
        except ValidationError as exc:
            raise MemoryParseError(
                start, f"entry {current['id']}: {exc.errors()[0]['msg']}"
            ) from exc

    for n, raw in enumerate(text.splitlines(), start=1):
        line = raw.strip()
        if line.startswith("### "):
            close()
            if group is None:
                raise MemoryParseError(n, "an entry must sit under a '## group' heading")
            current = {"id": line[4:].strip(), "group": group}
            start = n
        elif line.startswith("## "):
            close()
            current = None
            group = line[3:].strip()
        elif line.startswith("- ") and current is not None:
            key, sep, value = line[2:].partition(":")
            key, value = key.strip(), value.strip()
            if not sep or key not in FIELDS:
                raise MemoryParseError(n, f"expected '- <{'|'.join(FIELDS)}>: value', got {line!r}")
            try:
                if key in ("trigger", "correction", "source"):
                    current[key] = json.loads(value)
                elif key == "active":
                    if value.lower() not in ("true", "false"):
                        raise ValueError("active must be true or false")
                    current[key] = value.lower() == "true"
                else:
                    current[key] = value
            except (json.JSONDecodeError, ValueError) as exc:
                raise MemoryParseError(n, f"{key}: {exc}") from exc
    close()
    ids = [e.id for e in entries]
    dup = {i for i in ids if ids.count(i) > 1}
    if dup:
        raise MemoryParseError(0, f"duplicate entry ids {sorted(dup)}")
    return entries


class CorrectiveMemory:
    def __init__(self, path: Path) -> None:
        self.path = path
        self.history = path.with_name(path.name + ".history.jsonl")
        path.parent.mkdir(parents=True, exist_ok=True)
        self._entries: list[MemoryEntry] = []
        self._mtime: float | None = None
        self.error: str | None = None
        # the last version that parsed, kept beside the file: a process that starts while the
        # file is broken (a hand edit, a restart) still has the last good rules in force
        self.last_good = path.with_name(f".{path.name}.last-good")
        if not path.exists():
            self._write([], "create", {})
        self.reload()
        if self.error is not None and self.last_good.exists():
            with contextlib.suppress(MemoryParseError, OSError):
                self._entries = parse_markdown(self.last_good.read_text(encoding="utf-8"))

    @contextlib.contextmanager
    def _lock(self) -> Iterator[None]:
        with self.path.with_name(self.path.name + ".lock").open("w") as f:
            fcntl.flock(f, fcntl.LOCK_EX)
            try:
                yield
            finally:
                fcntl.flock(f, fcntl.LOCK_UN)

    def reload(self) -> bool:
        """Re-read the file if it changed; returns whether the entries changed."""
        try:
            mtime = self.path.stat().st_mtime_ns
        except FileNotFoundError:
            return False
        if mtime == self._mtime:
            return False
        self._mtime = mtime
        try:
            entries = parse_markdown(self.path.read_text(encoding="utf-8"))
        except MemoryParseError as exc:
            self.error = f"{self.path}: {exc} (the last good version stays in force)"
            return False
        self.error = None
        changed = entries != self._entries
        self._entries = entries
        with contextlib.suppress(OSError):  # a full disk: the previous copy stays
            tmp = self.last_good.with_name(self.last_good.name + ".tmp")
            tmp.write_text(render_markdown(entries), encoding="utf-8")
            os.replace(tmp, self.last_good)
        return changed

    @property
    def entries(self) -> list[MemoryEntry]:
        self.reload()
        return list(self._entries)

    def query(self, s: Situation | None, include_inactive: bool = False) -> list[MemoryEntry]:
        return [
            e
            for e in self.entries
            if (e.active or include_inactive) and (s is None or matches(e.trigger, s))
        ]

    def _write(self, entries: list[MemoryEntry], action: str, detail: dict[str, object]) -> None:
        tmp = self.path.with_name(f".{self.path.name}.{os.getpid()}.tmp")
        tmp.write_text(render_markdown(entries), encoding="utf-8")
        os.replace(tmp, self.path)
        with self.history.open("a", encoding="utf-8") as h:
            h.write(json.dumps({"at": _now(), "action": action, **detail}) + "\n")

    def change(
        self, add: list[NewEntry], source: str, edits: list[EntryEdit], delete: list[str]
    ) -> list[MemoryEntry]:
        """Apply one change atomically; returns the added or edited entries."""
        with self._lock():
            self._mtime = None
            self.reload()
            if self.error:
                raise MemoryParseError(0, self.error)
            entries = list(self._entries)
            touched: list[MemoryEntry] = []
            for new in add:
                e = MemoryEntry(
                    id=f"m-{uuid.uuid4().hex[:6]}",
                    group=new.group,
                    trigger=new.trigger,
                    correction=new.correction,
                    scope=new.scope,
                    source_utterance=source,
                    created=_now(),
                    active=True,
                )
                entries.append(e)
                touched.append(e)
            by_id = {e.id: i for i, e in enumerate(entries)}
            for ed in edits:
                if ed.id not in by_id:
                    raise KeyError(f"no memory entry {ed.id!r}")
                i = by_id[ed.id]
                update = {
                    k: v
                    for k, v in (
                        ("correction", ed.correction),
                        ("trigger", ed.trigger),
                        ("active", ed.active),
                    )
                    if v is not None
                }
                entries[i] = entries[i].model_copy(update=update)
                touched.append(entries[i])
            for d in delete:
                if d not in by_id:
                    raise KeyError(f"no memory entry {d!r}")
            entries = [e for e in entries if e.id not in set(delete)]
            self._write(
                entries,
                "change",
                {
                    "added": [e.id for e in touched if e.id not in {x.id for x in self._entries}],
                    "edited": [ed.id for ed in edits],
                    "deleted": delete,
                    "source": source,
                },
            )
            self._entries = entries
            self._mtime = self.path.stat().st_mtime_ns
            return touched


def _now() -> str:
    return dt.datetime.now(dt.UTC).strftime("%Y-%m-%dT%H:%M:%SZ")
