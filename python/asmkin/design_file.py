"""A design as a file: a :class:`~asmkin.Mechanism` to and from JSON, and read from TOML.

The file holds the constructor's arguments by name, each value type as a table of its fields, in SI units
(metres, radians)::

    {
      "format": "asmkin.Mechanism/1",
      "chain": {"l1": 0.75, "l2": 0.2, "l3": 0.25, "l4": 0.75},
      "steer": {"ab": 0.127, "cd": 0.197, "ge": 0.159, "gf": 0.014},
      "rear_pitch": {"ab": 0.192, "af": 0.074, "bc": 0.02, "cd": 0.108, "de": 0.036},
      "front_pitch": {"ab": 0.056, "bc": 0.015, "ad": 0.184},
      "cylinder": {"retracted_length": 0.15, "stroke": 0.053},
      "roll_limits": {"lo": -0.5, "hi": 0.5}
    }

``format`` is optional (checked if given), and so are ``roll_limits`` (no roll stops, as ``Mechanism``
without them) and the cylinder's ``bore_diameter`` and ``rod_diameter`` (both or neither). A TOML file has
the same tables (``[chain]``, ``l1 = 0.75``, ...); reading it needs Python 3.11 (``tomllib``). The numbers
are written as Python's shortest round-trip repr, so :func:`from_json` of :func:`to_json` gives back an
equal Mechanism. Every value is validated by its constructor, as in ``Mechanism(...)``; an unknown or a
missing key is named with its table, and an unknown one with the nearest valid name.

>>> import asmkin
>>> m = asmkin.Mechanism.reference()
>>> asmkin.design_file.from_json(asmkin.design_file.to_json(m)) == m
True

``asmkin reproduce --design FILE`` writes the range table and the figures of the design in FILE.
"""

import json
from pathlib import Path
from typing import Any, Optional, Union

from ._core import (
    PIN_DIMENSION_NAMES,
    ChainLengths,
    CylinderSpec,
    FrontPitchGeometry,
    Mechanism,
    RearPitchGeometry,
    RollLimits,
    SteerGeometry,
)
from ._core import _did_you_mean as did_you_mean

__all__ = ["FORMAT", "from_dict", "from_json", "load", "to_dict", "to_json"]

#: The value of a file's ``format`` key, which :func:`to_json` writes: the layout and its version.
FORMAT = "asmkin.Mechanism/1"


def _pins(joint: str) -> tuple[str, ...]:
    return tuple(name.split(".")[1] for name in PIN_DIMENSION_NAMES if name.startswith(joint + "."))


#: Each argument of ``Mechanism``, in the constructor's order: its type and the fields of that type, in the
#: order of its constructor (tests/python/test_design_file.py checks them against the types' pickled state).
_TABLES: dict[str, tuple[type, tuple[str, ...]]] = {
    "chain": (ChainLengths, ("l1", "l2", "l3", "l4")),
    "steer": (SteerGeometry, _pins("steer")),
    "rear_pitch": (RearPitchGeometry, _pins("rear_pitch")),
    "front_pitch": (FrontPitchGeometry, _pins("front_pitch")),
    "cylinder": (CylinderSpec, ("retracted_length", "stroke", "bore_diameter", "rod_diameter")),
    "roll_limits": (RollLimits, ("lo", "hi")),
}
#: The keys a file may leave out: a table, or a field of a table.
_OPTIONAL = {"format", "roll_limits", "cylinder.bore_diameter", "cylinder.rod_diameter"}


def to_dict(mechanism: Mechanism) -> dict[str, Any]:
    """The design as a mapping of plain Python values, the layout of the module docstring.

    Parameters
    ----------
    mechanism : Mechanism
        The design.

    Returns
    -------
    dict
        ``format``, then one dict of floats per constructor argument [m, rad]; the cylinder's diameters only
        where given.

    Raises
    ------
    TypeError
        `mechanism` not a Mechanism.
    """
    if not isinstance(mechanism, Mechanism):
        raise TypeError(f"mechanism: expected an asmkin.Mechanism, got {type(mechanism).__name__}")
    out: dict[str, Any] = {"format": FORMAT}
    for name, (_, fields) in _TABLES.items():
        value = getattr(mechanism, name)
        out[name] = {f: getattr(value, f) for f in fields if getattr(value, f) is not None}
    return out


def _keys(given: Any, allowed: tuple[str, ...], where: str) -> None:
    """ValueError for the first key of `given` not in `allowed`, with the nearest allowed one."""
    for key in given:
        if key not in allowed:
            place = f"{where}.{key}" if where else str(key)
            table = f"of {where} " if where else ""
            raise ValueError(
                f"{place}: unknown key{did_you_mean(key, allowed)}; the keys {table}are {', '.join(allowed)}"
            )


