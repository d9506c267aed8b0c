"""SGoLAM under the noisy track's actuation noise: it maps with GPS and compass, which stay
noiseless (as in MultiON) and report the true, noisy pose, so it must still find goals. (The
track's RGB noise is another matter: SGoLAM's colour detection finds no goal through it; see
docs/benchmark.md, tracks.)"""

from __future__ import annotations

from pathlib import Path

import pytest

from sgolam_cli.eval.runner import EpisodeRunner, RunSpec
from sgolam_cli.task.spec import NoiseSpec, TaskConfig
from sgolam_cli.task.tracks import get_track
from sgolam_cli.world.episodes import load_episodes

ROOT = Path(__file__).resolve().parents[2]
EPISODES = ROOT / "episodes" / "minival.json"
SCENES = ROOT / "scenes"
MAX_STEPS = 400


@pytest.mark.skipif(not EPISODES.is_file(), reason="the shipped minival episodes are missing")
def test_sgolam_finds_goals_through_actuation_noise():
    episodes = load_episodes(EPISODES, SCENES).episodes
    index, episode = next((i, e) for i, e in enumerate(episodes) if e.episode_id == "minival-0003")
    actuation = get_track("multion2021-noisy").rules.noise.actuation_multiplier
    rules = TaskConfig(max_steps=MAX_STEPS, noise=NoiseSpec(actuation_multiplier=actuation))
    runner = EpisodeRunner(RunSpec(root=SCENES, agent="sgolam", task_config=rules))
    try:
        outcome = runner.run(index, episode)
    finally:
        runner.close()
    record = outcome.record
    assert outcome.error == "", outcome.error
    assert record.end_reason in ("success", "max_steps"), record.end_reason
    assert len(record.found_at) >= 1, f"no goal found in {record.steps} steps ({record.end_reason})"
    assert record.path_length != pytest.approx(0.25 * round(record.path_length / 0.25))  # the motion was noisy
