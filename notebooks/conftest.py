"""`pytest --nbmake notebooks` fails a notebook whose cell shows a figure as text, not as an image.

A matplotlib figure that IPython cannot render comes out as the text/plain ``<Figure size 1200x600 with 6 Axes>``
alone (issue 10, 12_modes_ik_design). nbmake executes each notebook in `NotebookRun.execute`; this wraps it to
look at the executed outputs and turns such an output into nbmake's own notebook error, reported as one.
"""

import re

from nbformat import NotebookNode
from nbmake.nb_result import NotebookError, NotebookResult
from nbmake.nb_run import NotebookRun

FIGURE_TEXT = re.compile(r"<Figure size \d+(\.\d+)?x\d+(\.\d+)? with \d+ Axes>")


def text_figures(nb: NotebookNode) -> list[tuple[int, str]]:
    """(cell index, text) of every output that shows a figure as text/plain without an image/png."""
    found = []
    for index, cell in enumerate(nb.cells):
        for output in cell.get("outputs", []):
            data = output.get("data", {})
            figure = FIGURE_TEXT.search("".join(data.get("text/plain", "")))  # a str, or a list of lines
            if figure and "image/png" not in data:
                found.append((index, figure.group()))
    return found


_execute = NotebookRun.execute


def _execute_and_check_figures(self: NotebookRun) -> NotebookResult:
    result = _execute(self)
    found = text_figures(result.nb)
    if result.error is None and found:
        cells = ", ".join(f"cell {i}: {text}" for i, text in found)
        summary = f"a figure shown as text, not as an image ({cells})"
        result.error = NotebookError(summary=summary, trace=summary, failing_cell_index=found[0][0])
    return result


NotebookRun.execute = _execute_and_check_figures
