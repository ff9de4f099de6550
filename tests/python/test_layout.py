"""The core's rooms (docs/development.md): each includes only rooms before it in the order
src/core/CMakeLists.txt states, so that no cycle runs between rooms; every source of a room
is listed under it."""

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
CORE = ROOT / "src" / "core"


def _order():
    text = (CORE / "CMakeLists.txt").read_text()
    m = re.search(r"order and never back: ([a-z, ]+)\.", text)
    assert m, "src/core/CMakeLists.txt states no room order"
    return [r.strip() for r in m.group(1).split(",")]


def test_rooms_include_only_earlier_rooms():
    order = _order()
    rank = {r: i for i, r in enumerate(order)}
    bad = []
    for f in sorted(CORE.rglob("*.[ch]")):
        room = f.relative_to(CORE).parts[0]
        assert room in rank, f"{f}: room {room} is not in the stated order"
        for inc in re.findall(r'^#include "([a-z_]+)/', f.read_text(), re.M):
            if inc != "twinalign" and inc != room and rank[inc] > rank[room]:
                bad.append(f"{f.relative_to(ROOT)} includes {inc}/")
    assert not bad, "\n".join(bad)


def test_every_core_source_is_built():
    text = (CORE / "CMakeLists.txt").read_text()
    listed = set(re.findall(r"\b([a-z_]+/(?:generated/)?[a-z_]+\.c)\b", text))
    profiles = {f"vendor/{p}.c" for p in ("sbg", "xsens", "oxts")} | \
               {f"vendor/generated/ta_{p}.c" for p in ("sbg", "xsens", "oxts")}
    on_disk = {str(f.relative_to(CORE)) for f in CORE.rglob("*.c")}
    assert on_disk - listed - profiles == set()
