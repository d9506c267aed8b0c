"""`sgolam verify --rerun N`: the run's own agent, run again, chooses the stored actions; a run
whose actions were not its agent's fails; a plug-in is re-run only when the user names it."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pandas as pd
import pytest

from sgolam_cli.errors import InputError
from sgolam_cli.eval.evaluate import EvalRequest, execute, prepare
from sgolam_cli.eval.verify import verify_run
from sgolam_cli.eval.runfolder.stamp import VERIFIED_FILE
from tests.eval.helpers import two_rooms_world


@pytest.fixture(scope="module")
def world(tmp_path_factory) -> Path:
    world = two_rooms_world(tmp_path_factory.mktemp("world"), 2)
    for agent in ("random", "oracle"):
        execute(prepare(EvalRequest(world / "eps.json", agent, world / agent, world / "scenes")))
    return world


def test_the_runs_agent_chooses_its_stored_actions_again(world):
    result = verify_run(world / "random", rerun=2)
    assert result.mismatches == []
    assert any(n.startswith("re-ran random on 2 episode(s) (t-0000, t-0001): it chose every stored action")
               for n in result.notes)


def test_a_run_whose_actions_are_another_agents_fails(world, tmp_path):
    """The oracle's run relabelled as the random agent's: every row follows from its actions, so
    verify alone passes it; re-running the random agent shows the actions are not its."""
    forged = tmp_path / "forged"
    shutil.copytree(world / "oracle", forged)
    meta = json.loads((forged / "run.json").read_text())
    (forged / "run.json").write_text(json.dumps({**meta, "agent": "random", "privileged": False,
                                                 "agent_config_text": "", "agent_config_sha256": ""}))
    rows = [json.loads(line) for line in (forged / "results.jsonl").read_text().splitlines()]
    (forged / "results.jsonl").write_text("".join(json.dumps({**r, "agent": "random"}, sort_keys=True) + "\n"
                                                  for r in rows))
    episodes = pd.read_csv(forged / "episodes.csv", keep_default_na=False)
    episodes["agent"] = "random"
    episodes.to_csv(forged / "episodes.csv", index=False, float_format="%.6f")
    assert verify_run(forged).mismatches == []
    result = verify_run(forged, rerun=1)
    assert len(result.mismatches) == 1 and "the stored actions are not this agent's" in result.mismatches[0]
    assert not (forged / VERIFIED_FILE).exists()


def test_a_run_whose_agent_was_told_the_episodes_seed_is_not_rerun(world, tmp_path):
    """A run of an older sgolam (no agent_seed in run.json) told its agent the episode's seed: the
    random agent re-run now draws from another seed, so a mismatch would be no forgery."""
    older = tmp_path / "older"
    shutil.copytree(world / "random", older)
    meta = json.loads((older / "run.json").read_text())
    assert meta.pop("agent_seed") == "sha256 1"
    (older / "run.json").write_text(json.dumps(meta))
    with pytest.raises(InputError, match=r"--rerun: the run told its agent other seeds \(episode seed\) than this "
                                         r"sgolam tells \(sha256 1\)"):
        verify_run(older, rerun=1)
    assert verify_run(older).mismatches == []  # its rows still follow from its actions


def test_a_plugin_is_rerun_only_when_named_and_only_as_the_runs(world, tmp_path):
    received = tmp_path / "received"
    shutil.copytree(world / "random", received)
    meta = json.loads((received / "run.json").read_text())
    (received / "run.json").write_text(json.dumps({**meta, "agent": "runpy:run_path"}))
    with pytest.raises(InputError, match=r"--rerun: the run's agent 'runpy:run_path' is a plug-in, never imported"):
        verify_run(received, rerun=1)
    with pytest.raises(InputError, match=r"--agent: 'random' is not the run's agent 'runpy:run_path'"):
        verify_run(received, rerun=1, agent="random")
