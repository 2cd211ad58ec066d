"""The experiment report: every table beside the report's published numbers, as Markdown and as
a self-contained HTML page with plots. Built only from ``results.json``."""

from __future__ import annotations

import html
from dataclasses import dataclass, field
from typing import Any

import plotly.graph_objects as go

__all__ = ["PUBLISHED", "render", "summary", "tables"]

# The Zero2Skill report's published figures (Tables 1, 2, 4 and the policy table).
PUBLISHED: dict[str, Any] = {
    "table1": {
        "teleop": {
            "attempted": 50,
            "successful": 50,
            "failed": 0,
            "wall_min": 35.0,
            "teleop_min": 30.0,
            "human_min": 30.0,
            "success": 100.0,
            "tphm": 1.67,
        },
        "scripted": {
            "attempted": 50,
            "successful": 35,
            "failed": 15,
            "wall_min": 31.0,
            "teleop_min": 1.0,
            "human_min": 31.0,
            "success": 70.0,
            "tphm": 1.13,
        },
        "zero2skill": {
            "attempted": 50,
            "successful": 50,
            "failed": 0,
            "wall_min": 53.0,
            "teleop_min": 0.0,
            "human_min": 4.8,
            "success": 100.0,
            "tphm": 10.42,
        },
    },
    "table2": {
        ("basket_clearing", "collect"): ("4/10", "10/10"),
        ("basket_clearing", "reset"): ("0/10", "10/10"),
        ("bluebox_fruit", "collect"): ("0/10", "4/10"),
        ("category_sorting", "collect"): ("2/10", "10/10"),
    },
    "table4": {
        "teleop": ("78.1 ± 7.7", "55.2 ± 1.6", "133 ± 2", "267 ± 66"),
        "zero2skill": ("64.2 ± 22.7", "61.2 ± 1.1", "130 ± 2", "191 ± 97"),
    },
    "policy": {"scripted": 55.0, "teleop": 80.0, "zero2skill": 80.0},
}

SOURCES = ("teleop", "scripted", "zero2skill")
PHASE_KEYS = ("command_collect", "command_reset", "verify", "operator", "other")
NAMES = {"teleop": "Teleop stand-in", "scripted": "Scripts", "zero2skill": "Zero2Skill"}


@dataclass
class Table:
    title: str
    headers: list[str]
    rows: list[list[str]]
    note: str = ""
    extra: dict[str, Any] = field(default_factory=dict)


def _f(x: float | None, nd: int = 1) -> str:
    return "—" if x is None else f"{x:.{nd}f}"


def _table1(r: dict[str, Any]) -> Table:
    rows = {row["source"]: row for row in r["exp1"]["table1"]}
    pub = PUBLISHED["table1"]
    metrics = [
        ("Attempted episodes", lambda m: str(m["attempted"]), "attempted"),
        ("Collection attempts", lambda m: str(m["collection_attempts"]), None),
        ("Successful episodes (human label)", lambda m: str(m["successful"]), "successful"),
        ("Failed episodes", lambda m: str(m["failed"]), "failed"),
        ("Wall-clock time (min)", lambda m: _f(m["wall_time_s"] / 60), "wall_min"),
        ("Robot time (min, sim)", lambda m: _f(m["robot_time_s"] / 60), None),
        ("Teleoperation time (min)", lambda m: _f(m["teleoperation_time_s"] / 60), "teleop_min"),
        ("Human working time (min)", lambda m: _f(m["human_time_s"] / 60), "human_min"),
        ("Episode collection success (%)", lambda m: _f(100 * m["collection_success"]), "success"),
        ("TpHM", lambda m: _f(m["tphm"], 2), "tphm"),
        ("ALERTs", lambda m: str(m["alerts"]), None),
        ("Alerts per distinct failure mode", lambda m: _f(m["alerts_per_failure_mode"], 2), None),
    ]
    out = []
    for label, get, key in metrics:
        line = [label]
        for s in SOURCES:
            ours = get(rows[s]) if s in rows else "—"
            theirs = str(pub[s][key]) if key else "—"
            line.append(f"{ours} ({theirs})")
        out.append(line)
    return Table(
        "Table 1 — collection efficiency, " + r["exp1"]["scenario"],
        ["Metric", *(NAMES[s] for s in SOURCES)],
        out,
        "Ours (published). Wall-clock time is this machine's, running the simulation faster "
        "than real time; robot time is what the arms were commanded (sim seconds) and what "
        "the scripted collector's operator is charged for watching.",
    )


