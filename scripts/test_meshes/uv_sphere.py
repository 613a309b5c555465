#!/usr/bin/python3
"""Writes a UV sphere (tests/data/corpus/extra/uv_sphere_M.obj): usage uv_sphere.py M N OUT.obj.
After quadrangulation of the pole fans the poles have valence M."""
# UV sphere: m segments, n rings, quads between rings and triangle fans at the poles, vertices
# and normals exact on the unit sphere.
import math, sys
m, n, out = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
verts = [(0.0, 0.0, 1.0)]
for i in range(1, n):
    t = math.pi * i / n
    for j in range(m):
        p = 2 * math.pi * j / m
        verts.append((math.sin(t) * math.cos(p), math.sin(t) * math.sin(p), math.cos(t)))
verts.append((0.0, 0.0, -1.0))
ring = lambda i, j: 1 + (i - 1) * m + j % m
faces = [[0 + 1, ring(1, j) + 1, ring(1, j + 1) + 1] for j in range(m)]
for i in range(1, n - 1):
    faces += [[ring(i, j) + 1, ring(i + 1, j) + 1, ring(i + 1, j + 1) + 1, ring(i, j + 1) + 1] for j in range(m)]
south = len(verts)
faces += [[ring(n - 1, j + 1) + 1, ring(n - 1, j) + 1, south] for j in range(m)]
with open(out, "w") as f:
    f.write("# surface sphere radius=1 (uv sphere %d x %d, triangle fans at the poles)\n" % (m, n))
    for v in verts: f.write("v %.17g %.17g %.17g\n" % v)
    for v in verts: f.write("vn %.17g %.17g %.17g\n" % v)
    for q in faces: f.write("f " + " ".join("%d//%d" % (k, k) for k in q) + "\n")
