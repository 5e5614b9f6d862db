"""Benchmark summaries: per-scene SR / SPL / MTUR, failure-cause counts, ``summary.md`` and ``summary.png``.

Inputs are EPISODE records (DESIGN.md) as dicts. SR is the fraction of successful episodes (0..1
in JSON, percent in the tables), SPL and MTUR are means over episodes (MTUR is 1.0 for a failed
episode, SPL 0). Tables follow the paper: SR and MTUR per scene for the TIAMAT suites (Table 1),
SR and SPL per scene for ``real-world`` (Table 2).
"""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path
from typing import Any

from executive.episode import FailureCause

Record = Mapping[str, Any]
Stats = dict[str, float | int]

SPL_SUITES = frozenset({"real-world"})
"""Suites reported as SR and SPL (the paper's real-world Table 2); every other suite as SR and MTUR."""

CAUSE_COLUMNS: tuple[str, ...] = (
    FailureCause.TIMEOUT.value,
    FailureCause.FALSE_REPORT.value,
    FailureCause.NEVER_SAW_TARGET.value,
    FailureCause.SAW_BUT_NOT_REPORTED.value,
    FailureCause.STUCK.value,
    FailureCause.PLANNER_FAILURE.value,
    FailureCause.REASONER_FAILURE.value,
    FailureCause.CANCELLED.value,
    "exception",
    "other",
)
"""Failure-cause columns of the breakdown; every ``exception:<path>`` counts under ``exception``."""

_METRIC_TITLES = {"sr": "SR %", "mtur": "MTUR", "spl": "SPL"}
_HIGHER_IS_BETTER = {"sr": True, "spl": True, "mtur": False}


def table_metrics(suite: str) -> tuple[str, str]:
    """The two metrics a suite is reported with: ``("sr", "spl")`` for real-world, else ``("sr", "mtur")``."""
    return ("sr", "spl") if suite in SPL_SUITES else ("sr", "mtur")


def aggregate(records: Iterable[Record]) -> Stats:
    """``{"sr", "spl", "mtur", "n"}`` over ``records``; an empty set gives zeros with ``n == 0``."""
    rows = list(records)
    n = len(rows)
    if n == 0:
        return {"sr": 0.0, "spl": 0.0, "mtur": 0.0, "n": 0}
    sr = sum(1 for r in rows if r.get("success")) / n
    spl = sum(_number(r.get("spl"), 0.0) for r in rows) / n
    mtur = sum(_number(r.get("mtur"), 1.0) for r in rows) / n
    return {"sr": round(sr, 4), "spl": round(spl, 4), "mtur": round(mtur, 4), "n": n}


def summarise(records: Sequence[Record], methods: Sequence[str]) -> dict[str, dict[str, Stats]]:
    """The ``summary`` of results.json: ``{METHOD: {SCENE: {sr, spl, mtur, n}, "all": {...}}}``."""
    summary: dict[str, dict[str, Stats]] = {}
    for method in methods:
        mine = [r for r in records if r.get("method") == method]
        per_scene = {scene: aggregate(r for r in mine if r.get("scene") == scene) for scene in _scenes(mine)}
        per_scene["all"] = aggregate(mine)
        summary[method] = per_scene
    return summary


def summarise_suites(
    records: Sequence[Record], methods: Sequence[str], suites: Sequence[str]
) -> dict[str, dict[str, Stats]]:
    """``{METHOD: {SUITE: {sr, spl, mtur, n}}}``: the per-suite averages (indoor, outdoor, real-world)."""
    return {
        method: {
            suite: aggregate(r for r in records if r.get("method") == method and r.get("suite") == suite)
            for suite in suites
        }
        for method in methods
    }


def cause_column(cause: str | None) -> str:
    """The breakdown column of a failure cause (``exception:<path>`` -> ``exception``)."""
    if cause is None:
        return "other"
    if cause.startswith("exception"):
        return "exception"
    return cause if cause in CAUSE_COLUMNS else "other"


