# Blender's side of the import test (tests/export/export_blender_test.cpp): imports a glTF export
# with Blender's own glTF importer, headless, and writes what Blender made of it as JSON: the
# import's wall time, the actions' frame range, the number of balloon objects, and the world
# positions of the named objects at the asked-for times (converted back from Blender's z-up to
# glTF's y-up, in the file's metres).
#   blender -b --factory-startup --python blender_import.py -- FILE FPS OUT.json TIMES NAMES
# TIMES and NAMES are comma-separated (seconds; object names such as house,balloon_0).
import json
import sys
import time

import numpy

# Debian's Blender 3.4 importer still calls numpy.bool, which numpy 1.24 removed.
numpy.bool = bool

import bpy  # noqa: E402

args = sys.argv[sys.argv.index("--") + 1:]
path, fps, out = args[0], float(args[1]), args[2]
times = [float(t) for t in args[3].split(",")] if len(args) > 3 and args[3] else []
names = args[4].split(",") if len(args) > 4 and args[4] else []

bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
# Blender keys glTF's seconds at its scene's frame rate: the export's, so that frames land on keys.
scene.render.fps = int(round(fps))
scene.render.fps_base = round(fps) / fps

start = time.monotonic()
result = bpy.ops.import_scene.gltf(filepath=path)
import_seconds = time.monotonic() - start

# The importer leaves the scene's range at 1-250: the actions hold the file's own.
ranges = [a.frame_range for a in bpy.data.actions]
first = min(r[0] for r in ranges) if ranges else None
last = max(r[1] for r in ranges) if ranges else None

positions = {}
for t in times:
    frame = first + t * fps
    whole = int(numpy.floor(frame))
    scene.frame_set(whole, subframe=frame - whole)
    for name in names:
        obj = bpy.data.objects.get(name)
        if obj is None:
            continue
        x, y, z = obj.matrix_world.translation
        positions.setdefault(name, []).append([t, x, z, -y])  # Blender (x, -z, y) is glTF (x, y, z)

report = {
    "result": sorted(result),
    "import_seconds": import_seconds,
    "frame_start": first,
    "frame_end": last,
    "actions": len(bpy.data.actions),
    "balloon_objects": sum(1 for o in bpy.data.objects if o.name.startswith("balloon_")),
    "objects": len(bpy.data.objects),
    "positions": positions,
}
with open(out, "w") as f:
    json.dump(report, f, indent=1)
