#!/usr/bin/env python3
"""Writes the small models of the --pens-by tests (tests/cli/pens_cli_test.cpp) here:
two unit icospheres side by side along x (centres x = -1.5 and +1.5, a gap of 1 between
them), the left one the first part, the right one the second.

    two_materials.obj + .mtl  usemtl "red paint" (Kd 0.8 0.1 0.1) / "blue_2" (Kd 0.1 0.2 0.9)
    missing_mtl.obj           the same usemtl lines, its mtllib file absent
    groups.obj                g "Part.001" / "Part.002" (and usemtl lines it must ignore)
    face_colors.ply           ASCII PLY triangle soup (3 vertices per face), uchar face red green blue
Standard library only; run it from anywhere.
"""
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))


def icosphere(level):
    t = (1 + 5 ** 0.5) / 2
    v = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t), (0, -1, -t), (0, 1, -t),
         (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    v = [tuple(c / math.sqrt(sum(x * x for x in p)) for c in p) for p in v]
    f = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2), (10, 7, 6),
         (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10),
         (8, 6, 7), (9, 8, 1)]
    for _ in range(level):
        mid = {}

        def m(a, b):
            key = (min(a, b), max(a, b))
            if key not in mid:
                p = [(x + y) / 2 for x, y in zip(v[a], v[b])]
                n = math.sqrt(sum(x * x for x in p))
                v.append(tuple(x / n for x in p))
                mid[key] = len(v) - 1
            return mid[key]

        g = []
        for a, b, c in f:
            ab, bc, ca = m(a, b), m(b, c), m(c, a)
            g += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        f = g
    return v, f


def write_obj(name, parts, header, keyword, names, extra=None):
    with open(os.path.join(HERE, name), "w") as out:
        out.write(header)
        base = 0
        v, f = parts
        for k, dx in enumerate((-1.5, 1.5)):
            for p in v:
                out.write("v %.6f %.6f %.6f\n" % (p[0] + dx, p[1], p[2]))
            out.write("%s %s\n" % (keyword, names[k]))
            if extra:
                out.write("%s\n" % extra[k])
            for a, b, c in f:
                out.write("f %d %d %d\n" % (a + 1 + base, b + 1 + base, c + 1 + base))
            base += len(v)


def main():
    sphere = icosphere(2)
    with open(os.path.join(HERE, "two_materials.mtl"), "w") as out:
        out.write("# two paints\nnewmtl red paint\nKa 0 0 0\nKd 0.8 0.1 0.1\n\nnewmtl blue_2\nKd 0.1 0.2 0.9\n")
    write_obj("two_materials.obj", sphere, "mtllib two_materials.mtl\n", "usemtl", ["red paint", "blue_2"])
    write_obj("missing_mtl.obj", sphere, "mtllib no_such_file.mtl\n", "usemtl", ["red paint", "blue_2"])
    write_obj("groups.obj", sphere, "", "g", ["Part.001", "Part.002"], ["usemtl same", "usemtl same"])
    v, f = sphere
    colors = [(200, 30, 30), (30, 60, 220)]
    with open(os.path.join(HERE, "face_colors.ply"), "w") as out:
        out.write("ply\nformat ascii 1.0\ncomment two spheres, a soup, coloured faces\n")
        out.write("element vertex %d\nproperty float x\nproperty float y\nproperty float z\n" % (6 * len(f)))
        out.write("element face %d\nproperty list uchar int vertex_indices\n" % (2 * len(f)))
        out.write("property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n")
        for dx in (-1.5, 1.5):
            for tri in f:
                for i in tri:
                    out.write("%.6f %.6f %.6f\n" % (v[i][0] + dx, v[i][1], v[i][2]))
        for k in range(2):
            for i in range(len(f)):
                n = 3 * (k * len(f) + i)
                out.write("3 %d %d %d %d %d %d\n" % ((n, n + 1, n + 2) + colors[k]))


if __name__ == "__main__":
    main()
