"""What run.json records of the agent: whether it is privileged (takes the task's ground truth),
and the configuration it runs with, even a built-in one, which --resume checks; the seeds of
the episodes it runs; and the GL its workers drew with."""

from __future__ import annotations

import dataclasses
import hashlib
import json
from pathlib import Path

import pytest

from sgolam_cli.agents.sgolam.config import CONFIG_DIR
from sgolam_cli.errors import InputError
from sgolam_cli.eval.evaluate import EvalRequest, execute, prepare
from sgolam_cli.eval.runfolder.folder import read_meta, record_gl, recorded_track, run_track
from sgolam_cli.eval.selection import Selection
from sgolam_cli.task.tracks import DEFAULT_TRACK, TRACKS
from sgolam_cli.world.dataset.episodes import load_episodes
from tests.eval.helpers import two_rooms_world


@pytest.fixture(scope="module")
def world(tmp_path_factory) -> Path:
    return two_rooms_world(tmp_path_factory.mktemp("world"), 1)


def request(world: Path, out: Path, agent: str, config: Path | None = None) -> EvalRequest:
    return EvalRequest(world / "eps.json", agent, out, world / "scenes", config)


def run_json(world: Path, out: Path, agent: str, config: Path | None = None) -> dict:
    """The run.json that `sgolam eval` writes before its first episode."""
    prepare(request(world, out, agent, config))
    return json.loads((out / "run.json").read_text())


@pytest.mark.parametrize("agent, privileged", [("oracle", True), ("random", False)])
def test_run_json_says_whether_the_agent_is_privileged(world, tmp_path, agent, privileged):
    assert run_json(world, tmp_path / "run", agent)["privileged"] is privileged


BUILT_IN_CONFIGS = {
    "sgolam": (CONFIG_DIR / "default.toml").read_text(),
    "sgolam-paper": (CONFIG_DIR / "paper.toml").read_text(),
    "oracle": "found_distance = 1.4\n",
    "random": "",  # it has no options
}


@pytest.mark.parametrize("agent", list(BUILT_IN_CONFIGS))
def test_run_json_records_a_built_in_agents_own_config(world, tmp_path, agent):
    meta = run_json(world, tmp_path / "run", agent)
    text = BUILT_IN_CONFIGS[agent]
    assert meta["agent_config"] is None and meta["agent_config_text"] == text
    assert meta["agent_config_sha256"] == hashlib.sha256(text.encode()).hexdigest()


def test_run_json_records_a_given_config_file(world, tmp_path):
    config = tmp_path / "oracle.toml"
    config.write_text("found_distance = 0.5\n")
    meta = run_json(world, tmp_path / "run", "oracle", config)
    assert meta["agent_config"] == str(config) and meta["agent_config_text"] == "found_distance = 0.5\n"


def test_a_fresh_run_of_a_built_in_agent_resumes(world, tmp_path):
    req = request(world, tmp_path / "run", "sgolam")
    assert prepare(req).total == 1
    assert prepare(dataclasses.replace(req, resume=True)).total == 1


def test_a_run_of_an_older_sgolam_without_the_built_in_config_text_resumes(world, tmp_path):
    req = request(world, tmp_path / "run", "oracle")
    prepare(req)
    path = req.out_dir / "run.json"
    meta = json.loads(path.read_text())
    meta.update(agent_config_text="", agent_config_sha256=hashlib.sha256(b"").hexdigest())  # as it recorded
    path.write_text(json.dumps(meta))
    assert prepare(dataclasses.replace(req, resume=True)).total == 1
    config = tmp_path / "oracle.toml"
    config.write_text("found_distance = 1.4\n")
    with pytest.raises(InputError, match=r"cannot resume: agent config \(.*\) changed"):
        prepare(dataclasses.replace(req, resume=True, agent_config=config))  # a config file now, none then


