#!/usr/bin/python3
"""Instruction-count gate of the firmware's main tasks (ctest test_wcet_instructions).

Records a short SIL run (cocarry-sil --record), replays it once under callgrind through
cocarry-wcet-count, reads each task's inclusive instruction count (Ir) with callgrind_annotate and
compares it with the committed baseline: a rise above --tolerance percent fails. Callgrind counts
are exactly repeatable for one binary and one recording, so the gate is deterministic; a drop is
reported so the baseline can be lowered (--update writes the measured counts).

usage: check_instructions.py --sil BIN --count BIN --scenario YAML --duration S
                             --baseline JSON --tolerance PCT --work DIR [--update]
"""
import argparse
import json
import os
import re
import subprocess
import sys

TASKS = ["board_read", "estimation", "mode", "wpg_plan", "whole_body", "board_write"]


def run(cmd, **kw):
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, **kw)
    if r.returncode != 0:
        sys.stderr.write("check_instructions: %s failed (%d):\n%s\n%s\n" % (cmd[0], r.returncode, r.stdout[-2000:], r.stderr[-4000:]))
        sys.exit(1)
    return r.stdout


def main():
    ap = argparse.ArgumentParser()
    for a in ("--sil", "--count", "--scenario", "--baseline", "--work"):
        ap.add_argument(a, required=True)
    ap.add_argument("--duration", type=float, required=True)
    ap.add_argument("--tolerance", type=float, required=True)
    ap.add_argument("--update", action="store_true")
    args = ap.parse_args()
    os.makedirs(args.work, exist_ok=True)
    rec = os.path.join(args.work, "short.rec")
    run([args.sil, "run", args.scenario, "--out", os.path.join(args.work, "sil"), "--quiet",
         "--duration", str(args.duration), "--record", rec])
    # The client's stack layout (hence the alignment of the firmware's stack buffers, which glibc's
    # memcmp/memcpy paths depend on) follows from argv, the environment and the auxiliary vector:
    # fixed here (the same relative names in the work folder, an empty environment), so the counts
    # do not depend on where the build folder is or on the caller's environment.
    link = os.path.join(args.work, "cocarry-wcet-count")
    if os.path.lexists(link):
        os.remove(link)
    os.symlink(os.path.abspath(args.count), link)
    out = os.path.join(args.work, "callgrind.out")
    replay = run(["valgrind", "--tool=callgrind", "--callgrind-out-file=callgrind.out", "./cocarry-wcet-count", "count",
                  "short.rec"], cwd=args.work, env={"PATH": "/usr/bin:/bin"})
    ticks = int(re.search(r"ticks (\d+)", replay).group(1))
    annotated = run(["callgrind_annotate", "--inclusive=yes", "--threshold=100", out])
    counts = {}
    for task in TASKS:
        m = re.search(r"^\s*([\d,]+)\s.*count_%s\(" % task, annotated, re.M)
        if not m:
            sys.stderr.write("check_instructions: no count_%s in the callgrind profile\n" % task)
            sys.exit(1)
        counts[task] = int(m.group(1).replace(",", ""))
    measured = {"scenario": os.path.basename(args.scenario), "duration_s": args.duration, "ticks": ticks,
                "instructions": counts}
    print(json.dumps(measured, indent=2))
    if args.update:
        with open(args.baseline, "w") as f:
            json.dump(measured, f, indent=2)
            f.write("\n")
        print("check_instructions: baseline written to %s" % args.baseline)
        return 0
    with open(args.baseline) as f:
        base = json.load(f)
    if base["ticks"] != ticks:
        sys.stderr.write("check_instructions: the recording has %d ticks, the baseline %d\n" % (ticks, base["ticks"]))
        return 1
    failed = False
    print("%-12s %15s %15s %8s" % ("task", "baseline Ir", "measured Ir", "change"))
    for task in TASKS:
        b, c = base["instructions"][task], counts[task]
        change = 100.0 * (c - b) / b if b else 0.0
        verdict = ""
        if change > args.tolerance:
            verdict = "  FAIL: above +%.1f %%" % args.tolerance
            failed = True
        elif change < -args.tolerance:
            verdict = "  (dropped: lower the baseline with --update)"
        print("%-12s %15d %15d %+7.2f%%%s" % (task, b, c, change, verdict))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
