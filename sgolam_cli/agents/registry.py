"""Agents by name: the built-in ones, any class given as ``package.module:Class``, or a
Gymnasium-style policy given as ``gym:package.module:policy``."""

from __future__ import annotations

import importlib
import os
import sys
from pathlib import Path
from typing import Any, Callable

from sgolam_cli.errors import InputError
from sgolam_cli.user_files import MAX_CONFIG_BYTES, read_text_capped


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
    if unknown or isinstance(distance, bool) or not isinstance(distance, (int, float)) or not 0 <= distance <= 1.5:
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
