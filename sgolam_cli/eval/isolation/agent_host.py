"""The process of an isolated plug-in agent: it imports the agent's module, builds the agent and
answers its worker's requests (``agent_protocol``): reset, act, debug_state.

``agent_proxy`` starts it as a fresh interpreter (``--agent-python``, by default the evaluator's
own) that inherits nothing but its end of a socket pair and the images' shared memory file: not
the task, the scene, the renderer, nor any file of the run folder. What it learns of an episode is the ``TaskInfo`` and the
observations; a privileged agent (``--allow-privileged``) gets a ``GroundTruthView`` whose
every call is a request that the worker, which holds the task, answers.
"""

from __future__ import annotations

import base64
import io
import os
import signal
import threading
import time
import traceback
from multiprocessing.connection import Connection
from pathlib import Path
from typing import Any

import numpy as np

from sgolam_cli.agents.base import TaskInfo, is_action, is_privileged
from sgolam_cli.agents.registry import load_agent
from sgolam_cli.errors import InputError
from sgolam_cli.eval.isolation.agent_protocol import IMAGE_KEYS, SharedImages, receive, send, unpack
from sgolam_cli.task.spec import Observations

SHARED = "$shared"  # stands for an image of the observations that is in the shared memory file


def main(fd: int, images_fd: int) -> None:
    """Serve the worker on the socket ``fd`` until it closes it; the images come through the
    shared memory file ``images_fd``."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the evaluator's to handle
    threading.Thread(target=_exit_with_parent, args=(os.getppid(),), daemon=True).start()
    conn = Connection(fd)
    request = receive(conn)
    try:
        agent = load_agent(request["agent"], Path(request["config"]) if request["config"] else None)
    except InputError as e:
        send(conn, {"op": "refused", "source": e.source, "problem": e.problem, "field": e.field, "fix": e.fix})
        return
    except BaseException:  # the agent's module or constructor failed, sys.exit() included
        send(conn, {"op": "raised", "traceback": traceback.format_exc()})
        return
    send(conn, {"op": "loaded", "privileged": is_privileged(agent),
                "debug_state": callable(getattr(agent, "debug_state", None))})
    AgentHost(agent, conn, SharedImages(images_fd)).serve()


def _exit_with_parent(parent: int) -> None:
    """End this process when its worker is gone, even while the agent is stuck in act()."""
    while os.getppid() == parent:
        time.sleep(1.0)
    os._exit(1)


class AgentHost:
    """One agent answering its worker's requests, one at a time."""

    def __init__(self, agent: Any, conn: Connection, images: SharedImages):
        self.agent, self.conn, self.images = agent, conn, images

    def serve(self) -> None:
        handlers = {"reset": self.reset, "act": self.act, "debug_state": self.debug_state}
        while True:
            try:
                request = receive(self.conn)
            except EOFError:  # the worker closed the run, or died
                return
            try:
                reply = handlers[request["op"]](request)
            except BaseException:  # whatever the agent raised, sys.exit() included: its episode's error row
                reply = {"op": "raised", "traceback": traceback.format_exc()}
            send(self.conn, reply)

    def reset(self, request: dict[str, Any]) -> dict[str, Any]:
        info = TaskInfo(**unpack(request["task_info"]))
        if request["privileged"]:
            self.agent.reset(info, ground_truth=TruthClient(self.conn))
        else:
            self.agent.reset(info)
        return {"op": "ready"}

    def act(self, request: dict[str, Any]) -> dict[str, Any]:
        if request.get("images") is not None:  # the first images, or images of another size
            self.images.map(request["images"])
        observations = Observations(unpack(request["observations"]))  # a key the track lacks says so
        if any(observations.get(key) == SHARED for key in IMAGE_KEYS):
            observations.update(self.images.read())
        action = self.agent.act(observations)
        if is_action(action):
            return {"op": "action", "action": int(action)}
        return {"op": "returned", "repr": f"{action!r:.60}"}  # the worker stops the run on it

    def debug_state(self, request: dict[str, Any]) -> dict[str, Any]:
        """The agent's map as an .npz (read back without pickle), or None."""
        state = self.agent.debug_state()
        if state is None:
            return {"op": "state", "npz": None}
        buffer = io.BytesIO()
        np.savez(buffer, **{k: v for k, v in state.items() if v is not None})
        return {"op": "state", "npz": base64.b64encode(buffer.getvalue()).decode()}


class TruthClient:
    """A ``GroundTruthView`` whose every call asks the worker, which holds the task."""

    def __init__(self, conn: Connection):
        self._conn = conn

    def _ask(self, method: str, *args: Any) -> Any:
        send(self._conn, {"op": "truth", "method": method, "args": list(args)})
        return unpack(receive(self._conn)["value"])

    def pose(self) -> tuple[float, float, float]:
        x, y, yaw = self._ask("pose")
        return float(x), float(y), float(yaw)

    def goal_index(self) -> int:
        return int(self._ask("goal_index"))

    def goal_distance(self, position: Any = None) -> float:
        if position is None:
            return float(self._ask("goal_distance"))
        return float(self._ask("goal_distance", np.asarray(position, float).reshape(2).tolist()))

    def forward_from_here(self, yaw: float) -> tuple[np.ndarray, float]:
        new, moved = self._ask("forward_from_here", float(yaw))
        return np.asarray(new, float), float(moved)

    def path_to_goal(self) -> np.ndarray:
        return np.asarray(self._ask("path_to_goal"), float).reshape(-1, 2)
