#!/usr/bin/python3
"""The animation of a short carrying run: cocarry-sil writes frames.csv and skeleton.json at
10 frames per second, plot_run.py writes animation.gif, and Pillow reads it back.

    animation_test.py COCARRY_SIL SCENARIO.yaml PLOT_RUN.py WORKDIR

Checks (CTest test_sim_animation):
- frames.csv: one row per 20 ticks of 5 ms (the run's duration x 10, counted from the duration
  asked for), every body of skeleton.json with a parent of lower index (a tree), finite values;
- the logged points are a rigid robot: each bone (body to parent origin) keeps its length over
  the run within 1 mm (joints rotate, links do not stretch), each sole's heel-to-toe distance is
  the 0.20 m sole of the plant's foot box (docs/sim.md "Collision");
- the object's rotation matrix is orthonormal, the partner's hand is within 1.5 m of the object;
- animation.gif: Pillow opens it, it has exactly one frame per row of frames.csv, the frames
  differ (the robot moved: the walk to the stretcher starts after 2 s), 10 fps.
"""
import csv
import json
import os
import subprocess
import sys

from PIL import Image, ImageChops

DURATION = 4.0  # [s]: the walk starts at 2 s (controller.carry.commands)


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def main():
    if len(sys.argv) != 5:
        sys.exit("usage: animation_test.py COCARRY_SIL SCENARIO.yaml PLOT_RUN.py WORKDIR")
    sil, scenario, plot, work = sys.argv[1:]
    run = subprocess.run([sil, "run", scenario, "--out", work, "--quiet", "--duration", str(DURATION)],
                         capture_output=True, text=True)
    if run.returncode != 0:
        fail("cocarry-sil exit %d: %s" % (run.returncode, run.stderr))
    with open(os.path.join(work, "skeleton.json")) as f:
        sk = json.load(f)
    with open(os.path.join(work, "frames.csv"), newline="") as f:
        rows = list(csv.reader(f))
    header, data = rows[0], [[float(v) for v in r] for r in rows[1:]]
    col = {n: i for i, n in enumerate(header)}
    expected = int(round(DURATION / 0.005)) // 20
    if len(data) != expected:
        fail("frames.csv has %d rows, expected %d (10 per second over %.1f s)" % (len(data), expected, DURATION))
    if abs(sk["frame_period_s"] - 0.1) > 1e-9:
        fail("frame period %g s, expected 0.1 s" % sk["frame_period_s"])
    bodies = sk["bodies"]
    if len(bodies) < 2 or any(not (-1 <= b["parent"] < i) for i, b in enumerate(bodies)) or bodies[0]["parent"] != -1:
        fail("skeleton.json bodies are not a tree in model order: %s" % bodies)
    for r in data:
        if any(v != v or abs(v) > 1e3 for v in r):
            fail("non-finite or absurd value in frames.csv at t = %g" % r[0])

    def p(r, name):
        return [r[col[name + "_x"]], r[col[name + "_y"]], r[col[name + "_z"]]]

    def dist(a, b):
        return sum((x - y) ** 2 for x, y in zip(a, b)) ** 0.5

    worst = 0.0
    for i, b in enumerate(bodies):
        if b["parent"] < 0:
            continue
        lengths = [dist(p(r, "b%d" % i), p(r, "b%d" % b["parent"])) for r in data]
        worst = max(worst, max(lengths) - min(lengths))
    if worst > 1e-3:
        fail("a bone changed length by %.4f m over the run" % worst)
    for side in ("r", "l"):
        for r in data:
            d = dist(p(r, side + "sole_heel"), p(r, side + "sole_toe"))
            if abs(d - 0.20) > 1e-6:
                fail("%s sole %.4f m long, the foot box is 0.20 m" % (side, d))
    for r in data:
        R = [[r[col["obj_r%d%d" % (i, j)]] for j in range(3)] for i in range(3)]
        for i in range(3):
            for j in range(3):
                dot = sum(R[k][i] * R[k][j] for k in range(3))
                if abs(dot - (1.0 if i == j else 0.0)) > 1e-6:
                    fail("object rotation not orthonormal at t = %g" % r[0])
        # The partner holds the stretcher's front handle, 1 m from its centre.
        if dist(p(r, "hand"), p(r, "obj")) > 1.5:
            fail("partner's hand %.2f m from the object" % dist(p(r, "hand"), p(r, "obj")))
    moved = dist(p(data[0], "b0"), p(data[-1], "b0"))
    print("frames %d, bone length spread %.2e m, pelvis moved %.3f m" % (len(data), worst, moved))

    plot_run = subprocess.run([sys.executable, plot, work], capture_output=True, text=True)
    if plot_run.returncode != 0:
        fail("plot_run.py exit %d: %s" % (plot_run.returncode, plot_run.stderr))
    gif = os.path.join(work, "plots", "animation.gif")
    if not os.path.exists(gif):
        fail("no " + gif)
    im = Image.open(gif)
    if im.format != "GIF":
        fail("%s is %s, not a GIF" % (gif, im.format))
    n = getattr(im, "n_frames", 1)
    if n != len(data):
        fail("the GIF has %d frames, frames.csv %d rows" % (n, len(data)))
    im.seek(0)
    first = im.convert("RGB")
    im.seek(n - 1)
    last = im.convert("RGB")
    if ImageChops.difference(first, last).getbbox() is None:
        fail("the first and the last frame are identical")
    ms = im.info.get("duration", 0)
    if abs(ms - 100) > 1:
        fail("frame duration %s ms, expected 100 ms (10 fps)" % ms)
    print("animation.gif: %d frames, %dx%d pixels, %d ms per frame" % (n, first.size[0], first.size[1], ms))


if __name__ == "__main__":
    main()