def _table(name: str, given: Any) -> Any:
    """The value of one Mechanism argument from its table in the file."""
    cls, fields = _TABLES[name]
    if not isinstance(given, dict):
        raise TypeError(f"{name}: expected a table of {', '.join(fields)} ({cls.__name__}), got {type(given).__name__}")
    _keys(given, fields, name)
    kwargs = {}
    for f in fields:
        if f not in given:
            if f"{name}.{f}" in _OPTIONAL:
                continue
            raise ValueError(f"{name}.{f}: missing; {cls.__name__} needs {', '.join(fields)}")
        value = given[f]
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise TypeError(f"{name}.{f}: expected a number, got {type(value).__name__} {value!r}")
        kwargs[f] = value
    try:
        return cls(**kwargs)
    except ValueError as exc:  # "SteerGeometry.ab = -0.1: must be positive and finite", from the table "steer"
        raise ValueError(f"{name}: {exc}") from exc


def from_dict(design: Any) -> Mechanism:
    """The Mechanism of a mapping in the layout of the module docstring.

    Parameters
    ----------
    design : dict
        ``chain``, ``steer``, ``rear_pitch``, ``front_pitch``, ``cylinder`` (required) and ``roll_limits``
        (optional), each a dict of its type's fields [m, rad]; optionally ``format`` =
        :data:`FORMAT`.

    Returns
    -------
    Mechanism
        The design, validated as ``Mechanism(...)`` validates it.

    Raises
    ------
    TypeError
        `design` or one of its tables not a dict; a field not a number (a str, a bool, null).
    ValueError
        An unknown key (named with its table, and the nearest valid key: "steer.abb: unknown key (did you
        mean 'ab'?)"), a missing one, another ``format``; a value its constructor refuses (the message
        starts with the table: "steer: SteerGeometry.ab = -0.1: must be positive and finite"), or a design
        ``Mechanism`` refuses (a neutral length outside a stroke).
    """
    if not isinstance(design, dict):
        raise TypeError(
            f"design: expected a table (a JSON object) of {', '.join(_TABLES)}, got {type(design).__name__}"
        )
    _keys(design, ("format", *_TABLES), "")
    if "format" in design and design["format"] != FORMAT:
        raise ValueError(f"format = {design['format']!r}: expected {FORMAT!r} (or no format key)")
    for name in _TABLES:
        if name not in design and name not in _OPTIONAL:
            raise ValueError(f"{name}: missing; a design needs {', '.join(n for n in _TABLES if n not in _OPTIONAL)}")
    return Mechanism(**{name: _table(name, design[name]) for name in _TABLES if name in design})


def to_json(mechanism: Mechanism, path: Optional[Union[str, Path]] = None) -> str:
    """The design as JSON text (:func:`to_dict`, indented), written to `path` if given.

    Parameters
    ----------
    mechanism : Mechanism
        The design.
    path : str, pathlib.Path or None, default None
        A file to write the text to (UTF-8), replacing it; None to write nothing.

    Returns
    -------
    str
        The JSON text, a newline at the end; :func:`from_json` of it is equal to `mechanism`.

    Raises
    ------
    TypeError
        `mechanism` not a Mechanism.
    OSError
        `path` cannot be written.
    """
    text = json.dumps(to_dict(mechanism), indent=2) + "\n"
    if path is not None:
        Path(path).write_text(text, encoding="utf-8")
    return text


def from_json(text: Union[str, bytes]) -> Mechanism:
    """The Mechanism of JSON text in the layout of the module docstring (:func:`from_dict`).

    Parameters
    ----------
    text : str or bytes
        The JSON document (to read a file: :func:`load`).

    Returns
    -------
    Mechanism
        The design.

    Raises
    ------
    ValueError
        Not JSON (json.JSONDecodeError, with the line and column); as :func:`from_dict`.
    TypeError
        `text` not a str or bytes; as :func:`from_dict`.
    """
    if not isinstance(text, (str, bytes)):
        raise TypeError(f"text: expected the JSON text as a str (to read a file: load), got {type(text).__name__}")
    return from_dict(json.loads(text))


def load(path: Union[str, Path]) -> Mechanism:
    """The Mechanism in a ``.json`` or ``.toml`` file, by its suffix.

    Parameters
    ----------
    path : str or pathlib.Path
        The file (UTF-8), in the layout of the module docstring. TOML needs Python 3.11 or later.

    Returns
    -------
    Mechanism
        The design.

    Raises
    ------
    ValueError
        Another suffix; a TOML file before Python 3.11; a document that does not parse, or one
        :func:`from_dict` refuses: the message starts with the path.
    TypeError
        As :func:`from_dict`, the message starting with the path.
    OSError
        `path` cannot be read.
    """
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix not in (".json", ".toml"):
        raise ValueError(f"{path}: expected a .json or .toml file, got suffix {path.suffix!r}")
    text = path.read_text(encoding="utf-8")
    try:
        if suffix == ".json":
            return from_json(text)
        try:
            import tomllib
        except ImportError:  # pragma: no cover - Python 3.9, 3.10
            raise ValueError("reading TOML needs Python 3.11 or later (tomllib); write the design as JSON") from None
        return from_dict(tomllib.loads(text))
    except (TypeError, ValueError) as exc:  # tomllib.TOMLDecodeError and json.JSONDecodeError are ValueErrors
        raise (TypeError if isinstance(exc, TypeError) else ValueError)(f"{path}: {exc}") from exc
