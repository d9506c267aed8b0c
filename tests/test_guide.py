"""Runs every command of docs/guide.md, so the guide cannot rot.

Each line of a ```sh block runs with bash in a copy of the checkout's data (episodes, scenes,
examples) and each ```python block runs with this Python, in order, in one working folder. A
line ending in ``# exit N`` must exit with N, any other with 0. The one command not run is the
``pip install`` line (it would re-point this environment's installation at the copy): it is
checked instead against what is installed, requirement by requirement.
"""

from __future__ import annotations

import importlib.metadata
import os
import re
import shutil
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest
from packaging.requirements import Requirement

REPO = Path(__file__).resolve().parents[1]
GUIDE = REPO / "docs" / "guide.md"
HOUSEEXPO = Path("data") / "houseexpo" / "house_expo_room_0000.json"  # under ../shared of the checkout
EXIT = re.compile(r"#\s*exit (\d+)")


def guide_steps(text: str) -> list[tuple[str, str]]:
    """The guide's runnable steps in order: ("sh", one command line) or ("python", a block)."""
    steps, block, lang = [], [], None
    for line in text.splitlines():
        fence = re.match(r"^```(\w*)\s*$", line)
        if fence and lang is None:
            lang, block = fence.group(1), []
        elif fence:
            if lang == "sh":
                steps += [("sh", cmd) for cmd in _commands(block)]
            elif lang == "python":
                steps.append(("python", "\n".join(block)))
            lang = None
        elif lang is not None:
            block.append(line)
    assert lang is None, f"{GUIDE}: a code block is not closed"
    return steps


def _commands(lines: list[str]) -> list[str]:
    commands, pending = [], ""
    for line in lines:
        pending += line.strip() if pending else line.rstrip()
        if pending.endswith("\\"):
            pending = pending[:-1].rstrip() + " "
            continue
        if pending.strip() and not pending.lstrip().startswith("#"):
            commands.append(pending.strip())
        pending = ""
    return commands


def expected_exit(command: str) -> int:
    found = EXIT.search(command)
    return int(found.group(1)) if found else 0


def check_pip_install(command: str) -> None:
    """The guide's install line names this project's extras, and what it installs is installed."""
    found = re.fullmatch(r'pip install -e "\.\[([\w,-]+)\]"', command)
    assert found, f"unexpected install line {command!r}"
    project = tomllib.loads((REPO / "pyproject.toml").read_text())["project"]
    requirements = list(project["dependencies"])
    for extra in found.group(1).split(","):
        assert extra in project["optional-dependencies"], f"pyproject.toml has no extra {extra!r}"
        requirements += project["optional-dependencies"][extra]
    assert importlib.metadata.version(project["name"]) == project["version"]
    for requirement in map(Requirement, requirements):
        version = importlib.metadata.version(requirement.name)
        assert requirement.specifier.contains(version, prereleases=True), f"{requirement}: {version} installed"


def test_the_guide_parses_into_the_commands_it_promises():
    steps = guide_steps(GUIDE.read_text())
    commands = [s for kind, s in steps if kind == "sh"]
    assert len(commands) >= 15 and sum(kind == "python" for kind, _ in steps) == 1
    joined = "\n".join(commands)
    for needle in ("--agent examples.my_agent:MyAgent", "--agent gym:examples.my_policy:policy",
                   "scenes import ../shared/", "episodes export", "episodes import", "sgolam compare"):
        assert needle in joined
    assert expected_exit("sgolam compare a b  # exit 1: fell") == 1 and expected_exit("sgolam eval x") == 0
    assert _commands(["sgolam eval a \\", "  --limit 1", "# a comment", ""]) == ["sgolam eval a --limit 1"]


def test_every_guide_command_runs(tmp_path):
    shared = REPO.parent / "shared"
    if not (shared / HOUSEEXPO).is_file():
        pytest.skip(f"the guide's sample plan {shared / HOUSEEXPO} is not there")
    checkout = tmp_path / "checkout"
    for name in ("episodes", "scenes", "examples"):
        shutil.copytree(REPO / name, checkout / name, ignore=shutil.ignore_patterns("__pycache__"))
    (tmp_path / "shared" / HOUSEEXPO).parent.mkdir(parents=True)
    shutil.copy(shared / HOUSEEXPO, tmp_path / "shared" / HOUSEEXPO)
    # The guide's `sgolam` is this interpreter's, whether or not its environment is activated
    # (`make test PYTHON=/tmp/v/bin/python` does not put /tmp/v/bin on the PATH).
    path = os.pathsep.join([str(Path(sys.executable).parent), os.environ.get("PATH", "")])
    env = dict(os.environ, COLUMNS="120", PYTHONDONTWRITEBYTECODE="1", PATH=path)
    for kind, step in guide_steps(GUIDE.read_text()):
        if kind == "sh" and step.startswith("pip install"):
            check_pip_install(step)
            continue
        args = ["bash", "-c", step] if kind == "sh" else [sys.executable, "-c", step]
        done = subprocess.run(args, cwd=checkout, env=env, capture_output=True, text=True, timeout=600)
        want = expected_exit(step) if kind == "sh" else 0
        assert done.returncode == want, (f"guide step exited {done.returncode}, not {want}:\n{step}\n"
                                         f"--- stdout\n{done.stdout[-2000:]}\n--- stderr\n{done.stderr[-3000:]}")
    assert (checkout / "house.png").stat().st_size > 1000
    assert (checkout / "runs" / "my_policy" / "episodes.csv").is_file()
