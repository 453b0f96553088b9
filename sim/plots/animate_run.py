#!/usr/bin/python3
"""Animates a cocarry-sil run: the robot as a stick figure, the object and the partner, from the
side and from above, as a GIF (matplotlib + Pillow).

    /usr/bin/python3 sim/plots/animate_run.py DIR [--out FILE.gif] [--dpi N]

Reads DIR/frames.csv (10 frames per second of simulated time: every body's joint origin, palms,
soles, the object's pose, the partner's hand; written by cocarry-sil run) and DIR/skeleton.json
(body parents, object geometry, stands). Default output: DIR/plots/animation.gif. plot_run.py
calls it after the PNGs. The side view looks across the direction of travel (the horizontal axis
the object or the robot moved most along; in a short run, the one from the robot to the object). The partner of the SIL is a hand (a 6D spring-damper):
its body is drawn schematically, standing behind the hand, away from the object.
Needs python3-matplotlib and python3-pil (Debian).
"""
import argparse
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from PIL import Image  # noqa: E402

# fw/fsm/states.hpp, in the order of fsm::State (telemetry's fsm_state).
FSM_STATES = ["idle", "walk_to_object", "pregrasp", "squeeze", "lift", "carry", "place", "release",
              "safe_stop", "safe_hold"]

BOX_EDGES = [(0, 1), (2, 3), (4, 5), (6, 7), (0, 2), (1, 3), (4, 6), (5, 7), (0, 4), (1, 5), (2, 6), (3, 7)]


def load_frames(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if len(rows) < 2:
        sys.exit("animate_run.py: %s has no frames" % path)
    header = rows[0]
    data = np.array([[float(v) for v in r] for r in rows[1:]])
    return {name: data[:, i] for i, name in enumerate(header)}


def pts(c, name):
    """(frames, 3) array of the point `name` (columns name_x, name_y, name_z)."""
    return np.stack([c[name + "_x"], c[name + "_y"], c[name + "_z"]], axis=1)


def box_corners(lo, hi):
    return np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])])


def object_segments(obj, pos, rot):
    """Line segments (n, 2, 3) of the object in the world at one frame."""
    if obj is None or not np.all(np.isfinite(pos)):
        return np.zeros((0, 2, 3))
    h = np.array(obj["half_extents"])
    segs = []
    if obj["kind"] == "table":  # body frame = top centre: a thin top and four legs to the floor
        top = box_corners([-h[0], -h[1], -0.02], [h[0], h[1], 0.02])
        segs += [(top[a], top[b]) for a, b in BOX_EDGES]
        for sx in (-1, 1):
            for sy in (-1, 1):
                p = np.array([sx * (h[0] - 0.05), sy * (h[1] - 0.05), 0.0])
                segs.append((p, p - np.array([0, 0, obj["table_height"] - 0.02])))
    else:  # box, stretcher, pipe; a bucket as its bounding box
        cs = box_corners(-h, h)
        segs += [(cs[a], cs[b]) for a, b in BOX_EDGES]
    s = np.array(segs)
    return s @ rot.T + pos


def partner_figure(hand, obj_pos):
    """A schematic standing person holding `hand`: feet 0.35 m behind it, away from the object."""
    d = hand[:2] - obj_pos[:2] if np.all(np.isfinite(obj_pos)) else np.array([1.0, 0.0])
    n = np.linalg.norm(d)
    d = d / n if n > 1e-6 else np.array([1.0, 0.0])
    foot = np.array([hand[0] + 0.35 * d[0], hand[1] + 0.35 * d[1], 0.0])
    hip, shoulder, head = foot + [0, 0, 0.9], foot + [0, 0, 1.4], foot + [0, 0, 1.62]
    return np.array([foot, hip, shoulder, hand]), head


