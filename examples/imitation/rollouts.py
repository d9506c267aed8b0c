"""Episodes for imitation: the teacher's own (behaviour cloning), or the learner's with the
teacher's label at every state it reaches (DAgger). The teacher is the oracle, which reads the
ground truth (only this module gives it that), or SGoLAM, which sees what the learner sees; the
learner's inputs are the observations, made into network inputs by the agent's own code."""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Iterator

import numpy as np

from sgolam_cli.agents.baselines import OracleAgent
from sgolam_cli.agents.learned.agent import LearnedAgent
from sgolam_cli.agents.learned.inputs import MapGeometry, goal_input, image_input
from sgolam_cli.agents.learned.networks import START_ACTION
from sgolam_cli.agents.sgolam.agent import SGoLAMAgent
from sgolam_cli.task.multion import MultiONTask, to_gps
from sgolam_cli.task.scene import LoadedScene
from sgolam_cli.task.spec import FOUND, MOVE_FORWARD, MULTION_RULES, TURN_RIGHT
from sgolam_cli.world.dataset.episodes import Episode


@dataclass
class Trajectory:
    """One episode's network inputs and labels, step by step (T steps)."""

    images: np.ndarray  # (T, 4, S, S) float16
    goals: np.ndarray  # (T,) int64, the current goal's colour id
    taken: np.ndarray  # (T,) int64, the action applied (the previous action of the next step)
    labels: np.ndarray  # (T,) int64, the teacher's action there
    writes: np.ndarray  # (T, n*n) int64, ProjNeuralMap's write cells
    poses: np.ndarray  # (T, 3) float64: gps forward, gps left, compass
    cylinders: np.ndarray | None = None  # (n, 3) cylinder_sites(): from the episode's file, not saved

    def arrays(self) -> dict[str, np.ndarray]:
        return {k: getattr(self, k) for k in ("images", "goals", "taken", "labels", "writes", "poses")}


def fresh_oracle(task: MultiONTask) -> OracleAgent:
    oracle = OracleAgent()
    oracle.reset(task.task_info(), task.ground_truth())
    return oracle


class OracleTeacher:
    """The shortest path's next action. After an action that left its path, a fresh oracle
    plans from where the agent is (no memory of the way there)."""

    def start(self, task: MultiONTask) -> None:
        self.task, self.oracle, self.deviated = task, fresh_oracle(task), False

    def label(self, obs: dict) -> int:
        if self.deviated:
            self.oracle = fresh_oracle(self.task)
        return self.oracle.act(obs)

    def applied(self, action: int, label: int) -> None:
        self.deviated = action != label


class SGoLAMTeacher:
    """The shipped SGoLAM agent, fed every observation of the episode: its label depends only on
    what the learner could know too (the oracle's turns toward a goal nobody has seen cannot be
    learnt from the observations: the imitation gap of Weihs et al. 2021, "Bridging the
    Imitation Gap by Adaptive Insubordination")."""

    def __init__(self):
        self.agent = SGoLAMAgent()  # its configuration read once; reset() starts each episode afresh

    def start(self, task: MultiONTask) -> None:
        self.agent.reset(task.task_info())

    def label(self, obs: dict) -> int:
        return self.agent.act(obs)

    def applied(self, action: int, label: int) -> None:
        self.agent.applied(action)


TEACHERS = {"oracle": OracleTeacher, "sgolam": SGoLAMTeacher}


