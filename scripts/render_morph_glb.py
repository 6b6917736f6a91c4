# Renders frames of a morph.glb (polycube_morph, transfer_texture) side by side headlessly with
# Blender (Debian's `blender`), textured when the file carries a texture, and prints what Blender
# read: vertex and face counts, UV layers, shape keys (the glTF morph targets) and images.
# usage: blender -b --python scripts/render_morph_glb.py -- MORPH.glb OUT.png [--frames K ...]
#        [--size W H] [--samples N] [--view x y z] [--distance D]
#   --frames: the frame numbers to show, left to right (default: first, middle, last); frame k
#   is the base mesh with the k-th morph target at weight 1 (frame 0: the base mesh alone).
#   view: direction from the objects' centre to the camera, at D times their bounding radius.
# SPDX-License-Identifier: GPL-3.0-or-later
import os
import sys

import bpy
import numpy
from mathutils import Matrix, Vector

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from blender_scene import Render_options, print_materials, script_arguments  # noqa: E402

argv = script_arguments('usage: blender -b --python render_morph_glb.py -- MORPH.glb OUT.png [--frames K ...] [--size W H]')
glb_path, out_png = argv[0], argv[1]
opts = Render_options(1400, 600, 32, Vector((1.3, -0.35, 0.45)), 3.0)
frames = None
i = 2
while i < len(argv):
    j = opts.parse(argv, i)
    if j is not None:
        i = j
    elif argv[i] == '--frames':
        i += 1
        frames = []
        while i < len(argv) and not argv[i].startswith('--'):
            frames.append(int(argv[i])); i += 1
    else:
        print('unknown option', argv[i]); sys.exit(2)

bpy.ops.wm.read_factory_settings(use_empty=True)
# Debian's Blender 3.4 glTF importer still uses numpy.bool, which Debian's numpy 1.24 removed.
if 'bool' not in numpy.__dict__:
    numpy.bool = bool


def import_copy():
    before = set(bpy.context.scene.objects)
    bpy.ops.import_scene.gltf(filepath=glb_path)
    new = [o for o in bpy.context.scene.objects if o not in before and o.type == 'MESH']
    if len(new) != 1:
        print('IMPORT FAILED: expected one mesh, got', len(new)); sys.exit(3)
    return new[0]


first = import_copy()
me = first.data
keys = me.shape_keys.key_blocks if me.shape_keys else []
print('MESH', first.name, 'vertices', len(me.vertices), 'faces', len(me.polygons), 'uv_layers', len(me.uv_layers),
      'shape_keys', max(len(keys) - 1, 0))
print_materials(me)
count = len(keys) if keys else 1  # frames: the base and one per morph target
if frames is None:
    frames = sorted({0, count // 2, count - 1})
objects = []
for n, k in enumerate(frames):
    if k < 0 or k >= count:
        print('no frame', k, 'in', count); sys.exit(2)
    ob = first if n == 0 else import_copy()
    if ob.data.shape_keys:
        ob.data.shape_keys.animation_data_clear()  # the weights fixed at frame k, not animated
        for j, kb in enumerate(ob.data.shape_keys.key_blocks):
            if j > 0:
                kb.value = 1.0 if j == k else 0.0
    objects.append(ob)
bpy.context.view_layer.update()


def world_box(o):
    # The bounding box of the deformed mesh (shape keys applied) in world coordinates.
    deps = bpy.context.evaluated_depsgraph_get()
    ev = o.evaluated_get(deps)
    pts = [ev.matrix_world @ v.co for v in ev.to_mesh().vertices]
    ev.to_mesh_clear()
    return pts


# Side by side from left to right as the camera sees them (along the horizontal direction
# perpendicular to the view), a gap of 10% of the largest extent between two of them.
right_dir = Vector((-opts.view.y, opts.view.x, 0)).normalized()
boxes = [world_box(o) for o in objects]
gap = 0.1 * max((max(p[a] for p in bx) - min(p[a] for p in bx)) for bx in boxes for a in range(3))
right = None
for o, pts in zip(objects, boxes):
    left = min(p.dot(right_dir) for p in pts)
    if right is not None:
        # in world coordinates (the importer may parent the mesh under a node of the file)
        o.matrix_world = Matrix.Translation(right_dir * (right + gap - left)) @ o.matrix_world
        bpy.context.view_layer.update()
        pts = world_box(o)
    right = max(p.dot(right_dir) for p in pts)

opts.render([p for o in objects for p in world_box(o)], out_png)
print('RENDERED', out_png, 'frames', frames)
