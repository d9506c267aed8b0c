"""Users' strings (folder names, agent names, paths) as the output shows them: literally.

A run folder's name or its agent's name is chosen by whoever made the run, and reaches a
terminal, a markdown table, a pull-request comment or a plot. Each function here makes it text
and nothing else in one of those: no line break that starts a fake line, no ``|`` that adds a
cell, no markdown image or link, no ``$`` that starts matplotlib's mathtext.
"""

from __future__ import annotations

import re

# What means something inside a line of CommonMark or GitHub's markdown (emphasis, code, links
# and images, HTML, entities, tables' cells, strikethrough, math); a backslash before ASCII
# punctuation stands for the character itself. Text that starts a line is ours, never a user's.
MARKDOWN_SPECIAL = frozenset("\\`*_[]<>!|~&$")


def one_line(text: object) -> str:
    """The text with every character that is not printable (a newline, a tab, an escape code)
    written as its escape sequence, \\n say: one line, shown as it is."""
    return "".join(c if c.isprintable() else c.encode("unicode_escape").decode("ascii") for c in str(text))


def markdown_literal(text: object) -> str:
    """Markdown (a table cell included) that shows ``text`` as written: on one line, every
    markdown character escaped."""
    return "".join("\\" + c if c in MARKDOWN_SPECIAL else c for c in one_line(text))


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
