"""Which episodes of a file to run: --limit, --episodes 0-99,120, --ids, --scenes.

Ranges stay ranges until they are checked against the file: ``--episodes 0-100000000000`` is
refused as past the end, never expanded into a hundred billion indices.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

from sgolam_cli.errors import InputError
from sgolam_cli.eval.bounds import MAX_LIMIT
from sgolam_cli.world.dataset.episodes import Episode


def parse_ranges(text: str) -> tuple[tuple[int, int], ...]:
    """'0-99,120' -> ((0, 99), (120, 120)): inclusive ranges of indices into the episode file."""
    out = []
    for part in text.split(","):
        m = re.fullmatch(r"\s*(\d{1,18})\s*(?:-\s*(\d{1,18})\s*)?", part)
        if not m:
            raise InputError("--episodes", f"{part!r:.40} is not an index or a range",
                             fix="give indices and ranges like 0-99,120")
        lo, hi = int(m.group(1)), int(m.group(2) or m.group(1))
        if hi < lo:
            raise InputError("--episodes", f"range {part!r} runs backwards", fix=f"write {hi}-{lo}")
        out.append((lo, hi))
    return tuple(out)


def _names(text: str | None) -> tuple[str, ...]:
    return tuple(n.strip() for n in text.split(",") if n.strip()) if text else ()


@dataclass(frozen=True)
class Selection:
    """A filter over an episode file; every part that is set must match (then --limit applies)."""

    ranges: tuple[tuple[int, int], ...] = ()
    ids: tuple[str, ...] = ()
    scenes: tuple[str, ...] = ()
    limit: int | None = None

    def __post_init__(self) -> None:
        if self.limit is not None and not 1 <= self.limit <= MAX_LIMIT:
            raise InputError("--limit", f"{self.limit} is outside 1-{MAX_LIMIT}",
                             fix=f"give a number of episodes from 1 to {MAX_LIMIT}")

    @classmethod
    def from_options(cls, episodes: str | None, ids: str | None, scenes: str | None, limit: int | None) -> Selection:
        return cls(parse_ranges(episodes) if episodes else (), _names(ids), _names(scenes), limit)

    def indices(self) -> list[int]:
        """The indices of the ranges, sorted, unique; only once ``apply`` has checked them."""
        return sorted({i for lo, hi in self.ranges for i in range(lo, hi + 1)})

    def describe(self) -> dict:
        return {"indices": self.indices(), "ids": list(self.ids), "scenes": list(self.scenes), "limit": self.limit}

    def apply(self, episodes: tuple[Episode, ...], source: Path | str) -> list[tuple[int, Episode]]:
        """(index, episode) pairs selected, in file order; unknown indices, ids or scenes are errors."""
        last = max((hi for _, hi in self.ranges), default=-1)
        if last >= len(episodes):
            raise InputError("--episodes", f"index {last} is past the end of {source} "
                             f"({len(episodes)} episodes)", fix=f"use indices 0-{len(episodes) - 1}")
        known_ids = {e.episode_id for e in episodes}
        missing = [i for i in self.ids if i not in known_ids]
        if missing:
            raise InputError("--ids", f"{', '.join(missing[:5])} not in {source}", fix="check the episode ids")
        known_scenes = {e.scene_id for e in episodes}
        missing = [s for s in self.scenes if s not in known_scenes]
        if missing:
            raise InputError("--scenes", f"{', '.join(missing[:5])} not in {source}",
                             fix="use scene ids as the file names them, e.g. val/house_0003")
        wanted = set(self.indices())
        picked = [(i, e) for i, e in enumerate(episodes)
                  if (not wanted or i in wanted)
                  and (not self.ids or e.episode_id in self.ids)
                  and (not self.scenes or e.scene_id in self.scenes)]
        if not picked:
            raise InputError("--episodes", "the selection matches no episode", fix="loosen --episodes/--ids/--scenes")
        return picked[: self.limit]
