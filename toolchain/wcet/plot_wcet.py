#!/usr/bin/python3
"""One log2 histogram per piece from cocarry-wcet's wcet.json: DIR/plots/<piece>.png.

usage: /usr/bin/python3 toolchain/wcet/plot_wcet.py DIR   (needs Debian's python3-matplotlib)
"""
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

def main():
    if len(sys.argv) != 2:
        sys.stderr.write(__doc__)
        return 2
    folder = sys.argv[1]
    try:
        with open(os.path.join(folder, "wcet.json")) as f:
            data = json.load(f)
    except (OSError, ValueError) as e:
        sys.stderr.write("plot_wcet.py: cannot read %s/wcet.json: %s\n" % (folder, e))
        return 2
    out = os.path.join(folder, "plots")
    os.makedirs(out, exist_ok=True)
    for piece in data["pieces"]:
        fig, ax = plt.subplots(figsize=(6, 3.2))
        width = 0.4
        for shift, key in ((-width / 2, "warm"), (width / 2, "cold")):
            counts = piece[key]["log2_ns"]
            xs = [b + shift for b in range(len(counts)) if counts[b] > 0]
            ys = [c for c in counts if c > 0]
            ax.bar(xs, ys, width=width, label="%s (n = %d)" % (key, piece[key]["n"]))
        ax.set_yscale("log")
        budget_ns = piece["budget_us"] * 1000.0
        if budget_ns > 0:

            ax.axvline(math.log2(budget_ns), color="red", linestyle="--", label="budget %.0f us" % piece["budget_us"])
        ticks = range(6, 23, 2)
        ax.set_xticks(list(ticks))
        ax.set_xticklabels(["%.3g" % (2 ** b / 1000.0) for b in ticks], fontsize=7)
        ax.set_xlabel("execution time [us] (log2 buckets)")
        ax.set_ylabel("ticks")
        ax.set_title("%s: max warm %.1f us, cold %.1f us" % (piece["name"], piece["warm"]["max_us"], piece["cold"]["max_us"]))
        ax.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(os.path.join(out, piece["name"] + ".png"), dpi=90)
        plt.close(fig)
    return 0

if __name__ == "__main__":
    sys.exit(main())
