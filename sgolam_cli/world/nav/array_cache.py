"""An on-disk cache of numpy arrays by key, in the user's cache folder, for work that is slow to
redo and cheap to read (a scene's visibility graph).

Where: ``$SGOLAM_CACHE_DIR`` if set, else ``$XDG_CACHE_HOME/sgolam``, else ``~/.cache/sgolam``
(the XDG base directory rule): outside the repository, so a clone never ships or reads one.
``SGOLAM_NO_CACHE=1`` switches it off (nothing is read or written). Both are read from the
environment, which spawned workers inherit.

An entry is an uncompressed ``.npz`` (numeric arrays only, never pickle), written under a
temporary name and renamed, so a reader sees a whole entry or none, and two processes writing
one key each rename a whole file of the same content. Reading checks before it allocates: the
file's size, each member's size, and each array's declared shape against its member's bytes, so
a file built to exhaust memory is refused; a cut, corrupt (zip CRC) or foreign file is a miss.
A cache that cannot be written (read-only, disk full) is a miss every time, never an error.
"""

from __future__ import annotations

import hashlib
import math
import os
import tempfile
import zipfile
from collections.abc import Mapping
from pathlib import Path

import numpy as np

DIR_VAR = "SGOLAM_CACHE_DIR"
OFF_VAR = "SGOLAM_NO_CACHE"
MAX_ENTRY_BYTES = 64 * 2**20  # a realistic house's graph is under 2 MB
_KINDS = "biuf"  # bool, int, unsigned, float arrays: nothing that needs pickle


def cache_root(environ: Mapping[str, str] | None = None) -> Path | None:
    """The cache folder the environment names, or None when ``SGOLAM_NO_CACHE`` switches it off."""
    env = os.environ if environ is None else environ
    if env.get(OFF_VAR, "").strip() not in ("", "0"):
        return None
    if env.get(DIR_VAR):
        return Path(env[DIR_VAR])
    base = Path(env["XDG_CACHE_HOME"]) if env.get("XDG_CACHE_HOME") else Path.home() / ".cache"
    return base / "sgolam"


def digest(*parts: bytes | str) -> str:
    """A SHA-256 of the parts, each length-prefixed so that no two lists of parts share one."""
    h = hashlib.sha256()
    for part in parts:
        data = part.encode() if isinstance(part, str) else part
        h.update(len(data).to_bytes(8, "little"))
        h.update(data)
    return h.hexdigest()


class ArrayCache:
    """Named arrays stored by key in one folder of the cache.

    Args:
        folder: where the entries live; None for a cache that is off (every get misses, put
            writes nothing).
    """

    def __init__(self, folder: Path | None):
        self.folder = folder

    @classmethod
    def from_environment(cls, name: str, environ: Mapping[str, str] | None = None) -> ArrayCache:
        """The cache's folder ``name`` under :func:`cache_root`, or a cache that is off."""
        root = cache_root(environ)
        return cls(root / name if root is not None else None)

    def path(self, key: str) -> Path | None:
        return self.folder / f"{key}.npz" if self.folder is not None else None

    def get(self, key: str) -> dict[str, np.ndarray] | None:
        """The entry's arrays, or None for a miss (absent, off, cut, corrupt or too big)."""
        path = self.path(key)
        if path is None:
            return None
        try:
            if path.stat().st_size > MAX_ENTRY_BYTES:
                return None
            with zipfile.ZipFile(path) as archive:
                arrays = {}
                for info in archive.infolist():
                    array = _read_member(archive, info)
                    if array is None:
                        return None
                    arrays[info.filename.removesuffix(".npy")] = array
                return arrays
        except (OSError, ValueError, EOFError, zipfile.BadZipFile):  # cut, corrupt, not a zip
            return None

    def put(self, key: str, arrays: Mapping[str, np.ndarray]) -> None:
        """Stores the arrays under key, whole or not at all; a failure to write is ignored."""
        path = self.path(key)
        if path is None:
            return
        tmp = None
        try:
            path.parent.mkdir(parents=True, exist_ok=True)
            fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{key}.", suffix=".tmp")
            with os.fdopen(fd, "wb") as f:
                np.savez(f, **arrays)
            os.replace(tmp, path)
            tmp = None
        except OSError:  # read-only or full: the cache is an optimisation, the work is done
            pass
        finally:
            if tmp is not None:
                try:
                    os.unlink(tmp)
                except OSError:
                    pass


def _read_member(archive: zipfile.ZipFile, info: zipfile.ZipInfo) -> np.ndarray | None:
    """One stored .npy member, read only when its header promises no more bytes than it holds."""
    if (not info.filename.endswith(".npy") or info.compress_type != zipfile.ZIP_STORED
            or info.file_size > MAX_ENTRY_BYTES):
        return None
    with archive.open(info) as f:
        version = np.lib.format.read_magic(f)
        read_header = {(1, 0): np.lib.format.read_array_header_1_0,
                       (2, 0): np.lib.format.read_array_header_2_0}.get(version)
        if read_header is None:
            return None
        shape, fortran, dtype = read_header(f)
        if dtype.kind not in _KINDS or dtype.hasobject:
            return None
        nbytes = math.prod(shape) * dtype.itemsize  # Python ints: a forged shape cannot overflow
        if nbytes > info.file_size:
            return None
        data = f.read(info.file_size)  # to the member's end, where zipfile checks its CRC
    if len(data) != nbytes:
        return None
    return np.frombuffer(data, dtype).reshape(shape, order="F" if fortran else "C").copy()
