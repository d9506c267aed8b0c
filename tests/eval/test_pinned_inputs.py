"""A run pins what it ran on: run.json records a hash of every scene (layout, scene.xml and the
files it names) and of a plug-in's code; verify refuses to replay on other scenes, and resume
refuses other scenes, other plug-in code or another privilege, naming which."""

from __future__ import annotations

import dataclasses
import json
import shutil
from pathlib import Path

import pytest

from sgolam_cli.errors import InputError
from sgolam_cli.eval.isolation.agent_proxy import Isolation
from sgolam_cli.eval.evaluate import EvalRequest, execute, prepare
from sgolam_cli.eval.selection import Selection
from sgolam_cli.eval.verify import verify_run
from sgolam_cli.eval.runfolder.stamp import VERIFIED_FILE
from sgolam_cli.world.scene_store import scene_sha256
from tests.eval.helpers import two_rooms_world

FIRST = Selection(limit=1)  # one episode: a short run to resume
AGENT = '''import os
from sgolam_cli.agents.base import FOUND, MOVE_FORWARD, TURN_LEFT


class Walker:
    uses_ground_truth = os.environ.get("SGOLAM_AGENT_TEST_PRIVILEGED") == "1"

    def reset(self, task_info, ground_truth=None):
        self.steps = 0

    def act(self, observations):
        self.steps += 1
        return FOUND if self.steps > 20 else (TURN_LEFT if observations["collided"] else MOVE_FORWARD)
'''


@pytest.fixture(scope="module")
def world(tmp_path_factory) -> Path:
    return two_rooms_world(tmp_path_factory.mktemp("world"), 2)


@pytest.fixture
def plugin(tmp_path, monkeypatch) -> Path:
    """A plug-in package of its own, trustwalker.agent:Walker, importable from the current folder."""
    package = tmp_path / "code" / "trustwalker"
    package.mkdir(parents=True)
    (package / "__init__.py").write_text("")
    (package / "agent.py").write_text(AGENT)
    monkeypatch.chdir(tmp_path / "code")
    monkeypatch.syspath_prepend(str(tmp_path / "code"))
    return package


def request(world: Path, out: Path, agent: str = "oracle", **options) -> EvalRequest:
    return EvalRequest(world / "eps.json", agent, out, world / "scenes", **options)


def test_run_json_records_each_scene_and_the_plugins_code(world, plugin, tmp_path):
    req = request(world, tmp_path / "run", "trustwalker.agent:Walker")
    execute(prepare(req))
    meta = json.loads((req.out_dir / "run.json").read_text())
    assert meta["scenes_sha256"] == {"t/two_rooms": scene_sha256(world / "scenes", "t/two_rooms")}
    assert meta["agent_code"]["package"] == "trustwalker" and meta["agent_code"]["files"] == 2
    assert len(meta["agent_code"]["sha256"]) == 64


def test_verify_refuses_to_replay_on_scenes_other_than_the_runs(world, tmp_path):
    req = request(world, tmp_path / "run")
    execute(prepare(req))
    assert verify_run(req.out_dir).mismatches == []
    other = tmp_path / "other_scenes"
    shutil.copytree(world / "scenes", other)
    layout = other / "t" / "two_rooms" / "layout.json"
    doc = json.loads(layout.read_text())
    doc["walls"] = []  # the attack: the same house without its walls
    layout.write_text(json.dumps(doc))
    result = verify_run(req.out_dir, root=other)
    assert result.mismatches == [f"scene t/two_rooms: its files under {other} differ from those the run used "
                                 "(sha256 in run.json)"]
    assert result.episodes == 0 and not (req.out_dir / VERIFIED_FILE).exists()


def test_verify_says_when_it_trusts_the_scenes_run_json_names(world, tmp_path):
    req = request(world, tmp_path / "run")
    execute(prepare(req))
    assert any("pass --root with your own copy of the scenes" in n for n in verify_run(req.out_dir).notes)
    assert not any("--root" in n for n in verify_run(req.out_dir, root=world / "scenes").notes)


