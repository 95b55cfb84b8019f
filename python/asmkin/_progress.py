"""A dependency-free progress bar for long grids, drawn on standard error."""

import sys
import time
from typing import Callable, Optional, TextIO, Union

#: Grids from this many samples up show a bar by default (when standard error is a terminal).
AUTO_SAMPLES = 50_000_000


class Bar:
    """Draws ``label  42% [########          ] 4.2e+08/1e+09 samples  3.1 s`` on one line."""

    def __init__(self, samples: int, label: str, stream: Optional[TextIO] = None):
        self.samples, self.label = samples, label
        self.stream = stream if stream is not None else sys.stderr
        self.start = time.monotonic()

    def __call__(self, fraction: float) -> None:
        width = 30
        filled = round(width * fraction)
        self.stream.write(
            f"\r{self.label} {100 * fraction:3.0f}% [{'#' * filled}{' ' * (width - filled)}] "
            f"{fraction * self.samples:.2g}/{self.samples:.2g} samples {time.monotonic() - self.start:5.1f} s"
        )
        if fraction >= 1.0:
            self.stream.write("\n")
        self.stream.flush()


def make(
    progress: Union[bool, Callable[[float], Optional[bool]], None], samples: int, label: str
) -> Optional[Callable[[float], Optional[bool]]]:
    """The callback for ``progress=``: None shows a bar for large grids on a terminal, True always,
    False never; a callable is used as it is."""
    if callable(progress) and not isinstance(progress, bool):
        return progress
    if progress is not None and not isinstance(progress, bool):
        raise TypeError(
            f"progress: expected None, True, False or a callable taking the fraction done, got "
            f"{type(progress).__name__}"
        )
    if progress is None:
        progress = samples >= AUTO_SAMPLES and sys.stderr.isatty()
    return Bar(samples, label) if progress else None
