"""GL contexts for renderers: one kept for the next renderer when one closes, and what it runs on.

A worker closes a scene's renderer and opens the next scene's. In a fresh context, MuJoCo's
``MjrContext`` (uploading the scene to GL) takes 100-600 ms on llvmpipe, in a context that
rendered before 3-10 ms (``benchmarks/scene_start.py``), so :func:`release` keeps the last
closed context and :func:`acquire` hands it to the next renderer of the same size. Live renderers
never share a context. A kept context belongs to the process that made it (a fork copies the
pointer, not the context) and is freed at exit (OSMesa complains about one left over).

:func:`describe` reads ``GL_VENDOR``, ``GL_RENDERER`` and ``GL_VERSION`` of the current context
(through the GL library PyOpenGL loaded for the platform), so a run can say whether a GPU drew it.
"""

from __future__ import annotations

import atexit
import ctypes
import os
import sys
from typing import Any

from sgolam_cli.sim.gl_backend import context_class

GL_STRINGS = {"vendor": 0x1F00, "renderer": 0x1F01, "version": 0x1F02}  # GL_VENDOR, GL_RENDERER, GL_VERSION

_kept: tuple[Any, tuple[int, int], int] | None = None  # (context, (width, height), pid)
_exiting = False  # set at exit, after which a released context is freed at once


def acquire(width: int, height: int) -> Any:
    """A current GL context of this size: the one kept, if it fits, else a new one."""
    global _kept
    kept, _kept = _kept, None
    if kept is not None and kept[2] == os.getpid():
        context, size, _ = kept
        if size == (width, height):
            context.make_current()
            return context
        context.free()
    context = context_class()(width, height)
    context.make_current()
    return context


def release(context: Any, width: int, height: int) -> None:
    """Keeps a renderer's context of this size (its GL objects freed) for the next renderer,
    freeing the one kept before."""
    global _kept
    if _exiting or sys.is_finalizing():  # nobody renders again: free it now
        context.free()
        return
    previous, _kept = _kept, (context, (width, height), os.getpid())
    if previous is not None and previous[2] == os.getpid():
        previous[0].free()


@atexit.register
def _free_kept() -> None:
    global _kept, _exiting
    _exiting = True
    kept, _kept = _kept, None
    if kept is not None and kept[2] == os.getpid():
        try:
            kept[0].free()
        except Exception:  # the GL modules may be torn down already
            pass


def describe() -> dict[str, str]:
    """GL_VENDOR, GL_RENDERER and GL_VERSION of the current context ('' where they cannot be read,
    as with a GLFW context, which PyOpenGL did not load)."""
    try:
        gl = sys.modules["OpenGL.platform"].PLATFORM.GL  # the library mujoco's context loaded
        get_string = gl["glGetString"]  # a fresh function object: PyOpenGL's own keeps its types
    except (KeyError, AttributeError, OSError):
        return dict.fromkeys(GL_STRINGS, "")
    get_string.restype, get_string.argtypes = ctypes.c_char_p, [ctypes.c_uint]
    return {name: (get_string(code) or b"").decode(errors="replace") for name, code in GL_STRINGS.items()}