def _table2(r: dict[str, Any]) -> Table:
    rows = []
    for v in r["exp2"]["verifier"]:
        pub = PUBLISHED["table2"].get((v["scenario"], v["phase"]), ("—", "—"))
        n = v["cases"]
        rows.append(
            [
                v["scenario"],
                v["phase"],
                v["failure_mode"],
                f"{v['agree_before']}/{n} ({pub[0]})",
                f"{v['agree_after']}/{n} ({pub[1]})",
                f"{100 * (v['agree_after'] - v['agree_before']) / n:+.0f}",
            ]
        )
    return Table(
        "Table 2 — verifier accuracy against the human label, before and after correction",
        ["Setting", "Judgement", "Correction", "Before", "After", "Gain (pts)"],
        rows,
        "accuracy = agreements / cases; ours (published)",
    )


def _fig5(r: dict[str, Any]) -> Table:
    o = r["exp2"]["objects"]
    rows = []
    for obj, per in o["success"].items():
        rows.append([obj, *(f"{100 * sum(v) / len(v):.0f}" for v in per.values())])
    return Table(
        f"Figure 5 — single-attempt success (%) per object, {o['attempts']} attempts each",
        ["Object", *o["settings"]],
        rows,
        extra={"objects": o},
    )


def _table3(r: dict[str, Any]) -> Table:
    o = r["exp2"]["objects"]
    cells = []
    for s in o["settings"]:
        flat = [x for per in o["success"].values() for x in per[s]]
        cells.append(100 * sum(flat) / len(flat) if flat else 0.0)
    arm = r["exp2"]["arm_selection"]["success"]
    near = 100 * sum(arm["nearest arm"]) / max(1, len(arm["nearest arm"]))
    other = 100 * sum(arm["other arm"]) / max(1, len(arm["other arm"]))
    return Table(
        "Table 3 — cumulative success (%) as interventions accumulate",
        ["Interventions", "0 (agent plan)", "1 (+ re-prompt)", "2 (+ depth offset)"],
        [["all objects", *(f"{c:.0f}" for c in cells)]],
        f"Arm selection with an obstacle before the nearest arm: nearest {near:.0f} %, "
        f"the other arm (the correction) {other:.0f} %.",
    )


def _table4(r: dict[str, Any]) -> Table:
    rows = []
    names = ("Smoothness", "Aesthetics", "Brightness", "RMS jerk (rad/s³)")
    for q in r["exp1"]["table4"]:
        pub = PUBLISHED["table4"].get(q["source"])
        cells = []
        for i, n in enumerate(names):
            mean, std = q[n]
            cells.append(f"{mean:.1f} ± {std:.1f}" + (f" ({pub[i]})" if pub else ""))
        rows.append([NAMES.get(q["source"], q["source"]), str(q["episodes"]), *cells])
    return Table(
        "Table 4 — data quality of the delivered episodes (mean ± sd)",
        ["Training data", "Episodes", *names],
        rows,
        "ours (published)",
    )


POLICY_ROWS = (*SOURCES, "teleop_equal_minutes")
POLICY_NAMES = {**NAMES, "teleop_equal_minutes": "Teleop stand-in, Zero2Skill's human minutes"}


