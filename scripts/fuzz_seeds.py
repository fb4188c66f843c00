"""Fuzz seeds under libFuzzer's 64 KB -max_len from two small shipped OBJ models (scripts/fuzz.sh): OBJ (small,
every index form), ASCII and binary little- and big-endian PLY (the big-endian one with face colours, quads kept),
OFF, ASCII and binary STL, each also of the models' first 12 faces alone.
The shipped PLY and OFF files are larger than -max_len, so without these the fuzzer sees only their heads."""
import pathlib
import struct
import sys


def read_obj(path):
    verts, polys = [], []
    for line in path.read_text().splitlines():
        w = line.split()
        if w and w[0] == "v":
            verts.append(tuple(float(x) for x in w[1:4]))
        elif w and w[0] == "f":
            polys.append([int(x.split("/")[0]) - 1 for x in w[1:]])
    return verts, polys


def triangles(polys):
    return [(p[0], p[i], p[i + 1]) for p in polys for i in range(1, len(p) - 1)]


def ply_header(fmt, nv, nf, colour=False, count="uchar", index="int"):
    return (f"ply\nformat {fmt} 1.0\ncomment fuzz seed\nelement vertex {nv}\nproperty float x\nproperty float y\n"
            f"property float z\nelement face {nf}\nproperty list {count} {index} vertex_indices\n"
            + ("property uchar red\nproperty uchar green\nproperty uchar blue\n" if colour else "")
            + "end_header\n")


def write_ply(out, stem, v, polys):
    f = triangles(polys)
    body = b"".join(struct.pack("<fff", *p) for p in v) + b"".join(struct.pack("<Biii", 3, *t) for t in f)
    (out / "ply" / f"{stem}-binary.ply").write_bytes(ply_header("binary_little_endian", len(v), len(f)).encode() + body)
    body = b"".join(struct.pack(">fff", *p) for p in v) + b"".join(
        struct.pack(">H", len(p)) + b"".join(struct.pack(">I", i) for i in p) + bytes([200, 100, 50]) for p in polys)
    head = ply_header("binary_big_endian", len(v), len(polys), colour=True, count="ushort", index="uint")
    (out / "ply" / f"{stem}-binary-be.ply").write_bytes(head.encode() + body)
    text = "".join(f"{x} {y} {z}\n" for x, y, z in v)
    text += "".join(f"{len(p)} " + " ".join(map(str, p)) + "\n" for p in polys)
    (out / "ply" / f"{stem}-ascii.ply").write_text(ply_header("ascii", len(v), len(polys)) + text)


def write_off(out, stem, v, polys):
    text = f"OFF\n# fuzz seed\n{len(v)} {len(polys)} 0\n" + "".join(f"{x} {y} {z}\n" for x, y, z in v) + "".join(
        f"{len(p)} " + " ".join(map(str, p)) + "\n" for p in polys)
    (out / "off" / f"{stem}.off").write_text(text)


def write_stl(out, stem, v, polys):
    tris = [(v[a], v[b], v[c]) for a, b, c in triangles(polys)]
    text = "solid s\n" + "".join("facet normal 0 0 0\nouter loop\n" + "".join(f"vertex {x} {y} {z}\n" for x, y, z in t)
                                 + "endloop\nendfacet\n" for t in tris) + "endsolid s\n"
    (out / "stl" / f"{stem}-ascii.stl").write_text(text)
    binary = b"\0" * 80 + struct.pack("<I", len(tris)) + b"".join(
        struct.pack("<3f", 0, 0, 0) + b"".join(struct.pack("<3f", *p) for p in t) + b"\0\0" for t in tris)
    (out / "stl" / f"{stem}-binary.stl").write_bytes(binary)


def write_obj(out, stem, v, polys):
    """OBJ with the forms the reader accepts: v/vt/vn, negative (relative) indices, groups, comments."""
    text = "# fuzz seed\nmtllib none.mtl\no seed\n" + "".join(f"v {x} {y} {z}\n" for x, y, z in v)
    text += "vt 0.5 0.5\nvn 0 0 1\ng part\nusemtl m\n"
    for k, p in enumerate(polys):
        text += "f " + " ".join(f"{i + 1}/1/1" if k % 3 == 0 else f"{i - len(v)}//1" if k % 3 == 1 else f"{i + 1}"
                                for i in p) + "\n"
    (out / "obj" / f"{stem}.obj").write_text(text)


def main(data, out):
    out = pathlib.Path(out)
    for obj in ["spot_quads.obj", "teapot.obj"]:
        v, polys = read_obj(pathlib.Path(data) / obj)
        stem = obj[:-4]
        write_ply(out, stem, v, polys)
        write_off(out, stem, v, polys)
        write_stl(out, stem, v, polys)
        # The first few faces alone: small files whose every byte the fuzzer can reach quickly.
        used = sorted({i for p in polys[:12] for i in p})
        remap = {old: new for new, old in enumerate(used)}
        small = [[remap[i] for i in p] for p in polys[:12]]
        sv = [v[i] for i in used]
        write_ply(out, stem + "-small", sv, small)
        write_off(out, stem + "-small", sv, small)
        write_stl(out, stem + "-small", sv, small)
        write_obj(out, stem + "-small", sv, small)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
