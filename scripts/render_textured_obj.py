# Renders a textured OBJ (with its MTL and image) headlessly with Blender (Debian's `blender`),
# and prints what Blender read: vertex, face and UV-layer counts and the image of each material.
# usage: blender -b --python scripts/render_textured_obj.py -- MESH.obj OUT.png [--size W H]
#        [--samples N] [--view x y z]   (view: direction from the object's centre to the camera)
# SPDX-License-Identifier: GPL-3.0-or-later
import math
import sys

import bpy
from mathutils import Vector

argv = sys.argv[sys.argv.index('--') + 1:] if '--' in sys.argv else []
if len(argv) < 2:
    print('usage: blender -b --python render_textured_obj.py -- MESH.obj OUT.png [--size W H] [--samples N] [--view x y z]')
    sys.exit(2)
obj_path, out_png = argv[0], argv[1]
width, height, samples, view = 900, 700, 32, Vector((1.0, -1.3, 0.9))
i = 2
while i < len(argv):
    if argv[i] == '--size':
        width, height = int(argv[i + 1]), int(argv[i + 2]); i += 3
    elif argv[i] == '--samples':
        samples = int(argv[i + 1]); i += 2
    elif argv[i] == '--view':
        view = Vector((float(argv[i + 1]), float(argv[i + 2]), float(argv[i + 3]))); i += 4
    else:
        print('unknown option', argv[i]); sys.exit(2)

bpy.ops.wm.read_factory_settings(use_empty=True)
# Keep the file's axes (our OBJ files are in the mesh's own coordinates, any axis up).
bpy.ops.wm.obj_import(filepath=obj_path, forward_axis='Y', up_axis='Z')
objects = [o for o in bpy.context.scene.objects if o.type == 'MESH']
if not objects:
    print('IMPORT FAILED: no mesh'); sys.exit(3)
for ob in objects:
    me = ob.data
    print('MESH', ob.name, 'vertices', len(me.vertices), 'faces', len(me.polygons), 'uv_layers', len(me.uv_layers))
    for m in me.materials:
        images = [n.image for n in m.node_tree.nodes if n.type == 'TEX_IMAGE' and n.image] if m and m.use_nodes else []
        for im in images:
            print('MATERIAL', m.name, 'image', im.filepath, im.size[0], 'x', im.size[1])
        if not images:
            print('MATERIAL', m.name if m else None, 'has no image')

# Frame the objects: camera along `view` from the bounding-box centre.
pts = [ob.matrix_world @ Vector(c) for ob in objects for c in ob.bound_box]
lo = Vector((min(p.x for p in pts), min(p.y for p in pts), min(p.z for p in pts)))
hi = Vector((max(p.x for p in pts), max(p.y for p in pts), max(p.z for p in pts)))
centre, radius = (lo + hi) / 2, (hi - lo).length / 2
scene = bpy.context.scene
cam_data = bpy.data.cameras.new('camera')
cam_data.lens = 50
cam = bpy.data.objects.new('camera', cam_data)
scene.collection.objects.link(cam)
d = view.normalized()
cam.location = centre + d * radius * 3.2
cam.rotation_euler = (-d).to_track_quat('-Z', 'Y').to_euler()
scene.camera = cam
sun_data = bpy.data.lights.new('sun', 'SUN')
sun_data.energy = 3.0
sun = bpy.data.objects.new('sun', sun_data)
sun.rotation_euler = (Vector((0.4, -0.6, 1.0))).normalized().to_track_quat('Z', 'Y').to_euler()
scene.collection.objects.link(sun)
world = bpy.data.worlds.new('world')
world.use_nodes = True
world.node_tree.nodes['Background'].inputs[0].default_value = (0.9, 0.9, 0.92, 1)
world.node_tree.nodes['Background'].inputs[1].default_value = 0.8
scene.world = world
scene.render.engine = 'CYCLES'
scene.cycles.device = 'CPU'
scene.cycles.samples = samples
scene.cycles.use_denoising = False
scene.render.resolution_x, scene.render.resolution_y = width, height
scene.render.film_transparent = False
scene.view_settings.view_transform = 'Standard'
scene.render.filepath = out_png
bpy.ops.render.render(write_still=True)
print('RENDERED', out_png)
