"""The stamp `sgolam verify` leaves in a run folder it verified: ``verified.json``, with the
sha256 of every file it checked, the sgolam version and the time.

A run counts as verified while the stamp's hashes match its files: an edit after the check, of a
row, a table or run.json, takes the mark away. This module reads no more than those files, so
that the leaderboard can show the mark without importing the task.
"""

from __future__ import annotations

import hashlib
import json
from datetime import datetime, timezone
from pathlib import Path

from sgolam_cli import __version__
from sgolam_cli.errors import InputError
from sgolam_cli.eval.runfolder.folder import EPISODES_FILE, RESULTS_FILE, RUN_FILE, SUMMARY_FILE, write_file
from sgolam_cli.user_files import open_nofollow, read_capped

VERIFIED_FILE = "verified.json"
STAMP_BYTES = 2**16  # a stamp is four hashes and a date
STAMPED = (RUN_FILE, RESULTS_FILE, EPISODES_FILE, SUMMARY_FILE)  # what verify checks and the leaderboard reads


def _sha256(path: Path) -> str:
    """The file's hash, read in blocks and never through a link (a run folder is someone's data)."""
    digest = hashlib.sha256()
    with open(path, "rb", opener=open_nofollow) as f:
        while block := f.read(2**20):
            digest.update(block)
    return digest.hexdigest()


def write_stamp(run_dir: Path, episodes: int) -> None:
    stamp = {"sgolam": __version__, "verified_at": datetime.now(timezone.utc).isoformat(timespec="seconds"),
             "episodes": episodes, "sha256": {name: _sha256(Path(run_dir) / name) for name in STAMPED}}
    write_file(Path(run_dir) / VERIFIED_FILE, (json.dumps(stamp, indent=1) + "\n").encode())


def remove_stamp(run_dir: Path) -> None:
    """A failed check takes an older stamp away."""
    (Path(run_dir) / VERIFIED_FILE).unlink(missing_ok=True)


def is_verified(run_dir: Path) -> bool:
    """Whether `sgolam verify` passed on a run's files as they are now (its stamp's hashes match)."""
    try:
        stamp = json.loads(read_capped(Path(run_dir) / VERIFIED_FILE, STAMP_BYTES, follow=False))
        return all(stamp["sha256"][name] == _sha256(Path(run_dir) / name) for name in STAMPED)
    except (OSError, ValueError, KeyError, TypeError, InputError):
        return False
