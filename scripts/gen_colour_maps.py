#!/usr/bin/env python3
"""Writes src/core/plot/colour_map_data.cpp, the colour-map tables as data.

Usage: scripts/gen_colour_maps.py MATPLOTLIB_DIR > src/core/plot/colour_map_data.cpp
MATPLOTLIB_DIR holds matplotlib's _cm_listed.py and _cm.py (Debian 12's
python3-matplotlib 3.6.3: /usr/lib/python3/dist-packages/matplotlib).

viridis, magma, inferno, plasma: _cm_listed.py's 256-entry tables (Smith and
van der Walt, CC0). cividis: _cm_listed.py (Nunez, Anderton and Renslow, PLoS
ONE 2018). coolwarm: _cm.py's 33 control points (Moreland 2009), linear
between them to 256 entries. greys: computed here, CIE L* from 100 (white)
down to 0 (black) in equal steps, so equal steps look equally different.
"""
import ast
import sys


def read_tables(path, names):
    tree = ast.parse(open(path).read())
    out = {}
    for node in tree.body:
        if isinstance(node, ast.Assign) and isinstance(node.targets[0], ast.Name):
            name = node.targets[0].id
            if name in names:
                out[name] = ast.literal_eval(node.value)
    return out


def resample_segments(seg, n=256):
    """matplotlib segment data {'red': [(x, y0, y1)...], ...} -> n rgb rows."""
    rows = []
    for i in range(n):
        t = i / (n - 1)
        row = []
        for ch in ("red", "green", "blue"):
            pts = seg[ch]
            for (x0, _, y0), (x1, y1, _) in zip(pts, pts[1:]):
                if x0 <= t <= x1:
                    row.append(y0 + (y1 - y0) * (t - x0) / (x1 - x0))
                    break
        rows.append(row)
    return rows


def l_star_grey(l_star):
    """sRGB value (0..1) of the grey with CIE lightness l_star."""
    fy = (l_star + 16) / 116
    y = fy ** 3 if fy ** 3 > 216 / 24389 else l_star * 27 / 24389
    return 12.92 * y if y <= 0.0031308 else 1.055 * y ** (1 / 2.4) - 0.055


def main():
    d = sys.argv[1]
    listed = read_tables(d + "/_cm_listed.py",
                         {"_viridis_data", "_magma_data", "_inferno_data", "_plasma_data", "_cividis_data"})
    seg = read_tables(d + "/_cm.py", {"_coolwarm_data"})
    maps = [("viridis", listed["_viridis_data"]), ("magma", listed["_magma_data"]),
            ("inferno", listed["_inferno_data"]), ("plasma", listed["_plasma_data"]),
            ("cividis", listed["_cividis_data"]),
            ("greys", [[l_star_grey(100 - 100 * i / 255)] * 3 for i in range(256)]),
            ("coolwarm", resample_segments(seg["_coolwarm_data"]))]
    print("// Colour-map tables (256 sRGB rows each, low to high, components 0..1),")
    print("// written by scripts/gen_colour_maps.py; do not edit by hand. Origins:")
    print("// viridis, magma, inferno, plasma: matplotlib's _cm_listed.py (Smith and")
    print("// van der Walt, CC0); cividis: the same file (Nunez, Anderton and Renslow,")
    print("// PLoS ONE 2018; matplotlib licence); coolwarm: matplotlib's _cm.py, the")
    print("// 33 control points of Moreland (2009), linear between them; greys:")
    print("// computed, CIE L* from 100 (white) to 0 (black) in equal steps.")
    print('#include "core/plot/colour_map_data.hpp"')
    print()
    print("namespace st::plot::data {")
    print()
    for name, rows in maps:
        assert len(rows) == 256, name
        print(f"const float k_{name}[256][3] = {{")
        for r in rows:
            print("    {" + ", ".join(f"{v:.6f}f" for v in r) + "},")
        print("};")
        print()
    print("const std::array<Table, %d> kTables = {{" % len(maps))
    for name, _ in maps:
        print(f'    {{"{name}", k_{name}}},')
    print("}};")
    print()
    print("}  // namespace st::plot::data")


main()
