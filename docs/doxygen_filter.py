"""Doxygen INPUT_FILTER (docs/Doxyfile): reads the headers' plain `//` comments as Doxygen comments.

The headers keep the house style, `//` comments, and Doxygen sees them as documentation:

* the `#pragma once` line becomes `/// \\file`, so that the comment under it documents the header;
* a comment on lines of its own documents the declaration below it (`///`), and the block of
  declarations that follows it up to a blank line or another comment (`///<` with the same text on the
  line where each later declaration ends), as in `frames()` / `forward()` of mechanism.hpp;
* a comment after code documents that code (`///<`), and so do the comment lines aligned under it.

Line numbers are kept, so that Doxygen's warnings point at the header's own lines.
"""

import re
import sys

_TRAILING = re.compile(r"^(?P<code>.*?\S)(?P<gap>\s+)//(?!/)(?P<text>.*)$")
_OWN_LINE = re.compile(r"^(?P<indent>\s*)//(?!/)(?P<text>.*)$")
_NOT_A_MEMBER = re.compile(r"^(\}|#|public:|private:|protected:)")


def filtered(lines: list[str]) -> list[str]:
    out = []
    trailing_column = -1  # column of the `//` of the trailing comment the previous line ended with
    block = ""  # the own-line comment documenting the current block of declarations
    statements = 0  # declarations ended in the current block
    commented = False  # the current declaration has a comment of its own
    for original in lines:
        line = original
        own = _OWN_LINE.match(line)
        trailing = None if own else _TRAILING.match(line)
        code = line.strip() if not trailing else trailing["code"].strip()
        if line.strip() == "#pragma once":
            line, trailing_column = "/// \\file", -1
        elif own and len(own["indent"]) == trailing_column:
            line = f"{own['indent']}///<{own['text']}"
        elif own:
            block = (block + " " if statements == 0 and block else "") + own["text"].strip()
            statements, commented = 0, True
            line, trailing_column = f"{own['indent']}///{own['text']}", -1
        elif not code or _NOT_A_MEMBER.match(code):
            block, statements, trailing_column = "", 0, -1
        else:
            ends = code.endswith((";", "}"))
            if trailing and '"' not in trailing["code"]:
                trailing_column, commented = len(trailing["code"]) + len(trailing["gap"]), True
                line = f"{trailing['code']}{trailing['gap']}///<{trailing['text']}"
            else:
                trailing_column = -1
                if ends and block and statements > 0 and not commented:
                    line = f"{line}  ///< {block}"
            if ends:
                statements, commented = statements + 1, False
        out.append(line)
    return out


if __name__ == "__main__":
    with open(sys.argv[1], encoding="utf-8") as f:
        sys.stdout.write("\n".join(filtered(f.read().splitlines())) + "\n")
