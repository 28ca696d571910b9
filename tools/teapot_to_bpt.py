#!/usr/bin/env python3
"""Convert three.js's TeapotGeometry.js (npm package `three`, examples/jsm/geometries/) into the
classic .bpt text format: a line with the patch count, then per patch a line `3 3` and 16 lines
`x y z`, row by row (row index first). Usage: teapot_to_bpt.py TeapotGeometry.js > teapot.bpt"""
import re, sys

src = open(sys.argv[1]).read()
def array(name):
    body = re.search(name + r"\s*=\s*\[(.*?)\];", src, re.S).group(1)
    body = re.sub(r"/\*.*?\*/", "", body, flags=re.S)
    return [float(t.replace(" ", "")) for t in body.split(",") if t.strip()]
patches = [int(v) for v in array("teapotPatches")]
verts = array("teapotVertices")
# three.js stores 290 vertices (the original data set is usually quoted as 306).
assert len(patches) == 32 * 16 and len(verts) % 3 == 0 and max(patches) < len(verts) // 3, (len(patches), len(verts))
out = [str(len(patches) // 16)]
for p in range(len(patches) // 16):
    out.append("3 3")
    for k in range(16):
        i = patches[p * 16 + k]
        out.append("%s %s %s" % tuple(repr(verts[i * 3 + j]).rstrip("0").rstrip(".") if verts[i * 3 + j] != 0 else "0" for j in range(3)))
print("\n".join(out))
