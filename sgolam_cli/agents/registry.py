"""Agents by name: the built-in ones, any class given as ``package.module:Class``, or a
Gymnasium-style policy given as ``gym:package.module:policy``."""

from __future__ import annotations

import hashlib
import importlib
import os
import sys
from pathlib import Path
from typing import Any, Callable

from sgolam_cli.errors import InputError
from sgolam_cli.field_reader import is_number
from sgolam_cli.user_files import MAX_CONFIG_BYTES, read_capped, read_text_capped


def _random(config: Path | None) -> Any:
    from sgolam_cli.agents.baselines import RandomAgent

    return RandomAgent()


def _oracle(config: Path | None) -> Any:
    from sgolam_cli.agents.baselines import OracleAgent

    if config is None:
        return OracleAgent()
    import tomllib

    try:
        values = tomllib.loads(read_text_capped(config, fix="save it as UTF-8 TOML", limit=MAX_CONFIG_BYTES))
    except tomllib.TOMLDecodeError as e:
        raise InputError(config, f"not a readable TOML file ({e})", fix="e.g. found_distance = 0.5") from None
    unknown = set(values) - {"found_distance"}
    distance = values.get("found_distance", OracleAgent().found_distance)
    if unknown or not is_number(distance, 0, 1.5):
        raise InputError(config, f"oracle options {values!r:.60} are not valid", field="found_distance",
                         fix="the oracle takes one option, found_distance, in [0, 1.5] m")
    return OracleAgent(float(distance))


SGOLAM_CONFIGS = {"sgolam": "default", "sgolam-paper": "paper"}  # the named configuration each loads


def _sgolam(config: Path | None) -> Any:
    from sgolam_cli.agents.sgolam.agent import SGoLAMAgent

    return SGoLAMAgent(config if config is not None else SGOLAM_CONFIGS["sgolam"])


def _sgolam_paper(config: Path | None) -> Any:
    from sgolam_cli.agents.sgolam.agent import SGoLAMAgent

    return SGoLAMAgent(config if config is not None else SGOLAM_CONFIGS["sgolam-paper"])


LEARNED = ("nomap", "projneural")  # MultiON's learned baselines, trained by imitation: shipped weights


def _learned(spec: str) -> Callable[[Path | None], Any]:
    def create(config: Path | None) -> Any:
        from sgolam_cli.agents.learned.agent import open_learned

        return open_learned(spec, config)

    return create


BUILTIN: dict[str, Callable[[Path | None], Any]] = {
    "random": _random, "oracle": _oracle, "sgolam": _sgolam, "sgolam-paper": _sgolam_paper,
    **{name: _learned(name) for name in LEARNED},
}


def available() -> list[str]:
    return sorted(BUILTIN)


def config_text(spec: str, config: Path | None = None) -> str:
    """The configuration an agent runs with, as text, for run.json: the config file's text, else
    a built-in agent's own (SGoLAM's named TOML file, the oracle's options as the TOML its config
    file takes, a learned agent's weights file: its sha256 and its config); "" for an agent
    that has none. Recorded always, so that a later change of a
    built-in default stands out against every run made before it."""
    if spec in LEARNED:
        from sgolam_cli.agents.learned.agent import learned_config_text

        return learned_config_text(spec, config)
    if config is not None:
        return read_text_capped(config, fix="save the agent config as UTF-8 text")
    if spec in SGOLAM_CONFIGS:
        from sgolam_cli.agents.sgolam.config import CONFIG_DIR

        return (CONFIG_DIR / f"{SGOLAM_CONFIGS[spec]}.toml").read_text()
    if spec == "oracle":
        from sgolam_cli.agents.baselines import OracleAgent

        return f"found_distance = {OracleAgent().found_distance!r}\n"
    return ""


GYM_PREFIX = "gym:"  # gym:module:attribute is a Gymnasium-style policy (agents/gym_policy.py)


