"""End to end: the SGoLAM agent in the real simulator (MuJoCo rendering, the MultiON task).

One shipped minival episode through the batch runner, as `sgolam eval` runs it, with a step cap
that keeps the test short: the agent must find at least one goal and make no wrong FOUND, also
under the noisy track's actuation noise (it maps with GPS and compass, which stay noiseless and
report the true, noisy pose) and under all of that track's noise (RGB and depth too: TaskInfo
reports them, and the agent's noise-tolerant goal detection takes over, docs/benchmark.md).
"""

from __future__ import annotations

from pathlib import Path

import pytest

from sgolam_cli.eval.runner import EpisodeRunner, RunSpec
from sgolam_cli.task.spec import NoiseSpec, TaskConfig
from sgolam_cli.task.tracks import get_track
from sgolam_cli.world.dataset.episodes import load_episodes

ROOT = Path(__file__).resolve().parents[2]
EPISODES = ROOT / "episodes" / "minival.json"
SCENES = ROOT / "scenes"
MAX_STEPS = 400  # the agent finds the first goal of minival-0003 within about 100 steps


NOISY = get_track("multion2021-noisy").rules.noise
ACTUATION = NoiseSpec(actuation_multiplier=NOISY.actuation_multiplier)


@pytest.mark.skipif(not EPISODES.is_file(), reason="the shipped minival episodes are missing")
@pytest.mark.parametrize("noise", [NoiseSpec(), ACTUATION, NOISY], ids=["noiseless", "actuation-noise", "all-noise"])
def test_agent_finds_a_goal_of_a_minival_episode(noise):
    episodes = load_episodes(EPISODES, SCENES).episodes
    index, episode = next((i, e) for i, e in enumerate(episodes) if e.episode_id == "minival-0003")
    rules = TaskConfig(max_steps=MAX_STEPS, noise=noise)
    runner = EpisodeRunner(RunSpec(root=SCENES, agent="sgolam", task_config=rules))
    try:
        outcome = runner.run(index, episode)
    finally:
        runner.close()
    row = outcome.row
    assert outcome.error == "", outcome.error
    assert row["end_reason"] in ("success", "max_steps"), row["end_reason"]
    assert row["goals_found"] >= 1, f"no goal found in {row['steps']} steps ({row['end_reason']})"
    assert row["progress"] > 0
