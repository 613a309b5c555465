#!/usr/bin/python3
"""Writes tests/data/corpus/extra/nonplanar_hexahedron.obj: usage nonplanar_hexahedron.py OUT.obj.

A closed hexahedron (6 quads, 8 vertices of valence 3) whose faces are not planar: the unit
cube [-1, 1]^3 with each vertex moved by a fixed offset of up to 0.3 (no normals in the file,
so the Sec. 4 estimate is used). The header names the largest face non-planarity: the distance
of a face's corners from their least-squares plane, relative to the face's diagonal.
"""
import sys

import numpy as np

CORNERS = [(x, y, z) for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]
OFFSETS = [(0.3, -0.1, 0.2), (-0.2, 0.25, -0.1), (0.1, 0.2, 0.3), (-0.25, -0.15, 0.1),
           (0.2, 0.1, -0.3), (-0.1, -0.3, 0.15), (0.25, -0.2, -0.1), (-0.15, 0.3, -0.25)]
# Counter-clockwise seen from outside.
FACES = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]


def non_planarity(points):
    centred = points - points.mean(axis=0)
    normal = np.linalg.svd(centred)[2][-1]
    diagonal = max(np.linalg.norm(points[0] - points[2]), np.linalg.norm(points[1] - points[3]))
    return np.abs(centred @ normal).max() / diagonal


def main(path):
    vertices = np.array(CORNERS, dtype=float) + np.array(OFFSETS)
    worst = max(non_planarity(vertices[list(face)]) for face in FACES)
    with open(path, "w") as out:
        out.write("# surface none (cube with perturbed vertices: 6 non-planar quads, "
                  "max corner distance from the face plane / diagonal %.3f)\n" % worst)
        for v in vertices:
            out.write("v %.6f %.6f %.6f\n" % tuple(v))
        for face in FACES:
            out.write("f " + " ".join(str(i + 1) for i in face) + "\n")


if __name__ == "__main__":
    main(sys.argv[1])
