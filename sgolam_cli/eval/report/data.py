"""What `sgolam report` shows of each run, read from its folder: the episodes with their
difficulty, the outcome each failure bar counts, and the pictures and videos it links.

Difficulty is three numbers per episode: its geodesic length and its geodesic / Euclidean ratio
(``episodes.csv`` holds both, from the episode file), and the navigable area of its house
(``world.house_stats.navigable_area``, HM3D's definition), computed from the run's scenes. A run
whose scenes cannot be found still gets its report, without the house area, and a note says why.
"""

from __future__ import annotations

import base64
import os
import struct
from dataclasses import dataclass, field
from pathlib import Path
from urllib.parse import quote

import cv2
import numpy as np
import pandas as pd

from sgolam_cli.errors import InputError
from sgolam_cli.eval.runfolder.folder import (EPISODES_FILE, is_privileged_run, read_episodes, read_meta, recorded_path,
                                        topdown_name, video_name)
from sgolam_cli.eval.pictures.topdown import MAX_PICTURE_PIXELS
from sgolam_cli.user_files import read_capped
from sgolam_cli.world.nav.house_stats import navigable_area
from sgolam_cli.world.scene_store import PNG_SIGNATURE, load_layout

FAILURE_COLUMN = "failure"  # why an episode failed, where the run's episodes.csv has it (empty: success)
END_COLUMN = "end_reason"  # else how it ended: success, wrong_found, max_steps, error
SUCCESS = "success"  # the outcome of an episode that did not fail
THUMBNAIL_WIDTH = 160  # [px] of a top-down picture in the episode table
VIDEO_SUFFIXES = (".mp4", ".avi")
HOUSE_AREA = "house_area"  # the column added to a run's episodes [m^2]


@dataclass
class ReportRun:
    """One run as the report shows it.

    Attributes:
        episodes: its episodes.csv, with ``outcome`` (the failure reason or end reason,
            ``SUCCESS`` for a success) and ``house_area`` (NaN where the scenes are missing).
        outcome_column: the column ``outcome`` came from (``failure`` or ``end_reason``).
        thumbnails: episode id -> a data: URI of its top-down picture, downscaled.
        pictures, videos: episode id -> a link to its top-down picture, to its video, relative to
            the report's folder.
        notes: what the report could not show of this run, and why.
    """

    run_dir: Path
    name: str
    agent: str
    privileged: bool
    episodes: pd.DataFrame
    outcome_column: str
    thumbnails: dict[str, str] = field(default_factory=dict)
    pictures: dict[str, str] = field(default_factory=dict)
    videos: dict[str, str] = field(default_factory=dict)
    notes: list[str] = field(default_factory=list)

    @property
    def label(self) -> str:
        return f"{self.name} ({self.agent}, privileged)" if self.privileged else f"{self.name} ({self.agent})"


def outcomes(episodes: pd.DataFrame, source: str | Path = "episodes.csv") -> tuple[pd.Series, str]:
    """Each episode's outcome and the column it came from: the failure reason where the run has a
    ``failure`` column (empty for a success), else the end reason (source: the file, for errors).
    A failure column with an empty cell for an episode that failed (tables made again from an
    older sgolam's log, whose lines had no reason) is not used: its end reasons are."""
    if FAILURE_COLUMN in episodes.columns:
        reason = episodes[FAILURE_COLUMN].fillna("").astype(str).str.strip()
        if not ((reason == "") & (episodes["success"] < 1)).any():
            return reason.where(reason != "", SUCCESS), FAILURE_COLUMN
    if END_COLUMN not in episodes.columns:
        raise InputError(source, f"has neither a {FAILURE_COLUMN} nor an {END_COLUMN} column",
                         fix="re-run `sgolam eval` with this version")
    return episodes[END_COLUMN].fillna("").astype(str), END_COLUMN


MAX_PICTURE_BYTES = 32 * 2**20  # [B] a top-down PNG is some 100 kB


