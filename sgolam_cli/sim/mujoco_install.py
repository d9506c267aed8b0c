"""A MuJoCo installation broken by mixing its 3.x and 4.x packages, named before anything loads it.

MuJoCo 4 ships its bindings as ``mujoco-core``; ``mujoco`` became a metapackage on top of it.
Both write the same ``mujoco/`` package, so installing mujoco-core 4 into an environment that
holds mujoco 3 (as ``pip install sgolam`` does there) leaves 3.x's Python files beside 4.x's
library: ``import mujoco`` then fails to load ``libmujoco.so.3.x``, which would otherwise be
reported as a broken OpenGL.
"""

from __future__ import annotations

from collections.abc import Callable
from importlib import metadata

from sgolam_cli.errors import SgolamError


class MujocoInstallError(SgolamError):
    """The environment holds MuJoCo packages of two majors: says how to repair it."""


def _installed(name: str) -> str | None:
    try:
        return metadata.version(name)
    except metadata.PackageNotFoundError:
        return None


def mixed_install(version: Callable[[str], str | None] = _installed) -> str:
    """The problem with this environment's MuJoCo packages, or '' when there is none.

    Args:
        version: a distribution's installed version, or None (importlib.metadata's).
    """
    core, legacy = version("mujoco-core"), version("mujoco")
    if core is None or legacy is None or legacy.split(".")[0] == core.split(".")[0]:
        return ""
    return (f"this environment holds mujoco {legacy} and mujoco-core {core}, which overwrite each other's "
            "files (import mujoco then loads the wrong library): run `pip uninstall -y mujoco mujoco-core` "
            f"then `pip install \"mujoco-core=={core}\"`, or `make setup` in a fresh virtual environment")


def check_mujoco_install() -> None:
    """Raises MujocoInstallError when the MuJoCo packages are of two majors."""
    problem = mixed_install()
    if problem:
        raise MujocoInstallError(problem)
