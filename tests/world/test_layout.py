"""Layout validation: every malformed field is named, with the file."""

from __future__ import annotations

import copy
import json

import pytest

from sgolam_cli.errors import InputError
from sgolam_cli.world.layout import Layout
from tests.layouts import wide_two_rooms
from tests.world.overhangs import table_on_legs


def good() -> dict:
    return wide_two_rooms().to_dict()


def with_parts() -> dict:
    return table_on_legs().to_dict()


def test_round_trip_is_byte_stable(tmp_path):
    layout = wide_two_rooms()
    layout.save(tmp_path / "a.json")
    again = Layout.load(tmp_path / "a.json")
    again.save(tmp_path / "b.json")
    assert (tmp_path / "a.json").read_bytes() == (tmp_path / "b.json").read_bytes()
    assert again.free_floor().area == pytest.approx(layout.free_floor().area)


BAD = [
    (lambda d: d.pop("boundary"), r"boundary: missing field"),
    (lambda d: d.update(boundary=[[0, 0], [1, 0]]), r"boundary: expected a polygon"),
    (lambda d: d.update(boundary=[[0, 0], [2, 2], [2, 0], [0, 2]]), r"boundary: not a simple polygon \(Self-intersection"),
    (lambda d: d.update(boundary=[[0, 0], [1, "a"], [1, 1]]), r"boundary\[1\]: expected a point"),
    (lambda d: d.update(boundary=[[0, 0], [1, float("nan")], [1, 1]]), r"boundary\[1\]: coordinates .* not finite"),
    (lambda d: d["rooms"][0].update(type="ballroom"), r"rooms\[0\]\.type: unknown room type 'ballroom'"),
    (lambda d: d["walls"][0]["doors"][0].update(center=3.9), r"walls\[0\]\.doors\[0\]\.center: 3\.9 is outside"),
    (lambda d: d["walls"][0]["doors"][0].update(width=0.1), r"walls\[0\]\.doors\[0\]\.width: 0\.1 is outside"),
    (lambda d: d["walls"][0].update(end=[5.0, 0.01]), r"walls\[0\]: wall is 0\.010 m long"),
    (lambda d: d["furniture"][0].update(footprint=[[9, 1], [11, 1], [11, 2], [9, 2]]), r"furniture\[0\]\.footprint: furniture reaches outside"),
    (lambda d: d["furniture"][0].update(color=[1, 2, 3]), r"furniture\[0\]\.color: expected \[r, g, b\] in \[0, 1\]"),
    (lambda d: d["furniture"][0].update(height=True), r"furniture\[0\]\.height: expected"),
    (lambda d: d.update(version=9), r"version: unsupported layout version 9"),
    (lambda d: d.update(wall_height=0.5), r"wall_height: 0\.5 is outside"),
    (lambda d: d.update(wall_height=10**400), r"wall_height: 10{39} is outside \[1\.6, 10\.0\]"),  # no float of it
    (lambda d: d["furniture"][0].update(height="tall"), r"furniture\[0\]\.height: expected int/float, got str$"),
    (lambda d: d["furniture"][0].update(color=[True, 0, 0]), r"furniture\[0\]\.color: expected \[r, g, b\]"),
]


def test_pieces_with_parts_round_trip_and_old_pieces_stay_as_they_were(tmp_path):
    layout = table_on_legs()
    layout.save(tmp_path / "a.json")
    Layout.load(tmp_path / "a.json").save(tmp_path / "b.json")
    assert (tmp_path / "a.json").read_bytes() == (tmp_path / "b.json").read_bytes()
    assert [len(f.parts) for f in Layout.load(tmp_path / "b.json").furniture] == [5, 1]
    table = with_parts()["furniture"][0]
    assert table["parts"][0] == {"name": "top", "material": "wood", "footprint": table["footprint"],
                                 "z_bottom": 0.72, "z_top": 0.75}  # colour: the piece's
    assert "parts" not in good()["furniture"][0]


BAD_PARTS = [
    (lambda d: d["furniture"][0].update(parts=[]), r"furniture\[0\]\.parts: expected a non-empty list"),
    (lambda d: d["furniture"][0].update(parts={}), r"furniture\[0\]\.parts: expected list"),
    (lambda d: d["furniture"][0]["parts"][1].update(material="cheese"),
     r"furniture\[0\]\.parts\[1\]\.material: unknown material 'cheese'"),
    (lambda d: d["furniture"][0]["parts"][1].pop("z_top"), r"furniture\[0\]\.parts\[1\]\.z_top: missing field"),
    (lambda d: d["furniture"][0]["parts"][1].update(z_top=0.0), r"furniture\[0\]\.parts\[1\]\.z_top: 0\.0 is not above z_bottom"),
    (lambda d: d["furniture"][0]["parts"][1].update(z_bottom=-0.1), r"furniture\[0\]\.parts\[1\]\.z_bottom: -0\.1 is outside"),
    (lambda d: d["furniture"][0]["parts"][0].update(z_top=2.6), r"furniture\[0\]\.parts\[0\]\.z_top: 2\.6 is outside \[0\.0, 2\.5\]"),
    (lambda d: d["furniture"][0]["parts"][1].update(footprint=[[0, 0], [1, 0], [1, 1]]),
     r"furniture\[0\]\.parts\[1\]\.footprint: the part reaches outside its piece's footprint"),
    (lambda d: d["furniture"][0]["parts"][1].update(color=[0, 0]), r"furniture\[0\]\.parts\[1\]\.color: expected \[r, g, b\]"),
    (lambda d: d["furniture"][0].update(height=1.0), r"furniture\[0\]\.height: 1\.0 is not the top of its highest part \(0\.75\)"),
    (lambda d: d["furniture"][0]["parts"].__setitem__(0, "top"), r"furniture\[0\]\.parts\[0\]: expected an object"),
]


@pytest.mark.parametrize("document, change, message",
                         [(good, *bad) for bad in BAD] + [(with_parts, *bad) for bad in BAD_PARTS])
def test_bad_fields_are_named(tmp_path, document, change, message):
    doc = copy.deepcopy(document())
    change(doc)
    path = tmp_path / "layout.json"
    path.write_text(json.dumps(doc))
    with pytest.raises(InputError, match=message) as err:
        Layout.load(path)
    assert str(path) in str(err.value)


def test_not_json_and_missing_file(tmp_path):
    (tmp_path / "x.json").write_text("{")
    with pytest.raises(InputError, match="not valid JSON"):
        Layout.load(tmp_path / "x.json")
    with pytest.raises(InputError, match="file not found"):
        Layout.load(tmp_path / "none.json")