def thumbnail_uri(path: Path, width: int = THUMBNAIL_WIDTH) -> str | None:
    """A top-down picture as a PNG data: URI, downscaled to width; None if it is not a picture of
    ours: a link (or in a linked folder: a run folder's files are not followed out of it), over
    MAX_PICTURE_BYTES, not a PNG, or one that would decode to more than a picture's pixels."""
    try:
        data = b"" if path.parent.is_symlink() else read_capped(path, MAX_PICTURE_BYTES, follow=False)
    except InputError:
        return None
    if data[:8] != PNG_SIGNATURE or len(data) < 24:
        return None
    width_px, height_px = struct.unpack(">II", data[16:24])
    if width_px * height_px > MAX_PICTURE_PIXELS:  # a few bytes can claim a picture of gigabytes
        return None
    image = cv2.imdecode(np.frombuffer(data, np.uint8), cv2.IMREAD_COLOR)
    if image is None:
        return None
    h, w = image.shape[:2]
    if w > width:
        image = cv2.resize(image, (width, max(1, round(h * width / w))), interpolation=cv2.INTER_AREA)
    ok, data = cv2.imencode(".png", image)
    return "data:image/png;base64," + base64.b64encode(data.tobytes()).decode() if ok else None


def house_areas(scene_ids: list[str], root: Path) -> dict[str, float]:
    """scene id -> navigable area [m^2] of each scene in root."""
    return {scene_id: navigable_area(load_layout(root, scene_id)) for scene_id in scene_ids}


def read_report_run(run_dir: Path, report_dir: Path, root: Path | None = None,
                    areas: dict[tuple[str, str], float] | None = None) -> ReportRun:
    """A run folder read for the report (InputError for a missing or malformed one).

    Args:
        run_dir: the run folder.
        report_dir: the folder the report goes to (videos are linked relative to it).
        root: the scenes folder, if not the run's own.
        areas: house areas computed for other runs, by (scenes folder, scene id); this run's are added.
    """
    run_dir = Path(run_dir)
    meta = read_meta(run_dir)
    episodes = read_episodes(run_dir)
    outcome, column = outcomes(episodes, run_dir / EPISODES_FILE)
    run = ReportRun(run_dir, run_dir.name, str(meta.get("agent", run_dir.name)), is_privileged_run(meta),
                    episodes.assign(outcome=outcome), column)
    run.episodes[HOUSE_AREA] = _areas(run, meta, root, {} if areas is None else areas)
    for episode_id in run.episodes["episode_id"]:
        picture = run_dir / topdown_name(episode_id)
        uri = thumbnail_uri(picture) if picture.is_file() else None
        if uri:
            run.thumbnails[episode_id] = uri
            run.pictures[episode_id] = _relative(picture, report_dir)
        video = next((run_dir / video_name(episode_id, s) for s in VIDEO_SUFFIXES
                      if (run_dir / video_name(episode_id, s)).is_file()), None)
        if video is not None:
            run.videos[episode_id] = _relative(video, report_dir)
    return run


def _relative(path: Path, start: Path) -> str:
    """A link (URL-quoted) from a file in the folder start to path."""
    return quote(Path(os.path.relpath(path.resolve(), Path(start).resolve())).as_posix())


def _areas(run: ReportRun, meta: dict, root: Path | None, known: dict[tuple[str, str], float]) -> np.ndarray:
    """The house area of each of the run's episodes; NaN, with a note, where its scenes are missing."""
    try:
        scenes = recorded_path(meta, "scenes_root", root)
        folder = str(scenes.resolve())
        wanted = sorted({s for s in run.episodes["scene_id"] if (folder, s) not in known})
        known.update({(folder, s): area for s, area in house_areas(wanted, scenes).items()})
    except (InputError, OSError) as e:
        run.notes.append(f"no house areas: the run's scenes cannot be read ({e}); "
                         "give its scenes folder with --root")
        return np.full(len(run.episodes), np.nan)
    return np.array([known[(folder, s)] for s in run.episodes["scene_id"]], float)

