"""The duet in Blender: both dancers, their motion at 60 fps and the song (docs/blender.md).

    blender --python tools/blender_import.py -- out/ [--song FILE] [--bvh] [--save FILE.blend]
    blender -b --python-exit-code 1 --python tools/blender_import.py -- out/ --save duet.blend

Imports out/duet.glb (the main job's glTF: two skinned bodies in the viewer's colours, one
animation), sets the scene to 60 fps with its frame range on the animation, and adds the song as
a sound strip in the sequencer: --song FILE, else the soundtrack of out/duet.mp4 when the main job
rendered it (Blender plays audio files and videos' sound, not MIDI).
--bvh imports out/leader.bvh and out/partner.bvh instead (bare skeletons), working around the
importer bug of Debian 12's Blender 3.4 (it opens files with mode 'rU', which Python 3.11 refuses:
"ValueError: invalid mode: 'rU'").
"""
import math
import os
import sys

import bpy

FPS = 60


def parse_args(argv):
    """The arguments after Blender's own `--`: the output folder and the options."""
    args = argv[argv.index("--") + 1:] if "--" in argv else []
    opts = {"out": None, "song": None, "bvh": False, "save": None}
    i = 0
    while i < len(args):
        a = args[i]
        if a in ("--song", "--save"):
            if i + 1 >= len(args):
                raise SystemExit("blender_import.py: %s needs a file" % a)
            opts[a[2:]] = args[i + 1]
            i += 2
            continue
        if a == "--bvh":
            opts["bvh"] = True
        elif a.startswith("--"):
            raise SystemExit("blender_import.py: unknown option %s (expected --song, --bvh, --save)" % a)
        elif opts["out"] is None:
            opts["out"] = a
        else:
            raise SystemExit("blender_import.py: one output folder expected, got %s too" % a)
        i += 1
    if opts["out"] is None:
        raise SystemExit("blender_import.py: give the main job's output folder: blender --python tools/blender_import.py -- out/")
    return opts


def empty_scene():
    """The start-up file's cube, camera and light go; a camera and a sun suited to the couple come."""
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj, do_unlink=True)
    scene = bpy.context.scene
    scene.render.fps = FPS          # before the import: the glTF importer turns seconds into frames with it
    scene.render.fps_base = 1.0
    bpy.ops.object.light_add(type="SUN", location=(0, 0, 5), rotation=(math.radians(40), 0, math.radians(30)))
    # Blender is Z up: duet's floor (x, z) is Blender's (x, -y). The couple stands around x = 0.35 m.
    bpy.ops.object.camera_add(location=(0.35, -4.5, 1.4), rotation=(math.radians(85), 0, 0))
    scene.camera = bpy.context.object
    return scene


def import_glb(path):
    """The .glb's objects; returns the armatures, one per dancer. The importer needs numpy
    (Debian: python3-numpy). Smooth shading, which the body is, also keeps it off its flat-face
    guess, which calls numpy.bool, gone from Debian 12's numpy 1.24."""
    try:
        import numpy  # noqa: F401
    except ImportError:
        raise SystemExit("blender_import.py: Blender's glTF importer needs numpy (Debian: apt-get install python3-numpy)")
    before = set(bpy.data.objects)
    bpy.ops.import_scene.gltf(filepath=path, import_shading="SMOOTH")
    return [o for o in bpy.data.objects if o not in before and o.type == "ARMATURE"]


def import_bvh(paths):
    """Both BVH files, with the 'rU' mode of Debian's Blender 3.4 importer mended on the fly."""
    import io_anim_bvh.import_bvh as importer
    builtin_open = open

    def open_without_u(file, mode="r", *args, **kwargs):
        return builtin_open(file, mode.replace("U", ""), *args, **kwargs)

    importer.open = open_without_u  # the module's own name shadows the builtin it calls
    armatures = []
    for p in paths:
        bpy.ops.import_anim.bvh(filepath=p, global_scale=0.01, frame_start=0, use_fps_scale=False,
                                update_scene_fps=False, axis_forward="-Z", axis_up="Y")
        armatures.append(bpy.context.object)
    return armatures


def frame_range(scene, armatures):
    """The scene from frame 0 (time 0) to the last key of any dancer."""
    end = 0
    for a in armatures:
        if a.animation_data and a.animation_data.action:
            end = max(end, a.animation_data.action.frame_range[1])
    scene.frame_start = 0
    scene.frame_end = int(math.ceil(end))


def add_song(scene, path):
    """The song as a sound strip from frame 0, the playback kept in step with it."""
    seq = scene.sequence_editor_create()
    strip = seq.sequences.new_sound(name="song", filepath=os.path.abspath(path), channel=1, frame_start=0)
    scene.sync_mode = "AUDIO_SYNC"
    return strip


def import_duet(out, song=None, bvh=False):
    """Everything the command line does, for other scripts (tests/e2e/blender_feet.py): returns
    the scene, the armatures and the sound strip (None when there is no song)."""
    scene = empty_scene()
    if bvh:
        paths = [os.path.join(out, n) for n in ("leader.bvh", "partner.bvh")]
        missing = [p for p in paths if not os.path.exists(p)]
        if missing:
            raise SystemExit("blender_import.py: %s: no such file (run the main job first)" % missing[0])
        armatures = import_bvh(paths)
    else:
        glb = os.path.join(out, "duet.glb")
        if not os.path.exists(glb):
            raise SystemExit("blender_import.py: %s: no such file (run the main job first: duet scripts/salsa.lua --out %s)" % (glb, out))
        armatures = import_glb(glb)
    frame_range(scene, armatures)
    if song is None and os.path.exists(os.path.join(out, "duet.mp4")):
        song = os.path.join(out, "duet.mp4")
    strip = None
    if song is not None:
        if not os.path.exists(song):
            raise SystemExit("blender_import.py: %s: no such file (expected the song as audio, or a video with sound)" % song)
        strip = add_song(scene, song)
    else:
        print("blender_import.py: no song added (give --song FILE: a WAV/FLAC/OGG/MP3, or render out/duet.mp4)")
    scene.frame_set(0)
    return scene, armatures, strip


def main():
    opts = parse_args(sys.argv)
    scene, armatures, strip = import_duet(opts["out"], opts["song"], opts["bvh"])
    print("blender_import.py: %d dancers, frames %d-%d at %d fps%s" % (
        len(armatures), scene.frame_start, scene.frame_end, scene.render.fps,
        ", song " + strip.sound.filepath if strip else ""))
    if opts["save"]:
        bpy.ops.wm.save_as_mainfile(filepath=os.path.abspath(opts["save"]))


if __name__ == "__main__":
    main()
