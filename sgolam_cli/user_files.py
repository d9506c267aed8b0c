"""Reading users' files so that no file can exhaust memory: regular files only, sizes capped
before anything is read whole, gzip expanded in bounded steps. Every refusal is an InputError
naming the file and the limit."""

from __future__ import annotations

import errno
import os
import stat
import zlib
from pathlib import Path

from sgolam_cli.errors import InputError

MAX_FILE_BYTES = 128 * 2**20  # [B] any input file (a 3-ON val of 110 episodes is about 100 kB)
MAX_EXPANDED_BYTES = 128 * 2**20  # [B] what a compressed file may expand to
MAX_CONFIG_BYTES = 2**20  # [B] an agent config is a page of TOML; anything larger is not one
GZIP_MAGIC = b"\x1f\x8b"


LINK_FIX = "replace the link by the file itself (files in a run folder are never followed out of it)"


def refuse_link(path: str | Path) -> None:
    """A symbolic link where a run folder's own file or folder belongs is refused: following it
    would read or write outside the folder (another run's log, a file of the user's)."""
    if Path(path).is_symlink():
        raise InputError(path, "is a symbolic link", fix=LINK_FIX)


def open_nofollow(path: str | Path, flags: int, mode: int = 0o644, dir_fd: int | None = None,
                  shown: str | Path | None = None) -> int:
    """os.open without following a link at the last part of the path (O_NOFOLLOW); a pipe opens
    without blocking (O_NONBLOCK), so that its type can be checked. ``shown`` is the path to
    name in the error (when ``path`` is relative to ``dir_fd``).

    Raises:
        InputError: the path is a symbolic link; OSError: it cannot be opened otherwise.
    """
    try:
        return os.open(path, flags | os.O_NOFOLLOW | os.O_NONBLOCK, mode, dir_fd=dir_fd)
    except OSError as e:  # Linux says ENOTDIR for a link opened with O_DIRECTORY, ELOOP otherwise
        if e.errno in (errno.ELOOP, errno.ENOTDIR) and _is_link(path, dir_fd):
            raise InputError(shown or path, "is a symbolic link", fix=LINK_FIX) from None
        raise


def _is_link(path: str | Path, dir_fd: int | None) -> bool:
    try:
        return stat.S_ISLNK(os.stat(path, dir_fd=dir_fd, follow_symlinks=False).st_mode)
    except OSError:
        return False


def read_capped(path: str | Path, limit: int = MAX_FILE_BYTES, head: int | None = None,
                follow: bool = True) -> bytes:
    """The bytes of a regular file of at most ``limit`` bytes; with ``head``, only its first
    ``head`` bytes (the size checked from the file system, nothing else read). With ``follow``
    False, a symbolic link is refused (a run folder's files).

    Raises:
        InputError: missing, a folder, not a regular file (a device such as /dev/zero, a pipe),
            larger than the limit, or a link not to be followed.
    """
    path = Path(path)
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK) if follow else open_nofollow(path, os.O_RDONLY)
        with open(fd, "rb") as f:
            mode = stat.S_IFMT(os.fstat(f.fileno()).st_mode)
            if mode == stat.S_IFDIR:
                raise IsADirectoryError
            if mode != stat.S_IFREG:
                raise InputError(path, "is not a regular file (a device or a pipe)", fix="give a file")
            if head is not None and os.fstat(f.fileno()).st_size > limit:
                raise InputError(path, f"is larger than {_mib(limit)}", fix="split it into smaller files")
            data = f.read(limit + 1 if head is None else head)  # a file growing while read is cut at the limit
    except FileNotFoundError:
        raise InputError(path, "file not found", fix="check the path") from None
    except IsADirectoryError:
        raise InputError(path, "is a folder, not a file", fix="check the path") from None
    except PermissionError:
        raise InputError(path, "cannot be read (permission denied)", fix="check its permissions") from None
    except OSError as e:  # a loop of links, a name too long, a disk error
        raise InputError(path, f"cannot be read ({e.strerror or e})", fix="check the path") from None
    if len(data) > limit:
        raise InputError(path, f"is larger than {_mib(limit)}", fix="split it into smaller files")
    return data


def read_text_capped(path: str | Path, fix: str, limit: int = MAX_FILE_BYTES) -> str:
    """A capped UTF-8 text file (a TOML config, say)."""
    try:
        return read_capped(path, limit).decode("utf-8")
    except UnicodeDecodeError as e:
        raise InputError(path, f"is not UTF-8 text ({e})", fix=fix) from None


def gunzip_capped(data: bytes, source: str | Path, limit: int = MAX_EXPANDED_BYTES) -> bytes:
    """The expansion of gzip data (one or more members), refused as soon as it passes ``limit``.

    Raises:
        InputError: corrupt or truncated data, or an expansion beyond the limit.
    """
    out, rest = bytearray(), data
    try:
        while rest:
            member = zlib.decompressobj(16 + zlib.MAX_WBITS)
            while rest and not member.eof:
                out += member.decompress(rest, limit + 1 - len(out))
                if len(out) > limit:
                    raise InputError(source, f"expands beyond {_mib(limit)}", fix="split it into smaller files")
                rest = member.unconsumed_tail
            if not member.eof:
                raise InputError(source, "truncated gzip data", fix="regenerate or re-download it")
            rest = member.unused_data
            if rest[:2] != GZIP_MAGIC:
                break  # trailing zeros after the last member, as gzip(1) tolerates
    except zlib.error as e:
        raise InputError(source, f"corrupt gzip data ({e})", fix="regenerate or re-download it") from None
    return bytes(out)


def _mib(n: int) -> str:
    return f"{n / 2**20:.0f} MiB"
