"""Doxygen INPUT_FILTER (docs/Doxyfile): reads the headers' plain `//` comments as Doxygen comments.

The headers keep the house style, `//` comments, and Doxygen sees them as documentation:

* the `#pragma once` line becomes `/// \\file`, so that the comment under it documents the header;
* a comment on lines of its own documents the declaration below it (`///`);
* a comment after code documents that code (`///<`), and so do the comment lines aligned under it;
* a declaration with no comment that directly follows one of the same block (no blank line, no comment
  between them) shares its documentation (`///<` with the same text where it ends), as `kc()` and `ks()`
  share the comment above `k0()` in cylinder_linkage.hpp.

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
    above: list[str] = []  # the own-line comment just above
    doc = ""  # the documentation of the declaration being read
    previous = ""  # the documentation of the declaration before it in the same block
    in_statement = False  # a declaration has begun on an earlier line and not ended
    for original in lines:
        line = original
        own = _OWN_LINE.match(line)
        trailing = None if own else _TRAILING.match(line)
        code = trailing["code"].strip() if trailing else line.strip()
        if line.strip() == "#pragma once":
            line = "/// \\file"
        elif own and len(own["indent"]) == trailing_column:
            line = f"{own['indent']}///<{own['text']}"
            previous += own["text"]
        elif own:
            above = (
                [*above, own["text"].strip()] if out and _OWN_LINE.match(lines[len(out) - 1]) else [own["text"].strip()]
            )
            line, trailing_column = f"{own['indent']}///{own['text']}", -1
        elif not code or _NOT_A_MEMBER.match(code):
            above, doc, previous, in_statement, trailing_column = [], "", "", False, -1
        else:
            if not in_statement:
                doc, above = " ".join(above), []
            trailing_column = -1
            if trailing and '"' not in trailing["code"]:
                trailing_column = len(trailing["code"]) + len(trailing["gap"])
                line = f"{trailing['code']}{trailing['gap']}///<{trailing['text']}"
                doc = doc or trailing["text"].strip()
            in_statement = False
            if code.endswith((";", "}")):
                if not doc and previous:
                    line = f"{line}  ///< {previous}"
                previous = doc or previous
            elif code.endswith("{"):  # a scope opens: its first member follows no declaration
                previous = ""
            else:
                in_statement = True
        out.append(line)
    return out


if __name__ == "__main__":
    with open(sys.argv[1], encoding="utf-8") as f:
        sys.stdout.write("\n".join(filtered(f.read().splitlines())) + "\n")
