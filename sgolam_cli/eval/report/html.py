"""`sgolam report RUN [RUN ...]`: one self-contained HTML file about runs, for a browser.

No server and no network: the plots (``report_plots``) and the top-down thumbnails are embedded
as data: URIs, the style and the table sorting are inline, and videos are linked by relative
paths (they stay in their run folders). The file holds the leaderboard with its intervals
(``leaderboard``), the failure breakdown, Success and PPL against difficulty, for two runs the
paired differences and success flips of ``compare``, and every episode in a table sorted by
clicking a column's head. It records the versions of sgolam and matplotlib that made it and
holds nothing of the clock, so the same runs give the same file.
"""

from __future__ import annotations

import base64
import html
import math
import platform
from collections.abc import Iterable
from pathlib import Path

import matplotlib

from sgolam_cli import __version__
from sgolam_cli.errors import InputError
from sgolam_cli.eval.compare import LEVEL, Comparison, compare_runs, interval_text, signed, verdict_lines
from sgolam_cli.eval.leaderboard import leaderboard_table
from sgolam_cli.eval.report.data import ReportRun, read_report_run
from sgolam_cli.eval.report.plots import difficulty_plots, failure_bars
from sgolam_cli.task.metrics import METRIC_NAMES, METRICS

STYLE = """
body { font: 14px/1.4 system-ui, sans-serif; margin: 24px; color: #222; }
h1 { font-size: 22px; } h2 { font-size: 18px; margin-top: 32px; }
table { border-collapse: collapse; margin: 8px 0; }
th, td { border: 1px solid #ccc; padding: 3px 6px; text-align: right; vertical-align: middle; }
td { white-space: nowrap; }
th { background: #f0f0f0; }
td.text, th.text { text-align: left; }
table.sortable th[data-type] { cursor: pointer; user-select: none; }
table.sortable th[aria-sort=ascending]::after { content: " \\25B2"; }
table.sortable th[aria-sort=descending]::after { content: " \\25BC"; }
img.plot { max-width: 100%; }
img.thumb { display: block; }
.note { color: #7a4b00; }
footer { margin-top: 32px; color: #666; font-size: 12px; }
"""

# Sorts a table by the clicked column head: numbers by value (missing ones last), text by
# locale; a second click reverses. Rows carry their values in data-v, so formatting is free.
SORT_SCRIPT = """
"use strict";
function sortTable(table, head, column) {
  var ascending = head.getAttribute("aria-sort") !== "ascending";
  Array.prototype.forEach.call(table.tHead.rows[0].cells, function (h) { h.removeAttribute("aria-sort"); });
  head.setAttribute("aria-sort", ascending ? "ascending" : "descending");
  var numeric = head.dataset.type === "number";
  var key = function (row) {
    var v = row.cells[column].dataset.v;
    if (!numeric) { return v; }
    var x = parseFloat(v);
    return isNaN(x) ? (ascending ? Infinity : -Infinity) : x;
  };
  var body = table.tBodies[0];
  var rows = Array.prototype.slice.call(body.rows);
  rows.sort(function (a, b) {
    var x = key(a), y = key(b);
    var order = numeric ? (x < y ? -1 : x > y ? 1 : 0) : String(x).localeCompare(String(y));
    return ascending ? order : -order;
  });
  rows.forEach(function (row) { body.appendChild(row); });
}
document.querySelectorAll("table.sortable").forEach(function (table) {
  Array.prototype.forEach.call(table.tHead.rows[0].cells, function (head, column) {
    if (!head.dataset.type) { return; }
    head.tabIndex = 0;
    head.addEventListener("click", function () { sortTable(table, head, column); });
    head.addEventListener("keydown", function (e) { if (e.key === "Enter") { sortTable(table, head, column); } });
  });
});
"""

NAME_COLUMNS = (("run", "Run", "text", None), ("episode_id", "Episode", "text", None))
VALUE_COLUMNS = (  # episodes.csv column (or the report's own), head, type, digits
    ("scene_id", "Scene", "text", None), ("num_goals", "k", "number", 0),
    *((m, METRIC_NAMES[m], "number", 3) for m in METRICS),
    ("outcome", "Outcome", "text", None), ("steps", "Steps", "number", 0), ("path_length", "Path [m]", "number", 2),
    ("geodesic_distance", "Geodesic [m]", "number", 2), ("geodesic_euclidean_ratio", "Geodesic / Euclidean", "number", 3),
    ("house_area", "House area [m²]", "number", 1), ("collisions", "Collisions", "number", 0),
)


