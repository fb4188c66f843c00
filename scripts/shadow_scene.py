#!/usr/bin/env python3
"""The cast-shadow scene of the README and the tests: a sphere above a ground plane.

    scripts/shadow_scene.py OUT.obj

A UV sphere (radius 1, 48 x 24 segments, poles as fans) centred 1.6 above the square
[-2.5, 2.5]^2 of the z = 0 plane (20 x 20 quads, two triangles each). Lit from above
(--up z --light X,Y,-1) its shadow falls on the plane. Standard library only.
"""
import math
import sys


def main(out_path):
    verts, faces = [], []
    seg, rings = 48, 24
    verts.append((0.0, 0.0, 2.6))
    for i in range(1, rings):
        th = math.pi * i / rings
        for j in range(seg):
            ph = 2 * math.pi * j / seg
            verts.append((math.sin(th) * math.cos(ph), math.sin(th) * math.sin(ph), 1.6 + math.cos(th)))
    verts.append((0.0, 0.0, 0.6))
    ring = lambda i, j: 1 + (i - 1) * seg + j % seg
    bottom = len(verts) - 1
    for j in range(seg):
        faces.append((0, ring(1, j), ring(1, j + 1)))
        faces.append((bottom, ring(rings - 1, j + 1), ring(rings - 1, j)))
    for i in range(1, rings - 1):
        for j in range(seg):
            a, b, c, d = ring(i, j), ring(i, j + 1), ring(i + 1, j), ring(i + 1, j + 1)
            faces += [(a, c, b), (b, c, d)]
    base, n = len(verts), 20
    for i in range(n + 1):
        for j in range(n + 1):
            verts.append((-2.5 + 5.0 * j / n, -2.5 + 5.0 * i / n, 0.0))
    for i in range(n):
        for j in range(n):
            a = base + i * (n + 1) + j
            faces += [(a, a + 1, a + n + 2), (a, a + n + 2, a + n + 1)]
    with open(out_path, "w") as f:
        f.write("# sphere over a plane (scripts/shadow_scene.py)\n")
        for v in verts:
            f.write("v %.6f %.6f %.6f\n" % v)
        for t in faces:
            f.write("f %d %d %d\n" % (t[0] + 1, t[1] + 1, t[2] + 1))


if __name__ == "__main__":
    main(sys.argv[1])
