"""Blender Freestyle, outlines only, to SVG: the peer that scripts/bench_pipeline.py times hatch against.

    blender -b --factory-startup -P scripts/freestyle_svg.py -- MODEL OUT.svg [AZ,EL] [SIZE]

Loads MODEL (OBJ, PLY, STL with Blender's importers; OFF read here), frames it like hatch's default
camera (perspective, 30 degree vertical field of view, azimuth AZ about the up axis from the front,
elevation EL; default 30,20), and renders SIZE x SIZE pixels (default 800) with Cycles at one sample
and Freestyle drawing visible silhouettes, borders and creases, exported by Blender's
render_freestyle_svg add-on. The benchmark times the whole process, as it does hatch's.
Only for benchmarks: Blender is never needed to build or test hatch.
"""
import math
import os
import sys

import addon_utils
import bpy
from mathutils import Vector


def read_off(path):
    """Vertices and faces of an OFF file (Blender has no OFF importer)."""
    with open(path) as f:
        words = [w for line in f for w in line.split("#", 1)[0].split()]
    if words[0] != "OFF":
        sys.exit(f"freestyle_svg: {path}: not an OFF file")
    nv, nf = int(words[1]), int(words[2])
    at = 4
    verts = [tuple(float(w) for w in words[at + 3 * i:at + 3 * i + 3]) for i in range(nv)]
    at += 3 * nv
    faces = []
    for _ in range(nf):
        n = int(words[at])
        faces.append([int(w) for w in words[at + 1:at + 1 + n]])
        at += 1 + n
    return verts, faces


def load(path):
    """The model as one mesh object, Z up (Blender's importers turn Y-up OBJ files; OFF is turned here)."""
    ext = os.path.splitext(path)[1].lower()
    if ext == ".obj":
        bpy.ops.wm.obj_import(filepath=path)
    elif ext == ".ply":
        bpy.ops.import_mesh.ply(filepath=path)
    elif ext == ".stl":
        bpy.ops.import_mesh.stl(filepath=path)
    elif ext == ".off":
        verts, faces = read_off(path)
        mesh = bpy.data.meshes.new("model")
        mesh.from_pydata([(x, -z, y) for x, y, z in verts], [], faces)
        bpy.context.collection.objects.link(bpy.data.objects.new("model", mesh))
    else:
        sys.exit(f"freestyle_svg: {path}: unsupported format")
    return [o for o in bpy.context.scene.objects if o.type == "MESH"]


def frame(objects, az, el):
    """A perspective camera looking at the objects' bounding-box centre from AZ,EL, fitting their sphere."""
    corners = [o.matrix_world @ Vector(c) for o in objects for c in o.bound_box]
    lo = Vector(tuple(min(c[i] for c in corners) for i in range(3)))
    hi = Vector(tuple(max(c[i] for c in corners) for i in range(3)))
    centre, radius = (lo + hi) / 2, (hi - lo).length / 2
    fov = math.radians(30)
    a, e = math.radians(az), math.radians(el)
    toward_eye = Vector((math.sin(a) * math.cos(e), -math.cos(a) * math.cos(e), math.sin(e)))
    cam_data = bpy.data.cameras.new("camera")
    cam_data.sensor_fit = "VERTICAL"
    cam_data.angle_y = fov
    cam = bpy.data.objects.new("camera", cam_data)
    bpy.context.collection.objects.link(cam)
    cam.location = centre + toward_eye * (radius / math.sin(fov / 2) * 1.05)
    cam.rotation_euler = (-toward_eye).to_track_quat("-Z", "Y").to_euler()
    bpy.context.scene.camera = cam


def outlines_only(scene, out, size):
    """Freestyle on, one line set of visible silhouettes, borders and creases, written as SVG."""
    scene.render.engine = "CYCLES"
    scene.cycles.samples = 1
    scene.cycles.device = "CPU"
    scene.cycles.use_denoising = False
    scene.render.resolution_x = scene.render.resolution_y = size
    scene.render.resolution_percentage = 100
    scene.render.use_freestyle = True
    scene.render.filepath = os.path.splitext(out)[0]
    layer = scene.view_layers[0]
    layer.use_freestyle = True
    layer.cycles.denoising_store_passes = False
    linesets = layer.freestyle_settings.linesets
    lineset = linesets[0] if len(linesets) else linesets.new("outlines")
    if lineset.linestyle is None:
        lineset.linestyle = bpy.data.linestyles.new("outlines")
    lineset.select_by_visibility = True
    lineset.visibility = "VISIBLE"
    lineset.select_by_edge_types = True
    lineset.select_silhouette = lineset.select_border = lineset.select_crease = True
    addon_utils.enable("render_freestyle_svg", default_set=True)
    scene.svg_export.use_svg_export = True
    scene.svg_export.mode = "FRAME"


def main():
    args = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    if len(args) < 2:
        sys.exit(__doc__)
    model, out = args[0], args[1]
    az, el = (float(v) for v in (args[2] if len(args) > 2 else "30,20").split(","))
    size = int(args[3]) if len(args) > 3 else 800
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    frame(load(model), az, el)
    outlines_only(scene, out, size)
    bpy.ops.render.render(write_still=False)
    written = f"{scene.render.filepath}{scene.frame_current:04d}.svg"
    if not os.path.exists(written):
        sys.exit(f"freestyle_svg: Blender wrote no SVG ({written})")
    os.replace(written, out)


main()
