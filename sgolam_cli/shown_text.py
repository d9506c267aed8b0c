"""Users' strings (folder names, agent names, paths) as the output shows them: literally.

A run folder's name or its agent's name is chosen by whoever made the run, and reaches a
terminal, a markdown table, a pull-request comment or a plot. Each function here makes it text
and nothing else in one of those: no line break that starts a fake line, no ``|`` that adds a
cell, no markdown image or link, no ``$`` that starts matplotlib's mathtext, no LaTeX command
and no spreadsheet formula.
"""

from __future__ import annotations

import re

# What means something inside a line of CommonMark or GitHub's markdown (emphasis, code, links
# and images, HTML, entities, tables' cells, strikethrough, math); a backslash before ASCII
# punctuation stands for the character itself. Text that starts a line is ours, never a user's.
MARKDOWN_SPECIAL = frozenset("\\`*_[]<>!|~&$")
# LaTeX's special characters in text mode, each as what prints it; <, > and | print other glyphs
# in LaTeX's default font encoding.
LATEX_SPECIAL = {"\\": r"\textbackslash{}", "&": r"\&", "%": r"\%", "$": r"\$", "#": r"\#", "_": r"\_",
                 "{": r"\{", "}": r"\}", "~": r"\textasciitilde{}", "^": r"\textasciicircum{}",
                 "<": r"\textless{}", ">": r"\textgreater{}", "|": r"\textbar{}"}
# A spreadsheet reads a cell that starts with one of these as a formula (OWASP's CSV injection;
# a tab or carriage return, the other two, never starts a line that one_line made).
FORMULA_STARTS = ("=", "+", "-", "@")


def one_line(text: object) -> str:
    """The text with every character that is not printable (a newline, a tab, an escape code)
    written as its escape sequence, \\n say: one line, shown as it is."""
    return "".join(c if c.isprintable() else c.encode("unicode_escape").decode("ascii") for c in str(text))


def markdown_literal(text: object) -> str:
    """Markdown (a table cell included) that shows ``text`` as written: on one line, every
    markdown character escaped."""
    return "".join("\\" + c if c in MARKDOWN_SPECIAL else c for c in one_line(text))


def latex_literal(text: object) -> str:
    """LaTeX text (a tabular's cell included) of ``text`` on one line, its special characters
    escaped, so that no user's string is a command, a cell or math."""
    return "".join(LATEX_SPECIAL.get(c, c) for c in one_line(text))


def spreadsheet_text(text: object) -> str:
    """A CSV cell of ``text`` on one line that a spreadsheet shows as text: one that would start a
    formula gets a leading ``'``, as spreadsheets themselves mark text."""
    text = one_line(text)
    return "'" + text if text.startswith(FORMULA_STARTS) else text


def markdown_code(text: object) -> str:
    """An inline code span of ``text`` on one line: fenced by more backticks than it holds in a
    row, so that none of them ends the span."""
    text = one_line(text)
    fence = "`" * (max((len(run) for run in re.findall("`+", text)), default=0) + 1)
    pad = " " if text.startswith("`") or text.endswith("`") else ""
    return f"{fence}{pad}{text}{pad}{fence}"


def plot_text(text: object) -> str:
    """A label for matplotlib that shows ``text`` as written: ``$`` would start mathtext."""
    return one_line(text).replace("$", r"\$")
