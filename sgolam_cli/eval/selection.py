"""Which episodes of a file to run: --limit, --episodes 0-99,120, --ids, --scenes."""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

from sgolam_cli.errors import InputError
from sgolam_cli.world.episodes import Episode


def parse_ranges(text: str) -> tuple[int, ...]:
    """'0-99,120' -> (0, 1, ..., 99, 120): indices into the episode file, sorted, unique."""
    out: set[int] = set()
    for part in text.split(","):
        m = re.fullmatch(r"\s*(\d+)\s*(?:-\s*(\d+)\s*)?", part)
        if not m:
            raise InputError("--episodes", f"{part!r} is not an index or a range",
                             fix="give indices and ranges like 0-99,120")
        lo, hi = int(m.group(1)), int(m.group(2) or m.group(1))
        if hi < lo:
            raise InputError("--episodes", f"range {part!r} runs backwards", fix=f"write {hi}-{lo}")
        out.update(range(lo, hi + 1))
    return tuple(sorted(out))


def _names(text: str | None) -> tuple[str, ...]:
    return tuple(n.strip() for n in text.split(",") if n.strip()) if text else ()


@dataclass(frozen=True)
class Selection:
    """A filter over an episode file; every part that is set must match (then --limit applies)."""

    indices: tuple[int, ...] = ()
    ids: tuple[str, ...] = ()
    scenes: tuple[str, ...] = ()
    limit: int | None = None

    @classmethod
    def from_options(cls, episodes: str | None, ids: str | None, scenes: str | None, limit: int | None) -> Selection:
        return cls(parse_ranges(episodes) if episodes else (), _names(ids), _names(scenes), limit)

    def describe(self) -> dict:
        return {"indices": list(self.indices), "ids": list(self.ids), "scenes": list(self.scenes), "limit": self.limit}

    def apply(self, episodes: tuple[Episode, ...], source: Path | str) -> list[tuple[int, Episode]]:
        """(index, episode) pairs selected, in file order; unknown indices, ids or scenes are errors."""
        if self.indices and self.indices[-1] >= len(episodes):
            raise InputError("--episodes", f"index {self.indices[-1]} is past the end of {source} "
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
        wanted = set(self.indices)
        picked = [(i, e) for i, e in enumerate(episodes)
                  if (not wanted or i in wanted)
                  and (not self.ids or e.episode_id in self.ids)
                  and (not self.scenes or e.scene_id in self.scenes)]
        if not picked:
            raise InputError("--episodes", "the selection matches no episode", fix="loosen --episodes/--ids/--scenes")
        return picked[: self.limit]