class Roller:
    """Runs episodes scene by scene (one renderer at a time), in the eval's 256 px frames."""

    def __init__(self, root: str, config: dict, max_steps: int, noise: float = 0.0, found_noise: float = 0.0,
                 teacher: str = "oracle"):
        self.root, self.config, self.teacher = root, config, TEACHERS[teacher]()
        self.noise, self.found_noise = noise, found_noise
        self.geometry = MapGeometry(**config["map"]) if "map" in config else None
        self.rules = replace(MULTION_RULES, max_steps=max_steps)
        self.scene: LoadedScene | None = None

    def task_for(self, episode: Episode) -> MultiONTask:
        if self.scene is None or self.scene.scene_id != episode.scene_id:
            self.close()
            self.scene = LoadedScene.from_disk(self.root, episode.scene_id)
        return MultiONTask(self.scene, self.rules)

    def close(self) -> None:
        if self.scene is not None:
            self.scene.close()
            self.scene = None

    def run(self, episode: Episode, learner: LearnedAgent | None, beta: float,
            rng: np.random.Generator) -> tuple[Trajectory, dict]:
        """One episode: at each step the teacher's action with probability beta, else the
        learner's (beta = 1: the teacher's episode), except a wrong FOUND of the learner, for
        which the teacher's action goes on (it would end the episode: nothing further to
        learn); returns the trajectory and the metrics.

        Noise injection (DART, Laskey et al. 2017, "DART: Noise Injection for Robust Imitation
        Learning"): with probability noise the action applied is a random move instead, and a
        teacher's FOUND is replaced by one with probability found_noise, so the data holds the
        states off the teacher's path and many views of a goal within reach, each labelled by
        the teacher (a FOUND is 1 label in some 60 otherwise)."""
        task = self.task_for(episode)
        obs = task.reset(episode)
        if learner is not None:
            learner.reset(task.task_info())
        rows: dict[str, list] = {k: [] for k in ("images", "goals", "taken", "labels", "writes", "poses")}
        teacher = self.teacher
        teacher.start(task)
        done = False
        while not done:
            image = image_input(obs["rgb"], obs["depth"], self.config["image_size"], task.scene.camera.max_depth)
            label = teacher.label(obs)
            action = label
            if learner is not None:
                own = learner.act(obs)
                if rng.random() >= beta and (own != FOUND or label == FOUND):
                    action = own  # a wrong FOUND is labelled but not applied: the episode goes on
            chance = self.found_noise if action == FOUND else self.noise
            if chance and rng.random() < chance:  # no draw without noise: DAgger's own draws stay as they were
                action = int(rng.integers(MOVE_FORWARD, TURN_RIGHT + 1))
            if learner is not None:
                learner.previous = action  # the network's next input is the action applied
            gps, compass = np.asarray(obs["gps"], np.float64), float(obs["compass"])
            rows["images"].append(image.astype(np.float16))
            rows["goals"].append(goal_input(obs))  # our id, as the agent feeds its network
            rows["taken"].append(action)
            rows["labels"].append(label)
            teacher.applied(action, label)
            rows["writes"].append(self.geometry.write_cells(image[3], gps, compass) if self.geometry else np.zeros(0, int))
            rows["poses"].append((gps[0], gps[1], compass))
            obs, done = task.step(action)
        m = task.record.metrics
        arrays = {k: np.asarray(v) for k, v in rows.items()}
        return Trajectory(**arrays, cylinders=cylinder_sites(episode)), {"success": m.success, "progress": m.progress, "steps": task.record.steps}


def cylinder_sites(episode: Episode) -> np.ndarray:
    """(n, 3): each cylinder's colour (our id) and GPS reading (forward, left of the start), to
    compare with a trajectory's poses."""
    ids = [cylinder.category_id for cylinder in episode.cylinders]
    return np.column_stack([ids, to_gps(episode, [cylinder.position[:2] for cylinder in episode.cylinders])])


def previous_actions(taken: np.ndarray) -> np.ndarray:
    """Each step's previous action: START_ACTION first."""
    return np.concatenate([[START_ACTION], taken[:-1]]).astype(np.int64)


def episodes_round_robin(episodes: tuple[Episode, ...], count: int, rng: np.random.Generator) -> Iterator[Episode]:
    """count episodes drawn without repeats (a new shuffle per pass), grouped by scene so that
    each scene loads once per group."""
    chosen: list[Episode] = []
    while len(chosen) < count:
        order = rng.permutation(len(episodes))
        chosen.extend(episodes[i] for i in order[: count - len(chosen)])
    return iter(sorted(chosen, key=lambda e: e.scene_id))
