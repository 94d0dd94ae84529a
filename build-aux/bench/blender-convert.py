# SPDX-License-Identifier: GPL-3.0-or-later
# The Blender peer of figure 2: BVH import then glTF export, headless.
# Usage: blender -b --factory-startup --python blender-convert.py -- IN.bvh OUT.glb
import builtins
import sys

import bpy

# Debian's Blender 3.4 BVH importer opens files with mode 'rU', which Python 3.11 refuses
# ("invalid mode"); 'U' has meant nothing since Python 3, so it is dropped for this run.
_open = builtins.open


def _open_without_u(file, mode="r", *args, **kwargs):
    if isinstance(mode, str) and "U" in mode:
        mode = mode.replace("U", "") or "r"
    return _open(file, mode, *args, **kwargs)


builtins.open = _open_without_u

argv = sys.argv[sys.argv.index("--") + 1:]
src, dst = argv[0], argv[1]

# The factory scene's cube, light and camera would be exported too.
bpy.ops.object.select_all(action="SELECT")
bpy.ops.object.delete()
bpy.ops.import_anim.bvh(filepath=src, update_scene_fps=True, update_scene_duration=True)
bpy.ops.export_scene.gltf(filepath=dst, export_format="GLB", export_animations=True)
