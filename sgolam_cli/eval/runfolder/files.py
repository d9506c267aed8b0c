"""Writing a run folder's files: whole or not at all, and never through a symbolic link.

A run folder may come from someone else, and whoever made it could leave links in it: a
``verified.json.part`` or a ``topdown/`` that points elsewhere would have the evaluator write
(or delete) outside the folder. So every write here works from an open descriptor of the
folder: subfolders are opened with ``O_NOFOLLOW | O_DIRECTORY``, the temporary file is created
fresh (``O_EXCL | O_NOFOLLOW``, an old one unlinked first: unlinking a link removes the link,
not its target), and the rename into place replaces a link rather than following it.
"""

from __future__ import annotations

import os
from pathlib import Path

from sgolam_cli.errors import InputError
from sgolam_cli.user_files import open_nofollow

PART = ".part"  # the suffix of a file being written


class WriteFailed(InputError):
    """A file of the run folder could not be written (a full disk, say): bad input, as a folder
    that cannot be written is; a run stops on it, and ``--resume`` finishes it once the cause is
    gone (``evaluate.execute`` says so)."""

    def __init__(self, path: Path, error: OSError):
        self.path, self.strerror = Path(path), error.strerror or str(error)
        super().__init__(path, f"cannot be written ({self.strerror})", fix="free some disk space or choose another folder")


def open_folder(folder: Path, parts: tuple[str, ...] = (), make: bool = False) -> int:
    """A descriptor of folder/parts[0]/parts[1]/..., each part a real folder (made if ``make``),
    none a link. ``folder`` itself is the user's to choose, a link included.

    Raises:
        InputError: a part is a symbolic link; OSError: another failure.
    """
    fd = os.open(folder, os.O_RDONLY | os.O_DIRECTORY)
    where = Path(folder)
    try:
        for part in parts:
            where = where / part
            if make:
                try:
                    os.mkdir(part, dir_fd=fd)
                except FileExistsError:
                    pass
            sub = open_nofollow(part, os.O_RDONLY | os.O_DIRECTORY, dir_fd=fd, shown=where)
            os.close(fd)
            fd = sub
    except BaseException:
        os.close(fd)
        raise
    return fd


def write_in(folder: Path, name: str, data: bytes) -> None:
    """Write folder/name (``name`` may hold subfolders: "topdown/x.png") whole or not at all,
    following no link inside ``folder``, which is made if need be.

    Raises:
        InputError: a link where the file's folders are; WriteFailed: it could not be written.
    """
    *parts, leaf = name.split("/")
    path, part = Path(folder) / name, leaf + PART
    try:
        Path(folder).mkdir(parents=True, exist_ok=True)
        fd = open_folder(Path(folder), tuple(parts), make=True)
    except OSError as e:
        raise WriteFailed(path, e) from None
    try:
        try:
            os.unlink(part, dir_fd=fd)  # a leftover, or a link planted there: the link goes, not its target
        except FileNotFoundError:
            pass
        with open(path.with_name(part), "wb", opener=_fresh(fd)) as f:
            f.write(data)
        os.replace(part, leaf, src_dir_fd=fd, dst_dir_fd=fd)
    except OSError as e:
        try:
            os.unlink(part, dir_fd=fd)
        except OSError:
            pass
        raise WriteFailed(path, e) from None
    finally:
        os.close(fd)


def _fresh(dir_fd: int):
    """An ``open`` opener that creates a new file (never an existing one, nor a link) in dir_fd."""
    return lambda path, flags: open_nofollow(Path(path).name, os.O_WRONLY | os.O_CREAT | os.O_EXCL, dir_fd=dir_fd,
                                             shown=path)


def write_file(path: Path, data: bytes) -> None:
    """Write a whole file or nothing (``write_in``), making its folder if need be."""
    write_in(Path(path).parent, Path(path).name, data)
