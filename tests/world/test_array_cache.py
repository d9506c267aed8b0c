"""The on-disk array cache: where it lives, that it reads back what it stored, and that anything
else in its place (cut, corrupt, forged, too big, pickled) is a miss, never a crash."""

from __future__ import annotations

import io
import zipfile
from pathlib import Path

import numpy as np
import pytest

from sgolam_cli.world.nav import array_cache
from sgolam_cli.world.nav.array_cache import ArrayCache, cache_root, digest

ARRAYS = {"nodes": np.arange(12.0).reshape(6, 2), "edge_i": np.arange(5, dtype=np.int64)}


def test_location_follows_the_environment(tmp_path):
    assert cache_root({"SGOLAM_CACHE_DIR": str(tmp_path), "XDG_CACHE_HOME": "/x"}) == tmp_path
    assert cache_root({"XDG_CACHE_HOME": "/x"}) == Path("/x/sgolam")
    assert cache_root({}) == Path.home() / ".cache" / "sgolam"
    assert cache_root({"SGOLAM_NO_CACHE": "1", "SGOLAM_CACHE_DIR": str(tmp_path)}) is None
    assert cache_root({"SGOLAM_NO_CACHE": "0", "SGOLAM_CACHE_DIR": str(tmp_path)}) == tmp_path
    assert ArrayCache.from_environment("navigation", {"SGOLAM_CACHE_DIR": str(tmp_path)}).folder == tmp_path / "navigation"


def test_digest_separates_its_parts():
    assert digest("ab", "c") != digest("a", "bc")
    assert digest(b"x") == digest("x")


def test_round_trip_keeps_values_and_types(tmp_path):
    cache = ArrayCache(tmp_path)
    assert cache.get("k") is None
    cache.put("k", ARRAYS)
    got = cache.get("k")
    assert set(got) == set(ARRAYS)
    for name, a in ARRAYS.items():
        assert got[name].dtype == a.dtype and np.array_equal(got[name], a)
    assert [p.name for p in tmp_path.iterdir()] == ["k.npz"]  # no temporary file left


def test_off_reads_and_writes_nothing(tmp_path):
    cache = ArrayCache.from_environment("navigation", {"SGOLAM_NO_CACHE": "1", "SGOLAM_CACHE_DIR": str(tmp_path)})
    cache.put("k", ARRAYS)
    assert cache.get("k") is None and not any(tmp_path.iterdir())


def test_unwritable_folder_is_no_error(tmp_path):
    (tmp_path / "file").write_text("")
    cache = ArrayCache(tmp_path / "file" / "below")  # a folder cannot be made under a file
    cache.put("k", ARRAYS)
    assert cache.get("k") is None


@pytest.mark.parametrize("damage", ["cut", "flipped", "garbage", "empty"])
def test_damaged_entry_is_a_miss(tmp_path, damage):
    cache = ArrayCache(tmp_path)
    cache.put("k", ARRAYS)
    path = cache.path("k")
    data = bytearray(path.read_bytes())
    if damage == "cut":
        data = data[: len(data) // 2]
    elif damage == "flipped":
        data[len(data) // 3] ^= 0xFF  # inside the first array's bytes: the zip CRC catches it
    elif damage == "garbage":
        data = bytearray(b"not a zip" * 100)
    else:
        data = bytearray()
    path.write_bytes(bytes(data))
    assert cache.get("k") is None


def _zip_with(tmp_path: Path, name: str, member: bytes, compression=zipfile.ZIP_STORED) -> ArrayCache:
    with zipfile.ZipFile(tmp_path / "k.npz", "w", compression) as z:
        z.writestr(name, member)
    return ArrayCache(tmp_path)


def _npy(array: np.ndarray, **kwargs) -> bytes:
    buf = io.BytesIO()
    np.save(buf, array, **kwargs)
    return buf.getvalue()


def test_forged_shape_is_refused_before_allocating(tmp_path):
    buf = io.BytesIO()
    np.lib.format.write_array_header_1_0(buf, {"descr": "<f8", "fortran_order": False, "shape": (10**13,)})
    forged = buf.getvalue() + bytes(64)  # 80 TB promised, 64 bytes held
    f = io.BytesIO(forged)
    np.lib.format.read_magic(f)
    assert np.lib.format.read_array_header_1_0(f)[0] == (10**13,)  # a well-formed header: only its size is wrong
    assert _zip_with(tmp_path, "a.npy", forged).get("k") is None


def test_pickled_and_compressed_members_are_refused(tmp_path):
    assert _zip_with(tmp_path, "a.npy", _npy(np.array([{"x": 1}], dtype=object), allow_pickle=True)).get("k") is None
    assert _zip_with(tmp_path, "a.npy", _npy(np.zeros(1000)), zipfile.ZIP_DEFLATED).get("k") is None
    assert _zip_with(tmp_path, "a.txt", b"hello").get("k") is None


def test_entry_over_the_size_cap_is_a_miss(tmp_path, monkeypatch):
    cache = ArrayCache(tmp_path)
    cache.put("k", {"big": np.zeros(1000)})
    monkeypatch.setattr(array_cache, "MAX_ENTRY_BYTES", 4000)
    assert cache.get("k") is None
