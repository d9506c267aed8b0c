"""A received run folder is data, never code: no command imports or runs what run.json names."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from sgolam_cli.eval.evaluate import EvalRequest, execute, prepare
from tests.eval.helpers import sgolam_main as sgolam
from tests.eval.helpers import two_rooms_world


@pytest.fixture(scope="module")
def run(tmp_path_factory) -> Path:
    """A finished oracle run of one episode."""
    world = two_rooms_world(tmp_path_factory.mktemp("world"), 1)
    out = world / "run"
    execute(prepare(EvalRequest(world / "eps.json", "oracle", out, world / "scenes")))
    return out


def forged(run: Path, tmp_path: Path, **fields) -> Path:
    """A copy of the run whose run.json says what an attacker wrote."""
    copy = tmp_path / "received"
    copy.mkdir()
    for f in run.iterdir():
        if f.is_file():
            (copy / f.name).write_bytes(f.read_bytes())
    meta = json.loads((copy / "run.json").read_text())
    (copy / "run.json").write_text(json.dumps({**meta, **fields}))
    return copy


def test_show_runs_no_code_that_run_json_names(run, tmp_path, monkeypatch, capsys):
    marker = tmp_path / "pwned"
    received = forged(run, tmp_path, agent="runpy:run_path",
                      agent_config_text=f"open({str(marker)!r}, 'w').write('ran')\n", agent_config="x.py")
    code, err = sgolam(monkeypatch, capsys, "show", str(received), "t-0000", "--out", str(tmp_path / "shown"))
    assert not marker.exists(), "show executed the run folder's config text"
    assert code == 0, err
    assert "is a plug-in, never imported from a run folder; name it with --agent" in err
    assert (tmp_path / "shown" / "topdown" / "t-0000.png").is_file()  # the stored actions still replay


def test_show_runs_the_code_the_user_names(run, tmp_path, monkeypatch, capsys):
    script = tmp_path / "mine.py"
    script.write_text("raise SystemExit('the named code ran')\n")
    code, err = sgolam(monkeypatch, capsys, "show", str(run), "t-0000", "--out", str(tmp_path / "shown"),
                       "--agent", "runpy:run_path", "--agent-config", str(script))
    assert "the named code ran" in err  # named on the command line: the user's own choice (in its sandbox)
    assert code == 0 and "cannot be built here" in err  # it gives no agent: no map, the replay stands


def test_an_agent_config_without_an_agent_is_refused(run, tmp_path, monkeypatch, capsys):
    code, err = sgolam(monkeypatch, capsys, "show", str(run), "t-0000", "--agent-config", str(tmp_path / "c.toml"))
    assert code == 2 and err.startswith("error: --agent-config: configures no agent")
