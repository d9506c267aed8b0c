"""Where a run's wrong FOUNDs were called: at another goal of the episode, or at none.

Each episode that ended in a wrong FOUND is replayed from its stored actions without a renderer
(the task is deterministic; see ``sgolam_cli/eval/replay.py``), on the run's own track rules.
At the FOUND, every other goal of the episode is measured by FOUND's own rule (the track's,
``MultiONTask.found_distance``): a FOUND that would have counted for another goal was called at
a cylinder of the wrong colour, which says the agent knew it was at a goal but not which. A
FOUND at a distractor counts as at no goal. Prints one line per episode and the counts::

    python -m examples.imitation.wrong_found_sites runs/val/nomap-3on
"""

from __future__ import annotations

import argparse
import json
from collections import Counter
from pathlib import Path

from sgolam_cli.eval.replay import decode_actions, run_episode_set
from sgolam_cli.eval.runfolder.folder import RESULTS_FILE, check_noise_key, read_meta, run_track
from sgolam_cli.task.multion import MultiONTask
from sgolam_cli.task.noise_seeds import DEFAULT_NOISE_KEY
from sgolam_cli.task.scene import LoadedScene
from sgolam_cli.world.dataset.episodes import Episode

ANOTHER_GOAL, NO_GOAL = "another goal", "no goal"


def site_of_wrong_found(task: MultiONTask, episode: Episode, actions: list[int]) -> tuple[str, int | None]:
    """Replays the actions to the episode's end; at a wrong FOUND, the goal (its index) whose
    FOUND it would have been, else None. Raises ValueError when the actions end otherwise."""
    task.reset(episode)
    for action in actions:
        task.step(action)
        if task.done:
            break
    if task.record.end_reason != "wrong_found":
        raise ValueError(f"{episode.episode_id}: the actions end in {task.record.end_reason}, not a wrong FOUND")
    others = [i for i in range(episode.num_goals) if i != task.goal_index]
    near = [i for i in others if task.found_distance(i) <= task.config.success_distance]
    return (ANOTHER_GOAL, min(near, key=task.found_distance)) if near else (NO_GOAL, None)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("run", type=Path)
    parser.add_argument("--noise-key", default=DEFAULT_NOISE_KEY, help="the run's noise key, if it had its own")
    args = parser.parse_args()
    meta = read_meta(args.run)
    check_noise_key(meta, args.noise_key, args.run)
    episode_set, root = run_episode_set(meta, None, None)
    rules = run_track(meta, args.run).rules
    episodes = {e.episode_id: e for e in episode_set.episodes}
    scenes: dict[str, LoadedScene] = {}
    counts: Counter[str] = Counter()
    for line in (args.run / RESULTS_FILE).read_text().splitlines():
        row = json.loads(line)
        if row.get("end_reason") != "wrong_found":
            continue
        episode = episodes[row["episode_id"]]
        if episode.scene_id not in scenes:
            scenes[episode.scene_id] = LoadedScene.from_disk(root, episode.scene_id, render=False)
        task = MultiONTask(scenes[episode.scene_id], rules, args.noise_key)
        site, goal = site_of_wrong_found(task, episode, decode_actions(row["actions"]))
        counts[site] += 1
        looked_for = episode.goals[task.goal_index].category
        there = f": goal {goal + 1}, {episode.goals[goal].category}" if goal is not None else ""
        print(f"{episode.episode_id}: looking for goal {task.goal_index + 1}, {looked_for}; FOUND at {site}{there}")
    for scene in scenes.values():
        scene.close()
    print(", ".join(f"{n} at {site}" for site, n in counts.most_common()) or "no wrong FOUND")


if __name__ == "__main__":
    main()
