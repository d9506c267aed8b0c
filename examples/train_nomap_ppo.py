"""Train a NoMap (RNN)-style agent with recurrent PPO on sgolam/MultiON-v0.

MultiON's NoMap (RNN) baseline encodes RGB-D with a small CNN, adds the goal's category and the
GPS+compass reading, and keeps its memory in a recurrent cell; PPO trains it on the env's shaped
reward. Here: sb3-contrib's RecurrentPPO with ``MultiInputLstmPolicy`` and the encoder below,
envs in spawned processes (one renderer each), on the GPU when there is one. Install the extra
first (on a machine without a GPU, take a CPU build of torch before it)::

    pip install -e ".[train]"
    python examples/train_nomap_ppo.py --steps 30000 --out runs/nomap_ppo

It prints a line per rollout (steps/s, the last 20 episodes' mean return, success and progress)
and saves the model to OUT/model.zip. README.md ("Training") says what a run reaches on a CPU.
"""

from __future__ import annotations

import argparse
import statistics
import time
from collections import deque
from pathlib import Path

import gymnasium
import torch
from sb3_contrib import RecurrentPPO
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.torch_layers import BaseFeaturesExtractor
from stable_baselines3.common.vec_env import DummyVecEnv, SubprocVecEnv, VecMonitor

from sgolam_cli.embodiment import CameraSpec
from sgolam_cli.task.gym_env import ENV_ID

ENTRY = "sgolam_cli.task.gym_env:" + ENV_ID  # a spawned process imports the env's module from it
MAX_DEPTH = 10.0  # [m], the env's depth clip


class NoMapEncoder(BaseFeaturesExtractor):
    """RGB-D through a small CNN, plus the goal (one-hot) and the pose reading, in one vector.

    Stable-Baselines3 hands ``rgb`` over channel-first and scaled to [0, 1] (it treats a uint8
    image space so), ``depth`` as the env gives it (H, W, 1) in metres, ``multiobjectgoal`` (the
    current goal in MultiON's ids) one-hot (with a middle axis of 1).
    """

    def __init__(self, observation_space: gymnasium.spaces.Dict, features_dim: int = 256):
        super().__init__(observation_space, features_dim)
        self.cnn = torch.nn.Sequential(  # MultiON's SimpleCNN: 8/4/3 kernels, strides 4/2/1 (images >= 36 px)
            torch.nn.Conv2d(4, 32, 8, stride=4), torch.nn.ReLU(),
            torch.nn.Conv2d(32, 64, 4, stride=2), torch.nn.ReLU(),
            torch.nn.Conv2d(64, 32, 3, stride=1), torch.nn.ReLU(),
            torch.nn.AdaptiveAvgPool2d(4), torch.nn.Flatten())
        goals = observation_space["multiobjectgoal"].n
        self.head = torch.nn.Sequential(torch.nn.Linear(32 * 16 + goals + 4, features_dim), torch.nn.ReLU())

    def forward(self, obs: dict[str, torch.Tensor]) -> torch.Tensor:
        depth = obs["depth"].permute(0, 3, 1, 2) / MAX_DEPTH
        image = self.cnn(torch.cat([obs["rgb"], depth], dim=1))
        heading = obs["compass"]
        pose = torch.cat([obs["gps"] / MAX_DEPTH, torch.cos(heading), torch.sin(heading)], dim=1)
        return self.head(torch.cat([image, obs["multiobjectgoal"].flatten(1), pose], dim=1))


class EpisodeStats(BaseCallback):
    """Keeps the last episodes' return, success and progress, and prints them after each rollout."""

    def __init__(self, window: int = 20):
        super().__init__()
        self.returns, self.success, self.progress = (deque(maxlen=window) for _ in range(3))
        self.episodes, self.start = 0, time.perf_counter()

    def _on_step(self) -> bool:
        for info in self.locals["infos"]:
            if "metrics" in info:  # the env's metrics at an episode's end
                self.episodes += 1
                self.success.append(info["metrics"]["success"])
                self.progress.append(info["metrics"]["progress"])
                self.returns.append(info["episode"]["r"])  # VecMonitor's return
        return True

    def _on_rollout_end(self) -> None:
        print(f"{self.num_timesteps:7d} steps  {self.num_timesteps / (time.perf_counter() - self.start):6.1f} steps/s  "
              f"{self.episodes:4d} episodes  {self.summary()}", flush=True)

    def summary(self) -> str:
        if not self.returns:
            return "no episode ended yet"
        return (f"last {len(self.returns)}: return {statistics.mean(self.returns):6.2f}  "
                f"success {statistics.mean(self.success):.2f}  progress {statistics.mean(self.progress):.2f}")


def make_envs(episodes: str, root: str, image_size: int, max_steps: int, n_envs: int):
    kwargs = {"episodes": episodes, "root": root, "camera": CameraSpec(image_size, image_size), "max_steps": max_steps}
    makers = [lambda: gymnasium.make(ENTRY, **kwargs)] * n_envs
    envs = SubprocVecEnv(makers, start_method="spawn") if n_envs > 1 else DummyVecEnv(makers)
    return VecMonitor(envs)


def train(episodes: str = "episodes/minival.json", root: str = "scenes", steps: int = 30_000, n_envs: int = 2,
          image_size: int = 64, max_steps: int = 500, n_steps: int = 128, seed: int = 0, torch_threads: int = 1,
          out: Path | None = None) -> tuple[RecurrentPPO, EpisodeStats]:
    """Trains a NoMap (RNN)-style policy; returns the model and the episode statistics.

    torch_threads: CPU threads of the learner. One by default: the env processes render on the
    other cores, and torch's threads fighting them for a core were 10x slower here.
    """
    torch.set_num_threads(torch_threads)
    envs = make_envs(episodes, root, image_size, max_steps, n_envs)
    stats = EpisodeStats()
    try:
        model = RecurrentPPO(  # MultiON's ppo_multinav values, a smaller recurrent cell
            "MultiInputLstmPolicy", envs, learning_rate=2.5e-4, n_steps=n_steps, batch_size=n_steps, n_epochs=4,
            gamma=0.99, gae_lambda=0.95, clip_range=0.2, ent_coef=0.01, seed=seed, device="auto", verbose=0,
            policy_kwargs={"features_extractor_class": NoMapEncoder, "lstm_hidden_size": 256})
        print(f"training on {model.device}, {n_envs} envs of {image_size} x {image_size}", flush=True)
        model.learn(total_timesteps=steps, callback=stats)
    finally:
        envs.close()
    if out is not None:
        out.mkdir(parents=True, exist_ok=True)
        model.save(out / "model.zip")
    return model, stats


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--episodes", default="episodes/minival.json")
    parser.add_argument("--root", default="scenes")
    parser.add_argument("--steps", type=int, default=30_000)
    parser.add_argument("--envs", type=int, default=2)
    parser.add_argument("--image-size", type=int, default=64)
    parser.add_argument("--max-steps", type=int, default=500, help="episode step limit (MultiON's is 2500)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--torch-threads", type=int, default=1, help="the learner's CPU threads")
    parser.add_argument("--out", type=Path, default=Path("runs/nomap_ppo"))
    args = parser.parse_args()
    start = time.perf_counter()
    _, stats = train(args.episodes, args.root, args.steps, args.envs, args.image_size, args.max_steps,
                     seed=args.seed, torch_threads=args.torch_threads, out=args.out)
    minutes = (time.perf_counter() - start) / 60
    print(f"done: {args.steps} steps in {minutes:.1f} min, {stats.episodes} episodes; {stats.summary()}")


if __name__ == "__main__":
    main()
