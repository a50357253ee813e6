"""Blender's own BVH importer on an exported file (issues 7 and 18), run by Blender:

    python main.py export sessions/moves.yaml --out /tmp/moves.bvh
    python tools/bvh_expected.py /tmp/moves.bvh > /tmp/moves.json    # our own FK, optional
    blender --background --python tools/blender_bvh_check.py -- /tmp/moves.bvh [/tmp/moves.json]
    blender --background --python tools/blender_bvh_check.py -- FILE.bvh --measure OUT.json

Imports with bpy.ops.import_anim.bvh (BVH centimetres -> metres: global_scale 0.01; BVH Y
up -> Blender Z up), then prints the frame range, the bone count and a few bones' head and
tail positions at two frames. With the JSON from tools/bvh_expected.py it also compares
them with the positions our forward kinematics gives and prints the largest difference.
With --measure it writes what Blender made of the file, for bench/blender_bvh.py to hold
against `simulate --json`: {"frames": the action's frame count (its keys; the scene may be
longer: the importer only lengthens it), "first": its first frame,
"bones": [names], "heads": {frame: {bone: [x, y, z] BVH cm}}, "tails": the same,
"side_heading_deg": {frame: the heading (world convention, atan2(z, x) of the facing)
read from the root bone's side axis (BVH +X, the character's left) as Blender poses it}}.
Works for both skeletons (Mixamo names or our native links). Needs only bpy and the
standard library; never part of the test suite.

Debian's Blender 3.4 runs on Python 3.11, where its BVH importer's `open(path, 'rU')` is an
error ('U' was removed from Python); `_python311_open` lets the importer run unchanged.
"""

import json
import math
import sys

import bpy
from mathutils import Vector

SCALE = 0.01                               # BVH cm -> Blender m
SHOWN = {"native": ("pelvis", "head", "lower_arm_l", "toe_l", "toe_r"),
         "mixamo": ("Hips", "Head", "LeftForeArm", "LeftToeBase", "RightToeBase")}


def _python311_open():
    """Give Blender's importer module an `open` that drops the removed 'U' mode flag."""
    import builtins

    import io_anim_bvh.import_bvh as importer

    def open_without_u(file, mode="r", *args, **kwargs):
        return builtins.open(file, mode.replace("U", ""), *args, **kwargs)
    importer.open = open_without_u


def blender_point(bvh_xyz):
    """BVH (X, Y up, Z) -> Blender (X, -Z, Y) in metres."""
    x, y, z = bvh_xyz
    return (x * SCALE, -z * SCALE, y * SCALE)


def bvh_point(blender_xyz):
    """Blender metres -> BVH centimetres (the inverse of blender_point)."""
    x, y, z = blender_xyz
    return [x / SCALE, z / SCALE, -y / SCALE]


def import_bvh(path):
    bpy.ops.wm.read_factory_settings(use_empty=True)
    _python311_open()
    bpy.ops.import_anim.bvh(filepath=path, global_scale=SCALE, frame_start=1,
                            use_fps_scale=False, update_scene_fps=True,
                            update_scene_duration=True, rotate_mode="NATIVE",
                            axis_forward="-Z", axis_up="Y")
    return next(o for o in bpy.context.scene.objects if o.type == "ARMATURE")


def side_heading_deg(arm, root):
    """The heading of the root bone's side axis: BVH +X (Blender +X) turned as posed."""
    rest = root.bone.matrix_local.to_3x3()
    turn = arm.matrix_world.to_3x3() @ root.matrix.to_3x3() @ rest.inverted()
    left = turn @ Vector((1.0, 0.0, 0.0))
    x, _, z = bvh_point(left)                # world left = (sin h, 0, -cos h)
    return math.degrees(math.atan2(x, -z))


def measure(arm, out_path):
    scene = bpy.context.scene
    first, last = (int(round(v)) for v in arm.animation_data.action.frame_range)
    root = next(b for b in arm.pose.bones if b.parent is None)
    heads, tails, headings = {}, {}, {}
    for frame in range(first, last + 1):
        scene.frame_set(frame)
        bpy.context.view_layer.update()
        heads[frame] = {b.name: bvh_point(arm.matrix_world @ b.head) for b in arm.pose.bones}
        tails[frame] = {b.name: bvh_point(arm.matrix_world @ b.tail) for b in arm.pose.bones}
        headings[frame] = side_heading_deg(arm, root)
    with open(out_path, "w", encoding="utf-8") as out:
        json.dump({"frames": last - first + 1, "first": first, "fps": scene.render.fps,
                   "bones": [b.name for b in arm.data.bones], "root": root.name,
                   "heads": heads, "tails": tails, "side_heading_deg": headings}, out)
    print(f"measured {len(heads)} frames of {len(arm.data.bones)} bones into {out_path}")


def main(argv):
    path = argv[0]
    arm = import_bvh(path)
    if "--measure" in argv:
        measure(arm, argv[argv.index("--measure") + 1])
        return
    expected = json.load(open(argv[1])) if len(argv) > 1 else None
    scene = bpy.context.scene
    action = arm.animation_data.action
    first, last = (int(round(v)) for v in action.frame_range)
    print(f"BVH {path}")
    print(f"scene frames {scene.frame_start}..{scene.frame_end} "
          f"({scene.frame_end - scene.frame_start + 1} frames) at {scene.render.fps} fps; "
          f"action keys {first}..{last}")
    print(f"bones {len(arm.data.bones)}: {' '.join(b.name for b in arm.data.bones)}")
    shown = SHOWN["mixamo" if "Hips" in arm.pose.bones else "native"]
    worst = 0.0
    frames = sorted(int(k) for k in expected) if expected else [first, (first + last) // 2]
    for frame in frames:
        scene.frame_set(frame)
        bpy.context.view_layer.update()
        print(f"frame {frame}:")
        for name in shown:
            bone = arm.pose.bones[name]
            head = arm.matrix_world @ bone.head
            tail = arm.matrix_world @ bone.tail
            line = (f"  {name:12s} head ({head.x:+.3f}, {head.y:+.3f}, {head.z:+.3f}) m"
                    f"  tail ({tail.x:+.3f}, {tail.y:+.3f}, {tail.z:+.3f}) m")
            if expected:
                want = expected[str(frame)]
                pairs = [(head, want[name])]
                if name + ".end" in want:
                    pairs.append((tail, want[name + ".end"]))
                err = max(max(abs(a - b) for a, b in zip(got, blender_point(w)))
                          for got, w in pairs)
                worst = max(worst, err)
                line += f"  |diff| {err * 1000:.3f} mm"
            print(line)
    if expected:
        print(f"largest difference from our forward kinematics: {worst * 1000:.3f} mm")


if __name__ == "__main__":
    main(sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else [])
