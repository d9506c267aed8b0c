"""JSON documents in users' files, plain or gzip-compressed: reading within the size caps of
``user_files`` with errors that name the file and a fix, and byte-stable writing (the same
document always gives the same bytes)."""

from __future__ import annotations

import gzip
import json
from pathlib import Path
from typing import Any

from sgolam_cli.errors import InputError
from sgolam_cli.user_files import GZIP_MAGIC, gunzip_capped, read_capped


def read_json_file(path: str | Path, fix: str, follow: bool = True) -> tuple[bytes, Any]:
    """The file's bytes (for hashing) and the document they hold, gunzipped when compressed;
    with ``follow`` False a symbolic link is refused (``user_files.read_capped``).

    Raises:
        InputError: the file is missing, not a regular file, over the size caps, corrupt gzip or
            not JSON; ``fix`` says what to do about the last.
    """
    path = Path(path)
    raw = read_capped(path, follow=follow)
    try:
        doc = json.loads(gunzip_capped(raw, path) if raw[:2] == GZIP_MAGIC else raw)
    except ValueError as e:  # a JSON, UTF-8 or integer error (an int of over 4300 digits)
        raise InputError(path, f"not valid JSON ({e})", fix=fix) from None
    except RecursionError:
        raise InputError(path, "nested too deeply to be a document of ours", fix=fix) from None
    return raw, doc


def read_json(path: str | Path, fix: str, follow: bool = True) -> Any:
    """The parsed document of a JSON file (plain or gzip-compressed)."""
    return read_json_file(path, fix, follow)[1]


def write_json(doc: Any, path: str | Path) -> Path:
    """Writes a JSON document, gzip-compressed when the name ends in .gz, with no timestamp in
    the gzip header, so the same document gives the same bytes."""
    text = json.dumps(doc, indent=1) + "\n"
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    if path.name.endswith(".gz"):
        with open(path, "wb") as raw, gzip.GzipFile(fileobj=raw, mode="wb", mtime=0, filename="") as f:
            f.write(text.encode())
    else:
        path.write_text(text)
    return path
