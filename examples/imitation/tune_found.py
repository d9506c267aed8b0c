"""Choose a learned agent's FOUND threshold on train episodes it was not trained on.

The agent calls FOUND when the network gives it at least ``found_threshold`` (agent.LearnedAgent).
Each held-out episode is run once with FOUND held back entirely, keeping at every step FOUND's
probability and whether a FOUND there would count (the current goal within the success
distance). Until the agent's first FOUND, a run with any threshold takes exactly these steps
(the moves are drawn only when FOUND is not called), so one run per episode tells, for every
threshold, whether its first FOUND would find the first goal or end the episode. The threshold
that finds the most first goals (ties: the fewer wrong first FOUNDs, then the higher) is written
into a copy of the weights, with what it was chosen on; the script says when that is the top of
the grid or its bottom (one beyond might do better)::

    python -m examples.imitation.tune_found runs/imitation/nomap/round1.npz --exclude runs/imitation/nomap \\
        --out runs/imitation/nomap/tuned.npz
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

from sgolam_cli.sim.gl_backend import configure

configure()  # before anything imports mujoco

from examples.imitation.rollouts import Roller  # noqa: E402
from sgolam_cli.agents.base import FOUND  # noqa: E402
from sgolam_cli.agents.learned.agent import LearnedAgent, load_weights, weights_sha256  # noqa: E402
from sgolam_cli.eval.runner import StepHook, run_episode  # noqa: E402
from sgolam_cli.task.multion import MultiONTask  # noqa: E402
from sgolam_cli.world.dataset.episodes import load_episodes  # noqa: E402

# 0.05 apart, then finer near 1: a network sure of few states puts FOUND there; from 0.10, as
# a network trained with auxiliary terms can be right with FOUND the likeliest of four at 0.3
THRESHOLDS = np.round(np.concatenate([np.arange(0.10, 0.96, 0.05), [0.97, 0.98, 0.99]]), 2)


class FoundTrace(StepHook):
    """FOUND's probability at each step the agent acts, and whether a FOUND there would count."""

    def __init__(self, agent: LearnedAgent):
        self.agent, self.p_found, self.in_reach = agent, [], []

    def started(self, task: MultiONTask) -> None:
        self.task = task

    def acted(self, obs: dict, action: int) -> None:
        self.p_found.append(float(self.agent.probabilities[FOUND]))
        self.in_reach.append(self.task.found_distance() <= self.task.config.success_distance)  # FOUND's own rule


def found_trace(roller: Roller, agent: LearnedAgent, episode) -> tuple[np.ndarray, np.ndarray]:
    """The FoundTrace of the episode run, by the eval's episode loop, with the agent's FOUND held
    back (without a FOUND the first goal stays the current one throughout)."""
    trace = FoundTrace(agent)
    run_episode(roller.task_for(episode), agent, episode, hook=trace)
    return np.array(trace.p_found), np.array(trace.in_reach)


def first_found(p_found: np.ndarray, in_reach: np.ndarray, threshold: float) -> str:
    """What the first FOUND at this threshold would be: "right", "wrong" or "none"."""
    hits = np.flatnonzero(p_found >= threshold)
    return "none" if hits.size == 0 else ("right" if in_reach[hits[0]] else "wrong")


def choose(traces: list[tuple[np.ndarray, np.ndarray]]) -> tuple[float, dict]:
    table = {}
    for t in THRESHOLDS:
        outcomes = [first_found(p, r, t) for p, r in traces]
        table[float(t)] = {k: outcomes.count(k) for k in ("right", "wrong", "none")}
    best = max(table, key=lambda t: (table[t]["right"], -table[t]["wrong"], t))
    return best, table


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("weights", type=Path)
    parser.add_argument("--out", type=Path, required=True)
    parser.add_argument("--episodes", default="episodes/train.json")
    parser.add_argument("--root", default="scenes")
    parser.add_argument("--exclude", type=Path, nargs="*", default=[],
                        help="training runs whose collected episodes (data/round*/) are left out")
    parser.add_argument("--count", type=int, default=30)
    parser.add_argument("--max-steps", type=int, default=500)
    args = parser.parse_args()
    used = {f.stem for run in args.exclude for f in run.glob("data/round*/*.npz")}
    held_out = [e for e in load_episodes(args.episodes, args.root).episodes if e.episode_id not in used][: args.count]
    if len(held_out) < args.count:
        raise SystemExit(f"only {len(held_out)} train episodes were not trained on; lower --count")
    weights = load_weights(args.weights)
    if weights.config.get("sampling") != "sample":
        raise SystemExit(f"{args.weights}: its config's sampling is not \"sample\": the agent picks FOUND by argmax, "
                         "no threshold to choose")
    agent = LearnedAgent(args.weights)
    agent.config = {**agent.config, "found_threshold": np.inf}  # FOUND held back: the trace of every threshold
    roller = Roller(args.root, weights.config, args.max_steps)
    traces = []
    for episode in sorted(held_out, key=lambda e: e.scene_id):
        traces.append(found_trace(roller, agent, episode))
        print(f"{episode.episode_id}: {len(traces[-1][0])} steps, max P(FOUND) {traces[-1][0].max():.2f}, "
              f"in reach at {int(traces[-1][1].sum())} steps", flush=True)
    roller.close()
    best, table = choose(traces)
    for t, row in table.items():
        print(f"threshold {t:.2f}: first FOUND right {row['right']}, wrong {row['wrong']}, none {row['none']}")
    edge = {THRESHOLDS[-1]: " (the top of the grid: a higher threshold was not tried)",
            THRESHOLDS[0]: " (the bottom of the grid: a lower threshold was not tried)"}
    print(f"chosen: {best:.2f}" + edge.get(best, ""))
    config = {**weights.config, "found_threshold": best,
              "found_threshold_chosen_on": {"episodes": [e.episode_id for e in held_out], "max_steps": args.max_steps,
                                            "from_sha256": weights_sha256(args.weights), "table": table}}
    np.savez(args.out, config=np.array(json.dumps(config, sort_keys=True)), **weights.params)


if __name__ == "__main__":
    main()
