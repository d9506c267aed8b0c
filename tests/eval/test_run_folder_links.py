"""Nothing in a run folder is followed out of it: a symbolic link where the run's own files or
folders belong is refused or replaced, never written through, and what is read back is capped."""

from __future__ import annotations

import dataclasses
import os
import shutil
import struct
import zlib
from pathlib import Path

import cv2
import numpy as np
import pytest

from sgolam_cli.errors import InputError
from sgolam_cli.eval.evaluate import EvalRequest, execute, prepare
from sgolam_cli.eval.leaderboard import leaderboard
from sgolam_cli.eval.replay import show_episode
from sgolam_cli.eval.report.data import thumbnail_uri
from sgolam_cli.eval.verify import verify_run
from sgolam_cli.eval.runfolder.stamp import VERIFIED_FILE, is_verified
from tests.eval.helpers import two_rooms_world

THREE_GB = 3 * 2**30


@pytest.fixture(scope="module")
def finished(tmp_path_factory) -> tuple[Path, EvalRequest]:
    world = two_rooms_world(tmp_path_factory.mktemp("world"), 2)
    req = EvalRequest(world / "eps.json", "oracle", world / "run", world / "scenes")
    execute(prepare(req))
    return world / "run", req


@pytest.fixture
def run(finished, tmp_path) -> tuple[Path, EvalRequest]:
    """A copy of the finished run, and the request that resumes it."""
    source, req = finished
    copy = tmp_path / "run"
    shutil.copytree(source, copy)
    return copy, dataclasses.replace(req, out_dir=copy, resume=True)


@pytest.fixture
def target(tmp_path) -> Path:
    """Someone else's file that a link points to."""
    path = tmp_path / "elsewhere" / "precious.txt"
    path.parent.mkdir()
    path.write_text("mine")
    return path


def test_verify_writes_its_stamp_in_the_folder_not_through_a_planted_part_link(run, target):
    run_dir, _ = run
    (run_dir / (VERIFIED_FILE + ".part")).symlink_to(target)
    assert verify_run(run_dir).mismatches == []
    assert target.read_text() == "mine"
    assert not (run_dir / VERIFIED_FILE).is_symlink() and is_verified(run_dir)


def test_a_stamp_that_is_a_link_does_not_count(run, tmp_path):
    run_dir, _ = run
    verify_run(run_dir)
    (run_dir / VERIFIED_FILE).rename(tmp_path / "stamp.json")
    (run_dir / VERIFIED_FILE).symlink_to(tmp_path / "stamp.json")
    assert not is_verified(run_dir)


def test_a_lock_link_in_an_empty_out_folder_is_refused_and_its_target_kept(finished, tmp_path, target):
    _, req = finished
    out = tmp_path / "new"
    out.mkdir()
    (out / "run.lock").symlink_to(target)
    with pytest.raises(InputError, match="run.lock: is a symbolic link"):
        prepare(dataclasses.replace(req, out_dir=out))
    assert target.read_text() == "mine"


def test_resume_deletes_no_part_file_through_a_linked_picture_folder(run, target):
    run_dir, req = run
    outside = target.parent / "x.png.part"
    outside.write_text("someone's download")
    (run_dir / "topdown").symlink_to(target.parent)
    with pytest.raises(InputError, match="topdown: is a symbolic link"):
        prepare(req)
    assert outside.read_text() == "someone's download"


def test_resume_appends_to_no_other_log_through_a_linked_results_file(run, tmp_path):
    run_dir, req = run
    other = tmp_path / "other.jsonl"
    other.write_bytes((run_dir / "results.jsonl").read_bytes().splitlines(keepends=True)[0])
    before = other.read_bytes()
    (run_dir / "results.jsonl").unlink()
    (run_dir / "results.jsonl").symlink_to(other)
    with pytest.raises(InputError, match="results.jsonl: is a symbolic link"):
        prepare(req)
    assert other.read_bytes() == before


def test_show_writes_nothing_through_a_linked_picture_folder(run, tmp_path, target):
    run_dir, _ = run
    shown = tmp_path / "shown"
    shown.mkdir()
    (shown / "topdown").symlink_to(target.parent)
    with pytest.raises(InputError, match="shown/topdown: is a symbolic link"):
        show_episode(run_dir, "t-0000", out_dir=shown)
    assert sorted(p.name for p in target.parent.iterdir()) == ["precious.txt"]


def test_verify_refuses_a_huge_log_without_reading_it(run):
    run_dir, _ = run
    os.truncate(run_dir / "results.jsonl", THREE_GB)  # sparse: costs no disk
    with pytest.raises(InputError, match="results.jsonl: is larger than 512 MiB"):
        verify_run(run_dir)


def test_the_leaderboard_refuses_a_huge_summary_without_reading_it(run):
    run_dir, _ = run
    os.truncate(run_dir / "summary.csv", THREE_GB)
    with pytest.raises(InputError, match="summary.csv: is larger than 128 MiB"):
        leaderboard([run_dir], "PPL", "text", False)


def test_a_report_embeds_no_picture_through_a_link_nor_one_too_large_to_decode(run, tmp_path):
    run_dir, _ = run
    picture = tmp_path / "pic.png"
    with_topdown = run_dir / "topdown"
    with_topdown.mkdir()
    cv2.imwrite(str(picture), np.zeros((4, 4, 3), np.uint8))
    (with_topdown / "t-0000.png").symlink_to(picture)
    assert thumbnail_uri(picture) is not None and thumbnail_uri(with_topdown / "t-0000.png") is None
    header = b"\x89PNG\r\n\x1a\n" + struct.pack(">I", 13) + b"IHDR" + struct.pack(">IIBBBBB", 10**5, 10**5, 8, 2, 0, 0, 0)
    bomb = with_topdown / "t-0001.png"
    bomb.write_bytes(header + struct.pack(">I", zlib.crc32(header[12:])) + b"\0" * 64)
    assert thumbnail_uri(bomb) is None  # 10,000 Mpx claimed in 97 bytes: never decoded