def failure_breakdown(records: Sequence[Record], methods: Sequence[str]) -> dict[str, dict[str, int]]:
    """``{METHOD: {"episodes", "success", CAUSE: count...}}`` with every column of :data:`CAUSE_COLUMNS`."""
    breakdown: dict[str, dict[str, int]] = {}
    for method in methods:
        mine = [r for r in records if r.get("method") == method]
        counts = Counter(cause_column(r.get("failure_cause")) for r in mine if not r.get("success"))
        row = {"episodes": len(mine), "success": sum(1 for r in mine if r.get("success"))}
        row.update({column: counts.get(column, 0) for column in CAUSE_COLUMNS})
        breakdown[method] = row
    return breakdown


def exception_causes(records: Sequence[Record]) -> dict[str, int]:
    """How often each distinct ``exception:<path>`` cause occurred, most frequent first."""
    counts = Counter(
        str(r["failure_cause"]) for r in records
        if not r.get("success") and str(r.get("failure_cause") or "").startswith("exception")
    )
    return dict(counts.most_common())


# ---------------------------------------------------------------------------------------------
# summary.md
# ---------------------------------------------------------------------------------------------


def render_summary_md(results: Mapping[str, Any]) -> str:
    """The text of ``summary.md`` for a results.json mapping."""
    methods: list[str] = list(results["methods"])
    suites: list[str] = list(results["suites"])
    records: list[Record] = list(results["episodes"])
    summary = results["summary"]
    run = results.get("run", {})
    lines = ["# Benchmark summary", ""]
    lines.append(
        f"Suites: {', '.join(suites)} · methods: {', '.join(methods)} · trials: {run.get('trials', '?')} · "
        f"seed: {run.get('seed', '?')} · episodes: {len(records)}"
        + (f" of {run['episodes_expected']}" if "episodes_expected" in run else "")
    )
    lines.append("")
    lines.append("SR: success rate, percent (higher is better). MTUR: time used over the time limit, 1.0 on "
                 "failure (lower is better). SPL: success weighted by path length (higher is better).")
    groups: dict[tuple[str, str], list[str]] = {}
    for suite in suites:
        groups.setdefault(table_metrics(suite), []).append(suite)
    for metrics, group in groups.items():
        scenes = _scenes([r for r in records if r.get("suite") in group])
        title = " and ".join(_METRIC_TITLES[m].replace(" %", "") for m in metrics)
        lines += ["", f"## {title} per scene ({', '.join(group)})", ""]
        lines += _metric_table(summary, methods, scenes, metrics)
    lines += ["", "## Per suite", ""]
    lines += _suite_table(results.get("suite_summary", {}), methods, suites)
    lines += ["", "## Failure causes (episodes per cause)", ""]
    lines += _cause_table(results.get("failure_causes") or failure_breakdown(records, methods), methods)
    exceptions = exception_causes(records)
    if exceptions:
        lines += ["", "Exceptions: " + ", ".join(f"`{cause}` × {n}" for cause, n in exceptions.items())]
    lines += ["", "## Cost (worker minutes per suite; wall ms per simulated second)", ""]
    lines += _cost_table(records, methods, suites)
    return "\n".join(lines) + "\n"


def worker_cost(records: Iterable[Record]) -> tuple[float, float]:
    """``(worker seconds, simulated seconds)`` summed over ``records`` (``wall_s``, ``time_s``)."""
    wall = simulated = 0.0
    for record in records:
        wall += _number(record.get("wall_s"), 0.0)
        simulated += _number(record.get("time_s"), 0.0)
    return wall, simulated


def _cost_table(records: Sequence[Record], methods: Sequence[str], suites: Sequence[str]) -> list[str]:
    """Worker minutes per method and suite, their total, and wall ms per simulated second."""
    header = "| Method | " + " | ".join(suites) + " | all | ms per sim s |"
    rule = "|---|" + "---:|" * (len(suites) + 2)
    rows = []
    for method in [*methods, "all"]:
        mine = [r for r in records if method == "all" or r.get("method") == method]
        cells = [
            f"{worker_cost(r for r in mine if r.get('suite') == suite)[0] / 60.0:.1f}" for suite in suites
        ]
        wall, simulated = worker_cost(mine)
        pace = f"{1000.0 * wall / simulated:.1f}" if simulated > 0 else "–"
        rows.append(f"| {method} | " + " | ".join(cells) + f" | {wall / 60.0:.1f} | {pace} |")
    return [header, rule, *rows]


