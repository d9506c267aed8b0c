"""The episode loop: one episode through the task with one agent, and what it brings back.

One ``EpisodeRunner`` per worker keeps the last scene loaded (one renderer per process) and the
agent: a built-in one in this process, a plug-in in a process of its own behind an
``agent_proxy.AgentProxy``. Where the workers run and which episode each gets next is
``backends`` and ``scheduler``'s business. An agent that raises (or, as a plug-in, exits, dies
or passes a timeout) turns its episode into an ``error`` row with the traceback or what
happened, and the run goes on with a fresh agent. An agent that returns something other than an action is broken
for every episode: its outcome says so (``invalid_action``) and the caller stops the run. So does a
renderer that cannot start (``renderer_fault``: no GL, a platform conflict, a missing library).

An episode brings back its results line, made here (the record classified, the actions as a
digit string, for replay), never the record with its trajectory, and, when asked, its pictures
as file contents (``topdown/<id>.png``, ``videos/<id>.mp4``): they are drawn inside the worker,
where the scene and its renderer live, and written by the caller, so a worker on another
machine needs no access to the run folder.
"""

from __future__ import annotations

import time
import traceback
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from sgolam_cli.agents.base import is_action, is_privileged
from sgolam_cli.errors import InvalidAction
from sgolam_cli.eval.isolation.agent_proxy import AgentFailed, Isolation, close_agent, open_agent
from sgolam_cli.eval.runfolder.schema import Finished, make_row
from sgolam_cli.sim.gl_backend import GLBackendError
from sgolam_cli.task.goal_tracking import GoalTracker
from sgolam_cli.task.multion import EpisodeRecord, MultiONTask, TaskConfig
from sgolam_cli.task.noise_seeds import DEFAULT_NOISE_KEY
from sgolam_cli.task.scene import LoadedScene
from sgolam_cli.world.dataset.episodes import Episode

ACTION_DIGITS = "0123"  # an episode's actions are stored as one digit per step


@dataclass
class EpisodeOutcome:
    """One finished episode as it comes back from its worker: its results line (``schema.make_row``,
    made in the worker, failure reason included), for an error the traceback, and its pictures
    to write, by path relative to the run folder. No row where the run must stop instead."""

    row: dict[str, Any] | None
    error: str = ""
    files: dict[str, bytes] = field(default_factory=dict)
    invalid_action: str = ""  # what the agent returned instead of an action: the run must stop
    renderer_fault: str = ""  # why no renderer could start: the same for every episode, the run must stop
    gl: dict[str, str] = field(default_factory=dict)  # the worker's GL vendor, renderer, version: once


@dataclass(frozen=True)
class RunSpec:
    """What every worker needs to run episodes: where scenes are, which agent, which pictures.

    topdown: draw ``topdown/<episode_id>.png`` of every episode.
    video: record ``videos/<episode_id>.mp4`` of every episode (RGB, depth, agent map, top-down).
    isolation: how a plug-in agent's process runs (interpreter, timeouts, privileged channel).
    noise_key: the evaluator's key the noise is drawn with (``task.noise_seeds``); never the agent's.
    """

    root: Path
    agent: str
    agent_config: Path | None = None
    task_config: TaskConfig = field(default_factory=TaskConfig)
    topdown: bool = False
    video: bool = False
    isolation: Isolation = field(default_factory=Isolation)
    noise_key: str = DEFAULT_NOISE_KEY


def encode_actions(actions: Iterable[int]) -> str:
    """Actions as one digit each: '1123...'."""
    return "".join(ACTION_DIGITS[int(a)] for a in actions)


class StepHook:
    """What a caller watches of the episode loop (``run_episode``): a video takes each frame with
    its action, a benchmark times the parts or ends the episode early. Each method is called at
    its point of every step and does nothing here; a hook overrides those it needs."""

    def started(self, task: MultiONTask) -> None:
        """After the task's reset, before the goals' first tracking and the agent's reset."""

    def go_on(self) -> bool:
        """Before each act(): whether to take another step (False leaves the episode unfinished)."""
        return True

    def acted(self, obs: dict, action: int) -> None:
        """After act() gave an action, before the task applies it."""

    def stepped(self, obs: dict | None, done: bool) -> None:
        """After the task's step."""

    def tracked(self, tracker: GoalTracker) -> None:
        """After the goals' tracking of a step that did not end the episode."""


