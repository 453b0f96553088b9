#!/usr/bin/python3
"""Plots a cocarry-wpg run (DIR/wpg.csv) like the spec's Fig. 8 / Fig. 12.

    /usr/bin/python3 toolchain/cli/wpg/plot_wpg.py DIR [--out PLOTDIR]   (Debian python3-matplotlib)

Writes wpg_com_zmp.png (CoM and ZMP references, x and y, with the landed footsteps) and
wpg_force.png (the external force the WPG used, and the CoM velocity).
"""
import argparse
import csv
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def load(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, data = rows[0], rows[1:]
    def num(v):
        try:
            return float(v)
        except ValueError:  # phase / status columns are words
            return v

    return {name: [num(r[i]) for r in data] for i, name in enumerate(header)}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_dir")
    ap.add_argument("--out")
    a = ap.parse_args()
    out = a.out or os.path.join(a.run_dir, "plots")
    os.makedirs(out, exist_ok=True)
    c = load(os.path.join(a.run_dir, "wpg.csv"))
    t = c["t"]

    fig, ax = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    for i, axis in enumerate("xy"):
        ax[i].plot(t, c["com_" + axis], label="CoM reference")
        ax[i].plot(t, c["zmp_" + axis], label="ZMP reference", alpha=0.8)
        ax[i].plot(t, c["left_" + axis], "--", label="left sole", linewidth=0.8)
        ax[i].plot(t, c["right_" + axis], "--", label="right sole", linewidth=0.8)
        ax[i].set_ylabel(axis + " [m]")
        ax[i].grid(True)
    ax[0].legend(loc="upper left", fontsize=8)
    ax[1].set_xlabel("t [s]")
    fig.suptitle("WPG: CoM and ZMP references (cf. spec Fig. 8 / Fig. 12 top)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "wpg_com_zmp.png"), dpi=110)
    plt.close(fig)

    fig, ax = plt.subplots(2, 1, figsize=(9, 5), sharex=True)
    ax[0].plot(t, c["force_x"], label="f_ext x")
    ax[0].plot(t, c["force_y"], label="f_ext y")
    ax[0].set_ylabel("force [N]")
    ax[0].legend(fontsize=8)
    ax[0].grid(True)
    ax[1].plot(t, c["vel_x"], label="CoM velocity x")
    ax[1].set_ylabel("[m/s]")
    ax[1].set_xlabel("t [s]")
    ax[1].grid(True)
    fig.suptitle("WPG: external force and CoM velocity (cf. spec Fig. 12 bottom)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "wpg_force.png"), dpi=110)
    plt.close(fig)
    print("wrote", os.path.join(out, "wpg_com_zmp.png"), os.path.join(out, "wpg_force.png"))


if __name__ == "__main__":
    main()