def esc(value: object) -> str:
    return html.escape(str(value), quote=True)


def versions() -> dict[str, str]:
    """What made the report."""
    return {"sgolam": __version__, "matplotlib": matplotlib.__version__, "Python": platform.python_version()}


def png_uri(data: bytes) -> str:
    return "data:image/png;base64," + base64.b64encode(data).decode()


def table_html(heads: Iterable[str], rows: Iterable[Iterable[str]], css: str = "") -> str:
    """A plain table of text cells (escaped), the first column left-aligned."""
    head = "".join(f"<th{' class=text' if i == 0 else ''}>{esc(h)}</th>" for i, h in enumerate(heads))
    body = "".join("<tr>" + "".join(f"<td{' class=text' if i == 0 else ''}>{esc(c)}</td>" for i, c in enumerate(row))
                   + "</tr>" for row in rows)
    return f"<table{f' class={css}' if css else ''}><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>"


def leaderboard_section(runs: list[ReportRun]) -> str:
    table, notes = leaderboard_table([run.run_dir for run in runs])
    note = "".join(f"<p class=note>{esc(n)}</p>" for n in notes)
    return ("<h2>Leaderboard</h2><p>Metrics in %, with the half-width of their 95 % interval, best PPL first "
            "within each number of goals.</p>" + table_html(table.columns, table.itertuples(index=False)) + note)


def outcome_source(runs: list[ReportRun]) -> str:
    """Which column of episodes.csv the failure bars come from, per run where the runs differ."""
    columns = {run.outcome_column for run in runs}
    if len(columns) == 1:
        return f"the {columns.pop()} column"
    return ", ".join(f"the {run.outcome_column} column ({run.name})" for run in runs)


def plots_section(runs: list[ReportRun]) -> str:
    source = outcome_source(runs)
    return (f"<h2>Failure breakdown</h2><p>Counted from {esc(source)} of episodes.csv.</p>"
            f"<img class=plot alt='failure breakdown' src='{png_uri(failure_bars(runs, source))}'>"
            "<h2>Success and PPL against difficulty</h2>"
            "<p>Difficulty: the episode's geodesic length and geodesic / Euclidean ratio (from the episode file) "
            "and its house's navigable area (from the scenes).</p>"
            f"<img class=plot alt='Success and PPL against difficulty' src='{png_uri(difficulty_plots(runs))}'>")


def comparison_html(c: Comparison) -> str:
    """compare's table, flips and verdict."""
    rows = [(g.label, str(g.episodes), m.name, f"{m.base:.3f}", f"{m.new:.3f}", signed(m.diff),
             interval_text(m, " .. ")) for g in (c.overall, *c.per_k) for m in g.metrics]
    table = table_html(("k", "Episodes", "Metric", "Base", "New", "Diff (new - base)", f"{LEVEL:.0%} CI"), rows)
    flips = "".join(f"<p>{label} ({len(ids)}): {esc(', '.join(sorted(ids))) or 'none'}</p>"
                    for label, ids in (("Success gained", c.gained), ("Success lost", c.lost)))
    verdict = "".join(f"<p>{esc(line)}</p>" for line in verdict_lines(c))
    return (f"<p>Base <code>{esc(c.base_dir)}</code> ({esc(c.base_agent)}), new <code>{esc(c.new_dir)}</code> "
            f"({esc(c.new_agent)}): {c.overall.episodes} episodes matched by id; {LEVEL:.0%} intervals from a paired "
            f"bootstrap over episodes ({c.resamples} resamples, seed {c.seed}), as `sgolam compare` gives them.</p>"
            + table + flips + verdict)


def compare_section(runs: list[ReportRun]) -> str:
    if len(runs) != 2:
        return ""
    try:
        body = comparison_html(compare_runs(runs[0].run_dir, runs[1].run_dir))
    except InputError as e:  # runs of different episodes: the rest of the report still holds
        body = f"<p class=note>not compared: {esc(e)}</p>"
    return "<h2>Paired differences (second run - first run)</h2>" + body