def test_a_run_is_not_resumed_under_other_versions_that_draw_the_pixels(world, tmp_path):
    req = request(world, tmp_path / "run", "oracle")
    prepare(req)
    path = req.out_dir / "run.json"
    meta = json.loads(path.read_text())
    meta["versions"]["mujoco"] = "3.17.0"
    path.write_text(json.dumps(meta))
    with pytest.raises(InputError, match=r"cannot resume: mujoco version \(3\.17\.0 -> 4\..*\) changed"):
        prepare(dataclasses.replace(req, resume=True))
    del meta["versions"]["mujoco"], meta["versions"]["PyOpenGL"]  # as an older sgolam recorded none
    path.write_text(json.dumps(meta))
    assert prepare(dataclasses.replace(req, resume=True)).total == 1


def test_a_config_file_that_cannot_be_read_is_bad_input(world, tmp_path):
    missing = tmp_path / "missing.toml"  # the random agent takes no options, so only recording it reads it
    with pytest.raises(InputError, match="file not found") as e:
        prepare(request(world, tmp_path / "run", "random", missing))
    assert e.value.source == str(missing) and not (tmp_path / "run").exists()  # nothing started


def test_run_json_records_the_seeds_of_the_selected_episodes(tmp_path):
    repo = Path(__file__).resolve().parents[2]
    minival = repo / "episodes" / "minival.json"
    req = EvalRequest(minival, "random", tmp_path / "run", repo / "scenes",
                      selection=Selection.from_options(None, "minival-0003,minival-0001", None, None))
    prepare(req)
    seeds = {e.episode_id: e.seed for e in load_episodes(minival).episodes}
    meta = json.loads((req.out_dir / "run.json").read_text())
    assert meta["seeds"] == [seeds["minival-0001"], seeds["minival-0003"]] and meta["episodes_selected"] == 2


def test_run_json_records_the_versions_that_draw_the_pixels(tmp_path):
    import mujoco
    import OpenGL

    repo = Path(__file__).resolve().parents[2]
    req = EvalRequest(repo / "episodes" / "minival.json", "random", tmp_path / "run", repo / "scenes")
    prepare(req)
    versions = json.loads((req.out_dir / "run.json").read_text())["versions"]
    assert (versions["mujoco"], versions["PyOpenGL"]) == (mujoco.__version__, OpenGL.__version__)


def test_run_json_records_the_gl_the_workers_drew_with(world, tmp_path):
    req = request(world, tmp_path / "run", "oracle")
    execute(prepare(req))
    (gl,) = json.loads((req.out_dir / "run.json").read_text())["gl"]
    assert list(gl) == ["vendor", "renderer", "version"] and all(gl.values())


def test_gl_entries_are_kept_once_each_across_a_resume(world, tmp_path):
    req = request(world, tmp_path / "run", "oracle")
    prepare(req)
    gpu = {"vendor": "NVIDIA Corporation", "renderer": "H100", "version": "4.6"}
    cpu = {"vendor": "Mesa", "renderer": "llvmpipe", "version": "4.5"}
    assert record_gl(req.out_dir, [gpu]) == [gpu]
    assert record_gl(req.out_dir, [cpu, gpu]) == [gpu, cpu]  # a resumed run's workers on another GL; sorted
    assert read_meta(req.out_dir)["gl"] == [gpu, cpu]


@pytest.mark.parametrize("meta, sensor", [
    ({"track": TRACKS[DEFAULT_TRACK].describe()}, "multiobjectgoal"),
    ({"track": TRACKS["multion2021-goal-list"].describe()}, "goal_list"),
    ({"track": {k: v for k, v in TRACKS[DEFAULT_TRACK].describe().items() if k != "goal_sensor"}}, "goal_list"),
    ({}, "goal_list"),
], ids=["multion", "goal-list track", "older track record", "no track"])
def test_a_run_is_replayed_with_the_goal_sensor_its_agent_read(tmp_path, meta, sensor):
    """show and verify replay on run_track: an older run's agent read the goal list."""
    assert run_track(meta, tmp_path).rules.goal_sensor == sensor
    assert recorded_track(meta)["goal_sensor"] == sensor
