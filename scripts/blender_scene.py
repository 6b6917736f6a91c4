# Shared by the headless Blender render scripts (render_textured_obj.py, render_morph_glb.py):
# frames the given objects with a camera, lights them with a sun and a grey world, and renders
# them with Cycles on the CPU.
# SPDX-License-Identifier: GPL-3.0-or-later
import sys

import bpy
from mathutils import Vector


def script_arguments(usage, count=2):
    """The arguments after '--' on Blender's command line; prints `usage` and exits with 2 when
    there are fewer than `count`."""
    argv = sys.argv[sys.argv.index('--') + 1:] if '--' in sys.argv else []
    if len(argv) < count:
        print(usage)
        sys.exit(2)
    return argv


def render_objects(points, out_png, width, height, samples, view, distance):
    """Renders the scene into out_png, the camera along `view` from the centre of `points`
    (world coordinates of what is shown) at `distance` times their bounding radius."""
    lo = Vector((min(p.x for p in points), min(p.y for p in points), min(p.z for p in points)))
    hi = Vector((max(p.x for p in points), max(p.y for p in points), max(p.z for p in points)))
    centre, radius = (lo + hi) / 2, (hi - lo).length / 2
    scene = bpy.context.scene
    cam_data = bpy.data.cameras.new('camera')
    cam_data.lens = 50
    cam = bpy.data.objects.new('camera', cam_data)
    scene.collection.objects.link(cam)
    d = view.normalized()
    cam.location = centre + d * radius * distance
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


def print_materials(mesh):
    """Prints the image of every material of a mesh (what Blender read)."""
    for m in mesh.materials:
        images = [n.image for n in m.node_tree.nodes if n.type == 'TEX_IMAGE' and n.image] if m and m.use_nodes else []
        for im in images:
            print('MATERIAL', m.name, 'image', im.filepath or im.name, im.size[0], 'x', im.size[1])
        if not images:
            print('MATERIAL', m.name if m else None, 'has no image')


class Render_options:
    """The options both scripts share: --size W H, --samples N, --view x y z, --distance D."""

    def __init__(self, width, height, samples, view, distance):
        self.width, self.height, self.samples, self.view, self.distance = width, height, samples, view, distance

    def parse(self, argv, i):
        """Reads the shared option at argv[i]; returns the index after it, or None when argv[i]
        is not one of them."""
        if argv[i] == '--size':
            self.width, self.height = int(argv[i + 1]), int(argv[i + 2])
            return i + 3
        if argv[i] == '--samples':
            self.samples = int(argv[i + 1])
            return i + 2
        if argv[i] == '--view':
            self.view = Vector((float(argv[i + 1]), float(argv[i + 2]), float(argv[i + 3])))
            return i + 4
        if argv[i] == '--distance':
            self.distance = float(argv[i + 1])
            return i + 2
        return None

    def render(self, points, out_png):
        """render_objects() with these options."""
        render_objects(points, out_png, self.width, self.height, self.samples, self.view, self.distance)