def _policy(r: dict[str, Any]) -> Table:
    rows = []
    for s in POLICY_ROWS:
        d = r["exp3"]["deploy"].get(s)
        ds = r["exp3"]["datasets"].get(s)
        if ds is None:
            continue
        pub = PUBLISHED["policy"].get(s)
        published = "—" if pub is None else f"{pub:.0f}"
        if d is None:
            none = "0 (no episode to train on)" if ds.get("episodes", 0) == 0 else "—"
            rows.append([POLICY_NAMES[s], str(ds.get("episodes", 0)), none, "—", "—", published])
            continue
        lo, hi = d.get("interval_95", (0.0, 1.0))
        rows.append(
            [
                POLICY_NAMES[s],
                str(ds.get("episodes", 0)),
                f"{100 * d['success_rate']:.0f} ({d['success']}/{d['trials']})",
                f"{100 * lo:.0f} to {100 * hi:.0f}",
                f"{100 * d['object_rate']:.0f}",
                published,
            ]
        )
    budget = r["exp3"].get("equal_minutes_budget_s")
    note = "held-out layouts from the collection's distribution; 95 % Wilson intervals"
    if budget is not None:
        note += (
            f"; the equal-minutes set is the teleop episodes finished within Zero2Skill's "
            f"{budget / 60:.1f} human minutes"
        )
    return Table(
        "Policy success after behaviour cloning on each source (no agent, verifier or memory)",
        [
            "Data source",
            "Training episodes",
            "Success (%)",
            "95 % interval (%)",
            "Objects placed (%)",
            "Published (%)",
        ],
        rows,
        note,
    )


def _datasets(r: dict[str, Any]) -> Table | None:
    """What each policy learned from (Exp 3's diagnosis: retries, smoothness, diversity)."""
    rows = []
    for s in POLICY_ROWS:
        st = (r["exp3"]["datasets"].get(s) or {}).get("stats")
        if not st:
            continue
        spread = st["grasp_spread_m"]
        rows.append(
            [
                POLICY_NAMES[s],
                str(st["episodes"]),
                str(st["pick_and_places"]),
                _f(st["per_episode"], 2),
                " / ".join(f"{100 * v:.1f}" for v in spread) if spread else "—",
                _f(1e3 * st["mean_jerk_rad"], 2) if st["mean_jerk_rad"] is not None else "—",
                str(st["retries"]),
            ]
        )
    if not rows:
        return None
    return Table(
        "Training sets compared",
        [
            "Data source",
            "Episodes",
            "Pick-and-places found",
            "Per episode",
            "Grasp spread x / y (cm, std)",
            "Jerk (mrad/frame³, mean)",
            "Retries",
        ],
        rows,
        "pick-and-places as the trainer finds them in the recorded joint states; retries: "
        "episodes recorded from a scene an earlier try had left",
    )


def _profile(r: dict[str, Any]) -> Table | None:
    """Where the wall time goes: each stage's wall seconds and its CPU seconds by service."""
    stages = r.get("stages") or {}
    if not stages:
        return None
    services = sorted({k for s in stages.values() for k in s["cpu_s"]})
    total = {k: sum(s["cpu_s"].get(k, 0.0) for s in stages.values()) for k in services}
    services = [k for k in sorted(services, key=lambda k: -total[k]) if total[k] >= 1.0]
    rows = [
        [name, _f(st["wall_s"] / 60), *(_f(st["cpu_s"].get(k, 0.0) / 60) for k in services)]
        for name, st in stages.items()
    ]
    return Table(
        "Where the wall time goes — each stage's wall minutes and CPU minutes by service",
        ["Stage", "Wall (min)", *services],
        rows,
        "CPU minutes from the kernel's per-process counters, each service with its helper "
        "processes; the sim process steps the physics and renders every camera frame",
    )


def _phases(r: dict[str, Any]) -> Table | None:
    """Zero2Skill's loop, per attempt: commanding the cell, verifying, and the rest."""
    rows = []
    for source, tl in (r["exp1"].get("phase_wall_s") or {}).items():
        if not tl.get("command_collect"):
            continue  # a baseline collector's journal carries no loop timings
        rows.append([NAMES.get(source, source), *(_f(tl.get(k, 0.0) / 60) for k in PHASE_KEYS)])
    if not rows:
        return None
    return Table(
        "Where each source's wall time goes (min): the loop's own timings",
        ["Source", "command collect", "command reset", "verify", "operator wait", "other"],
        rows,
    )


