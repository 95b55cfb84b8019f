"""The nearest valid name, for the messages of a mistyped key or keyword."""

import difflib
from collections.abc import Iterable


def did_you_mean(name: object, options: Iterable[str]) -> str:
    """``" (did you mean 'front_pitch'?)"`` for the option nearest `name`: the closest by difflib's ratio (at
    least 0.6), else the one option that `name` begins (``bore`` for ``bore_diameter``); ``""`` when none is
    near or `name` is not a str."""
    if not isinstance(name, str):
        return ""
    options = list(options)
    near = difflib.get_close_matches(name, options, n=1)
    if not near and name:
        near = [o for o in options if o.startswith(name)]
    return f" (did you mean {near[0]!r}?)" if len(near) == 1 else ""
