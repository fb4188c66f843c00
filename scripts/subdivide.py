#!/usr/bin/env python3
"""1-to-4 midpoint subdivision of a triangle mesh, for the benchmark's size ladder.

    scripts/subdivide.py IN.(obj|off) OUT.(obj|ply|stl) [levels]

Each level splits every triangle into four at its edge midpoints (shared edges share
their midpoint, so a closed mesh stays closed): faces x4 per level, the surface unchanged.
Reads OFF and OBJ ('v' and 'f' lines; polygons fanned). Writes ASCII OBJ (6 decimals),
binary little-endian PLY (float32 vertices, int32 index lists) or binary STL.
Standard library only.
"""
import struct
import sys


def read_mesh(path):
    verts, faces = [], []
    with open(path) as f:
        if path.lower().endswith(".off"):
            words = [w for line in f for w in line.split("#")[0].split()]
            nv, nf = int(words[1]), int(words[2])
            at = 4
            for _ in range(nv):
                verts.append(tuple(float(x) for x in words[at:at + 3]))
                at += 3
            for _ in range(nf):
                k = int(words[at])
                poly = [int(x) for x in words[at + 1:at + 1 + k]]
                at += 1 + k
                faces += [(poly[0], poly[i], poly[i + 1]) for i in range(1, k - 1)]
        else:
            for line in f:
                t = line.split("#")[0].split()
                if not t:
                    continue
                if t[0] == "v":
                    verts.append(tuple(float(x) for x in t[1:4]))
                elif t[0] == "f":
                    poly = [int(c.split("/")[0]) for c in t[1:]]
                    poly = [i - 1 if i > 0 else len(verts) + i for i in poly]
                    faces += [(poly[0], poly[i], poly[i + 1]) for i in range(1, len(poly) - 1)]
    return verts, faces


def subdivide(verts, faces):
    verts = list(verts)
    mid = {}

    def midpoint(a, b):
        key = (a, b) if a < b else (b, a)
        m = mid.get(key)
        if m is None:
            pa, pb = verts[a], verts[b]
            m = len(verts)
            verts.append(((pa[0] + pb[0]) * 0.5, (pa[1] + pb[1]) * 0.5, (pa[2] + pb[2]) * 0.5))
            mid[key] = m
        return m

    out = []
    for a, b, c in faces:
        ab, bc, ca = midpoint(a, b), midpoint(b, c), midpoint(c, a)
        out += [(a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca)]
    return verts, out


def write_mesh(path, verts, faces):
    low = path.lower()
    if low.endswith(".obj"):
        with open(path, "w") as f:
            f.write("".join("v %.6f %.6f %.6f\n" % v for v in verts))
            f.write("".join("f %d %d %d\n" % (a + 1, b + 1, c + 1) for a, b, c in faces))
    elif low.endswith(".ply"):
        with open(path, "wb") as f:
            f.write(("ply\nformat binary_little_endian 1.0\nelement vertex %d\nproperty float x\n"
                     "property float y\nproperty float z\nelement face %d\n"
                     "property list uchar int vertex_indices\nend_header\n" % (len(verts), len(faces))).encode())
            f.write(b"".join(struct.pack("<3f", *v) for v in verts))
            f.write(b"".join(struct.pack("<B3i", 3, *t) for t in faces))
    elif low.endswith(".stl"):
        with open(path, "wb") as f:
            f.write(b"hatch benchmark mesh".ljust(80, b" ") + struct.pack("<I", len(faces)))
            f.write(b"".join(struct.pack("<12fH", 0, 0, 0, *verts[a], *verts[b], *verts[c], 0)
                             for a, b, c in faces))
    else:
        sys.exit("subdivide.py: output must be .obj, .ply or .stl")


def main():
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__)
    verts, faces = read_mesh(sys.argv[1])
    for _ in range(int(sys.argv[3]) if len(sys.argv) == 4 else 1):
        verts, faces = subdivide(verts, faces)
    write_mesh(sys.argv[2], verts, faces)


if __name__ == "__main__":
    main()
