"""The wire between a worker and the process of its isolated plug-in agent (``agent_host``).

Messages are JSON objects, one per frame of a ``multiprocessing.connection.Connection`` over a
socket pair: JSON, not pickle, because the worker must decode the agent's messages without
running code of the agent's choosing. NumPy arrays and tuples travel tagged (``pack``) so that
both sides see the same types and the same bits (float32 and float64 survive JSON exactly).
The two images of a step, rgb and depth, travel through one shared memory file instead
(``SharedImages``): a step then sends a few hundred bytes.

Both sides import this module; the agent's side may run another Python environment, so it
imports only the standard library and NumPy.
"""

from __future__ import annotations

import json
import mmap
import os
from multiprocessing.connection import Connection
from typing import Any

import numpy as np

MAX_MESSAGE_BYTES = 64 * 2**20  # [B] a larger frame from the agent is refused: it must not exhaust the worker
IMAGE_KEYS = ("rgb", "depth")  # the observations that go through shared memory
IMAGE_DTYPES = {"rgb": np.dtype(np.uint8), "depth": np.dtype(np.float32)}
NUMERIC_KINDS = "biuf"  # the dtypes an array may have on the wire: bool, int, uint, float


def pack(value: Any) -> Any:
    """A JSON-ready copy of value: arrays and tuples tagged, NumPy scalars as Python numbers."""
    if isinstance(value, np.ndarray):
        return {"$array": [value.dtype.str, list(value.shape), value.ravel().tolist()]}
    if isinstance(value, tuple):
        return {"$tuple": [pack(v) for v in value]}
    if isinstance(value, list):
        return [pack(v) for v in value]
    if isinstance(value, dict):
        return {str(k): pack(v) for k, v in value.items()}
    if isinstance(value, np.generic):
        return value.item()
    return value


def unpack(value: Any) -> Any:
    """The value ``pack`` made; an array of anything but numbers is a ValueError."""
    if isinstance(value, list):
        return [unpack(v) for v in value]
    if not isinstance(value, dict):
        return value
    if set(value) == {"$tuple"}:
        return tuple(unpack(v) for v in value["$tuple"])
    if set(value) == {"$array"}:
        dtype, shape, flat = value["$array"]
        dtype = np.dtype(str(dtype))
        if dtype.kind not in NUMERIC_KINDS:
            raise ValueError(f"arrays of {dtype} are not accepted")
        return np.array(flat, dtype).reshape([int(n) for n in shape])
    return {k: unpack(v) for k, v in value.items()}


def send(conn: Connection, message: dict[str, Any]) -> None:
    conn.send_bytes(json.dumps(message).encode())


def receive(conn: Connection) -> dict[str, Any]:
    """The next message; EOFError when the other side is gone, ValueError when it is not a
    JSON object (or longer than MAX_MESSAGE_BYTES, an OSError)."""
    message = json.loads(conn.recv_bytes(MAX_MESSAGE_BYTES))
    if not isinstance(message, dict):
        raise ValueError(f"expected a JSON object, got {type(message).__name__}")
    return message


class SharedImages:
    """The rgb and depth images of one observation in one shared memory file that both processes
    map: an anonymous ``memfd`` that the worker creates and hands to the agent's process when it
    starts it. It has no name, so no other process can open it, it cannot outlive the two, and
    no resource tracker has to clean it up (as one would a named ``multiprocessing`` segment,
    which Python before 3.13 registers with a tracker process in every process that opens it).
    """

    def __init__(self, fd: int):
        self.fd = fd
        self.shapes: dict[str, tuple[int, ...]] | None = None
        self.views: dict[str, np.ndarray] = {}
        self._map: mmap.mmap | None = None

    @classmethod
    def create(cls) -> SharedImages:
        return cls(os.memfd_create("sgolam-images"))  # close-on-exec: it goes only where passed

    @staticmethod
    def placement(shapes: dict[str, tuple[int, ...]]) -> tuple[dict[str, int], int]:
        """Each image's offset in the file (aligned to 8 bytes), and the file's size."""
        offsets, end = {}, 0
        for key in IMAGE_KEYS:
            offsets[key] = -(-end // 8) * 8
            end = offsets[key] + int(np.prod(shapes[key])) * IMAGE_DTYPES[key].itemsize
        return offsets, end

    def fits(self, observations: dict[str, Any]) -> bool:
        return self.shapes is not None and all(tuple(np.shape(observations[k])) == self.shapes[k] for k in IMAGE_KEYS)

    def resize(self, observations: dict[str, Any]) -> dict[str, list[int]]:
        """Size the file for these images and map it (the worker); returns the layout to send."""
        layout = {k: list(np.shape(observations[k])) for k in IMAGE_KEYS}
        os.ftruncate(self.fd, self.placement(self._shapes(layout))[1])
        self.map(layout)
        return layout

    def map(self, layout: dict[str, Any]) -> None:
        """Map the file as the images of a layout (``resize``'s)."""
        shapes = self._shapes(layout)
        offsets, size = self.placement(shapes)
        if os.fstat(self.fd).st_size < size:
            raise ValueError("the shared images file is smaller than its layout")
        self._unmap()
        self._map = mmap.mmap(self.fd, size)
        self.shapes = shapes
        self.views = {k: np.ndarray(shapes[k], IMAGE_DTYPES[k], self._map, offsets[k]) for k in IMAGE_KEYS}

    @staticmethod
    def _shapes(layout: dict[str, Any]) -> dict[str, tuple[int, ...]]:
        return {k: tuple(int(n) for n in layout[k]) for k in IMAGE_KEYS}

    def write(self, observations: dict[str, Any]) -> None:
        for key in IMAGE_KEYS:
            np.copyto(self.views[key], observations[key])

    def read(self) -> dict[str, np.ndarray]:
        """Copies of the images: the agent may keep them while the next step overwrites these."""
        return {key: view.copy() for key, view in self.views.items()}

    def _unmap(self) -> None:
        self.views = {}  # the views hold the map: they must go before it closes
        if self._map is not None:
            self._map.close()
            self._map = None

    def close(self) -> None:
        self._unmap()
        os.close(self.fd)
