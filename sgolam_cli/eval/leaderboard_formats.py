"""The leaderboard written out: as a terminal table, markdown, a LaTeX tabular (cells), or as
numbers for papers' own tables and scripts, CSV and JSON (rows).

The cells come already shown (``shown_text``) for their format; the rows hold the numbers, the
95 % half-widths beside their means, so that a paper's table is made from them, not re-typed.
"""

from __future__ import annotations

import csv
import io
import json

import pandas as pd

from sgolam_cli.shown_text import latex_literal, markdown_literal, spreadsheet_text

Row = dict[str, str | bool | int | float | None]


def with_notes(text: str, notes: list[str]) -> str:
    """The table and then each footnote after a blank line (which ends a markdown table)."""
    return "".join([text, *(f"\n\n{note}" for note in notes)])


def as_text(table: pd.DataFrame, notes: list[str]) -> str:
    return with_notes(table.to_string(index=False), notes)


def as_markdown(table: pd.DataFrame, notes: list[str]) -> str:
    head = "| " + " | ".join(table.columns) + " |"
    rule = "| " + " | ".join("---" for _ in table.columns) + " |"
    body = ["| " + " | ".join(map(markdown_literal, row)) + " |" for row in table.itertuples(index=False)]
    return with_notes("\n".join([head, rule, *body]), notes)


def as_latex(table: pd.DataFrame, right_aligned: set[str], notes: list[str]) -> str:
    """A plain tabular (no package needed) of cells that are LaTeX already; the header and the
    notes are escaped here."""
    align = "".join("r" if column in right_aligned else "l" for column in table.columns)
    lines = [rf"\begin{{tabular}}{{{align}}}", r"\hline", " & ".join(map(latex_literal, table.columns)) + r" \\",
             r"\hline", *(" & ".join(row) + r" \\" for row in table.itertuples(index=False)),
             r"\hline", r"\end{tabular}"]
    return with_notes("\n".join(lines), list(map(latex_literal, notes)))


def as_csv(columns: list[str], rows: list[Row]) -> str:
    """A header of the columns and one line per row: text as a spreadsheet shows it, true or
    false, numbers as Python writes them (which read back exactly), an empty cell for no number."""
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(columns)
    writer.writerows([_csv_cell(row[column]) for column in columns] for row in rows)
    return buffer.getvalue().removesuffix("\n")


def _csv_cell(value: str | bool | int | float | None) -> str:
    if value is None:
        return ""
    if isinstance(value, bool):
        return "true" if value else "false"
    return spreadsheet_text(value) if isinstance(value, str) else repr(value)


def as_json(rows: list[Row], notes: list[str]) -> str:
    """``{"rows": [...], "notes": [...]}``, numbers as JSON numbers and no number as null."""
    return json.dumps({"rows": rows, "notes": notes}, indent=2, allow_nan=False)
