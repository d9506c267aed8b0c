"""The wire to an isolated agent (eval/isolation/agent_protocol.py): values arrive with the same types and
bits, nothing but numbers unpacks as an array, and the images' shared file reads back whole."""

from __future__ import annotations

import json
import math
import subprocess
import sys

import numpy as np
import pytest

from sgolam_cli.eval.isolation.agent_protocol import SharedImages, pack, unpack


def test_observations_cross_the_wire_with_their_types_and_bits():
    observations = {"gps": np.array([0.1, -1 / 3], np.float32), "compass": math.pi / 7, "multiobjectgoal": 3,
                    "goals": (3, 1, 6), "collided": True, "path": np.arange(6.0).reshape(3, 2) / 7,
                    "distance": math.inf, "count": np.int64(4)}
    back = unpack(json.loads(json.dumps(pack(observations))))
    assert list(back) == list(observations)
    assert back["gps"].dtype == np.float32 and back["gps"].tobytes() == observations["gps"].tobytes()
    assert back["path"].shape == (3, 2) and back["path"].tobytes() == observations["path"].tobytes()
    assert back["goals"] == (3, 1, 6) and back["compass"] == observations["compass"] and back["distance"] == math.inf
    assert type(back["count"]) is int and back["collided"] is True


@pytest.mark.parametrize("dtype", ["|O", "<U3", "|V8"])
def test_arrays_of_anything_but_numbers_are_refused(dtype):
    with pytest.raises(ValueError, match="not accepted"):
        unpack({"$array": [dtype, [1], ["x"]]})


def test_another_process_reads_the_images_from_the_shared_file():
    rng = np.random.default_rng(0)
    observations = {"rgb": rng.integers(0, 256, (5, 7, 3), dtype=np.uint8),
                    "depth": rng.random((5, 7), dtype=np.float32)}
    mine = SharedImages.create()
    try:
        assert not mine.fits(observations)
        layout = mine.resize(observations)
        mine.write(observations)
        read = subprocess.run([sys.executable, "-c", MAP_AND_READ, str(mine.fd), json.dumps(layout)],
                              pass_fds=(mine.fd,), capture_output=True, text=True, timeout=60)
        assert read.returncode == 0, read.stderr
        assert read.stdout.split() == [observations["rgb"].tobytes().hex(), observations["depth"].tobytes().hex()]
        assert mine.fits(observations) and not mine.fits({**observations, "rgb": observations["rgb"][1:]})
    finally:
        mine.close()


MAP_AND_READ = """import json, sys
from sgolam_cli.eval.isolation.agent_protocol import SharedImages
images = SharedImages(int(sys.argv[1]))
images.map(json.loads(sys.argv[2]))
read = images.read()
images.close()
print(read["rgb"].tobytes().hex(), read["depth"].tobytes().hex())
"""
