"""`sgolam verify --rerun N`: the run's own agent, run again on N of its episodes, must choose the
stored actions.

verify shows that a run's rows follow from its stored actions; it cannot show that the agent
chose them. For a deterministic agent (the built-in ones are, and so is any plug-in that draws
its randomness from ``TaskInfo.seed``), running it again with the same code, config, seeds,
scenes and noise key gives the same actions, so a stored action sequence that the agent does not
choose again was not the agent's. Each episode is replayed with rendering, the stored actions
driving it and the agent fed the same observations alongside (``replay.ReplayAgent``): the
first step where the agent chooses otherwise is reported.

The agent is code: a built-in one is rebuilt from run.json's name and config (as ``show`` does);
a plug-in only when the user names it (``--agent``, which must be the run's), whose code found
here must hash as run.json recorded, and it runs in the sandbox.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from sgolam_cli.agents.registry import plugin_code
from sgolam_cli.errors import InputError
from sgolam_cli.eval.isolation.agent_proxy import close_agent, is_plugin
from sgolam_cli.eval.replay import ReplayAgent, ShownAgent, decode_actions, load_run_agent
from sgolam_cli.eval.runfolder.folder import agent_seed_rule
from sgolam_cli.eval.runner import EpisodeRunner, RunSpec
from sgolam_cli.task.noise_seeds import AGENT_SEED_RULE
from sgolam_cli.world.dataset.episodes import Episode

SAMPLE_SEED = 0  # which episodes are re-run: the same ones every time, for the same run


def check_rerunnable(meta: dict[str, Any], named: str | None) -> ShownAgent | None:
    """The agent to re-run, as ``replay.load_run_agent`` takes it: None for the run's built-in
    agent; a plug-in only when ``named`` is the run's own and its code here is the run's.

    Raises:
        InputError: a plug-in not named, named otherwise, or whose code differs from run.json's;
            a run whose agents were told their seeds by another rule.
    """
    agent = meta["agent"]
    if agent_seed_rule(meta) != AGENT_SEED_RULE:
        raise InputError("--rerun", f"the run told its agent other seeds ({agent_seed_rule(meta)}) than this sgolam "
                         f"tells ({AGENT_SEED_RULE}): an agent that draws random numbers would choose otherwise",
                         fix="re-run it with the sgolam version that made the run")
    if named is not None and named != agent:
        raise InputError("--agent", f"{named!r:.60} is not the run's agent {agent!r:.60}",
                         fix="name the run's own agent: re-running another proves nothing about the run")
    if not is_plugin(agent):
        return None
    if named is None:
        raise InputError("--rerun", f"the run's agent {agent!r:.60} is a plug-in, never imported from a run folder",
                         fix=f"name it to re-run it: --agent {agent}")
    recorded = (meta.get("agent_code") or {}).get("sha256")
    here = (plugin_code(agent) or {}).get("sha256")
    if recorded and here != recorded:
        raise InputError("--agent", f"the code of {agent} here is not the run's (its sha256 differs from run.json's)",
                         fix="re-run with the plug-in's code as it was for the run")
    return ShownAgent(agent)


def sampled(count: int, total: int) -> list[int]:
    """``count`` of ``total`` positions, drawn without repeats from a fixed seed, in order."""
    rng = np.random.default_rng(SAMPLE_SEED)
    return sorted(rng.choice(total, size=min(count, total), replace=False).tolist())


def rerun_differences(meta: dict[str, Any], spec: RunSpec, rows: list[tuple[dict[str, Any], Episode]],
                      named: ShownAgent | None) -> list[str]:
    """One line per re-run episode whose agent does not choose its stored actions again."""
    found = []
    runner = EpisodeRunner(spec, render=True)
    try:
        for row, episode in rows:
            agent = load_run_agent(meta, named)
            replaying = ReplayAgent(decode_actions(row["actions"]), agent)
            try:
                outcome = runner.run(row["index"], episode, agent=replaying)
            finally:
                close_agent(agent)
            if outcome.error and row.get("end_reason") != "error":
                found.append(f"{episode.episode_id}: the re-run failed: {outcome.error.strip().splitlines()[-1]}")
            elif replaying.diverged_at is not None:
                found.append(f"{episode.episode_id}: the re-run agent chose another action than the stored one at "
                             f"step {replaying.diverged_at}: the stored actions are not this agent's")
    finally:
        runner.close()
    return found
