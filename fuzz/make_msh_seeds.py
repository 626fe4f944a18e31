#!/usr/bin/env python3
"""Writes the seed corpus of fuzz_msh: small meshes encoded as fuzz_msh.cpp decodes them."""
import os
import sys

out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "corpus", "fuzz_msh")
os.makedirs(out, exist_ok=True)

LINE, TRI, QUAD, TET, HEX, PRISM, PYRAMID = 1, 2, 3, 4, 5, 6, 7
NAMES = {"": 0, "wall": 1, "inlet": 2, "outlet": 3}


def i8(v):
    q = int(round(v * 4))
    assert -128 <= q <= 127
    return q & 0xFF


def encode(dim, nodes, cells, groups, mode=0):
    """nodes: [(x, y, z)]; cells, and each group's entity: [(type, [[node index, ...], ...])]."""
    b = [dim - 2, mode, len(nodes)]
    for k, (x, y, z) in enumerate(nodes):
        if mode & 1:
            tag = k + 1
            b += [tag & 0xFF, tag >> 8]
        b += [i8(x), i8(y)]
        if dim == 3 or mode & 4:
            b.append(i8(z))

    def block(blocks, first):
        r = [len(blocks)]
        for gtype, elements in blocks:
            r += [gtype - first, len(elements)]
            for e in elements:
                r += list(e)
        return r

    b += block(cells, 0)
    b.append(len(groups))
    for name, tag, entities in groups:
        b += [NAMES[name], tag, len(entities)]
        for entity in entities:
            b += block(entity, 0)
    return bytes(b)


def write(name, data):
    with open(os.path.join(out, name), "wb") as f:
        f.write(data)


# Two triangles in a unit square, one wall patch on every edge.
sq = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)]
write("two_triangles", encode(2, sq, [(TRI, [[0, 1, 2], [0, 2, 3]])],
                              [("wall", 1, [[(LINE, [[0, 1], [1, 2], [2, 3], [3, 0]])]])]))
# 2 x 2 quadrilaterals with inlet, outlet and walls.
grid = [(i * 0.5, j * 0.5, 0) for j in range(3) for i in range(3)]
n = lambda i, j: j * 3 + i
quads = [[n(i, j), n(i + 1, j), n(i + 1, j + 1), n(i, j + 1)] for j in range(2) for i in range(2)]
write("quads_2x2", encode(2, grid, [(QUAD, quads)], [
    ("inlet", 1, [[(LINE, [[n(0, 0), n(0, 1)], [n(0, 1), n(0, 2)]])]]),
    ("outlet", 2, [[(LINE, [[n(2, 0), n(2, 1)], [n(2, 1), n(2, 2)]])]]),
    ("wall", 3, [[(LINE, [[n(0, 0), n(1, 0)], [n(1, 0), n(2, 0)], [n(0, 2), n(1, 2)], [n(1, 2), n(2, 2)]])]]),
]))
# Mixed triangles and a quadrilateral, explicit node tags.
write("mixed_2d", encode(2, grid, [(QUAD, quads[:2]), (TRI, [[n(0, 1), n(1, 1), n(1, 2)], [n(0, 1), n(1, 2), n(0, 2)]])],
                         [("", 5, [[(LINE, [[n(0, 0), n(1, 0)]])]])], mode=1))
# One tetrahedron, one hexahedron, a prism and a pyramid in 3D.
tet = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
write("tetrahedron", encode(3, tet, [(TET, [[0, 1, 2, 3]])],
                            [("wall", 1, [[(TRI, [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])]])]))
cube = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]
write("hexahedron", encode(3, cube, [(HEX, [[0, 1, 2, 3, 4, 5, 6, 7]])],
                           [("inlet", 1, [[(QUAD, [[0, 3, 2, 1]])]]), ("wall", 2, [[(QUAD, [[4, 5, 6, 7], [0, 1, 5, 4]])]])]))
write("prism_pyramid", encode(3, cube + [(0.5, 0.5, 1.5)],
                              [(PRISM, [[0, 1, 2, 4, 5, 6]]), (PYRAMID, [[4, 5, 6, 7, 8]])],
                              [("outlet", 1, [[(TRI, [[0, 1, 2]]), (QUAD, [[0, 1, 5, 4]])]])]))
# Hostile: a duplicate triangle, a triangle with a repeated node, an inverted (folded) pair.
write("duplicate_triangle", encode(2, sq, [(TRI, [[0, 1, 2], [0, 1, 2], [0, 2, 3]])], []))
write("degenerate_triangle", encode(2, sq, [(TRI, [[0, 1, 1], [0, 2, 3]])], []))
write("folded_pair", encode(2, sq + [(0.5, 0.25, 0)], [(TRI, [[0, 1, 2], [0, 1, 4]])], []))
