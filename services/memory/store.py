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
nothing; every change is appended to ``<file>.history.jsonl`` for audit, and to
``<file>.changes.jsonl`` with each entry before and after it, so the latest change (or a named
one) can be undone, after a restart too. A hand edit is picked
up on the next read (mtime); one that does not parse is reported with its line number and the
last good version stays in force.
"""

from __future__ import annotations

import contextlib
import datetime as dt
import fcntl
import json
import logging
import os
import uuid
from collections.abc import Iterator
from pathlib import Path

from pydantic import ValidationError

from schemas.memory import (
    ChangeRecord,
    EntryChange,
    EntryEdit,
    MemoryEntry,
    NewEntry,
    Situation,
)
from services.memory.fold import fold
from z2s.rules import matches
from z2s.words import describe, describe_change, describe_undo

__all__ = [
    "CorrectiveMemory",
    "MemoryParseError",
    "UndoConflict",
    "parse_markdown",
    "render_markdown",
]

log = logging.getLogger("z2s.memory")

HEADER = (
    "# Corrective Memory\n\n"
    "Edit freely: one `###` block per entry; set `active: false` to switch one off.\n"
)
FIELDS = ("trigger", "correction", "scope", "source", "created", "active")


class UndoConflict(Exception):
    """A change that cannot be undone as asked: undone already, or overtaken by a later one."""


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
        # every change applied, with each entry before and after it, so it can be undone
        self.changes_path = path.with_name(path.name + ".changes.jsonl")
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
        self._entries = entries
        self._mtime = self.path.stat().st_mtime_ns

    def change(
        self, add: list[NewEntry], source: str, edits: list[EntryEdit], delete: list[str]
    ) -> ChangeRecord:
        """Apply one change atomically: fold each new entry into memory (see ``fold``), then
        the edits and deletions; log it so it can be undone. Returns its record."""
        with self._lock():
            entries = self._fresh()
            before = {e.id: e for e in entries}
            replaces: dict[str, str] = {}
            refined: list[str] = []
            for new in add:
                made = MemoryEntry(
                    id=f"m-{uuid.uuid4().hex[:6]}",
                    group=new.group,
                    trigger=new.trigger,
                    correction=new.correction,
                    scope=new.scope,
                    source_utterance=source,
                    created=_now(),
                    active=True,
                )
                folded = fold(entries, new, made)
                entries = folded.entries
                replaces |= folded.replaced
                refined += folded.refined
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
            for d in delete:
                if d not in by_id:
                    raise KeyError(f"no memory entry {d!r}")
            entries = [e for e in entries if e.id not in set(delete)]
            after = {e.id: e for e in entries}
            rec = ChangeRecord(
                id=f"c-{uuid.uuid4().hex[:12]}",
                at=_now(),
                source_utterance=source,
                entries=[
                    EntryChange(id=i, before=before.get(i), after=after.get(i))
                    for i in [*before, *(i for i in after if i not in before)]
                    if before.get(i) != after.get(i)
                ],
                replaced=list(replaces.values()),
                refined=refined,
            )
            text = describe_change(rec, replaces)
            same = [i for i in dict.fromkeys([*refined, *(ed.id for ed in edits)]) if i in after]
            if not rec.entries and same:  # a rule said again
                text = "Already stored: " + "; ".join(describe(after[i]) for i in same) + "."
            rec = rec.model_copy(update={"text": text})
            self._write(
                entries,
                "change",
                {
                    "change": rec.id,
                    "added": [i for i in after if i not in before],
                    "edited": [ed.id for ed in edits],
                    "replaced": rec.replaced,
                    "refined": refined,
                    "deleted": delete,
                    "source": source,
                },
            )
            if rec.entries:
                self._log_change({"change": rec.model_dump(mode="json")})
            return rec

    def changes(self) -> list[ChangeRecord]:
        """The change log, oldest first, each with ``undone_at`` set once it was undone."""
        records: dict[str, ChangeRecord] = {}
        if not self.changes_path.exists():
            return []
        for n, line in enumerate(self.changes_path.read_text(encoding="utf-8").splitlines(), 1):
            if not line.strip():
                continue
            try:
                item = json.loads(line)
                if "change" in item:
                    rec = ChangeRecord.model_validate(item["change"])
                    records[rec.id] = rec
                elif item.get("undone") in records:
                    i = item["undone"]
                    records[i] = records[i].model_copy(update={"undone_at": item["at"]})
            except (json.JSONDecodeError, ValidationError, KeyError, TypeError):
                # a torn last line (a crash mid-append) or a bad hand edit: skip that line
                log.warning("%s line %d is not a change record; skipped", self.changes_path, n)
        return list(records.values())

    def undo(self, change_id: str | None = None) -> ChangeRecord:
        """Revert one change atomically: the latest one not yet undone, or ``change_id``.
        Entries it added are removed, entries it deactivated, edited or deleted are put back
        as they were. Refused (``UndoConflict``) where an entry it touched changed since."""
        with self._lock():
            entries = self._fresh()
            records = self.changes()
            if change_id is None:
                standing = [r for r in records if r.undone_at is None]
                if not standing:
                    raise KeyError("nothing to undo: every stored change was undone already")
                rec = standing[-1]
            else:
                found = [r for r in records if r.id == change_id]
                if not found:
                    raise KeyError(f"no memory change {change_id!r}")
                rec = found[0]
                if rec.undone_at is not None:
                    raise UndoConflict(f"change {rec.id} was undone already ({rec.undone_at})")
            now = {e.id: e for e in entries}
            for ch in rec.entries:
                if now.get(ch.id) != ch.after:
                    raise UndoConflict(
                        f"memory entry {ch.id} changed after change {rec.id} "
                        "(undo the later change first)"
                    )
            restored = {ch.id: ch.before for ch in rec.entries}
            out = [restored.get(e.id, e) for e in entries]
            out += [b for i, b in restored.items() if b is not None and i not in now]
            kept = [e for e in out if e is not None]
            self._write(kept, "undo", {"change": rec.id, "source": rec.source_utterance})
            at = _now()
            self._log_change({"undone": rec.id, "at": at})
            return rec.model_copy(update={"undone_at": at, "text": describe_undo(rec)})

    def _fresh(self) -> list[MemoryEntry]:
        """The file as it is now (under the lock); refused while a hand edit is broken."""
        self._mtime = None
        self.reload()
        if self.error:
            raise MemoryParseError(0, self.error)
        return list(self._entries)

    def _log_change(self, item: dict[str, object]) -> None:
        with self.changes_path.open("a", encoding="utf-8") as f:
            f.write(json.dumps(item) + "\n")
            f.flush()
            os.fsync(f.fileno())


def _now() -> str:
    return dt.datetime.now(dt.UTC).strftime("%Y-%m-%dT%H:%M:%SZ")