def animate(run_dir, out_path, dpi=60):
    frames_csv = os.path.join(run_dir, "frames.csv")
    skel_path = os.path.join(run_dir, "skeleton.json")
    for p in (frames_csv, skel_path):
        if not os.path.exists(p):
            sys.exit("animate_run.py: no %s in %s" % (os.path.basename(p), run_dir))
    c = load_frames(frames_csv)
    with open(skel_path) as f:
        sk = json.load(f)
    t = c["t"]
    nf = len(t)
    bodies = sk["bodies"]
    B = np.stack([pts(c, "b%d" % i) for i in range(len(bodies))], axis=1)  # (frames, bodies, 3)
    extra = {k: pts(c, k) for k in ("rpalm", "lpalm", "rsole_heel", "rsole_toe", "lsole_heel", "lsole_toe", "obj", "hand")}
    rot = np.stack([[c["obj_r%d%d" % (i, j)] for j in range(3)] for i in range(3)]).transpose(2, 0, 1)
    # Bones: each body to its parent; palms and soles to the body origin nearest at the start.
    bones = [(("b", b["parent"]), ("b", i)) for i, b in enumerate(bodies) if b["parent"] >= 0]
    for k in ("rpalm", "lpalm", "rsole_heel", "rsole_toe", "lsole_heel", "lsole_toe"):
        if np.all(np.isfinite(extra[k][0])):
            near = int(np.argmin(np.linalg.norm(B[0] - extra[k][0], axis=1)))
            bones.append((("b", near), ("x", k)))
    bones += [(("x", "rsole_heel"), ("x", "rsole_toe")), (("x", "lsole_heel"), ("x", "lsole_toe"))]
    necks = [i for i, b in enumerate(bodies) if "NECK" in b["name"].upper()]
    head_body = max(necks) if necks else None
    obj = sk.get("object")
    has_partner = sk.get("partner", False) and np.all(np.isfinite(extra["hand"][0]))

    def point(ref, k):
        return B[k, ref[1]] if ref[0] == "b" else extra[ref[1]][k]

    # The side view's horizontal axis: the one the object (else the pelvis) travelled most along;
    # in a short run where neither went far, the one from the robot to the object.
    has_obj = np.all(np.isfinite(extra["obj"]))
    track = extra["obj"] if has_obj else B[:, 0]
    span = track[:, :2].max(axis=0) - track[:, :2].min(axis=0)
    if span.max() < 0.3:
        span = np.abs((extra["obj"][0] if has_obj else B[-1, 0])[:2] - B[0, 0, :2]) + span
    ax_h = 1 if span[1] > span[0] else 0
    every = [B.reshape(-1, 3)]
    for k in ("obj", "hand"):
        if np.all(np.isfinite(extra[k])):
            every.append(extra[k])
    allp = np.concatenate(every)
    lo, hi = allp.min(axis=0) - 0.5, allp.max(axis=0) + 0.5
    if has_partner:  # room for the schematic partner behind the hand
        lo[:2], hi[:2] = np.minimum(lo[:2], allp[:, :2].min(axis=0) - 0.8), np.maximum(hi[:2], allp[:, :2].max(axis=0) + 0.8)

    fig, (ax_s, ax_t) = plt.subplots(1, 2, figsize=(11, 3.4), gridspec_kw={"width_ratios": [1.2, 1]})
    name_h = "xy"[ax_h]
    ax_s.set_xlim(lo[ax_h], hi[ax_h])
    ax_s.set_ylim(0.0, max(hi[2], 1.8))
    ax_s.set_xlabel(name_h + " [m]")
    ax_s.set_ylabel("z [m]")
    ax_s.set_title("side (looking across %s)" % name_h, fontsize=9)
    ax_t.set_xlim(lo[0], hi[0])
    ax_t.set_ylim(lo[1], hi[1])
    ax_t.set_xlabel("x [m]")
    ax_t.set_ylabel("y [m]")
    ax_t.set_title("top", fontsize=9)
    for a in (ax_s, ax_t):
        a.set_aspect("equal", adjustable="box")
        a.grid(True, lw=0.3)
    ax_s.axhline(0.0, color="k", lw=0.8)
    for st in sk.get("stands", []):
        p, s = np.array(st["position"]), np.array(st["size"])
        ax_s.add_patch(plt.Rectangle((p[ax_h] - s[ax_h] / 2, p[2] - s[2] / 2), s[ax_h], s[2], color="0.85", zorder=0))
        ax_t.add_patch(plt.Rectangle((p[0] - s[0] / 2, p[1] - s[1] / 2), s[0], s[1], color="0.85", zorder=0))
    # Trails: the object's and the pelvis' paths from above.
    ax_t.plot(B[:, 0, 0], B[:, 0, 1], color="tab:blue", lw=0.5, alpha=0.5)
    if has_obj:
        ax_t.plot(extra["obj"][:, 0], extra["obj"][:, 1], color="tab:orange", lw=0.5, alpha=0.5)

    def lines(ax, n, **kw):
        return [ax.plot([], [], **kw)[0] for _ in range(n)]

    n_obj = len(object_segments(obj, extra["obj"][0], rot[0])) if obj else 0
    art = {}
    for key, ax, hz in (("s", ax_s, (ax_h, 2)), ("t", ax_t, (0, 1))):
        art[key] = {
            "axes": hz,
            "robot": ax.plot([], [], color="tab:blue", lw=1.6, solid_capstyle="round")[0],
            "head": ax.plot([], [], "o", color="tab:blue", ms=7)[0],
            "object": lines(ax, n_obj, color="tab:orange", lw=1.2),
            "partner": ax.plot([], [], color="tab:green", lw=1.6)[0],
            "partner_head": ax.plot([], [], "o", color="tab:green", ms=7)[0],
            "hand": ax.plot([], [], "s", color="tab:green", ms=4)[0],
        }
    title = fig.suptitle("", fontsize=10)

    def draw(k):
        segs = np.array([[point(a, k), point(b, k)] for a, b in bones])
        osegs = object_segments(obj, extra["obj"][k], rot[k]) if obj else []
        head = B[k, head_body] + [0, 0, 0.12] if head_body is not None else None
        pfig = partner_figure(extra["hand"][k], extra["obj"][k]) if has_partner else None
        changed = []
        for a in art.values():
            i, j = a["axes"]
            # One polyline with NaN breaks: one artist for all the bones (fast to redraw).
            xs = np.column_stack([segs[:, 0, i], segs[:, 1, i], np.full(len(segs), np.nan)]).ravel()
            ys = np.column_stack([segs[:, 0, j], segs[:, 1, j], np.full(len(segs), np.nan)]).ravel()
            a["robot"].set_data(xs, ys)
            if head is not None:
                a["head"].set_data([head[i]], [head[j]])
            for ln, s in zip(a["object"], osegs):
                ln.set_data(s[:, i], s[:, j])
            if pfig is not None:
                body, phead = pfig
                a["partner"].set_data(body[:, i], body[:, j])
                a["partner_head"].set_data([phead[i]], [phead[j]])
                a["hand"].set_data([extra["hand"][k][i]], [extra["hand"][k][j]])
            changed += [a["robot"], a["head"], a["partner"], a["partner_head"], a["hand"]] + a["object"]
        s = int(c["fsm_state"][k])
        state = ("   FSM: " + FSM_STATES[s]) if 0 <= s < len(FSM_STATES) else ""
        title.set_text("%s   t = %5.1f s%s" % (sk.get("scenario", ""), t[k], state))
        return changed + [title]

    fig.tight_layout()
    period = float(sk.get("frame_period_s", 0.1))
    # Blitting: the axes, ticks, stands and trails are rendered once; each frame restores that
    # background and draws only the moving artists (a full redraw is ~30x slower: tick labels).
    moving = [title] + [x for a in art.values() for x in
                        [a["robot"], a["head"], a["partner"], a["partner_head"], a["hand"]] + a["object"]]
    for m in moving:
        m.set_animated(True)
    fig.set_dpi(dpi)
    canvas = fig.canvas
    canvas.draw()
    background = canvas.copy_from_bbox(fig.bbox)
    images = []
    for k in range(nf):
        draw(k)
        canvas.restore_region(background)
        for m in moving:
            fig.draw_artist(m)
        canvas.blit(fig.bbox)
        w, h = canvas.get_width_height()
        rgb = Image.frombuffer("RGBA", (w, h), bytes(canvas.buffer_rgba()), "raw", "RGBA", 0, 1).convert("RGB")
        # A few flat colours, one byte per pixel in memory (600 frames ~ 100 MB): the first frame's
        # 32-colour palette serves every frame (the same artists and colours throughout; a
        # palette per frame cost 14 ms a frame, the mapping 0.4 ms).
        if not images:
            palette = rgb.quantize(colors=32, method=Image.Quantize.MEDIANCUT)
        images.append(rgb.quantize(palette=palette, dither=Image.Dither.NONE))
    plt.close(fig)
    os.makedirs(os.path.dirname(os.path.abspath(out_path)), exist_ok=True)
    images[0].save(out_path, save_all=True, append_images=images[1:], duration=int(round(1000 * period)), loop=0)
    print("wrote", out_path)
    return out_path


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_dir", help="folder written by cocarry-sil run ... --out DIR")
    ap.add_argument("--out", help="the GIF to write (default: RUN_DIR/plots/animation.gif)")
    ap.add_argument("--dpi", type=int, default=60, help="resolution (default 60: 660 x 204 pixels)")
    a = ap.parse_args()
    if a.dpi < 10 or a.dpi > 300:
        sys.exit("animate_run.py: --dpi must be in [10, 300]")
    animate(a.run_dir, a.out or os.path.join(a.run_dir, "plots", "animation.gif"), a.dpi)


if __name__ == "__main__":
    main()