def run_episode(task: MultiONTask, agent: Any, episode: Episode, actions: list[int] | None = None,
                hook: StepHook = StepHook(), stored_seen: list[int | None] | None = None) -> EpisodeRecord:
    """Run one episode to its end (or until ``hook.go_on()`` says no); exceptions of the agent
    propagate to the caller. The record also says when each goal was first seen and first
    within reach (``goal_tracking``).

    Args:
        actions: if given, every action the task applied is appended to it.
        hook: told of every step (``StepHook``).
        stored_seen: each goal's first-seen step from a stored run, for a task that does not
            render (see ``GoalTracker``).
    """
    obs = task.reset(episode)
    hook.started(task)
    tracker = GoalTracker(task, stored_seen)
    tracker.update()
    info = task.task_info()
    if is_privileged(agent):
        agent.reset(info, ground_truth=task.ground_truth())
    else:
        agent.reset(info)
    done = False
    while not done and hook.go_on():
        action = agent.act(obs)
        if not is_action(action):  # before anything (a video frame) uses it
            raise InvalidAction(action)
        hook.acted(obs, action)
        obs, done = task.step(action)
        hook.stepped(obs, done)
        if actions is not None:
            actions.append(action)
        if not done:
            tracker.update()
            hook.tracked(tracker)
    return task.record


class _Frames(StepHook):
    """An episode's video as a hook: each observation acted on, with its action, is a frame."""

    def __init__(self, video: Any):
        self.video = video

    def acted(self, obs: dict, action: int) -> None:
        self.video.add(obs, action)


