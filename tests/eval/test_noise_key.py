"""The noise stays the evaluator's: it is drawn from the episode's seed through a key (public by
default, a host's own with --noise-key), run.json keeps the key's hash and never the key, and a
replay or a resume with another key is refused."""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import numpy as np
import pytest

from sgolam_cli.errors import InputError
from sgolam_cli.eval.evaluate import EvalRequest, execute, prepare, recorded_command
from sgolam_cli.eval.verify import verify_run
from sgolam_cli.task.multion import MultiONTask
from sgolam_cli.task.noise_seeds import DEFAULT_NOISE_KEY, RGB_STREAM, agent_seed, key_sha256, noise_rng, noise_seed
from sgolam_cli.task.noise_rgb import GaussianRGBNoise
from sgolam_cli.task.scene import LoadedScene
from sgolam_cli.task.tracks import get_track
from sgolam_cli.world.dataset.episodes import load_episodes
from tests.eval.helpers import two_rooms_world

NOISY = get_track("multion2021-noisy")
HOST_KEY = "a host's own key, long and random"


@pytest.fixture(scope="module")
def world(tmp_path_factory) -> Path:
    return two_rooms_world(tmp_path_factory.mktemp("world"), 1)


def first_frame(world: Path, key: str) -> tuple[np.ndarray, np.ndarray, int]:
    """The noisy and the clean first RGB frame of the world's episode, and the seed the agent is told."""
    episode = load_episodes(world / "eps.json").episodes[0]
    scene = LoadedScene.from_disk(world / "scenes", episode.scene_id)
    try:
        task = MultiONTask(scene, NOISY.rules, key)
        noisy = task.reset(episode)["rgb"]
        told = task.task_info().seed
        return noisy, MultiONTask(scene).reset(episode)["rgb"], told
    finally:
        scene.close()


def test_the_seed_an_agent_is_told_does_not_give_the_noise(world):
    noisy, clean, told = first_frame(world, DEFAULT_NOISE_KEY)
    guess = GaussianRGBNoise(NOISY.rules.noise.rgb_intensity).apply(clean, noise_rng(told, 0, RGB_STREAM))
    assert not np.array_equal(guess, noisy)  # the attack: the agent's own draw of the noise


def test_the_seed_an_agent_is_told_is_not_the_episodes(world):
    """With the public default key, the episode's seed would give the noise away: the agent is told
    a one-way function of it instead, and that gives the noise neither (the attack above, with the
    episode's seed recovered from the agent's)."""
    episode = load_episodes(world / "eps.json").episodes[0]
    noisy, clean, told = first_frame(world, DEFAULT_NOISE_KEY)
    assert told == agent_seed(episode.seed) != episode.seed
    assert told != noise_seed(DEFAULT_NOISE_KEY, episode.seed)
    assert 0 <= told < 2**63


def test_agent_seeds_are_stable_and_apart():
    """The same episode seed always gives the same agent seed (reruns are byte-identical), and
    a thousand episode seeds give a thousand agent seeds."""
    seeds = [agent_seed(s) for s in range(1000)]
    assert seeds == [agent_seed(s) for s in range(1000)] and len(set(seeds)) == 1000
    assert agent_seed(1234) == 0x10FFCC2180888DF7  # pinned: a new derivation changes every seeded agent's runs


def test_another_key_draws_other_noise_and_the_same_key_the_same(world):
    public, _, _ = first_frame(world, DEFAULT_NOISE_KEY)
    again, _, _ = first_frame(world, DEFAULT_NOISE_KEY)
    hosts, _, _ = first_frame(world, HOST_KEY)
    assert np.array_equal(public, again) and not np.array_equal(public, hosts)


def test_run_json_keeps_the_keys_hash_never_the_key(world, tmp_path, monkeypatch):
    monkeypatch.setattr("sys.argv", ["sgolam", "eval", "--noise-key", HOST_KEY, "--out", "x"])
    req = EvalRequest(world / "eps.json", "oracle", tmp_path / "run", world / "scenes", track=NOISY.name,
                      noise_key=HOST_KEY)
    execute(prepare(req))
    text = (req.out_dir / "run.json").read_text()
    assert HOST_KEY not in text and json.loads(text)["noise_key_sha256"] == key_sha256(HOST_KEY)
    assert json.loads(text)["command"] == ["sgolam", "eval", "--noise-key", "<hidden>", "--out", "x"]
    assert recorded_command(["sgolam", f"--noise-key={HOST_KEY}"]) == ["sgolam", "--noise-key=<hidden>"]
    with pytest.raises(InputError, match="--noise-key: is not the key .* was run with"):
        verify_run(req.out_dir)
    assert verify_run(req.out_dir, noise_key=HOST_KEY).mismatches == []
    with pytest.raises(InputError, match=r"cannot resume: noise key \(--noise-key\) changed"):
        prepare(dataclasses.replace(req, resume=True, noise_key=DEFAULT_NOISE_KEY))
