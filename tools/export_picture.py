# Blender's side of tools/export_picture.sh: imports a glTF export with Blender's own importer,
# renders it at time T through the file's camera with Eevee (headless, under xvfb-run), and writes
# that picture beside Lahaut's own frame of the same time (a PNG `lahaut render` drew) as one image.
#   blender -b --factory-startup --python export_picture.py -- FILE FPS T WIDTH HEIGHT LAHAUT.png OUT.png
import sys

import numpy

numpy.bool = bool  # Debian's Blender 3.4 importer still calls numpy.bool (numpy 1.24 removed it)

import bpy  # noqa: E402

path, fps, t, width, height, lahaut_png, out = sys.argv[sys.argv.index("--") + 1:]
fps, t, width, height = float(fps), float(t), int(width), int(height)

bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
scene.render.fps = int(round(fps))
bpy.ops.import_scene.gltf(filepath=path)
first = min(a.frame_range[0] for a in bpy.data.actions)
scene.frame_set(int(round(first + t * fps)))
scene.camera = bpy.data.objects["camera"]
scene.render.engine = "BLENDER_EEVEE"
scene.eevee.taa_render_samples = 16
scene.render.resolution_x, scene.render.resolution_y = width, height
scene.render.resolution_percentage = 100
scene.view_settings.view_transform = "Standard"  # as Lahaut's tone curve, not Filmic's flatter one
world = bpy.data.worlds.new("sky")
world.use_nodes = True
world.node_tree.nodes["Background"].inputs[0].default_value = (0.42, 0.55, 0.80, 1.0)  # the renderer's sky ambient
world.node_tree.nodes["Background"].inputs[1].default_value = 0.6
scene.world = world
scene.render.filepath = out + ".blender.png"
bpy.ops.render.render(write_still=True)

# Side by side: Lahaut's frame on the left, Blender's on the right (both width x height).
left = bpy.data.images.load(lahaut_png)
right = bpy.data.images.load(out + ".blender.png")
a = numpy.array(left.pixels[:]).reshape(left.size[1], left.size[0], 4)
b = numpy.array(right.pixels[:]).reshape(right.size[1], right.size[0], 4)
gap = numpy.ones((height, 8, 4))
both = numpy.concatenate([a, gap, b], axis=1)
img = bpy.data.images.new("side_by_side", both.shape[1], both.shape[0], alpha=False)
img.pixels[:] = both.ravel()
img.filepath_raw = out
img.file_format = "PNG"
img.save()
