"""What several eval and CLI tests share: a small world on disk, and `sgolam` run in this process."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

from sgolam_cli.cli import main
from sgolam_cli.world.dataset.generator import SceneSampler, generate_episodes
from sgolam_cli.world.dataset.episodes import save_episodes
from sgolam_cli.world.scene_store import save_scene
from tests.layouts import wide_two_rooms


def two_rooms_world(root: Path, count: int) -> Path:
    """root/scenes/t/two_rooms and root/eps.json with `count` 2-ON episodes in it (ids t-0000...)."""
    layout = wide_two_rooms()
    save_scene(layout, root / "scenes", "t/two_rooms")
    save_episodes(generate_episodes([SceneSampler("t/two_rooms", layout)], 2, count, seed=2, prefix="t"),
                  root / "eps.json")
    return root


def sgolam_main(monkeypatch, capsys, *args: str) -> tuple[int, str]:
    """(exit code, stderr) of `sgolam ARGS`, run through the console script's main()."""
    monkeypatch.setattr(sys, "argv", ["sgolam", *args])
    with pytest.raises(SystemExit) as done:
        main()
    return done.value.code, capsys.readouterr().err