class EpisodeRunner:
    """Runs episodes one at a time in this process, keeping the last scene and the agent.

    Args:
        spec: the run's agent, scenes and pictures.
        render: False loads scenes without a renderer (observations carry no images): enough to
            replay stored actions for a top-down picture.
    """

    def __init__(self, spec: RunSpec, render: bool = True):
        self.spec, self.render = spec, render
        self.scene: LoadedScene | None = None
        self.task: MultiONTask | None = None
        self.agent: Any = None
        self._pictures: Any = None  # pictures.ScenePictures of the loaded scene, made when needed
        self._gl_told = False  # whether an outcome carried this worker's GL strings yet

    def _scene_for(self, scene_id: str) -> MultiONTask:
        if self.scene is None or self.scene.scene_id != scene_id:
            self._close_scene()  # release the previous renderer before making the next one
            self.scene = LoadedScene.from_disk(self.spec.root, scene_id, render=self.render)
            self.task = MultiONTask(self.scene, self.spec.task_config, self.spec.noise_key)
        return self.task

    def _scene_pictures(self) -> Any:
        from sgolam_cli.eval.pictures.episode import ScenePictures

        if self._pictures is None:
            self._pictures = ScenePictures(self.scene.layout, self.scene.nav)
        return self._pictures

    def run(self, index: int, episode: Episode, agent: Any = None,
            stored_seen: list[int | None] | None = None) -> EpisodeOutcome:
        """Run one episode; ``agent`` replaces the run's own agent for this episode (replays), and
        ``stored_seen`` the goals' first-seen steps where nothing renders (``run_episode``).

        Whatever fails, in the episode or in its pictures, fails it the one way: an ``error`` row
        with what happened, and a fresh agent for the next episode. Only a fault no episode
        would escape stops the run instead (``_stop``).
        """
        t, cpu = time.perf_counter(), time.process_time()
        actions: list[int] = []
        video = None
        try:
            task = self._scene_for(episode.scene_id)
            agent = self._own_agent() if agent is None else agent
            video = self._video(episode, task, agent)
            run_episode(task, agent, episode, actions, StepHook() if video is None else _Frames(video), stored_seen)
            error = ""
        except (GLBackendError, InvalidAction) as e:
            return self._stop(e, episode, len(actions), video)
        except Exception as e:  # the agent's or the renderer's fault: keep the row, log, go on
            error = failure_text(e)
        wall_time, cpu_time = time.perf_counter() - t, time.process_time() - cpu
        record = self.task.record if self._started(episode) else EpisodeRecord.empty(episode)
        if error:
            record.end_reason = "error"  # before its pictures, which say how it ended
        files, picture_error = self._pictures_of(episode, record, video, agent)
        if error or picture_error:  # the one way an episode fails: an error row, a fresh agent next
            error += picture_error
            record.end_reason = "error"
            self._drop_agent()
        row = make_row(Finished(index, self.spec.agent, record, wall_time, cpu_time, encode_actions(actions)))
        return EpisodeOutcome(row, error, files, gl=self._gl_news())

    def _own_agent(self) -> Any:
        if self.agent is None:
            self.agent = open_agent(self.spec.agent, self.spec.agent_config, self.spec.isolation)
        return self.agent

    def _video(self, episode: Episode, task: MultiONTask, agent: Any) -> Any:
        """The episode's video (``pictures.video.EpisodeVideo``) when the run records them."""
        if not self.spec.video:
            return None
        from sgolam_cli.eval.pictures.video import EpisodeVideo

        return EpisodeVideo(self._scene_pictures(), episode, task, agent, self.spec.agent)

    def _started(self, episode: Episode) -> bool:
        """Whether the task was reset with the episode (else it failed before: it has no record)."""
        return self.task is not None and self.task.episode is episode

    def _stop(self, fault: Exception, episode: Episode, steps: int, video: Any) -> EpisodeOutcome:
        """The outcome of a fault that would end every episode the same way, so the run stops: no
        renderer here (no GL, a platform conflict), or an agent whose act() returns no action."""
        if video is not None:
            video.discard()
        if isinstance(fault, GLBackendError):
            return EpisodeOutcome(None, renderer_fault=str(fault))
        self._drop_agent()
        return EpisodeOutcome(None, invalid_action=f"act() returned {fault.action!r:.60} at step {steps + 1} "
                                                   f"of episode {episode.episode_id}")

    def _pictures_of(self, episode: Episode, record: EpisodeRecord, video: Any,
                     agent: Any) -> tuple[dict[str, bytes], str]:
        """The episode's pictures to write, and what went wrong drawing them (a fault of this
        episode's run); none for an episode that failed before its reset."""
        if not self._started(episode) or not (self.spec.topdown or video is not None):
            return {}, ""
        try:
            return self._draw(episode, record, video, agent), ""
        except Exception as e:
            return {}, failure_text(e)

    def _gl_news(self) -> dict[str, str]:
        """The renderer's GL strings the first time there is one, for run.json; then nothing."""
        renderer = self.scene.renderer if self.scene is not None else None
        if self._gl_told or renderer is None:
            return {}
        self._gl_told = True
        return dict(renderer.gl_info)

    def _draw(self, episode: Episode, record: EpisodeRecord, video: Any, agent: Any) -> dict[str, bytes]:
        files = {}
        if video is not None:
            files.update(video.finish())
        if self.spec.topdown:
            state, note = final_agent_map(agent, record)
            files.update(self._scene_pictures().topdown_file(episode, record, self.spec.agent, state, note))
        return files

    def _drop_agent(self) -> None:
        close_agent(self.agent)
        self.agent = None

    def _close_scene(self) -> None:
        if self.scene is not None:
            self.scene.close()
        self.scene = self.task = self._pictures = None

    def close(self) -> None:
        """Release the renderer and stop a plug-in agent's process."""
        self._close_scene()
        self._drop_agent()


def failure_text(error: Exception) -> str:
    """What an error row's log says: a plug-in's failure as it happened in its process (the
    proxy's frames would only hide it), anything else as its traceback."""
    return f"{error}\n" if isinstance(error, AgentFailed) else traceback.format_exc()


def final_agent_map(agent: Any, record: EpisodeRecord) -> tuple[dict | None, str]:
    """The agent's ``debug_state()`` at the end of an episode, for its top-down picture, else a
    short note why there is none (empty for agents without one); never raises, since a picture
    must not turn a finished episode into an error."""
    debug_state = getattr(agent, "debug_state", None)
    if not callable(debug_state):
        return None, ""
    if record.steps == 0:  # it failed before acting: its state would be the previous episode's
        return None, "no agent map"
    try:
        state = debug_state()
    except Exception:
        return None, "debug_state() failed"
    return state, "" if state is not None else "no agent map"


def crashed_outcome(index: int, episode: Episode, agent: str, reason: str) -> EpisodeOutcome:
    """The error row of an episode whose worker died under it."""
    record = EpisodeRecord.empty(episode)
    record.end_reason = "error"
    row = make_row(Finished(index, agent, record, 0.0, 0.0, ""))
    return EpisodeOutcome(row, f"{reason} while running this episode\n")
