#!/usr/bin/python3
"""Turns a cocarry-sil run (DIR/log.csv) into PNG plots.

    /usr/bin/python3 sim/plots/plot_run.py DIR [--out PLOTDIR]   (Debian python3 + python3-matplotlib)

Writes base_com.png (base and CoM trajectory), feet_ft.png (ankle F/T, sum vs weight),
wrist_ft.png (wrist F/T), human.png (partner force and hand/object motion) and joints.png.
Firmware runs (columns fw_*) add com_zmp.png (CoM and ZMP reference vs achieved, Fig. 8 style),
footsteps.png (feet and CoM from above), interaction.png (partner force, h_ext the firmware
estimates) and task_times.png (execution time of each executive task per tick). Carrying-FSM runs
(fsm_state >= 0) add carry.png (FSM state, gripper command, object height and partner force).
Then, when the run wrote frames.csv, animation.gif: the robot, the object and the partner from the
side and from above (animate_run.py; --no-animation skips it).
Needs python3-matplotlib and python3-pil (Debian).
"""
import argparse
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from animate_run import FSM_STATES, animate  # noqa: E402  (beside this script)


def load(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, data = rows[0], rows[1:]
    cols = {name: [float(r[i]) for r in data] for i, name in enumerate(header)}
    return cols


def save(fig, out, name):
    path = os.path.join(out, name)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    print("wrote", path)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_dir", help="folder written by cocarry-sil run ... --out DIR")
    ap.add_argument("--out", help="where to write the PNGs (default: RUN_DIR/plots)")
    ap.add_argument("--no-animation", action="store_true", help="PNGs only (no animation.gif)")
    a = ap.parse_args()
    log = os.path.join(a.run_dir, "log.csv")
    if not os.path.exists(log):
        sys.exit("plot_run.py: no log.csv in " + a.run_dir)
    out = a.out or os.path.join(a.run_dir, "plots")
    os.makedirs(out, exist_ok=True)
    c = load(log)
    t = c["t"]

    fig, ax = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
    for i, k in enumerate("xyz"):
        ax[i].plot(t, c["base_" + k], label="base " + k)
        ax[i].plot(t, c["com_" + k], label="CoM " + k)
        ax[i].set_ylabel("[m]")
        ax[i].legend(loc="best")
    ax[2].set_xlabel("t [s]")
    ax[0].set_title("base and centre of mass")
    save(fig, out, "base_com.png")

    fig, ax = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    ax[0].plot(t, c["ft_rfoot_fz"], label="right ankle fz")
    ax[0].plot(t, c["ft_lfoot_fz"], label="left ankle fz")
    ax[0].plot(t, c["ankle_fz_world"], label="sum (world z)")
    ax[0].set_ylabel("[N]")
    ax[0].legend(loc="best")
    ax[0].set_title("ankle F/T")
    for s in ("rfoot", "lfoot"):
        ax[1].plot(t, c["ft_%s_nx" % s], label=s + " nx")
        ax[1].plot(t, c["ft_%s_ny" % s], label=s + " ny")
    ax[1].set_ylabel("[N m]")
    ax[1].set_xlabel("t [s]")
    ax[1].legend(loc="best")
    save(fig, out, "feet_ft.png")

    fig, ax = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    for s in ("rhand", "lhand"):
        for k in ("fx", "fy", "fz"):
            ax[0].plot(t, c["ft_%s_%s" % (s, k)], label="%s %s" % (s, k))
    ax[0].plot(t, c["wrist_fz_world"], "k--", label="sum fz (world)")
    ax[0].set_ylabel("[N]")
    ax[0].legend(loc="best", fontsize=7, ncol=2)
    ax[0].set_title("wrist F/T (sensor frames)")
    for s in ("rhand", "lhand"):
        for k in ("nx", "ny", "nz"):
            ax[1].plot(t, c["ft_%s_%s" % (s, k)], label="%s %s" % (s, k))
    ax[1].set_ylabel("[N m]")
    ax[1].set_xlabel("t [s]")
    ax[1].legend(loc="best", fontsize=7, ncol=2)
    save(fig, out, "wrist_ft.png")

    fig, ax = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    for k in ("fx", "fy", "fz"):
        ax[0].plot(t, c["human_" + k], label="partner " + k)
    ax[0].set_ylabel("[N]")
    ax[0].legend(loc="best")
    ax[0].set_title("force the partner applies to the object")
    ax[1].plot(t, c["hand_x"], label="partner hand x")
    ax[1].plot(t, c["obj_x"], label="object x")
    ax[1].plot(t, c["human_speed"], label="leader speed [m/s]")
    ax[1].set_xlabel("t [s]")
    ax[1].legend(loc="best")
    save(fig, out, "human.png")

    fig, ax = plt.subplots(2, 1, figsize=(9, 7), sharex=True)
    for name in c:
        if name.startswith("q_"):
            ax[0].plot(t, c[name], lw=0.8)
        if name.startswith("tau_"):
            ax[1].plot(t, c[name], lw=0.8)
    ax[0].set_ylabel("q [rad]")
    ax[0].set_title("joints (32, model order)")
    ax[1].set_ylabel("tau [N m]")
    ax[1].set_xlabel("t [s]")
    save(fig, out, "joints.png")
    if "fw_com_ref_x" in c:
        plot_firmware(c, t, out)
    if not a.no_animation and os.path.exists(os.path.join(a.run_dir, "frames.csv")):
        animate(a.run_dir, os.path.join(out, "animation.gif"))


def plot_firmware(c, t, out):
    active = [i for i, p in enumerate(c["fw_phase"]) if p == 2]
    if not active:
        return
    a = active[0]
    ts = t[a:]
    fig, ax = plt.subplots(2, 1, figsize=(9, 7), sharex=True)
    for i, k in enumerate("xy"):
        ax[i].plot(ts, c["fw_com_ref_" + k][a:], label="CoM reference (WPG)")
        ax[i].plot(ts, c["com_" + k][a:], label="CoM achieved (plant)")
        ax[i].plot(ts, c["fw_zmp_ref_" + k][a:], "--", lw=0.8, label="ZMP reference")
        ax[i].plot(ts, c["zmp_" + k][a:], ":", lw=0.8, label="ZMP measured (ankle F/T)")
        ax[i].set_ylabel(k + " [m]")
        ax[i].legend(loc="best", fontsize=7)
    ax[0].set_title("CoM and ZMP, reference vs achieved")
    ax[1].set_xlabel("t [s]")
    save(fig, out, "com_zmp.png")

    fig, ax = plt.subplots(figsize=(9, 5))
    ax.plot(c["com_x"][a:], c["com_y"][a:], label="CoM (plant)")
    ax.plot(c["fw_com_ref_x"][a:], c["fw_com_ref_y"][a:], "--", label="CoM reference")
    ax.plot(c["rfoot_x"][a:], c["rfoot_y"][a:], ".", ms=1, label="right ankle (plant)")
    ax.plot(c["lfoot_x"][a:], c["lfoot_y"][a:], ".", ms=1, label="left ankle (plant)")
    ax.plot(c["fw_rfoot_x"][a:], c["fw_rfoot_y"][a:], "+", ms=3, label="right sole (plan)")
    ax.plot(c["fw_lfoot_x"][a:], c["fw_lfoot_y"][a:], "x", ms=3, label="left sole (plan)")
    ax.set_aspect("equal", "datalim")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.legend(loc="best", fontsize=7)
    ax.set_title("footsteps from above")
    save(fig, out, "footsteps.png")

    fig, ax = plt.subplots(figsize=(9, 4))
    for k in ("fx", "fy", "fz"):
        ax.plot(t, c["human_" + k], label="partner " + k)
    for k in ("fx", "fy", "fz"):
        ax.plot(t, c["fw_hext_" + k], "--", lw=0.8, label="h_ext " + k + " (firmware)")
    ax.set_ylabel("[N]")
    ax.set_xlabel("t [s]")
    ax.legend(loc="best", fontsize=7, ncol=2)
    ax.set_title("interaction force")
    save(fig, out, "interaction.png")

    fig, ax = plt.subplots(figsize=(9, 4))
    for name in c:
        if name.startswith("us_"):
            ax.plot(t, c[name], lw=0.6, label=name[3:])
    ax.set_yscale("log")
    ax.set_ylabel("[us] (thread CPU time)")
    ax.set_xlabel("t [s]")
    ax.legend(loc="best", fontsize=7, ncol=2)
    ax.set_title("execution time of each task per tick")
    save(fig, out, "task_times.png")

    if "fsm_state" in c and max(c["fsm_state"]) >= 0:
        names = FSM_STATES
        fig, ax = plt.subplots(3, 1, figsize=(9, 8), sharex=True)
        ax[0].step(t, c["fsm_state"], where="post", label="FSM state")
        ax[0].step(t, [g - 1.5 for g in c["fsm_gripper"]], where="post", lw=0.8, label="gripper command - 1.5")
        ax[0].set_yticks(range(len(names)))
        ax[0].set_yticklabels(names, fontsize=7)
        ax[0].legend(loc="best", fontsize=7)
        ax[1].plot(t, c["obj_z"], label="object z (plant)")
        ax[1].set_ylabel("[m]")
        ax[1].legend(loc="best", fontsize=7)
        for k in ("fx", "fy", "fz"):
            ax[2].plot(t, c["human_" + k], label="partner " + k)
        ax[2].set_ylabel("[N]")
        ax[2].set_xlabel("t [s]")
        ax[2].legend(loc="best", fontsize=7)
        ax[0].set_title("carrying FSM")
        save(fig, out, "carry.png")


if __name__ == "__main__":
    main()
