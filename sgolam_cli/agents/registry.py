"""Agents by name: the built-in ones, or any class given as ``package.module:Class``."""

from __future__ import annotations

import importlib
from pathlib import Path
from typing import Any, Callable

from sgolam_cli.errors import InputError


def _random(config: Path | None) -> Any:
    from sgolam_cli.agents.baselines import RandomAgent

    return RandomAgent()


def _oracle(config: Path | None) -> Any:
    from sgolam_cli.agents.baselines import OracleAgent

    return OracleAgent()


def _sgolam(config: Path | None) -> Any:
    from sgolam_cli.agents.sgolam.agent import SGoLAMAgent

    return SGoLAMAgent(config if config is not None else "default")


def _sgolam_paper(config: Path | None) -> Any:
    from sgolam_cli.agents.sgolam.agent import SGoLAMAgent

    return SGoLAMAgent(config if config is not None else "paper")


BUILTIN: dict[str, Callable[[Path | None], Any]] = {
    "random": _random, "oracle": _oracle, "sgolam": _sgolam, "sgolam-paper": _sgolam_paper,
}


def available() -> list[str]:
    return sorted(BUILTIN)


def load_agent(spec: str, config: Path | None = None) -> Any:
    """An agent instance from a built-in name or ``package.module:Class``."""
    if spec in BUILTIN:
        agent = BUILTIN[spec](config)
    elif ":" in spec:
        module_name, _, cls_name = spec.partition(":")
        try:
            module = importlib.import_module(module_name)
        except Exception as e:  # an import of user code can fail in any way
            raise InputError("--agent", f"cannot import {module_name!r}: {type(e).__name__}: {e}",
                             fix="check the module path and that it is importable from here") from None
        cls = getattr(module, cls_name, None)
        if cls is None:
            raise InputError("--agent", f"module {module_name!r} has no {cls_name!r}")
        try:
            agent = cls(config) if config is not None else cls()
        except Exception as e:
            raise InputError("--agent", f"{spec} could not be created: {type(e).__name__}: {e}") from None
    else:
        raise InputError("--agent", f"unknown agent {spec!r}",
                         fix="use one of " + ", ".join(available()) + " or package.module:Class")
    for method in ("reset", "act"):
        if not callable(getattr(agent, method, None)):
            raise InputError("--agent", f"{spec} has no {method}() method",
                             fix="implement reset(task_info) and act(observations) -> action")
    return agent
