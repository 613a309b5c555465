#!/usr/bin/python3
"""Writes the hex test meshes of tests/data/hex/ (run from the repository root):

ball.msh, ball.vtk   cube-sphere ball of radius 1: an inner cube of n^3 hexes and six blocks of
                     n x n x m hexes from its faces to the sphere (boundary nodes on the sphere)
cylinder.msh         O-grid cylinder of radius 1, z in [0, 2]: an inner square of n x n columns
                     and four blocks of n x m columns to the circle, nz layers
inverted.msh         the ball with hex 0's vertices mirrored (negative Jacobian)
mixed.vtk            one hexahedron and one tetrahedron
truncated.msh        ball.msh cut in the middle of its $Nodes section

Files are written by hand in the documented formats (Gmsh MSH 4.1 ASCII, VTK legacy 4.2).
"""
import numpy as np

N, M = 3, 2  # cells per cube edge, radial layers
A = 0.5      # inner cube half-size


def hex_corners(f, i, j, k):
    """The eight lattice corners of cell (i, j, k) of a block map f, in Gmsh/VTK order."""
    c = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]
    return [f(i + a, j + b, k + d) for a, b, d in c]


def orient(hexpts):
    """Vertex order with a positive Jacobian at vertex 0 (mirrors the cell otherwise)."""
    p = np.array(hexpts)
    if np.linalg.det(np.array([p[1] - p[0], p[3] - p[0], p[4] - p[0]])) < 0:
        return [hexpts[i] for i in (0, 3, 2, 1, 4, 7, 6, 5)]
    return hexpts


class Mesh:
    def __init__(self):
        self.nodes, self.index, self.hexes = [], {}, []

    def node(self, x):
        key = tuple(np.round(x, 9))
        if key not in self.index:
            self.index[key] = len(self.nodes)
            self.nodes.append(np.array(x, dtype=float))
        return self.index[key]

    def add(self, pts):
        self.hexes.append([self.node(x) for x in orient(pts)])


def ball():
    m = Mesh()
    t = lambda i: -A + 2 * A * i / N
    for i in range(N):
        for j in range(N):
            for k in range(N):
                m.add(hex_corners(lambda a, b, c: np.array([t(a), t(b), t(c)]), i, j, k))
    for axis in range(3):
        for sign in (-1, 1):
            def f(a, b, r, axis=axis, sign=sign):
                p = np.zeros(3)
                others = [d for d in range(3) if d != axis]
                p[axis] = sign * A
                p[others[0]], p[others[1]] = t(a), t(b)
                s = r / M
                return (1 - s) * p + s * p / np.linalg.norm(p)
            for i in range(N):
                for j in range(N):
                    for k in range(M):
                        m.add(hex_corners(f, i, j, k))
    return m


def cylinder(nz=3, height=2.0):
    m = Mesh()
    t = lambda i: -A + 2 * A * i / N


    def square(a, b, c):
        return np.array([t(a), t(b), height * c / nz])
    for i in range(N):
        for j in range(N):
            for k in range(nz):
                m.add(hex_corners(square, i, j, k))
    for side in range(4):
        def f(a, r, c, side=side):
            q = [(t(a), -A), (A, t(a)), (-t(a), A), (-A, -t(a))][side]
            q = np.array(q)
            s = r / M
            xy = (1 - s) * q + s * q / np.linalg.norm(q)
            return np.array([xy[0], xy[1], height * c / nz])
        for i in range(N):
            for j in range(M):
                for k in range(nz):
                    m.add(hex_corners(f, i, j, k))
    return m


def write_msh(path, m, hexes=None):
    hexes = m.hexes if hexes is None else hexes
    x = np.array(m.nodes)
    lo, hi = x.min(axis=0), x.max(axis=0)
    with open(path, "w") as out:
        out.write("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n")
        out.write("$Entities\n0 0 0 1\n1 %.17g %.17g %.17g %.17g %.17g %.17g 0 0\n$EndEntities\n"
                  % (*lo, *hi))
        n = len(m.nodes)
        out.write("$Nodes\n1 %d 1 %d\n3 1 0 %d\n" % (n, n, n))
        for i in range(n):
            out.write("%d\n" % (i + 1))
        for p in m.nodes:
            out.write("%.17g %.17g %.17g\n" % tuple(p))
        out.write("$EndNodes\n")
        e = len(hexes)
        out.write("$Elements\n1 %d 1 %d\n3 1 5 %d\n" % (e, e, e))
        for i, h in enumerate(hexes):
            out.write("%d %s\n" % (i + 1, " ".join(str(v + 1) for v in h)))
        out.write("$EndElements\n")


def write_vtk(path, nodes, cells):
    """cells: (vtk type, node list)."""
    with open(path, "w") as out:
        out.write("# vtk DataFile Version 4.2\nhex test mesh\nASCII\nDATASET UNSTRUCTURED_GRID\n")
        out.write("POINTS %d double\n" % len(nodes))
        for p in nodes:
            out.write("%.17g %.17g %.17g\n" % tuple(p))
        out.write("CELLS %d %d\n" % (len(cells), sum(len(c) + 1 for _, c in cells)))
        for _, c in cells:
            out.write("%d %s\n" % (len(c), " ".join(map(str, c))))
        out.write("CELL_TYPES %d\n" % len(cells))
        for t, _ in cells:
            out.write("%d\n" % t)


def main():
    d = "tests/data/hex/"
    b = ball()
    write_msh(d + "ball.msh", b)
    write_vtk(d + "ball.vtk", b.nodes, [(12, h) for h in b.hexes])
    write_msh(d + "cylinder.msh", cylinder())
    inverted = [list(h) for h in b.hexes]
    inverted[0] = [inverted[0][i] for i in (0, 3, 2, 1, 4, 7, 6, 5)]
    write_msh(d + "inverted.msh", b, inverted)
    cube = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1),
            (0.5, 0.5, 2)]
    write_vtk(d + "mixed.vtk", cube, [(12, list(range(8))), (10, [4, 5, 6, 8])])
    text = open(d + "ball.msh").read()
    cut = text.index("$Nodes") + (text.index("$EndNodes") - text.index("$Nodes")) // 2
    open(d + "truncated.msh", "w").write(text[:cut])
    print("ball: %d nodes, %d hexes" % (len(b.nodes), len(b.hexes)))


if __name__ == "__main__":
    main()
