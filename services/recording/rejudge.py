"""Offline re-judging: episodes' final observations through the live verification service.

    python -m services.recording.rejudge var/runs/<run> [--containment partly]
        [--containment-of pepper=partly ...] [--prompt TEXT]

The criterion defaults to the run's collection criterion as the operator left it (the
journal's last correction, one object's own containment included); ``--containment`` sets
every object's, ``--containment-of`` one object's, ``--prompt`` replaces the rendered prompt
(see :func:`override`). Each episode's
``result.json`` gets a :class:`schemas.run.Relabel` recording which criterion produced which
outcome, and its ``outcome_label`` follows the new verdict.
"""

from __future__ import annotations

import argparse
import asyncio
import base64
import sys
import time
import zlib
from pathlib import Path

from schemas import endpoints
from schemas.criteria import CollectionCriterion, Containment, render_prompt
from schemas.run import EpisodeResult, OutcomeLabel, Relabel
from schemas.sim import GroundTruth
from schemas.verification import VerdictValue, VerifyRequest
from services.bus import Bus, BusSettings, RpcError, load_settings
from services.recording.episode import write_atomic
from z2s.journal import Journal, replay

__all__ = ["final_criterion", "main", "override", "rejudge_episode"]

_OUTCOME = {
    VerdictValue.yes: OutcomeLabel.success,
    VerdictValue.no: OutcomeLabel.failure,
    VerdictValue.unknown: OutcomeLabel.unknown,
}


def final_criterion(run_dir: Path) -> CollectionCriterion:
    rec = replay(Journal(run_dir / "journal.jsonl").entries(), run_dir)
    if rec.collection_criterion is None:
        raise ValueError(f"{run_dir}: the run never confirmed a plan")
    return rec.collection_criterion


def override(
    criterion: CollectionCriterion, containment: str | None, per_object: list[str]
) -> CollectionCriterion:
    """The criterion with the command line's containment: ``containment`` for every object
    (one object's own rule dropped), then each ``OBJECT=fully|partly`` for that object."""
    if containment:
        criterion = criterion.model_copy(
            update={"containment": Containment(containment), "containment_by_object": {}}
        )
    own = dict(criterion.containment_by_object)
    for item in per_object:
        obj, _, way = item.partition("=")
        if obj not in criterion.objects or way not in {c.value for c in Containment}:
            raise ValueError(
                f"--containment-of {item!r}: expected OBJECT=fully|partly with OBJECT one of "
                f"{', '.join(criterion.objects)}"
            )
        own[obj] = Containment(way)
    return criterion.model_copy(update={"containment_by_object": own})


def label_criterion(ep: EpisodeResult) -> CollectionCriterion:
    """The criterion that produced the episode's current outcome label."""
    return ep.relabels[-1].criterion if ep.relabels else ep.criterion


async def rejudge_episode(
    bus: Bus, folder: Path, criterion: CollectionCriterion, prompt: str | None = None
) -> EpisodeResult:
    ep = EpisodeResult.model_validate_json((folder / "result.json").read_text())
    images = {
        p.stem: base64.b64encode(p.read_bytes()).decode()
        for p in sorted((folder / "final").glob("*.png"))
    }
    truth_path = folder / "final" / "ground_truth.json"
    truth = GroundTruth.model_validate_json(truth_path.read_text()) if truth_path.exists() else None
    req = VerifyRequest(
        criterion=criterion,
        prompt=prompt,
        images_png_b64=images,
        ground_truth=truth,
        seed=zlib.crc32(ep.episode_id.encode()),
    )
    verdict = await bus.call(endpoints.VERIFY, req, timeout_s=120)
    relabel = Relabel(
        criterion=criterion,
        prompt=verdict.prompt or render_prompt(criterion),
        verdict=verdict,
        outcome_label=_OUTCOME[verdict.verdict],
        at_ns=time.time_ns(),
    )
    new = ep.model_copy(
        update={"relabels": [*ep.relabels, relabel], "outcome_label": relabel.outcome_label}
    )
    write_atomic(folder / "result.json", new.model_dump_json(indent=2))
    return new


async def _main(args: argparse.Namespace) -> int:
    run_dir = Path(args.run)
    try:
        criterion = override(final_criterion(run_dir), args.containment, args.containment_of)
    except ValueError as exc:
        print(exc, file=sys.stderr)
        return 2
    async with Bus(load_settings(BusSettings), "rejudge", declare_alive=False) as bus:
        if await bus.watch_alive().wait_for({"verification"}, 15):
            print("the verification service is not running", file=sys.stderr)
            return 2
        flips = 0
        for folder in sorted((run_dir / "episodes").iterdir()):
            if not (folder / "result.json").exists():
                continue
            before = EpisodeResult.model_validate_json((folder / "result.json").read_text())
            try:
                after = await rejudge_episode(bus, folder, criterion, args.prompt)
            except RpcError as exc:
                print(f"{folder.name}: {exc}", file=sys.stderr)
                continue
            mark = "" if after.outcome_label is before.outcome_label else "  <- flipped"
            flips += bool(mark)
            print(
                f"{folder.name}: {before.outcome_label.value} -> {after.outcome_label.value}{mark}"
            )
        print(f"{flips} labels changed under: {render_prompt(criterion)}")
    return 0


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="z2s rejudge")
    p.add_argument("run", help="a run folder, var/runs/<run_id>")
    p.add_argument("--containment", choices=[c.value for c in Containment])
    p.add_argument(
        "--containment-of",
        action="append",
        default=[],
        metavar="OBJECT=WAY",
        help="one object's containment (fully or partly); repeat for more objects",
    )
    p.add_argument("--prompt", help="override the prompt rendered from the criterion")
    return asyncio.run(_main(p.parse_args(argv)))


if __name__ == "__main__":
    raise SystemExit(main())
