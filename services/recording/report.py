"""A self-contained HTML report of runs or a dataset, readable on a phone.

    python -m services.recording.report var/runs/<run> [...] --out report.html

Summary table per run (from the journal), what each Corrective Memory rule did (fired, success
before and with it, the ALERT it answered and whether it came back), a per-episode table
(labels, rating, Appendix C.2 statistics), and the per-episode distributions of Smoothness,
Aesthetics, Brightness and RMS jerk as violin + box plots (the report's Figure 7). plotly.js
is inlined: no network needed.
"""

from __future__ import annotations

import argparse
import html
from collections.abc import Sequence
from pathlib import Path

import plotly.graph_objects as go

from schemas.run import EpisodeResult
from services.recording.episode import load_stats
from services.recording.quality import aggregate
from z2s.journal import Journal, replay
from z2s.rule_metrics import rule_metrics
from z2s.summary import summarize

__all__ = ["render_report"]

METRICS = (
    ("Smoothness", lambda s: s.joints.smoothness),
    ("Aesthetics", lambda s: s.images.aesthetics),
    ("Brightness", lambda s: s.images.brightness),
    ("RMS jerk (rad/s³)", lambda s: s.joints.rms_jerk_rad_s3),
)

CSS = """body{font-family:system-ui,sans-serif;margin:12px;color:#222}
table{border-collapse:collapse;font-size:13px;display:block;overflow-x:auto}
td,th{border:1px solid #ccc;padding:3px 6px;text-align:left;white-space:nowrap}
th{background:#f0f0f0}.good{color:#080}.marginal{color:#a60}.bad{color:#c00}
.plots{display:flex;flex-wrap:wrap}.plots>div{width:min(100%,420px)}"""


def _table(header: list[str], rows: Sequence[Sequence[object]]) -> str:
    head = "".join(f"<th>{html.escape(h)}</th>" for h in header)
    body = ""
    for r in rows:
        cells = ""
        for c in r:
            text = f"{c:.2f}" if isinstance(c, float) else str(c)
            cls = f' class="{text}"' if text in ("good", "marginal", "bad") else ""
            cells += f"<td{cls}>{html.escape(text)}</td>"
        body += f"<tr>{cells}</tr>"
    return f"<table><tr>{head}</tr>{body}</table>"


def _share(pair: tuple[int, int]) -> str:
    return f"{pair[0]}/{pair[1]}" if pair[1] else "-"


def render_report(runs: list[Path]) -> str:
    run_rows, ep_rows, rule_rows = [], [], []
    values: dict[str, list[float]] = {m: [] for m, _ in METRICS}
    for run in sorted(runs):
        entries = Journal(run / "journal.jsonl").entries()
        rec = replay(entries, run)
        s = summarize(rec)
        for m in rule_metrics(entries):
            rule_rows.append(
                [
                    rec.run_id,
                    m.rule_id,
                    "+".join(m.phases),
                    m.fired,
                    _share(m.before),
                    _share(m.with_rule),
                    "; ".join(m.answered) or "-",
                    m.recurred,
                    m.avoided,
                ]
            )
        run_rows.append(
            [
                rec.run_id,
                rec.state.value,
                s.attempted_episodes,
                s.successful_episodes,
                s.failed_episodes,
                s.unknown_episodes,
                s.alerts,
                s.wall_time_s,
                s.human_time_s,
                s.collection_success_rate,
                s.tphm,
            ]
        )
        for folder in sorted((run / "episodes").glob("*")):
            if not (folder / "result.json").exists():
                continue
            ep = EpisodeResult.model_validate_json((folder / "result.json").read_text())
            st = load_stats(folder)
            metrics = [f(st) for _, f in METRICS] if st else [float("nan")] * len(METRICS)
            if st:
                for (name, _), v in zip(METRICS, metrics, strict=True):
                    values[name].append(v)
            ep_rows.append(
                [
                    ep.episode_id,
                    ep.execution_label.value,
                    ep.outcome_label.value,
                    ep.rating.value if ep.rating else "-",
                    *metrics,
                ]
            )
    agg_rows = [[m, *aggregate(v), len(v)] for m, v in values.items()]
    plots = []
    for i, (name, v) in enumerate(values.items()):
        fig = go.Figure(
            go.Violin(
                y=v,
                box_visible=True,
                meanline_visible=True,
                points="all",
                name=name,
                line_color="#36c",
            )
        )
        fig.update_layout(
            title=name, height=320, margin={"l": 40, "r": 10, "t": 40, "b": 30}, showlegend=False
        )
        plots.append(
            fig.to_html(full_html=False, include_plotlyjs=(i == 0), config={"responsive": True})
        )
    return (
        "<!doctype html><html><head><meta charset='utf-8'>"
        "<meta name='viewport' content='width=device-width,initial-scale=1'>"
        f"<title>Zero2Skill report</title><style>{CSS}</style></head><body>"
        "<h1>Zero2Skill collection report</h1><h2>Runs</h2>"
        + _table(
            [
                "run",
                "state",
                "attempted",
                "successful",
                "failed",
                "unknown",
                "alerts",
                "wall s",
                "human s",
                "success rate",
                "TpHM",
            ],
            run_rows,
        )
        + "<h2>Corrective Memory rules</h2>"
        + _table(
            [
                "run",
                "rule",
                "phase",
                "fired (attempts)",
                "passed before it",
                "passed with it",
                "the ALERT it answered",
                "that ALERT again",
                "ALERTs avoided",
            ],
            rule_rows,
        )
        + "<h2>Dataset statistics (episode mean ± sample std)</h2>"
        + _table(["metric", "mean", "std", "episodes"], agg_rows)
        + "<h2>Distributions</h2><div class='plots'>"
        + "".join(f"<div>{p}</div>" for p in plots)
        + "</div><h2>Episodes</h2>"
        + _table(["episode", "execution", "outcome", "rating", *[m for m, _ in METRICS]], ep_rows)
        + "</body></html>"
    )


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="z2s report")
    p.add_argument("runs", nargs="+", type=Path)
    p.add_argument("--out", type=Path, default=Path("report.html"))
    args = p.parse_args(argv)
    args.out.write_text(render_report(args.runs), encoding="utf-8")
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