def write_summary_md(results: Mapping[str, Any], path: Path) -> None:
    """Write ``summary.md`` for ``results`` to ``path``."""
    path.write_text(render_summary_md(results), encoding="utf-8")


def _metric_table(
    summary: Mapping[str, Any], methods: Sequence[str], scenes: Sequence[str], metrics: Sequence[str]
) -> list[str]:
    columns = [(metric, scene) for metric in metrics for scene in scenes]
    header = "| Method | " + " | ".join(f"{_METRIC_TITLES[m]} {s}" for m, s in columns) + " |"
    rule = "|---|" + "---:|" * len(columns)
    values = {
        method: [_stat(summary, method, scene, metric) for metric, scene in columns] for method in methods
    }
    best = [
        _best([values[m][i] for m in methods], _HIGHER_IS_BETTER[metric])
        for i, (metric, _) in enumerate(columns)
    ]
    rows = []
    for method in methods:
        cells = [
            _cell(value, metric, value is not None and value == best[i])
            for i, (value, (metric, _)) in enumerate(zip(values[method], columns, strict=True))
        ]
        rows.append(f"| {method} | " + " | ".join(cells) + " |")
    return [header, rule, *rows]


def _suite_table(
    suite_summary: Mapping[str, Any], methods: Sequence[str], suites: Sequence[str]
) -> list[str]:
    columns = [(suite, metric) for suite in suites for metric in table_metrics(suite)]
    header = "| Method | " + " | ".join(f"{suite} {_METRIC_TITLES[m]}" for suite, m in columns) + " | n |"
    rule = "|---|" + "---:|" * (len(columns) + 1)
    rows = []
    for method in methods:
        per_suite = suite_summary.get(method, {})
        cells = []
        for suite, metric in columns:
            stats = per_suite.get(suite)
            value = None if not stats or not stats.get("n") else float(stats[metric])
            cells.append(_cell(value, metric, False))
        n = sum(int(per_suite.get(suite, {}).get("n", 0)) for suite in suites)
        rows.append(f"| {method} | " + " | ".join(cells) + f" | {n} |")
    return [header, rule, *rows]


def _cause_table(breakdown: Mapping[str, Mapping[str, int]], methods: Sequence[str]) -> list[str]:
    header = "| Method | episodes | success | " + " | ".join(CAUSE_COLUMNS) + " |"
    rule = "|---|" + "---:|" * (len(CAUSE_COLUMNS) + 2)
    rows = []
    for method in methods:
        row = breakdown.get(method, {})
        cells = [str(row.get("episodes", 0)), str(row.get("success", 0))]
        cells += [str(row.get(column, 0)) for column in CAUSE_COLUMNS]
        rows.append(f"| {method} | " + " | ".join(cells) + " |")
    return [header, rule, *rows]


def _stat(summary: Mapping[str, Any], method: str, scene: str, metric: str) -> float | None:
    stats = summary.get(method, {}).get(scene)
    if not stats or not stats.get("n"):
        return None
    return float(stats[metric])


def _best(values: Sequence[float | None], higher: bool) -> float | None:
    present = [v for v in values if v is not None]
    if len(present) < 2 or len(set(present)) == 1:
        return None  # nothing to compare against, or all equal: no bold
    return max(present) if higher else min(present)


def _cell(value: float | None, metric: str, bold: bool) -> str:
    if value is None:
        return "–"
    text = f"{100.0 * value:.1f}" if metric == "sr" else f"{value:.3f}"
    return f"**{text}**" if bold else text


def _scenes(records: Iterable[Record]) -> list[str]:
    return list(dict.fromkeys(str(r.get("scene")) for r in records))


