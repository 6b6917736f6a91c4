# Renders a textured OBJ (with its MTL and image) headlessly with Blender (Debian's `blender`),
# and prints what Blender read: vertex, face and UV-layer counts and the image of each material.
# usage: blender -b --python scripts/render_textured_obj.py -- MESH.obj OUT.png [--size W H]
#        [--samples N] [--view x y z] [--distance D] [--y-up] [--also MESH2.obj ...]
#   view: direction from the objects' centre to the camera, at D times their bounding radius
#   (default 3.2); --y-up: the files are +Y up (imported
#   with Blender's Y-up conversion); --also: more meshes, placed side by side along +X.
# SPDX-License-Identifier: GPL-3.0-or-later
import os
import sys

import bpy
from mathutils import Vector

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from blender_scene import Render_options, print_materials, script_arguments  # noqa: E402

argv = script_arguments('usage: blender -b --python render_textured_obj.py -- MESH.obj OUT.png [--size W H] [--samples N] [--view x y z]')
obj_path, out_png = argv[0], argv[1]
opts = Render_options(900, 700, 32, Vector((1.0, -1.3, 0.9)), 3.2)
y_up, extra = False, []
i = 2
while i < len(argv):
    j = opts.parse(argv, i)
    if j is not None:
        i = j
    elif argv[i] == '--y-up':
        y_up = True; i += 1
    elif argv[i] == '--also':
        i += 1
        while i < len(argv) and not argv[i].startswith('--'):
            extra.append(argv[i]); i += 1
    else:
        print('unknown option', argv[i]); sys.exit(2)

bpy.ops.wm.read_factory_settings(use_empty=True)
# Keep the file's axes (our OBJ files are in the mesh's own coordinates, any axis up), or turn
# +Y up into Blender's +Z up.
objects = []
for k, path in enumerate([obj_path] + extra):
    before = set(bpy.context.scene.objects)
    if y_up:
        bpy.ops.wm.obj_import(filepath=path, forward_axis='NEGATIVE_Z', up_axis='Y')
    else:
        bpy.ops.wm.obj_import(filepath=path, forward_axis='Y', up_axis='Z')
    new = [o for o in bpy.context.scene.objects if o not in before and o.type == 'MESH']
    if k > 0 and objects and new:
        # Side by side: to the right of everything imported so far, with a 10% gap.
        bpy.context.view_layer.update()
        right = max((o.matrix_world @ Vector(c)).x for o in objects for c in o.bound_box)
        left = min((o.matrix_world @ Vector(c)).x for o in new for c in o.bound_box)
        width_so_far = right - min((o.matrix_world @ Vector(c)).x for o in objects for c in o.bound_box)
        for o in new:
            o.location.x += right - left + 0.1 * width_so_far
        bpy.context.view_layer.update()
    objects += new
if not objects:
    print('IMPORT FAILED: no mesh'); sys.exit(3)
for ob in objects:
    me = ob.data
    print('MESH', ob.name, 'vertices', len(me.vertices), 'faces', len(me.polygons), 'uv_layers', len(me.uv_layers))
    print_materials(me)

pts = [ob.matrix_world @ Vector(c) for ob in objects for c in ob.bound_box]
opts.render(pts, out_png)
print('RENDERED', out_png)