def _flywheel(r: dict[str, Any]) -> Table | None:
    f = r.get("flywheel")
    if not f:
        return None
    rows = []
    for name, key in (
        ("Round 1 (scripted routine)", "round1"),
        ("Round 2 (policy in the loop)", "round2"),
    ):
        d = f[key]
        c = d["collection"]
        rows.append(
            [
                name,
                f"{100 * d['single_attempt']:.0f}",
                str(c["alerts"]),
                _f(c["tphm"], 2),
                f"{100 * d['policy']['success_rate']:.0f}",
            ]
        )
    return Table(
        "Flywheel — the fine-tuned policy as the collection routine, then fine-tuned again",
        ["Round", "Single-attempt success (%)", "ALERTs", "TpHM", "Policy success (%)"],
        rows,
        f"round 2's run: {f['run']}",
    )


def targets(r: dict[str, Any]) -> list[str]:
    rows = {row["source"]: row for row in r["exp1"]["table1"]}
    out = []
    z = rows.get("zero2skill", {}).get("tphm", 0.0)
    for s, want in (("teleop", 6.0), ("scripted", 9.0)):
        t = rows.get(s, {}).get("tphm", 0.0)
        ratio = f"{z / t:.1f}x" if t else "n/a (no successful baseline episode)"
        out.append(f"TpHM Zero2Skill / {NAMES[s]}: {ratio} (target ≥ {want:.0f}x)")
    for v in r["exp2"]["verifier"]:
        out.append(
            f"verifier after correction, {v['scenario']} {v['phase']}: "
            f"{v['agree_after']}/{v['cases']}"
        )
    apm = rows.get("zero2skill", {}).get("alerts_per_failure_mode", 0.0)
    out.append(f"alerts per distinct failure mode: {apm:.2f} (target ≤ 1.2)")
    dep = r["exp3"]["deploy"]
    if "zero2skill" in dep and "scripted" in dep:
        out.append(
            f"policy success, Zero2Skill data {100 * dep['zero2skill']['success_rate']:.0f} % vs "
            f"scripted data {100 * dep['scripted']['success_rate']:.0f} % (target: at least match)"
        )
    return out


def tables(r: dict[str, Any]) -> list[Table]:
    out = [_table1(r), _table2(r), _fig5(r), _table3(r), _table4(r), _policy(r)]
    extra = [_datasets(r), _flywheel(r), _phases(r), _profile(r)]
    return out + [t for t in extra if t is not None]


def _rate(r: dict[str, Any], name: str) -> float | None:
    """A policy's success rate; 0 where its source delivered no episode to train on (no
    policy succeeds), None where it was not run."""
    e3 = r.get("exp3", {})
    d = e3.get("deploy", {}).get(name)
    if d is not None:
        return float(d["success_rate"])
    ds = e3.get("datasets", {}).get(name)
    return 0.0 if ds is not None and ds["episodes"] == 0 else None


def summary(r: dict[str, Any]) -> dict[str, Any]:
    """The run's headline numbers, each keyed by source where it has one."""
    rows = {row["source"]: row for row in r["exp1"]["table1"]}
    z = rows.get("zero2skill", {})
    key = {"zero2skill": "z2s", "teleop": "teleop", "scripted": "scripts"}
    return {
        "z2s_successful": z.get("successful"),
        "z2s_attempted": z.get("attempted"),
        "physical_interventions": z.get("physical_interventions"),
        "alerts_per_failure_mode": z.get("alerts_per_failure_mode"),
        "z2s_human_min": z["human_time_s"] / 60 if z else None,
        "z2s_wall_s": z.get("wall_time_s"),
        "successful": {key[s]: row["successful"] for s, row in rows.items()},
        "attempted": {key[s]: row["attempted"] for s, row in rows.items()},
        "tphm": {key[s]: row["tphm"] for s, row in rows.items()},
        "policy_success_rate": {
            **{key[s]: _rate(r, s) for s in SOURCES},
            "teleop_equal_minutes": _rate(r, "teleop_equal_minutes"),
        },
        "wall_s": r.get("wall_s"),
    }


def _md(t: Table) -> str:
    lines = [f"### {t.title}", "", "| " + " | ".join(t.headers) + " |"]
    lines.append("|" + "---|" * len(t.headers))
    lines += ["| " + " | ".join(row) + " |" for row in t.rows]
    if t.note:
        lines += ["", t.note]
    return "\n".join(lines) + "\n"


