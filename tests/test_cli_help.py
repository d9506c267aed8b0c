"""Every command's --help is complete: a description, its options, and at least one Example line."""

from __future__ import annotations

import typer
from typer.testing import CliRunner

from sgolam_cli.cli import app


def all_commands() -> list[tuple[list[str], object]]:
    """(path, command) of the app, every group and every command, depth first."""
    found, stack = [], [([], typer.main.get_command(app))]
    while stack:
        path, command = stack.pop()
        found.append((path, command))
        for name, sub in sorted(getattr(command, "commands", {}).items(), reverse=True):
            stack.append((path + [name], sub))
    return found


def test_the_walk_finds_the_known_commands():
    names = {" ".join(path) for path, _ in all_commands()}
    assert {"eval", "leaderboard", "compare", "scenes generate", "scenes import", "scenes show",
            "episodes generate", "episodes check", "episodes export", "episodes import"} <= names


def test_every_command_help_has_an_example_and_documents_its_options():
    runner = CliRunner()
    missing = []
    for path, command in all_commands():
        result = runner.invoke(app, [*path, "--help"], terminal_width=240)
        assert result.exit_code == 0, (path, result.output)
        if "Example" not in result.output:
            missing.append(" ".join(["sgolam", *path]))
        for param in getattr(command, "params", []):
            if getattr(param, "param_type_name", "") == "option" and not param.hidden:
                assert param.help, f"sgolam {' '.join(path)}: option {param.opts[0]} has no help text"
    assert not missing, "no 'Example:' in the --help of: " + ", ".join(missing)
