"""`--backend ray`: the same rows and pictures as the local backend, on a local Ray instance."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

from sgolam_cli.errors import InputError
from sgolam_cli.eval.evaluate import EvalRequest, check_backend, execute, prepare
from sgolam_cli.eval.selection import Selection

REPO = Path(__file__).resolve().parents[2]
MINIVAL = REPO / "episodes" / "minival.json"
SCENES = REPO / "scenes"


def run(out: Path, **options):
    req = EvalRequest(MINIVAL, "tests.eval.scripted_agents:ShortWalk", out, SCENES, selection=Selection(limit=3),
                      topdown=True, **options)
    execute(prepare(req))
    return out


def test_ray_runs_the_episodes_of_the_local_backend(tmp_path):
    ray = pytest.importorskip("ray")
    local = run(tmp_path / "local", workers=1)
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    try:
        remote = run(tmp_path / "ray", workers=2, backend="ray")
    finally:
        ray.shutdown()
    assert (remote / "episodes.csv").read_bytes() == (local / "episodes.csv").read_bytes()
    names = sorted(p.name for p in (local / "topdown").iterdir())
    assert names == ["minival-0000.png", "minival-0001.png", "minival-0002.png"]
    for name in names:
        assert (remote / "topdown" / name).read_bytes() == (local / "topdown" / name).read_bytes()


def test_missing_ray_says_how_to_install_it(monkeypatch):
    monkeypatch.setitem(sys.modules, "ray", None)  # `import ray` now raises ImportError
    with pytest.raises(InputError, match=r"ray is not installed \(fix: pip install sgolam\[ray\]"):
        check_backend("ray", None)


def test_bad_backend_options_are_named():
    with pytest.raises(InputError, match=r"--backend: unknown backend 'dask'.*local, ray"):
        check_backend("dask", None)
    with pytest.raises(InputError, match=r"--address: is the address of a Ray cluster"):
        check_backend("local", "auto")


def test_actors_get_absolute_paths_and_an_agent_python_by_name_stays_a_name(tmp_path, monkeypatch):
    from sgolam_cli.eval.isolation.agent_proxy import Isolation
    from sgolam_cli.eval.workers.ray_pool import absolute_spec
    from sgolam_cli.eval.runner import RunSpec

    monkeypatch.chdir(tmp_path)
    spec = absolute_spec(RunSpec(Path("scenes"), "m:A", Path("a.toml"), isolation=Isolation(python="venv/bin/python")))
    here = Path.cwd()
    assert (spec.root, spec.agent_config) == (here.resolve() / "scenes", here.resolve() / "a.toml")
    assert spec.isolation.python == str(here / "venv" / "bin" / "python")
    assert absolute_spec(RunSpec(Path("s"), "m:A", isolation=Isolation(python="python3"))).isolation.python == "python3"
