"""Reading a JSON document from a user's file, with errors that name the file and a fix."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from sgolam_cli.errors import InputError


def read_json(path: str | Path, fix: str) -> Any:
    """The parsed document; InputError when the file is missing, a folder, or not JSON."""
    path = Path(path)
    try:
        return json.loads(path.read_text())
    except FileNotFoundError:
        raise InputError(path, "file not found", fix="check the path") from None
    except IsADirectoryError:
        raise InputError(path, "is a folder, not a file", fix="check the path") from None
    except (json.JSONDecodeError, UnicodeDecodeError) as e:
        raise InputError(path, f"not valid JSON ({e})", fix=fix) from None
