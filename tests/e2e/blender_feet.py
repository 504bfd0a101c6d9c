"""Run inside Blender (tests/e2e/gltf_blender.sh): imports the main job's duet.glb through
tools/blender_import.py and checks that every planted foot is over its footprint.

    blender -b --factory-startup --python-exit-code 2 --python tests/e2e/blender_feet.py -- OUT SOURCE

For each row of OUT/leader.footplan.csv and OUT/partner.footplan.csv (docs/formats.md), at the
frame halfway between the touch-down and the end of the stance, the ankle (the foot bone's head,
which leg planting puts over the footprint) must be within 1 cm of (f1_x, f1_z). Blender is Z up:
duet's (x, z) in cm is Blender's (x, -y) in metres. Exit 0 when all are, 1 otherwise.
"""
import csv
import importlib.util
import math
import os
import sys

TOLERANCE_CM = 1.0


def read_footplan(path):
    header, lines = {}, []
    with open(path) as f:
        for line in f:
            if line.startswith("#"):
                key, _, value = line[1:].strip().partition(":")
                header[key.strip()] = value.strip()
            else:
                lines.append(line)
    return header, list(csv.DictReader(lines))


def main():
    out, source = sys.argv[sys.argv.index("--") + 1:][:2]
    spec = importlib.util.spec_from_file_location("blender_import", os.path.join(source, "tools", "blender_import.py"))
    tool = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(tool)
    scene, armatures, _ = tool.import_duet(out)
    problems = []
    if scene.render.fps != 60:
        problems.append("the scene runs at %d fps, not 60" % scene.render.fps)
    worst_all = 0.0
    for who in ("leader", "partner"):
        arms = [a for a in armatures if (who + ":Hips") in a.data.bones]
        if len(arms) != 1:
            problems.append("%s: %d armatures with the bone %s:Hips (expected one)" % (who, len(arms), who))
            continue
        arm = arms[0]
        bodies = [o for o in arm.children if o.type == "MESH" and any(m.type == "ARMATURE" for m in o.modifiers)]
        if len(bodies) != 1:
            problems.append("%s: %d skinned meshes on the armature (expected one)" % (who, len(bodies)))
        header, rows = read_footplan(os.path.join(out, who + ".footplan.csv"))
        duration = float(header["duration"])
        if abs(scene.frame_end - duration * 60) > 1.5:
            problems.append("%s: the scene ends at frame %d, the song at %.2f s (frame %.1f)" % (
                who, scene.frame_end, duration, duration * 60))
        worst, total, n = 0.0, 0.0, 0
        for i, r in enumerate(rows):
            t0, t1 = float(r["touch_down"]), float(r["end"])
            if t1 - t0 < 2.0 / 60:
                continue
            frame = int(round((t0 + t1) / 2 * 60))
            scene.frame_set(frame)
            bone = arm.pose.bones[who + (":LeftFoot" if r["foot"] == "left" else ":RightFoot")]
            p = arm.matrix_world @ bone.head
            x, z = p.x * 100, -p.y * 100
            err = math.hypot(x - float(r["f1_x"]), z - float(r["f1_z"]))
            total, n = total + err, n + 1
            if err > worst:
                worst = err
            if err > TOLERANCE_CM and len(problems) < 20:
                problems.append("%s.footplan.csv row %d (beat %s, %s foot) at frame %d: the ankle is %.2f cm from its footprint" % (
                    who, i + 1, r["beat"], r["foot"], frame, err))
        if n < 50:
            problems.append("%s: only %d planted feet checked" % (who, n))
        print("%s: %d planted feet, ankle to footprint mean %.3f cm, worst %.3f cm" % (who, n, total / max(n, 1), worst))
        worst_all = max(worst_all, worst)
    for p in problems:
        print("FAIL: " + p)
    print("feet on the footplan: worst %.3f cm (tolerance %.1f cm)" % (worst_all, TOLERANCE_CM))
    sys.exit(1 if problems else 0)


main()