def test_resume_refuses_changed_scene_files_naming_the_scene(world, tmp_path):
    scenes = tmp_path / "scenes"
    shutil.copytree(world / "scenes", scenes)
    req = dataclasses.replace(request(world, tmp_path / "run", selection=FIRST), root=scenes)
    execute(prepare(req))
    xml = scenes / "t" / "two_rooms" / "scene.xml"
    xml.write_text(xml.read_text().replace("</mujoco>", "<!-- edited --></mujoco>"))
    with pytest.raises(InputError, match=r"cannot resume: the files of scene t/two_rooms changed"):
        prepare(dataclasses.replace(req, resume=True))


def test_resume_refuses_a_run_whose_agents_were_told_the_episodes_seed(world, tmp_path):
    """An older sgolam told agents the episode's seed: resuming its run now would mix two seeds."""
    req = request(world, tmp_path / "run", "random", selection=FIRST)
    execute(prepare(req))
    meta = json.loads((req.out_dir / "run.json").read_text())
    del meta["agent_seed"]
    (req.out_dir / "run.json").write_text(json.dumps(meta))
    with pytest.raises(InputError, match=r"cannot resume: the agents' seeds \(episode seed -> sha256 1\) changed"):
        prepare(dataclasses.replace(req, resume=True))


@pytest.mark.parametrize("older", ["track without the goal sensor", "no track"])
def test_resume_refuses_a_run_whose_agents_were_handed_the_goal_list(world, tmp_path, older):
    """An older sgolam handed every agent the goal list and our ids: resuming its run now would
    mix runs of two goal sensors."""
    req = request(world, tmp_path / "run", "random", selection=FIRST)
    execute(prepare(req))
    meta = json.loads((req.out_dir / "run.json").read_text())
    assert meta["track"]["goal_sensor"] == "multiobjectgoal"
    if older == "no track":
        del meta["track"]
    else:
        del meta["track"]["goal_sensor"]
    (req.out_dir / "run.json").write_text(json.dumps(meta))
    with pytest.raises(InputError, match=r"cannot resume: the goal sensor \(goal_list -> multiobjectgoal\) changed"):
        prepare(dataclasses.replace(req, resume=True))


def test_resume_refuses_changed_plugin_code(world, plugin, tmp_path):
    req = request(world, tmp_path / "run", "trustwalker.agent:Walker", selection=FIRST)
    execute(prepare(req))
    (plugin / "agent.py").write_text(AGENT.replace("> 20", "> 30"))
    with pytest.raises(InputError, match=r"cannot resume: plug-in code changed"):
        prepare(dataclasses.replace(req, resume=True))


def test_resume_keeps_the_privileged_mark(world, plugin, tmp_path, monkeypatch):
    req = request(world, tmp_path / "run", "trustwalker.agent:Walker", selection=FIRST)
    execute(prepare(req))
    monkeypatch.setenv("SGOLAM_AGENT_TEST_PRIVILEGED", "1")  # the same code, now asking for the ground truth
    resumed = dataclasses.replace(req, resume=True, isolation=Isolation(allow_privileged=True))
    with pytest.raises(InputError, match=r"cannot resume: privileged channel \(--allow-privileged\) changed"):
        prepare(resumed)
    assert json.loads((req.out_dir / "run.json").read_text())["privileged"] is False


def test_a_run_outside_the_sandbox_says_so_in_run_json_and_on_the_leaderboard(world, plugin, tmp_path):
    from sgolam_cli.eval.leaderboard import leaderboard

    out = tmp_path / "run"
    execute(prepare(request(world, out, "trustwalker.agent:Walker", selection=FIRST,
                            isolation=Isolation(sandbox=False))))
    assert json.loads((out / "run.json").read_text())["sandbox"] is False
    board = leaderboard([out])
    assert "trustwalker.agent:Walker (unsandboxed)" in board and "\n\n(unsandboxed): the plug-in ran as the user" in board
    execute(prepare(request(world, tmp_path / "oracle", selection=FIRST)))
    assert json.loads((tmp_path / "oracle" / "run.json").read_text())["sandbox"] is None  # built in: ours
    assert "unsandboxed" not in leaderboard([tmp_path / "oracle"])
