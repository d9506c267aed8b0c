"""The one reader of a document's fields: each check, its message in a file kind's wording, the
field's path, and numbers that are no bool, no NaN and no int too large for a float."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sgolam_cli.errors import InputError
from sgolam_cli.field_reader import FieldReader, Wording, field_path, is_integer, is_number, is_real

PLAIN = Wording(wrong_type="expected {want}, got {got} {value!r:.10}", not_a_number="{value!r:.10} not in [{lo}, {hi}]")
LENIENT = Wording(wrong_type="want {want}, got {value!r}", not_a_number="{number!s:.12} is no number",
                  wrong_length="not {size} numbers: {value!r}", missing=None, vector_as_list=True)


def error(call, *args, **kwargs) -> InputError:
    with pytest.raises(InputError) as err:
        call(*args, **kwargs)
    return err.value


@pytest.mark.parametrize("value, integer, real, number", [
    (3, True, True, True), (np.int64(3), True, True, True), (-2**70, True, True, True),
    (2.5, False, True, True), (np.float64(2.5), False, True, True),
    (True, False, False, False), (False, False, False, False), (np.bool_(True), False, False, False),
    (math.nan, False, True, False), (math.inf, False, True, False), (-math.inf, False, True, False),
    (10**400, True, True, False),  # an int that float() cannot take
    ("3", False, False, False), (None, False, False, False), ([1], False, False, False),
])
def test_kinds_of_values(value, integer, real, number):
    assert (is_integer(value), is_real(value), is_number(value)) == (integer, real, number)


def test_a_number_within_a_range_is_compared_without_float():
    assert is_number(0, 0, 1) and is_number(1, 0, 1) and is_number(0.5, 0, 1)
    assert not is_number(1.0000001, 0, 1) and not is_number(-1, 0, 1) and not is_number(True, 0, 1)
    assert not is_number(10**400, -1e4, 1e4) and not is_number(math.nan, -math.inf, math.inf)


def test_paths_join_keys_to_the_object_or_the_document():
    assert field_path("episodes[3].goals[0]", "position") == "episodes[3].goals[0].position"
    assert field_path("", "boundary") == "boundary"


def test_get_names_the_nested_field_and_its_kind():
    reader = FieldReader("f.json", PLAIN)
    doc = {"a": {"b": [1], "c": "x", "d": True}}
    assert reader.get(doc["a"], "b", "a", list) == [1]
    assert str(error(reader.get, doc["a"], "z", "a", list)) == "f.json: a.z: missing field"
    assert reader.get(doc["a"], "z", "a", list, default=None) is None
    err = error(reader.get, doc["a"], "c", "a", (int, float))
    assert (err.source, err.field, err.problem) == ("f.json", "a.c", "expected int/float, got str 'x'")
    assert error(reader.get, doc, "a", "", list).field == "a"


def test_a_bool_is_no_int_unless_bool_is_asked_for():
    reader = FieldReader("f.json", PLAIN)
    assert error(reader.get, {"n": True}, "n", "x", int).problem == "expected int, got bool True"
    assert error(reader.get, {"n": False}, "n", "x", (str, int)).problem == "expected str/int, got bool False"
    assert reader.get({"n": True}, "n", "x", bool) is True
    assert reader.typed(7, "x.n", (str, int)) == 7


def test_a_wording_may_name_what_it_expects_and_read_a_missing_field_as_null():
    reader = FieldReader("m.json", LENIENT)
    err = error(reader.get, {}, "id", "episodes[0]", (str, int), want="a string or an integer")
    assert (err.field, err.problem) == ("episodes[0].id", "want a string or an integer, got None")


@pytest.mark.parametrize("value", [math.nan, math.inf, -math.inf, 10**400, True, "1", None, 1e4 + 1])
def test_number_refuses_what_is_no_finite_number_in_range(value):
    reader = FieldReader("f.json", PLAIN)
    err = error(reader.number, value, "a[2]", -1e4, 1e4)
    assert err.field == "a[2]" and err.problem == f"{value!r:.10} not in [-10000.0, 10000.0]"


def test_number_gives_a_float_and_shows_one_where_the_value_is_one():
    assert FieldReader("f.json", PLAIN).number(3, "x", 0, 5) == 3.0
    reader = FieldReader("f.json", LENIENT)
    assert error(reader.number, 7, "x", 0, 5).problem == "7.0 is no number"
    assert error(reader.number, 10**400, "x", 0, 5).problem == "100000000000 is no number"  # no float of it
    assert error(reader.number, math.nan, "x").problem == "nan is no number"


def test_vector_checks_the_list_its_length_and_each_number():
    reader = FieldReader("f.json", PLAIN)
    obj = {"p": [1, 2, 3], "short": [1, 2], "text": "x", "bad": [1, math.nan, 3]}
    assert reader.vector(obj, "p", "e[0]", 3) == (1.0, 2.0, 3.0)
    assert (error(reader.vector, obj, "short", "e[0]", 3).problem) == "expected 3 numbers, got 2"
    assert error(reader.vector, obj, "text", "e[0]", 3).problem == "expected list, got str 'x'"
    assert error(reader.vector, obj, "gone", "e[0]", 3).problem == "missing field"
    err = error(reader.vector, obj, "bad", "e[0]", 3, -10, 10)
    assert (err.field, err.problem) == ("e[0].bad[1]", "nan not in [-10, 10]")


def test_vector_as_one_list_words_every_shape_fault_alike():
    reader = FieldReader("m.json", LENIENT)
    for value in ([1, 2], "x", None):
        err = error(reader.vector, {"p": value}, "p", "e[0]", 3)
        assert (err.field, err.problem) == ("e[0].p", f"not 3 numbers: {value!r}")
    assert error(reader.vector, {"p": [1, 10**400, 3]}, "p", "e[0]", 3).field == "e[0].p[1]"


def test_one_of_names_the_choices():
    reader = FieldReader("f.json", PLAIN)
    assert reader.one_of({"t": "a"}, "t", "r[0]", ("a", "b"), "type") == "a"
    err = error(reader.one_of, {"t": "c"}, "t", "r[0]", ("a", "b"), "type")
    assert str(err) == "f.json: r[0].t: unknown type 'c' (fix: use one of a, b)"