def _html_table(t: Table) -> str:
    head = "".join(f"<th>{html.escape(h)}</th>" for h in t.headers)
    body = "".join(
        "<tr>" + "".join(f"<td>{html.escape(c)}</td>" for c in row) + "</tr>" for row in t.rows
    )
    note = f"<p class='note'>{html.escape(t.note)}</p>" if t.note else ""
    return f"<h3>{html.escape(t.title)}</h3><table><tr>{head}</tr>{body}</table>{note}"


LANE_COLOURS = {"robot": "#4c78a8", "human": "#e45756"}


def _timeline(r: dict[str, Any]) -> go.Figure | None:
    """Table 1's timeline: for each source, the robot's and the operator's time on the clock
    TpHM charges (minutes from the run's start), one bar per interval."""
    lines = r["exp1"].get("timeline") or {}
    if not lines:
        return None
    fig = go.Figure()
    shown: set[str] = set()
    for source, rows in lines.items():
        for lane in ("robot", "human"):
            mine = [x for x in rows if x["lane"] == lane]
            if not mine:
                continue
            fig.add_trace(
                go.Bar(
                    name=lane,
                    legendgroup=lane,
                    showlegend=lane not in shown,
                    orientation="h",
                    y=[f"{NAMES.get(source, source)} — {lane}"] * len(mine),
                    x=[x["duration_s"] / 60 for x in mine],
                    base=[x["start_s"] / 60 for x in mine],
                    hovertext=[x["what"] for x in mine],
                    marker_color=LANE_COLOURS[lane],
                    opacity=0.45 if lane == "human" and mine[-1]["what"] == "monitoring" else 1,
                )
            )
            shown.add(lane)
    fig.update_layout(
        title="Collection timeline: robot and human time per source (charged minutes)",
        barmode="overlay",
        xaxis_title="minutes from the run's start",
        height=140 + 60 * len(lines),
    )
    return fig


def render(r: dict[str, Any]) -> tuple[str, str]:
    ts = tables(r)
    goals = targets(r)
    runs = r["exp1"]["runs"]
    md = "# Zero2Skill in simulation: the report's experiments\n\n"
    md += f"Configuration `{r['config']['name']}`; run folders: " + ", ".join(
        f"{k} `{v}`" for k, v in runs.items()
    )
    md += "\n\n## Targets\n\n" + "\n".join(f"- {g}" for g in goals) + "\n\n"
    md += "\n".join(_md(t) for t in ts)
    figs = []
    o = r["exp2"]["objects"]
    bar = go.Figure(
        [
            go.Bar(
                name=s,
                x=list(o["success"]),
                y=[100 * sum(p[s]) / len(p[s]) for p in o["success"].values()],
            )
            for s in o["settings"]
        ]
    )
    bar.update_layout(barmode="group", title="Single-attempt success per object (%)", height=380)
    figs.append(bar.to_html(full_html=False, include_plotlyjs="inline"))
    if timeline := _timeline(r):
        figs.append(timeline.to_html(full_html=False, include_plotlyjs=False))
    t1 = {row["source"]: row for row in r["exp1"]["table1"]}
    tphm = go.Figure([go.Bar(x=[NAMES[s] for s in t1], y=[row["tphm"] for row in t1.values()])])
    tphm.update_layout(title="TpHM per source", height=320)
    figs.append(tphm.to_html(full_html=False, include_plotlyjs=False))
    page = (
        "<!doctype html><html><head><meta charset='utf-8'>"
        "<meta name='viewport' content='width=device-width,initial-scale=1'>"
        "<title>Zero2Skill experiments</title><style>body{font-family:system-ui,sans-serif;"
        "margin:12px;color:#222}table{border-collapse:collapse;font-size:13px}"
        "td,th{border:1px solid #ccc;padding:3px 6px}.note{color:#555;font-size:12px}"
        "</style></head><body><h1>Zero2Skill in simulation</h1><h2>Targets</h2><ul>"
        + "".join(f"<li>{html.escape(g)}</li>" for g in goals)
        + "</ul>"
        + "".join(_html_table(t) for t in ts)
        + "".join(figs)
        + "</body></html>"
    )
    return md, page