def _number(value: object, default: float) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        return default
    return float(value)


# ---------------------------------------------------------------------------------------------
# summary.png
# ---------------------------------------------------------------------------------------------


def write_summary_png(results: Mapping[str, Any], path: Path) -> None:
    """Bar charts of ``results`` to ``path``: SR, MTUR and SPL per scene and the failure causes per method.

    Uses matplotlib's Agg canvas directly (no pyplot state, no display needed).
    """
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    methods: list[str] = list(results["methods"])
    suites: list[str] = list(results["suites"])
    records: list[Record] = list(results["episodes"])
    summary = results["summary"]
    mtur_scenes = _scenes(r for r in records if r.get("suite") not in SPL_SUITES)
    spl_scenes = _scenes(r for r in records if r.get("suite") in SPL_SUITES)
    all_scenes = _scenes(records)

    figure = Figure(figsize=(14, 9), dpi=100)
    FigureCanvasAgg(figure)
    axes = figure.subplots(2, 2)
    _grouped_bars(axes[0][0], summary, methods, all_scenes, "sr", "Success rate (%)", 100.0)
    _grouped_bars(axes[0][1], summary, methods, mtur_scenes, "mtur", "MTUR (lower is better)", 1.0)
    _grouped_bars(axes[1][0], summary, methods, spl_scenes, "spl", "SPL", 1.0)
    breakdown = results.get("failure_causes") or failure_breakdown(records, methods)
    _cause_bars(axes[1][1], breakdown, methods)
    figure.suptitle(f"vlnav benchmark: {', '.join(suites)} ({len(records)} episodes)")
    figure.tight_layout()
    figure.savefig(path)


def _grouped_bars(
    ax: Any, summary: Mapping[str, Any], methods: Sequence[str], scenes: Sequence[str],
    metric: str, title: str, scale: float,
) -> None:
    ax.set_title(title)
    if not scenes or not methods:
        ax.text(0.5, 0.5, "no episodes", ha="center", va="center", transform=ax.transAxes)
        ax.set_xticks([])
        return
    width = 0.8 / len(methods)
    for k, method in enumerate(methods):
        heights = [scale * (_stat(summary, method, scene, metric) or 0.0) for scene in scenes]
        xs = [i + (k - (len(methods) - 1) / 2) * width for i in range(len(scenes))]
        ax.bar(xs, heights, width=width, label=method)
    ax.set_xticks(range(len(scenes)))
    ax.set_xticklabels(scenes, rotation=15)
    ax.set_ylim(0, scale * 1.3)  # head room for the legend above the bars
    ax.set_yticks([scale * k / 5 for k in range(6)])
    ax.legend(fontsize="small", ncol=3, loc="upper center")


def _cause_bars(ax: Any, breakdown: Mapping[str, Mapping[str, int]], methods: Sequence[str]) -> None:
    ax.set_title("Outcomes per method (episodes)")
    columns = ["success", *CAUSE_COLUMNS]
    used = [c for c in columns if any(breakdown.get(m, {}).get(c, 0) for m in methods)]
    if not used:
        ax.text(0.5, 0.5, "no episodes", ha="center", va="center", transform=ax.transAxes)
        return
    bottoms = [0] * len(methods)
    for column in used:
        counts = [int(breakdown.get(m, {}).get(column, 0)) for m in methods]
        ax.bar(range(len(methods)), counts, bottom=bottoms, label=column)
        bottoms = [b + c for b, c in zip(bottoms, counts, strict=True)]
    ax.set_xticks(range(len(methods)))
    ax.set_xticklabels(methods, rotation=15)
    ax.legend(fontsize="small")


__all__ = [
    "CAUSE_COLUMNS",
    "SPL_SUITES",
    "aggregate",
    "cause_column",
    "exception_causes",
    "failure_breakdown",
    "render_summary_md",
    "summarise",
    "summarise_suites",
    "table_metrics",
    "write_summary_md",
    "write_summary_png",
]
