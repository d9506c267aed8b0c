"""Reading users' files: devices, oversize files, gzip bombs, truncation and deep nesting are
refused with one InputError naming the file, before memory grows with them."""

from __future__ import annotations

import gzip
import json
import resource
import zlib

import pytest

from sgolam_cli.errors import InputError
from sgolam_cli.json_files import read_json, write_json
from sgolam_cli.user_files import MAX_EXPANDED_BYTES, gunzip_capped, read_capped, read_text_capped
from sgolam_cli.world.dataset.episodes import load_episodes


def test_a_device_is_not_read():
    with pytest.raises(InputError, match="not a regular file") as e:
        load_episodes("/dev/zero")
    assert e.value.source == "/dev/zero"


def test_a_file_over_the_cap_is_refused_before_it_is_read_whole(tmp_path):
    path = tmp_path / "big.json"
    path.write_bytes(b" " * 100)
    assert read_capped(path, limit=100) == b" " * 100
    with pytest.raises(InputError, match="larger than"):
        read_capped(path, limit=99)


def test_a_gzip_bomb_stops_at_the_cap(tmp_path):
    """129 MiB of zeros in about 130 kB: refused while the peak memory stays near the cap."""
    path = tmp_path / "bomb.json.gz"
    squeeze = zlib.compressobj(9, zlib.DEFLATED, 16 + zlib.MAX_WBITS)
    chunk = b"0" * 2**20
    path.write_bytes(b"".join(squeeze.compress(chunk) for _ in range(MAX_EXPANDED_BYTES // 2**20 + 1))
                     + squeeze.flush())
    before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    with pytest.raises(InputError, match="expands beyond 128 MiB"):
        load_episodes(path)
    grown_mib = (resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - before) / 1024
    assert grown_mib < 400


def test_truncated_gzip_and_several_members():
    data = gzip.compress(b'{"a": 1}')
    with pytest.raises(InputError, match="truncated gzip"):
        gunzip_capped(data[:-10], "x.json.gz")
    with pytest.raises(InputError, match="corrupt gzip"):
        gunzip_capped(data[:10] + b"\xff" * 20, "x.json.gz")
    assert gunzip_capped(gzip.compress(b"[1,") + gzip.compress(b"2]"), "x") == b"[1,2]"
    with pytest.raises(InputError, match="expands beyond"):
        gunzip_capped(gzip.compress(b"x" * 101), "x", limit=100)


def test_deep_nesting_is_bad_input(tmp_path):
    path = tmp_path / "deep.json"
    path.write_text("[" * 200_000 + "]" * 200_000)
    with pytest.raises(InputError, match="nested too deeply"):
        read_json(path, fix="regenerate it")


def test_text_must_be_utf8(tmp_path):
    path = tmp_path / "c.toml"
    path.write_bytes(b"\xff\xfe")
    with pytest.raises(InputError, match="not UTF-8"):
        read_text_capped(path, fix="save it as UTF-8")


def test_writes_are_byte_stable(tmp_path):
    doc = {"b": [1, 2], "a": "x"}
    first = write_json(doc, tmp_path / "one.json.gz").read_bytes()
    assert write_json(doc, tmp_path / "two.json.gz").read_bytes() == first
    assert json.loads(gzip.decompress(first)) == doc


def test_the_head_of_a_file_within_the_cap(tmp_path):
    path = tmp_path / "t.png"
    path.write_bytes(b"0123456789" * 10)
    assert read_capped(path, limit=100, head=4) == b"0123"
    with pytest.raises(InputError, match="larger than"):
        read_capped(path, limit=99, head=4)
    with pytest.raises(InputError, match="not a regular file"):
        read_capped("/dev/zero", head=4)
