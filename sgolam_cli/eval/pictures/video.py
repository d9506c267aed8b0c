"""Episode videos: RGB | depth | the agent's own map | the ground-truth top-down so far, per step.

``sgolam eval --video`` records ``videos/<episode_id>.mp4`` inside the worker that runs the
episode (where the renderer is). A frame is added after every act, before the step: it shows
the observation the agent acted on, the agent's map after it (only for agents with a
``debug_state()``, such as SGoLAM's: occupancy, goal cells in their colours, frontier, planned
path and target), and the house from above with the trajectory, collisions and FOUND calls so
far. So a video has one frame per step. The top-down panel is kept as an image that each step
draws onto (one segment per step), so a frame costs the same at step 2500 as at step 1.

Videos are MPEG-4 Part 2 (fourcc ``mp4v``) in .mp4, which every OpenCV wheel with FFmpeg writes;
if this OpenCV cannot, Motion-JPEG in .avi is written instead (``videos/<episode_id>.avi``).
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from sgolam_cli.errors import InputError
from sgolam_cli.eval.pictures.agent_map import MAP_PX, agent_map_panel, blank
from sgolam_cli.eval.pictures.episode import FONT, ScenePictures, draw_collision, draw_found, draw_path, draw_pose
from sgolam_cli.eval.runfolder.folder import video_name
from sgolam_cli.task.multion import MultiONTask
from sgolam_cli.world.dataset.episodes import Episode

FPS = 10
HEADER_PX = 40
FORMATS = (("mp4v", ".mp4"), ("MJPG", ".avi"))  # preferred first
ACTION_NAMES = ("FOUND", "FORWARD", "LEFT", "RIGHT")



def open_writer(stem: Path, size: tuple[int, int], fps: float = FPS) -> tuple[cv2.VideoWriter, Path]:
    """A VideoWriter for frames of size (width, height), in the first format that opens here."""
    for fourcc, suffix in FORMATS:
        path = stem.with_suffix(suffix)
        writer = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*fourcc), fps, size)
        if writer.isOpened():
            return writer, path
        writer.release()
        path.unlink(missing_ok=True)
    raise RuntimeError(f"this OpenCV ({cv2.__version__}) can write neither mp4v nor MJPG video; "
                       "install opencv-python-headless from PyPI, whose wheels bring FFmpeg")


def check_video_writer() -> str:
    """The suffix of the video files this OpenCV writes (.mp4, else .avi); InputError if none."""
    fd, name = tempfile.mkstemp(prefix="sgolam-video-check-")
    os.close(fd)
    stem = Path(name)
    try:
        writer, path = open_writer(stem, (64, 64))
        writer.write(np.zeros((64, 64, 3), np.uint8))
        writer.release()
        path.unlink(missing_ok=True)
        return path.suffix
    except RuntimeError as e:
        raise InputError("--video", str(e), fix="drop --video, or install an OpenCV with FFmpeg") from None
    finally:
        stem.unlink(missing_ok=True)


def depth_panel(depth: np.ndarray | None, max_depth: float, size: tuple[int, int]) -> np.ndarray:
    """Depth [m] colour-mapped (near dark blue, far red); no image gives a grey panel."""
    if depth is None:
        return blank(size, "no depth")
    scaled = np.clip(depth / max_depth * 255.0, 0, 255).astype(np.uint8)
    return cv2.applyColorMap(scaled, cv2.COLORMAP_TURBO)


def rgb_panel(rgb: np.ndarray | None, size: tuple[int, int]) -> np.ndarray:
    if rgb is None:
        return blank(size, "no image")
    return np.ascontiguousarray(rgb[..., ::-1])


class TopdownTrail:
    """The ground-truth top-down panel, drawn onto step by step (fixed size for the whole video)."""

    def __init__(self, pictures: ScenePictures, episode: Episode, height: int, max_width: int):
        self.episode = episode
        self.canvas = pictures.canvas(episode, pictures.video_scale(height, max_width))
        h, w = self.canvas.image.shape[:2]
        self.size = (height, w + (w % 2))
        self._drawn = self._collisions = self._found = 0

    def frame(self, record) -> np.ndarray:
        """The panel with everything in the record so far and the agent at its last pose."""
        canvas = self.canvas
        if len(record.trajectory) > self._drawn:
            draw_path(canvas, record.trajectory, self._drawn)
            self._drawn = len(record.trajectory)
        for p in record.collision_points[self._collisions:]:
            draw_collision(canvas, p)
        self._collisions = len(record.collision_points)
        for goal in range(self._found, len(record.found_steps)):
            draw_found(canvas, self.episode, record, goal)
        self._found = len(record.found_steps)
        live = canvas.image.copy()
        saved, canvas.image = canvas.image, live
        try:
            draw_pose(canvas, record.trajectory[-1] if record.trajectory else None)
        finally:
            canvas.image = saved
        panel = np.full((*self.size, 3), 255, np.uint8)
        h, w = live.shape[:2]
        panel[:min(h, self.size[0]), :w] = live[:self.size[0]]
        return panel


class EpisodeVideo:
    """Records one episode's frames into a temporary video file; ``finish()`` returns its bytes.

    Args:
        pictures: the scene's pictures (the drawn house is shared with the top-down PNG).
        episode: the episode being run.
        task: the task running it (its record is read at every frame).
        agent: the agent; its map panel is shown when it has a ``debug_state()`` method.
        agent_name: for the header.
    """

    def __init__(self, pictures: ScenePictures, episode: Episode, task: MultiONTask, agent: Any,
                 agent_name: str = "", fps: float = FPS):
        self.episode, self.task, self.agent, self.agent_name = episode, task, agent, agent_name
        cam = task.scene.camera
        self.view = (cam.height, cam.width)
        self.max_depth = cam.max_depth
        self.has_map = callable(getattr(agent, "debug_state", None))
        self.trail = TopdownTrail(pictures, episode, cam.height, 2 * cam.width)
        widths = [cam.width, cam.width] + ([MAP_PX] if self.has_map else []) + [self.trail.size[1]]
        self.titles = ["RGB", "depth"] + (["agent map"] if self.has_map else []) + ["top-down (ground truth)"]
        self.offsets = np.cumsum([0] + widths[:-1]).tolist()
        width = sum(widths)
        self.size = (width + width % 2, HEADER_PX + max(cam.height, MAP_PX if self.has_map else 0))
        fd, name = tempfile.mkstemp(prefix="sgolam-video-")
        os.close(fd)
        self._stem = Path(name)
        self.writer, self.path = open_writer(self._stem, self.size, fps)
        self.frames = 0

    def add(self, obs: dict, action: int) -> None:
        """Add the frame of one step: the observation acted on, the agent's map, the top-down."""
        h, w = self.view
        panels = [rgb_panel(obs.get("rgb"), self.view), depth_panel(obs.get("depth"), self.max_depth, self.view)]
        if self.has_map:
            panels.append(agent_map_panel(self.agent.debug_state(), MAP_PX, start_yaw=self.episode.start_yaw))
        panels.append(self.trail.frame(self.task.record))
        frame = np.zeros((self.size[1], self.size[0], 3), np.uint8)
        frame[:HEADER_PX] = 255
        for x, title, panel in zip(self.offsets, self.titles, panels):
            ph, pw = panel.shape[:2]
            frame[HEADER_PX:HEADER_PX + ph, x:x + pw] = panel
            cv2.putText(frame, title, (x + 6, HEADER_PX - 6), FONT, 0.45, (60, 60, 60), 1, cv2.LINE_AA)
        rec = self.task.record
        name = ACTION_NAMES[int(action)]
        info = (f"{self.episode.episode_id}  {self.agent_name}  step {rec.steps + 1}  action {name}  "
                f"goal {min(len(rec.found_steps) + 1, rec.num_goals)}/{rec.num_goals}  "
                f"path {rec.path_length:.1f} m  collisions {rec.collisions}")
        cv2.putText(frame, info, (6, 15), FONT, 0.45, (20, 20, 20), 1, cv2.LINE_AA)
        self.writer.write(frame)
        self.frames += 1

    def discard(self) -> None:
        """Close and delete the file, for an episode whose video is not wanted (a stopped run)."""
        self.writer.release()
        self.path.unlink(missing_ok=True)
        self._stem.unlink(missing_ok=True)

    def finish(self) -> dict[str, bytes]:
        """Close the file; returns {"videos/<episode_id>.<ext>": its bytes} and deletes it."""
        self.writer.release()
        try:
            data = self.path.read_bytes()
        finally:
            self.path.unlink(missing_ok=True)
            self._stem.unlink(missing_ok=True)
        return {video_name(self.episode.episode_id, self.path.suffix): data}
