"""The README and the pages of docs/ hold together: every relative link and anchor leads
somewhere, the README stays a landing page whose commands parse, and user documentation names
no issue numbers or commit hashes (their history is CHANGELOG.md's; the contract's "changed:
issue N" markers are its convention)."""

from __future__ import annotations

import itertools
import re
import shlex
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
README = REPO / "README.md"
PAGES = [README, REPO / "CHANGELOG.md", *sorted((REPO / "docs").glob("*.md"))]
USER_DOCS = [README, *sorted((REPO / "docs").glob("*.md"))]
LINK = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)\)")
CODE = re.compile(r"^```.*?^```|`[^`\n]*`", re.S | re.M)
HASH = re.compile(r"\b(?=[0-9a-f]*[a-f])(?=[0-9a-f]*[0-9])[0-9a-f]{7,40}\b")
ISSUE = re.compile(r"\bissues? #?\d+", re.I)
CONTRACT_MARK = re.compile(r"changed:\s+issues?\s+\d+(?:\s*(?:,|and)\s*\d+)*")


def prose(path: Path) -> str:
    """The page without its code (fenced blocks and inline spans), where a link is only text."""
    return CODE.sub("", path.read_text())


def anchors(path: Path) -> set[str]:
    """GitHub's anchors of a page's headings: lower case, punctuation dropped, spaces as hyphens."""
    headings = re.findall(r"^#+ (.+)$", CODE.sub(lambda m: m.group(0).replace("#", ""), path.read_text()), re.M)
    return {re.sub(r"[^\w\- ]", "", h.strip().lower()).replace(" ", "-") for h in headings}


def relative_links(path: Path) -> list[str]:
    return [t for t in LINK.findall(prose(path)) if not re.match(r"[a-z]+:", t)]


@pytest.mark.parametrize("page", PAGES, ids=lambda p: str(p.relative_to(REPO)))
def test_every_relative_link_and_anchor_resolves(page):
    broken = []
    for target in relative_links(page):
        file, _, anchor = target.partition("#")
        resolved = (page.parent / file).resolve() if file else page
        if not resolved.exists():
            broken.append(f"{target} (no file {resolved})")
        elif anchor and resolved.suffix == ".md" and anchor not in anchors(resolved):
            broken.append(f"{target} (no heading #{anchor} in {resolved.name})")
    assert not broken, f"{page.name}: " + "; ".join(broken)


def test_the_link_check_can_fail(tmp_path):
    (tmp_path / "docs").mkdir()
    page = tmp_path / "docs" / "a.md"
    page.write_text("# A page\n\n[ok](a.md#a-page) [gone](b.md) `[code](x.md)`\n\n```\n[code](y.md)\n```\n")
    assert relative_links(page) == ["a.md#a-page", "b.md"]
    assert anchors(page) == {"a-page"}


def test_the_readme_is_a_landing_page_with_the_scores_and_links_to_every_docs_page():
    text = README.read_text()
    assert len(text.splitlines()) <= 200
    assert "## Scores, and the calibration against the paper" in text and "![" in text
    linked = {(README.parent / t.partition("#")[0]).resolve() for t in relative_links(README)}
    assert set(USER_DOCS[1:]) <= linked, "a docs page the README does not link to"


@pytest.mark.parametrize("page", USER_DOCS, ids=lambda p: str(p.relative_to(REPO)))
def test_user_docs_name_no_issue_numbers_or_commit_hashes(page):
    text = page.read_text()
    if page.name == "benchmark.md":  # its header's convention marks each change of the contract
        text = CONTRACT_MARK.sub("", text)
    found = ISSUE.findall(text) + HASH.findall(text)
    assert not found, f"{page.name} names {found[:5]}: move the history to CHANGELOG.md"


def readme_commands() -> list[list[str]]:
    """The README's `sgolam ...` lines (indented code), without comments or redirections."""
    lines = [line.strip() for line in README.read_text().splitlines() if line.startswith("    sgolam ")]
    return [list(itertools.takewhile(lambda a: a != ">", shlex.split(line, comments=True)))
            for line in lines]


def test_every_readme_command_parses():
    from typer.main import get_command

    from sgolam_cli.cli import app

    commands = readme_commands()
    assert len(commands) >= 8
    for argv in commands:
        command, args = get_command(app), argv[1:]
        while hasattr(command, "commands") and args and args[0] in command.commands:
            command, args = command.commands[args[0]], args[1:]
        command.make_context(" ".join(argv[:2]), args)  # raises on an unknown option or a bad value
