"""`sgolam eval`: load episodes, run an agent on them, write the run folder."""

from __future__ import annotations

import hashlib
import json
import os
import platform
import subprocess
import sys
from collections.abc import Callable
from dataclasses import dataclass
from importlib import metadata
from pathlib import Path
from typing import Any

import pandas as pd

from sgolam_cli.errors import InputError
from sgolam_cli.eval.reports import ResultsLog, outcome_row, write_tables
from sgolam_cli.eval.runner import EpisodeOutcome, by_scene, run_scene
from sgolam_cli.world.episodes import EpisodeSet, load_episodes


@dataclass(frozen=True)
class EvalRequest:
    episodes: Path
    agent: str
    out_dir: Path
    root: Path = Path("scenes")
    agent_config: Path | None = None
    limit: int | None = None


def _versions() -> dict[str, str]:
    names = ("sgolam", "mujoco", "numpy", "shapely", "scipy", "opencv-python-headless", "pandas", "trimesh")
    found = {}
    for name in names:
        try:
            found[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            continue
    found["python"] = platform.python_version()
    return found


def _git_commit() -> str:
    here = Path(__file__).resolve().parent
    try:
        return subprocess.run(["git", "rev-parse", "HEAD"], cwd=here, capture_output=True, text=True,
                              timeout=5).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return ""


def run_metadata(req: EvalRequest, episode_set: EpisodeSet, selected: int) -> dict[str, Any]:
    """What a run needs to be reproduced: versions, commit, agent config and its hash, inputs."""
    config_text = req.agent_config.read_text() if req.agent_config else ""
    return {
        "agent": req.agent,
        "agent_config": str(req.agent_config) if req.agent_config else None,
        "agent_config_text": config_text,
        "agent_config_sha256": hashlib.sha256(config_text.encode()).hexdigest(),
        "episodes_file": episode_set.path,
        "episodes_sha256": episode_set.sha256,
        "episodes_selected": selected,
        "limit": req.limit,
        "seeds": [e.seed for e in episode_set.episodes[:selected]],
        "scenes_root": str(req.root),
        "versions": _versions(),
        "git_commit": _git_commit(),
        "gl_backend": os.environ.get("MUJOCO_GL", ""),
        "machine": {"platform": platform.platform(), "cpus": os.cpu_count(), "python": sys.version.split()[0]},
        "command": sys.argv,
    }


def prepare_out_dir(out_dir: Path) -> None:
    """Create the run folder and prove it is writable before any work starts."""
    try:
        out_dir.mkdir(parents=True, exist_ok=True)
        probe = out_dir / ".write-test"
        probe.write_text("ok")
        probe.unlink()
    except OSError as e:
        raise InputError(out_dir, f"cannot write the run folder ({e.strerror})",
                         fix="choose another --out or free some disk space") from None
    if (out_dir / "results.jsonl").exists():
        raise InputError(out_dir, "already holds a run", fix="choose another --out or delete it")


@dataclass
class PreparedRun:
    """A run whose inputs are checked and whose folder is ready: nothing left to fail on input."""

    req: EvalRequest
    episode_set: EpisodeSet
    selected: list

    @property
    def total(self) -> int:
        return len(self.selected)


def prepare(req: EvalRequest) -> PreparedRun:
    """Check every input (episodes, scenes, agent, run folder) before any work starts."""
    from sgolam_cli.agents.registry import load_agent

    episode_set = load_episodes(req.episodes, req.root)
    load_agent(req.agent, req.agent_config)
    selected = list(enumerate(episode_set.episodes))[: req.limit]
    prepare_out_dir(req.out_dir)
    meta = run_metadata(req, episode_set, len(selected))
    (req.out_dir / "run.json").write_text(json.dumps(meta, indent=1) + "\n")
    return PreparedRun(req, episode_set, selected)


def execute(run: PreparedRun, on_done: Callable[[dict[str, Any]], None] = lambda row: None) -> pd.DataFrame:
    """Run every selected episode, appending each to the log; returns the summary table."""
    req = run.req
    log = ResultsLog(req.out_dir)

    def finished(outcome: EpisodeOutcome) -> None:
        row = outcome_row(outcome, req.agent)
        log.append(row, outcome.error)
        on_done(row)

    for scene_id, items in by_scene(run.selected).items():
        run_scene(req.root, scene_id, items, req.agent, req.agent_config, finished)
    return write_tables(req.out_dir, log.rows())