def load_agent(spec: str, config: Path | None = None) -> Any:
    """An agent instance from a built-in name, ``package.module:Class`` or ``gym:module:policy``.

    Modules are imported with the current folder on ``sys.path`` (as ``python -m`` has it), so
    ``examples.my_agent:MyAgent`` works from a checkout's root.
    """
    if spec in BUILTIN:
        agent = BUILTIN[spec](config)
    elif spec.startswith(GYM_PREFIX) and ":" in spec[len(GYM_PREFIX):]:
        from sgolam_cli.agents.gym_policy import GymPolicyAgent

        target = _import_attribute(spec[len(GYM_PREFIX):])
        policy = _create(spec, target, config) if isinstance(target, type) else target
        if not callable(policy):
            raise InputError("--agent", f"{spec} is a {type(policy).__name__}, not a callable policy",
                             fix="give a function observation -> action, or a class with __call__")
        agent = GymPolicyAgent(policy)
    elif ":" in spec:
        agent = _create(spec, _import_attribute(spec), config)
    else:
        raise InputError("--agent", f"unknown agent {spec!r}",
                         fix="use one of " + ", ".join(available()) + ", package.module:Class or gym:module:policy")
    for method in ("reset", "act"):
        if not callable(getattr(agent, method, None)):
            raise InputError("--agent", f"{spec} has no {method}() method",
                             fix="implement reset(task_info) and act(observations) -> action")
    return agent


MAX_CODE_FILES = 10_000  # Python files of a plug-in's package, hashed for run.json
MAX_CODE_BYTES = 256 * 2**20


def plugin_location(spec: str) -> tuple[str, list[Path]] | None:
    """A plug-in's top-level package (or module) name and where its code is: the package's
    folders, or its one file; found without importing anything. None for a built-in agent, or a
    module not found from here (one of another interpreter's, ``--agent-python``, or built in)."""
    if spec in BUILTIN or ":" not in spec:
        return None
    from importlib.machinery import PathFinder

    module = spec[len(GYM_PREFIX):] if spec.startswith(GYM_PREFIX) else spec
    top = module.partition(":")[0].split(".")[0]
    found = PathFinder.find_spec(top, [os.getcwd(), *sys.path])
    if found is None:
        return None
    if found.submodule_search_locations:
        return top, [Path(p) for p in found.submodule_search_locations]
    if found.origin and found.has_location:
        return top, [Path(found.origin)]
    return None


def plugin_code(spec: str) -> dict[str, Any] | None:
    """What a plug-in's code is, for run.json: the sha256 of the Python source of its module's
    top-level package (every .py file under it, by relative name) or of its one file
    (``plugin_location``); None for a built-in agent, {} for a module not found from here.

    Raises:
        InputError: the package holds more than MAX_CODE_FILES files or MAX_CODE_BYTES.
    """
    if spec in BUILTIN:
        return None
    located = plugin_location(spec)
    if located is None:
        return {}
    top, paths = located
    if paths[0].is_dir():
        files = sorted((f.relative_to(folder).as_posix(), f) for folder in paths for f in folder.rglob("*.py")
                       if "__pycache__" not in f.parts)
    else:
        files = [(paths[0].name, paths[0])]
    where = str(paths[0])
    if len(files) > MAX_CODE_FILES or sum(f.stat().st_size for _, f in files) > MAX_CODE_BYTES:
        raise InputError("--agent", f"{top}'s package holds more than {MAX_CODE_FILES} Python files or "
                         f"{MAX_CODE_BYTES // 2**20} MiB", fix="put the agent in a package of its own")
    digest = hashlib.sha256()
    for name, f in files:
        data = read_capped(f, MAX_CODE_BYTES)
        digest.update(f"{name}\0{len(data)}\0".encode() + data)
    return {"package": top, "path": where, "files": len(files), "sha256": digest.hexdigest()}


def _import_attribute(spec: str) -> Any:
    """The object named by ``module:attribute``, imported with the current folder importable."""
    module_name, _, name = spec.partition(":")
    cwd = os.getcwd()
    if cwd not in sys.path and "" not in sys.path:
        sys.path.insert(0, cwd)
    try:
        module = importlib.import_module(module_name)
    except Exception as e:  # an import of user code can fail in any way
        raise InputError("--agent", f"cannot import {module_name!r}: {type(e).__name__}: {e}",
                         fix="check the module path and that it is importable from here") from None
    target = getattr(module, name, None)
    if target is None:
        raise InputError("--agent", f"module {module_name!r} has no {name!r}")
    return target


def _create(spec: str, factory: Any, config: Path | None) -> Any:
    """factory(config), or factory() without a config, with creation errors as bad input."""
    try:
        return factory(config) if config is not None else factory()
    except Exception as e:
        raise InputError("--agent", f"{spec} could not be created: {type(e).__name__}: {e}") from None
