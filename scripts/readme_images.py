"""Regenerate the pictures the README shows, under docs/images/, from the reference design.

Run it after a change that alters them: ``python scripts/readme_images.py``. They are a few of the pictures
``asmkin reproduce --out DIR`` writes (``asmkin.plotting.FIGURES`` and ``save_sweep``), at a resolution
for a web page; ``tests/python/test_examples.py`` checks that the README shows exactly these files.
"""

from pathlib import Path

from asmkin import plotting

OUT = Path(__file__).resolve().parents[1] / "docs" / "images"
#: The README's pictures, by their stems in plotting.FIGURES, in the order it shows them.
STEMS = ("mechanism_neutral", "linkage_steer_right", "fig08_steer", "fig11_workspace")


def main() -> None:
    for path in plotting.save_figures(OUT, formats=("png",), dpi=90, stems=STEMS):
        print(f"wrote {path}")
    print(f"wrote {plotting.save_sweep(OUT, dpi=60)}")


if __name__ == "__main__":
    main()
