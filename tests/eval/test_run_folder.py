"""The run folder keeps to itself: no path built from an episode id leaves it, a folder of someone
else's files is never written into, one eval at a time writes a run, and a full disk stops a run
with one line that says how to finish it, its finished rows kept and no table cut short."""

from __future__ import annotations

import dataclasses
import errno
import os
from pathlib import Path

import pandas as pd
import pytest

from sgolam_cli.errors import InputError
from sgolam_cli.eval.runfolder import files as run_files
from sgolam_cli.eval.runfolder import folder as run_folder
from sgolam_cli.eval.evaluate import EvalRequest, execute, prepare
from sgolam_cli.eval.runfolder.folder import RunLock, episode_file, topdown_name, video_name
from tests.eval.helpers import sgolam_main as sgolam
from tests.eval.helpers import two_rooms_world


@pytest.fixture(scope="module")
def world(tmp_path_factory) -> Path:
    return two_rooms_world(tmp_path_factory.mktemp("world"), 3)


def request(world: Path, out: Path, **options) -> EvalRequest:
    return EvalRequest(world / "eps.json", "oracle", out, world / "scenes", **options)


@pytest.mark.parametrize("episode_id", ["../../../../tmp/x", "/tmp/x", "a/b", "..", ".hidden", "x" * 101, "",
                                        "NaN", "a\n", "a\x00b"])
def test_no_picture_path_is_built_from_an_id_that_is_not_a_plain_name(episode_id):
    for name in (lambda: topdown_name(episode_id), lambda: video_name(episode_id, ".mp4")):
        with pytest.raises(InputError, match="is not a plain name"):
            name()


def test_a_plain_id_names_one_file_in_its_folder():
    assert topdown_name("val-0003") == "topdown/val-0003.png" and video_name("v.1_a", ".avi") == "videos/v.1_a.avi"
    assert episode_file("val-0003", "videos", ".mp4") == video_name("val-0003", ".mp4")


def test_show_refuses_an_id_that_would_leave_the_run_folder(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    code, err = sgolam(monkeypatch, capsys, "show", str(tmp_path), "../../x")
    assert code == 2 and err.count("\n") == 1 and err.startswith("error: episode id: '../../x' is not a plain name")
    assert not (tmp_path.parent / "x.png").exists() and not list(tmp_path.parent.parent.glob("x.png"))


def test_a_folder_of_other_files_is_refused_and_left_untouched(world, tmp_path):
    mine = tmp_path / "mine"
    (mine / "photos").mkdir(parents=True)
    (mine / "photos" / "holiday.jpg.part").write_text("a download in progress")
    (mine / "episodes.csv").write_text("my own table\n")
    with pytest.raises(InputError, match="holds files but no run \\(no run.json\\)") as e:
        prepare(request(world, mine))
    assert e.value.fix == "choose a new or empty folder for --out"
    assert (mine / "photos" / "holiday.jpg.part").read_text() == "a download in progress"
    assert (mine / "episodes.csv").read_text() == "my own table\n"
    assert sorted(p.name for p in mine.iterdir()) == ["episodes.csv", "photos"]


def test_an_empty_folder_takes_a_run(world, tmp_path):
    (tmp_path / "empty").mkdir()
    assert prepare(request(world, tmp_path / "empty")).total == 3


def test_a_second_eval_on_a_folder_in_use_is_refused_naming_the_process(world, tmp_path):
    first = prepare(request(world, tmp_path / "run"))
    with pytest.raises(InputError) as e:
        prepare(dataclasses.replace(request(world, tmp_path / "run"), resume=True))
    assert f"is in use by process {os.getpid()}" in e.value.problem
    execute(first)  # releases the lock at the end
    assert prepare(dataclasses.replace(request(world, tmp_path / "run"), resume=True)).todo == []


def test_the_lock_is_the_systems_and_goes_with_its_holder(tmp_path):
    lock = RunLock(tmp_path)
    with pytest.raises(InputError, match="in use"):
        RunLock(tmp_path)
    lock.release()
    RunLock(tmp_path).release()  # a lock file left behind locks nothing


class FullDisk:
    """run_folder's and run_files' open(): a file opened for writing (whose name ends in `only`) takes `after`
    writes, then fails with ENOSPC, having written half the bytes, as a full disk does."""

    def __init__(self, after: int, only: str = ""):
        self.after, self.only = after, only

    def __call__(self, path, mode="r", *args, **kwargs):
        f = open(path, mode, *args, **kwargs)
        if "r" in mode and "+" not in mode or not str(path).endswith(self.only):
            return f
        return FillingFile(f, self)


class FillingFile:
    def __init__(self, f, disk: FullDisk):
        self.f, self.disk = f, disk

    def write(self, data):
        if self.disk.after <= 0:
            self.f.write(data[: len(data) // 2])
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
        self.disk.after -= 1
        return self.f.write(data)

    def __getattr__(self, name):
        return getattr(self.f, name)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.f.close()


# During the episodes (the log fills after 1 row), or writing the tables (the disk fills after 4
# writes: run.json's gl, which the first episode reports, and the 3 rows).
@pytest.mark.parametrize("after, only, kept", [(1, "results.jsonl", 1), (4, "", 3)])
def test_a_full_disk_stops_the_run_with_one_line_and_resume_finishes_it(world, tmp_path, monkeypatch, after, only,
                                                                         kept):
    req = request(world, tmp_path / "run", workers=1)
    run = prepare(req)
    disk = FullDisk(after, only)  # one disk for both modules' writes
    for module in (run_folder, run_files):
        monkeypatch.setattr(module, "open", disk, raising=False)
    with pytest.raises(InputError) as e:
        execute(run)
    assert "cannot be written (No space left on device): the run stopped" in str(e.value)
    assert f"rerun with --resume to finish the run (the {kept} episode(s) finished are kept)" in e.value.fix
    for table in ("episodes.csv", "timing.csv", "summary.csv"):
        assert not (req.out_dir / table).exists()  # no table cut short
    assert not list(req.out_dir.glob("*.part"))
    monkeypatch.undo()
    resumed = prepare(dataclasses.replace(req, resume=True))
    if kept == 1:  # the second row was cut: read as torn, it runs again
        assert resumed.warnings and "line 2 is not a valid row" in resumed.warnings[0]
    assert len(resumed.todo) == 3 - kept
    execute(resumed)
    episodes = pd.read_csv(req.out_dir / "episodes.csv")
    assert list(episodes["episode_id"]) == ["t-0000", "t-0001", "t-0002"]


def test_the_cli_says_a_full_disk_in_one_line_with_exit_2(world, tmp_path, monkeypatch, capsys):
    monkeypatch.setattr(run_folder, "open", FullDisk(0, only="results.jsonl"), raising=False)
    code, err = sgolam(monkeypatch, capsys, "eval", str(world / "eps.json"), "--agent", "oracle", "--root",
                       str(world / "scenes"), "--out", str(tmp_path / "run"), "--workers", "1")
    lines = [line for line in err.splitlines() if line.startswith("error:")]  # the rest is the progress bar
    assert code == 2 and len(lines) == 1 and "Traceback" not in err
    assert "--resume to finish the run" in lines[0]
