"""Binary PLY, ASCII and binary STL fuzz seeds from two small shipped OBJ models (scripts/fuzz.sh)."""
import pathlib
import struct
import sys


def read_obj(path):
    verts, faces = [], []
    for line in path.read_text().splitlines():
        w = line.split()
        if w and w[0] == "v":
            verts.append(tuple(float(x) for x in w[1:4]))
        elif w and w[0] == "f":
            idx = [int(x.split("/")[0]) - 1 for x in w[1:]]
            faces += [(idx[0], idx[i], idx[i + 1]) for i in range(1, len(idx) - 1)]
    return verts, faces


def main(data, out):
    for obj in ["spot_quads.obj", "teapot.obj"]:
        v, f = read_obj(pathlib.Path(data) / obj)
        stem = obj[:-4]
        head = (f"ply\nformat binary_little_endian 1.0\nelement vertex {len(v)}\nproperty float x\nproperty float y\n"
                f"property float z\nelement face {len(f)}\nproperty list uchar int vertex_indices\nend_header\n")
        body = b"".join(struct.pack("<fff", *p) for p in v) + b"".join(struct.pack("<Biii", 3, *t) for t in f)
        (pathlib.Path(out) / "ply" / f"{stem}-binary.ply").write_bytes(head.encode() + body)
        tris = [(v[a], v[b], v[c]) for a, b, c in f]
        text = "solid s\n" + "".join("facet normal 0 0 0\nouter loop\n" + "".join(f"vertex {x} {y} {z}\n" for x, y, z in t)
                                     + "endloop\nendfacet\n" for t in tris) + "endsolid s\n"
        (pathlib.Path(out) / "stl" / f"{stem}-ascii.stl").write_text(text)
        binary = b"\0" * 80 + struct.pack("<I", len(tris)) + b"".join(
            struct.pack("<3f", 0, 0, 0) + b"".join(struct.pack("<3f", *p) for p in t) + b"\0\0" for t in tris)
        (pathlib.Path(out) / "stl" / f"{stem}-binary.stl").write_bytes(binary)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
