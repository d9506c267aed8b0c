"""One BLAS thread for the learned agents' small products. numpy's OpenBLAS splits even a
225 x 256 x 32 product over every core, and on a busy machine the threads wait for each other:
a NoMap step took 85 ms so, and 2 ms on one thread. OpenBLAS's thread-local setting changes
the calling thread only, and the agent puts the old value back after each step."""

from __future__ import annotations

import ctypes
from contextlib import contextmanager
from pathlib import Path
from typing import Iterator

import numpy as np

_SETTER = "openblas_set_num_threads_local"  # OpenBLAS >= 0.3.27: returns the previous count


def _find_setter():
    """numpy's bundled OpenBLAS's setter, or None (another BLAS, or an older OpenBLAS)."""
    root = Path(np.__file__).resolve().parent
    for library in sorted([*root.parent.glob("numpy.libs/*openblas*"), *root.glob(".dylibs/*openblas*")]):
        try:
            setter = getattr(ctypes.CDLL(str(library)), _SETTER)
        except (OSError, AttributeError):
            continue
        setter.argtypes, setter.restype = [ctypes.c_int], ctypes.c_int
        return setter
    return None


SETTER = _find_setter()


@contextmanager
def one_blas_thread() -> Iterator[None]:
    if SETTER is None:
        yield
        return
    previous = SETTER(1)
    try:
        yield
    finally:
        SETTER(previous)
