"""Every public declaration of cpp/include/asmkin/*.hpp has a comment (detail/ is internal).

The parser is scripts/gen_api_docs.py's `parse_header`; its module docstring gives the rules (what a
declaration is, and when a comment documents it). docs/api-cpp.md is generated from the same parse.
"""

import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "scripts"))
import gen_api_docs as gen  # noqa: E402

HEADERS = sorted((ROOT / "cpp" / "include" / "asmkin").glob("*.hpp"))


@pytest.mark.parametrize("path", HEADERS, ids=lambda p: p.name)
def test_every_public_declaration_is_commented(path):
    header = gen.parse_header(path)
    assert header.summary, f"{path.name}: no file comment after #pragma once"
    gaps = [f"{path.name}:{d.line}: {d.text}" for d in header.declarations if not d.documented]
    assert gaps == []


def test_the_headers_are_found():
    names = {p.name for p in HEADERS}
    assert {"mechanism.hpp", "transforms.hpp", "workspace.hpp"} <= names
    counts = {p.name: len(gen.parse_header(p).declarations) for p in HEADERS}
    assert counts["mechanism.hpp"] > 30 and sum(counts.values()) > 400


def test_the_parser_finds_a_gap(tmp_path):
    header = tmp_path / "example.hpp"
    header.write_text(
        "#pragma once\n"
        "// An example.\n"
        "namespace asmkin {\n"
        "// Documented.\n"
        "struct A {\n"
        "    double x;  // trailing\n"
        "    double y;\n"
        "\n"
        "    double z;\n"
        "    bool operator==(const A& o) const { return x == o.x; }\n"
        "\n"
        "private:\n"
        "    double hidden;\n"
        "};\n"
        "\n"
        "double f(double a,\n"
        "         double b);\n"
        "namespace detail {\n"
        "double internal();\n"
        "}  // namespace detail\n"
        "}  // namespace asmkin\n",
        encoding="utf-8",
    )
    parsed = gen.parse_header(header)
    by_text = {d.text: d.documented for d in parsed.declarations}
    assert by_text == {
        "struct A": True,
        "double x;": True,  # trailing comment
        "double y;": True,  # follows x in the same block
        "double z;": False,  # after a blank line
        "bool operator==(const A& o) const;": True,  # comparison operators are exempt
        "double f(double a, double b);": False,
    }
