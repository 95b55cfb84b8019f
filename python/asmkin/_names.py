"""The nearest valid name, for the messages of a mistyped key or keyword."""

import difflib
from collections.abc import Iterable


def did_you_mean(name: object, options: Iterable[str]) -> str:
    """``" (did you mean 'front_pitch'?)"`` for the option nearest `name` (difflib's ratio at least 0.6), or
    ``""`` when none is near or `name` is not a str."""
    if not isinstance(name, str):
        return ""
    near = difflib.get_close_matches(name, list(options), n=1)
    return f" (did you mean {near[0]!r}?)" if near else ""
