"""Reading the fields of a user's document (parsed JSON or TOML): a value's kind and range, and
an error that names the file, the field (a dotted path such as ``episodes[3].goals[0].position``)
and what was expected.

Python's bool is an int, so every check of a number here refuses true and false; and a number
is compared, never converted, before it is known to fit a float (``float(10**400)`` overflows).
Each kind of file words its faults as it always has; a ``Wording`` holds that wording.
"""

from __future__ import annotations

import sys
from collections.abc import Sequence
from dataclasses import dataclass
from numbers import Integral, Real
from typing import Any

from sgolam_cli.errors import InputError

FLOAT_MAX = sys.float_info.max
REQUIRED = object()  # get()'s default: the field must be there


def is_integer(value: Any) -> bool:
    """An integer (numpy's included), not a bool."""
    return isinstance(value, Integral) and not isinstance(value, bool)


def is_real(value: Any) -> bool:
    """A real number (numpy's included), not a bool; NaN and the infinities too."""
    return isinstance(value, Real) and not isinstance(value, bool)


def is_number(value: Any, lo: float = -FLOAT_MAX, hi: float = FLOAT_MAX) -> bool:
    """A real number, not a bool, within [lo, hi]: so finite (NaN is within no range) and, with
    the default range, one that float() takes."""
    return is_real(value) and lo <= value <= hi


def field_path(fld: str, key: str) -> str:
    """The path of a key of the object at fld ("" for the document itself)."""
    return f"{fld}.{key}" if fld else key


@dataclass(frozen=True)
class Wording:
    """How one kind of file words each fault: ``str.format`` templates of the names given.

    wrong_type: want (the kinds expected), got (the type's name), value.
    not_a_number: value, number (as a float where it is one), lo, hi.
    wrong_length: a list that is not of ``size`` numbers: size, length, value.
    missing: a required field that is not there; None reads it as null (a wrong type).
    vector_as_list: a vector that is not a list is worded as wrong_length, not wrong_type.
    """

    wrong_type: str
    not_a_number: str
    wrong_length: str = "expected {size} numbers, got {length}"
    missing: str | None = "missing field"
    vector_as_list: bool = False


class FieldReader:
    """Reads the fields of one file's document, raising an InputError that names the file, the
    field and the fault in the file kind's wording."""

    def __init__(self, source: str, wording: Wording):
        self.source, self.wording = source, wording

    def fail(self, fld: str, problem: str, fix: str | None = None) -> InputError:
        return InputError(self.source, problem, field=fld, fix=fix)

    def typed(self, value: Any, fld: str, kind: type | tuple[type, ...], want: str | None = None) -> Any:
        """The value if it is of kind (a bool only where kind names bool), else an error that says
        it expected ``want`` (default: the kinds' names, as "str/int")."""
        kinds = kind if isinstance(kind, tuple) else (kind,)
        if not isinstance(value, kinds) or isinstance(value, bool) and bool not in kinds:
            want = want or "/".join(k.__name__ for k in kinds)
            raise self.fail(fld, self.wording.wrong_type.format(want=want, got=type(value).__name__, value=value))
        return value

    def get(self, obj: dict, key: str, fld: str, kind: type | tuple[type, ...], default: Any = REQUIRED,
            want: str | None = None) -> Any:
        """obj[key] of kind; where it is not there, default (a required field is an error)."""
        if key not in obj:
            if default is not REQUIRED:
                return default
            if self.wording.missing is not None:
                raise self.fail(field_path(fld, key), self.wording.missing)
        return self.typed(obj.get(key), field_path(fld, key), kind, want)

    def number(self, value: Any, fld: str, lo: float = -FLOAT_MAX, hi: float = FLOAT_MAX) -> float:
        """A number within [lo, hi], as a float."""
        if not is_number(value, lo, hi):
            number = float(value) if is_number(value) else value
            raise self.fail(fld, self.wording.not_a_number.format(value=value, number=number, lo=lo, hi=hi))
        return float(value)

    def vector(self, obj: dict, key: str, fld: str, size: int, lo: float = -FLOAT_MAX,
               hi: float = FLOAT_MAX) -> tuple[float, ...]:
        """obj[key]: a list of size numbers, each within [lo, hi]."""
        name = field_path(fld, key)
        value = obj.get(key) if self.wording.vector_as_list else self.get(obj, key, fld, list)
        if not isinstance(value, list) or len(value) != size:
            length = len(value) if isinstance(value, list) else None
            raise self.fail(name, self.wording.wrong_length.format(size=size, length=length, value=value))
        return tuple(self.number(v, f"{name}[{i}]", lo, hi) for i, v in enumerate(value))

    def one_of(self, obj: dict, key: str, fld: str, allowed: Sequence[str], what: str) -> str:
        """obj[key]: one of the allowed names."""
        value = self.get(obj, key, fld, str)
        if value not in allowed:
            raise self.fail(field_path(fld, key), f"unknown {what} {value!r}", fix="use one of " + ", ".join(allowed))
        return value
