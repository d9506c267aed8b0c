"""Users' strings are shown literally: one line, and no markdown, markup or mathtext of theirs."""

from __future__ import annotations

from sgolam_cli.shown_text import markdown_code, markdown_literal, one_line, plot_text


def test_one_line_writes_line_breaks_and_escape_codes_as_escapes():
    assert one_line("a\nb\r\x1b[31mc\td") == "a\\nb\\r\\x1b[31mc\\td"
    assert one_line("runs/ok-é") == "runs/ok-é"


def test_markdown_literal_adds_no_cell_image_or_emphasis():
    text = markdown_literal("x | y ![i](https://e.invalid/p.png) **PASS**\n<b>")
    assert "|" not in text.replace("\\|", "") and "![" not in text and "**" not in text and "<b>" not in text
    assert "\n" not in text


def test_markdown_code_cannot_be_closed_from_inside():
    assert markdown_code("a`b") == "``a`b``"
    assert markdown_code("`x") == "`` `x ``"
    assert markdown_code("run\n**PASS**") == "`run\\n**PASS**`"


def test_plot_text_starts_no_mathtext():
    assert plot_text(r"a$\x$b") == r"a\$\x\$b"