def _cell(value: object, kind: str, digits: int | None) -> str:
    if kind == "text":
        return f"<td class=text data-v='{esc(value)}'>{esc(value)}</td>"
    x = float(value)
    if not math.isfinite(x):
        return "<td data-v=''>-</td>"
    return f"<td data-v='{x!r}'>{x:.{digits}f}</td>"


def _cells(row: dict, columns) -> str:
    return "".join(_cell(row[col], kind, digits) for col, _, kind, digits in columns)


def _heads(columns) -> str:
    return "".join(f"<th class=text data-type={kind}>{esc(head)}</th>" if kind == "text"
                   else f"<th data-type={kind}>{esc(head)}</th>" for _, head, kind, _ in columns)


def episode_rows(run: ReportRun) -> Iterable[str]:
    """A row per episode: its names, its picture (a thumbnail linked to the whole one) and video
    where the run has them, its values."""
    for row in run.episodes.assign(run=run.name).to_dict("records"):
        episode_id = row["episode_id"]
        thumb = run.thumbnails.get(episode_id)
        picture = (f"<a href='{esc(run.pictures[episode_id])}'><img class=thumb alt='top-down {esc(episode_id)}' "
                   f"src='{thumb}'></a>" if thumb else "")
        video = run.videos.get(episode_id)
        link = f"<a href='{esc(video)}'>video</a>" if video else ""
        yield (f"<tr>{_cells(row, NAME_COLUMNS)}<td class=text>{picture}</td><td class=text>{link}</td>"
               f"{_cells(row, VALUE_COLUMNS)}</tr>")


def episodes_section(runs: list[ReportRun]) -> str:
    heads = _heads(NAME_COLUMNS) + "<th class=text>Top-down</th><th class=text>Video</th>" + _heads(VALUE_COLUMNS)
    rows = "".join(row for run in runs for row in episode_rows(run))
    return ("<h2>Episodes</h2><p>Click a column's head to sort by it (again to reverse). Top-down pictures and "
            "videos appear where the run has them (<code>sgolam eval --topdown --video</code>, or "
            "<code>sgolam show</code>).</p>"
            f"<table class=sortable id=episodes><thead><tr>{heads}</tr></thead><tbody>{rows}</tbody></table>")


def render_report(runs: list[ReportRun]) -> str:
    """The whole HTML document."""
    made_by = ", ".join(f"{name} {version}" for name, version in versions().items())
    listed = "".join(f"<li><code>{esc(run.run_dir)}</code>: {esc(run.label)}, {len(run.episodes)} episodes</li>"
                     for run in runs)
    notes = "".join(f"<p class=note>{esc(run.name)}: {esc(note)}</p>" for run in runs for note in run.notes)
    return ("<!doctype html><html lang=en><head><meta charset=utf-8>"
            f"<meta name=generator content='{esc(made_by)}'><title>sgolam report</title>"
            f"<style>{STYLE}</style></head><body><h1>sgolam report</h1><ul>{listed}</ul>{notes}"
            + leaderboard_section(runs) + plots_section(runs) + compare_section(runs) + episodes_section(runs)
            + f"<footer>Made by {esc(made_by)}.</footer><script>{SORT_SCRIPT}</script></body></html>\n")


def build_report(run_dirs: list[Path], out_path: Path, root: Path | None = None) -> tuple[str, list[str]]:
    """The report of the runs, for a file at out_path (videos are linked relative to it), and the
    notes on what it could not show.

    Raises:
        InputError: a run folder is missing or malformed, or one is given twice.
    """
    seen = set()
    for run_dir in run_dirs:
        if Path(run_dir).resolve() in seen:
            raise InputError(run_dir, "is given twice", fix="give each run folder once")
        seen.add(Path(run_dir).resolve())
    areas: dict[tuple[str, str], float] = {}
    runs = [read_report_run(Path(d), Path(out_path).parent, root, areas) for d in run_dirs]
    return render_report(runs), [f"{run.name}: {note}" for run in runs for note in run.notes]
