#!/usr/bin/env python3
"""Size and stack report of the bare-metal controller image, against the board's budgets.

Sizes: from the linker map (what was really linked, COMDAT copies counted once), summed per
module (firmware library, image object, toolchain library) and per kind: text (ROM: code,
constants, tables), data (RAM, initialised, its copy in ROM), bss (RAM, zeroed).
Stack: GCC's -fcallgraph-info=su files (.ci, one per object: each function's frame and its
calls). The worst depth of a function is its frame plus the deepest of its callees; recursion and
calls through pointers are reported (not bounded by this analysis). Each controller task's depth
is reported, and the image's worst depth (from the reset handler) is checked against the stack
budget: above it, the report fails (exit 1).
"""
import argparse
import collections
import os
import re
import subprocess
import sys

# Each task: the member function run_task() dispatches to, then (when the compiler inlined it
# into run_task) the component call it consists of.
TASKS = [
    ("kBoardRead", [r"Controller<.*>::read\(", r"IobBoard::read\("]),
    ("kEstimation", [r"Controller<.*>::estimate\(", r"RobotStateEstimator<S>::update\(.*S = double"]),
    ("kMode", [r"Controller<.*>::step_mode\("]),
    ("kWpg", [r"Controller<.*>::plan\(", r"WalkingStage<S>::plan\(.*S = double", r"Wpg<S, kMaxN>::plan\(.*S = double; int kMaxN = 102"]),
    ("kWholeBody", [r"Controller<.*>::whole_body\("]),
    ("kBoardWrite", [r"Controller<.*>::write\(", r"IobBoard::write\("]),
    ("kTelemetry", [r"Controller<.*>::publish\("]),
]
OTHERS = [  # not tasks, reported for the whole picture
    ("run_task (dispatch, any task)", [r"Controller<.*>::run_task\("]),
    ("one executive frame", [r"Executive<.*>::run_frame\("]),
    ("init (once, before the loop)", [r"Controller<.*>::init\(", r"\bint main\("]),
    ("reset -> main (the whole image)", [r"\bcocarry_c_reset\("]),
]


def parse_map(path):
    """Per-module byte counts {module: {text, data, bss}} from a GNU ld map file."""
    sizes = collections.defaultdict(lambda: collections.Counter())
    kind_of = {".text": "text", ".vectors": "text", ".ARM.extab": "text", ".ARM.exidx": "text",
               ".preinit_array": "text", ".init_array": "text", ".fini_array": "text",
               ".data": "data", ".bss": "bss"}
    out_kind = None
    pending = None
    in_map = False
    with open(path, errors="replace") as f:
        for line in f:
            if line.startswith("Linker script and memory map"):
                in_map = True
                continue
            if not in_map:
                continue
            m = re.match(r"^(\.[A-Za-z0-9_.]+)(\s|$)", line)
            if m:  # an output section
                out_kind = kind_of.get(m.group(1))
                pending = None
                continue
            if out_kind is None:
                continue
            m = re.match(r"^ (\S+)\s+0x([0-9a-f]+)\s+0x([0-9a-f]+)\s+(\S.*)$", line)
            if m and not m.group(1).startswith("0x"):
                add(sizes, out_kind, int(m.group(3), 16), m.group(4))
                pending = None
                continue
            m = re.match(r"^ (\S+)\s*$", line)
            if m and not line.startswith("  "):
                pending = m.group(1)
                continue
            m = re.match(r"^\s+0x([0-9a-f]+)\s+0x([0-9a-f]+)\s+(\S.*)$", line)
            if m and pending is not None:
                add(sizes, out_kind, int(m.group(2), 16), m.group(3))
                pending = None
    return sizes


def add(sizes, kind, size, source):
    if size == 0:
        return
    m = re.match(r"^(.*?\.a)\((.*)\)$", source.strip())
    module = os.path.basename(m.group(1)) if m else os.path.basename(source.strip())
    module = re.sub(r"\.(cpp|c|S)\.(o|obj)$", r".\1", module)
    sizes[module][kind] += size


def key(title):
    """A function's identity across objects: a definition's title is '<source path>:<symbol>', a
    reference from another object is '<symbol>' (file-local functions of the same name merge,
    keeping the larger frame: conservative)."""
    return title.rsplit(":", 1)[-1]


def parse_ci(files):
    """{title: (label, frame bytes or None, dynamic)} and {title: set(callees)} from .ci files."""
    nodes, edges = {}, collections.defaultdict(set)
    node_re = re.compile(r'node: \{ title: "([^"]+)" label: "([^"]*)"')
    edge_re = re.compile(r'edge: \{ sourcename: "([^"]+)" targetname: "([^"]+)"')
    for path in files:
        with open(path, errors="replace") as f:
            for line in f:
                m = node_re.search(line)
                if m:
                    title, label = key(m.group(1)), m.group(2)
                    s = re.search(r"\\n(\d+) bytes \(([a-z,]+)\)", label)
                    frame = int(s.group(1)) if s else None
                    dynamic = bool(s and "dynamic" in s.group(2) and "bounded" not in s.group(2))
                    old = nodes.get(title)
                    if old is None or (frame is not None and (old[1] is None or frame > old[1])):
                        nodes[title] = (label.split("\\n")[0], frame, dynamic)
                    continue
                m = edge_re.search(line)
                if m:
                    edges[key(m.group(1))].add(key(m.group(2)))
    return nodes, edges


def depth_of(root, nodes, edges):
    """Worst stack depth [bytes] below `root` (its frame included), the path, and caveats."""
    memo, on_path = {}, set()
    caveats = {"recursion": set(), "indirect": set(), "unknown": set(), "dynamic": set()}

    def visit(t):
        if t in memo:
            return memo[t]
        if t in on_path:
            caveats["recursion"].add(t)
            return (0, [])
        on_path.add(t)
        label, frame, dynamic = nodes.get(t, (t, None, False))
        if frame is None:  # a complete-object ctor/dtor (C1/D1) is an alias of the base one (C2/D2)
            alt = re.sub(r"([CD])1([EI])", r"\g<1>2\2", t, count=1)
            if alt != t and nodes.get(alt, (None, None))[1] is not None:
                label, frame, dynamic = nodes[alt]
                t_edges = edges.get(alt, ())
                edges.setdefault(t, set()).update(t_edges)
        if frame is None:
            (caveats["indirect"] if "indirect" in t else caveats["unknown"]).add(label)
        if dynamic:
            caveats["dynamic"].add(label)
        best = (0, [])
        for c in edges.get(t, ()):
            d = visit(c)
            if d[0] > best[0]:
                best = d
        on_path.discard(t)
        memo[t] = ((frame or 0) + best[0], [t] + best[1])
        return memo[t]

    d, path = visit(root)
    return d, path, caveats


def selftest(tmp):
    """The depth analysis on a hand-made call graph (expected values computed by hand)."""
    os.makedirs(tmp, exist_ok=True)
    g1 = os.path.join(tmp, "a.ci")
    g2 = os.path.join(tmp, "b.ci")
    with open(g1, "w") as f:
        f.write('graph: { title: "a.cpp"\n'
                'node: { title: "a.cpp:main" label: "int main()\\na.cpp:1:5\\n16 bytes (static)" }\n'
                'node: { title: "a.cpp:_Z1av" label: "void a()\\na.cpp:2:6\\n32 bytes (static)" }\n'
                'node: { title: "_Z1bv" label: "void b()\\nb.cpp:1:6" shape : ellipse }\n'
                'node: { title: "_ZN1SC1Ev" label: "S::S()\\nb.cpp:3:1" shape : ellipse }\n'
                'edge: { sourcename: "a.cpp:main" targetname: "a.cpp:_Z1av" label: "a.cpp:1:20" }\n'
                'edge: { sourcename: "a.cpp:_Z1av" targetname: "_Z1bv" label: "a.cpp:2:20" }\n'
                'edge: { sourcename: "a.cpp:main" targetname: "_ZN1SC1Ev" label: "a.cpp:1:30" }\n'
                'edge: { sourcename: "a.cpp:main" targetname: "__indirect_call" label: "a.cpp:1:40" }\n}\n')
    with open(g2, "w") as f:
        f.write('graph: { title: "b.cpp"\n'
                'node: { title: "b.cpp:_Z1bv" label: "void b()\\nb.cpp:1:6\\n64 bytes (static)" }\n'
                'node: { title: "b.cpp:_ZN1SC2Ev" label: "S::S()\\nb.cpp:3:1\\n200 bytes (static)" }\n'
                'node: { title: "b.cpp:_Z1rv" label: "void r()\\nb.cpp:5:6\\n8 bytes (static)" }\n'
                'edge: { sourcename: "b.cpp:_Z1rv" targetname: "b.cpp:_Z1rv" label: "b.cpp:5:20" }\n}\n')
    nodes, edges = parse_ci([g1, g2])
    d, path, cav = depth_of("main", nodes, edges)
    checks = [
        (d == 216, f"depth(main) = 16 + 200 (S::S through its C2 alias) = 216, got {d}"),
        (path[:1] == ["main"], f"path starts at main: {path}"),
        (depth_of("_Z1av", nodes, edges)[0] == 96, "depth(a) = 32 + 64 = 96 across objects"),
        (bool(cav["indirect"]), "the indirect call is reported"),
        (depth_of("_Z1rv", nodes, edges)[2]["recursion"] == {"_Z1rv"}, "recursion is reported"),
    ]
    bad = [m for ok_, m in checks if not ok_]
    for m in bad:
        print("FAIL:", m)
    print(f"image_report selftest: {len(checks) - len(bad)} of {len(checks)} checks passed")
    return 1 if bad else 0


def main():
    if len(sys.argv) == 3 and sys.argv[1] == "--selftest":
        return selftest(sys.argv[2])
    ap = argparse.ArgumentParser()
    ap.add_argument("--size", required=True)
    ap.add_argument("--image", required=True)
    ap.add_argument("--board", required=True)
    ap.add_argument("--ram-budget", required=True)
    ap.add_argument("--stack-budget", required=True)
    ap.add_argument("--build-dir", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--libs", default="")
    ap.add_argument("--objects", default="")
    a = ap.parse_args()
    ram_budget, stack_budget = int(a.ram_budget, 0), int(a.stack_budget, 0)

    lines = []
    image_size = subprocess.run([a.size, a.image], capture_output=True, text=True, check=True).stdout
    print("cocarry cortex-r5 link-test image size (arm-none-eabi-size, the controller image):")
    print(image_size.rstrip())
    sections = subprocess.run([a.size, "-A", a.image], capture_output=True, text=True, check=True).stdout
    sec = {}
    for line in sections.splitlines():
        p = line.split()
        if len(p) >= 2 and p[0].startswith(".") and p[1].isdigit():
            sec[p[0]] = int(p[1])
    statics = sec.get(".data", 0) + sec.get(".bss", 0)
    rom = sum(v for k, v in sec.items() if k not in (".bss", ".stack") and not k.startswith((".debug", ".comment", ".ARM.attributes")))

    lines.append(f"# Bare-metal controller image: board `{a.board}`\n")
    lines.append("| memory | used [bytes] | budget [bytes] | margin |")
    lines.append("|---|---|---|---|")
    lines.append(f"| RAM: statics (.data + .bss) | {statics:,} | {ram_budget:,} | {100.0 * (ram_budget - statics) / ram_budget:.1f} % |")
    lines.append(f"| ROM: .text + constants + .data image | {rom:,} | | |")

    sizes = parse_map(a.image + ".map")
    lines.append("\n## Size per module (linked bytes, from the map file)\n")
    lines.append("| module | text | data | bss |")
    lines.append("|---|---|---|---|")
    tot = collections.Counter()
    for mod, c in sorted(sizes.items(), key=lambda kv: -(kv[1]["text"] + kv[1]["data"] + kv[1]["bss"])):
        lines.append(f"| {mod} | {c['text']:,} | {c['data']:,} | {c['bss']:,} |")
        tot.update(c)
    lines.append(f"| **total** | {tot['text']:,} | {tot['data']:,} | {tot['bss']:,} |")

    # Call graphs of the linked objects only: each linked library's and the image's object folders.
    targets = [re.sub(r"^lib(.*)\.a$", r"\1", os.path.basename(l)) for l in a.libs.split("|") if l]
    targets += ["cocarry_r5_image_objs", "cocarry_r5_controller"]
    wanted = tuple(f"/CMakeFiles/{t}.dir" for t in targets)
    ci = []
    for root, _, files in os.walk(a.build_dir):
        if any(w in root + "/" for w in wanted):
            ci += [os.path.join(root, f) for f in files if f.endswith(".ci")]
    nodes, edges = parse_ci(ci)
    lines.append(f"\n## Worst stack depth per task (-fcallgraph-info=su, {len(ci)} call-graph files)\n")
    lines.append("| task | entry | worst depth [bytes] | budget [bytes] | deepest call (frames) |")
    lines.append("|---|---|---|---|---|")
    worst_image = None
    all_caveats = collections.defaultdict(set)
    for name, patterns in TASKS + OTHERS:
        roots = []
        for pattern in patterns:  # the first pattern with a function of its own
            rx = re.compile(pattern)
            roots = [t for t, n in nodes.items() if rx.search(n[0]) and n[1] is not None]
            if roots:
                break
        if not roots:
            lines.append(f"| {name} | not found | | | |")
            continue
        best = max((depth_of(r, nodes, edges) for r in roots), key=lambda x: x[0])
        d, path, cav = best
        for k, v in cav.items():
            all_caveats[k] |= v
        deepest = " > ".join(nodes.get(t, (t,))[0].split("(")[0].split("::")[-1] for t in path[:8])
        lines.append(f"| {name} | `{nodes[path[0]][0].split('(')[0]}` | {d:,} | {stack_budget:,} | {deepest}{' ...' if len(path) > 8 else ''} |")
        if name.startswith("reset"):
            worst_image = d
    if all_caveats["recursion"]:
        lines.append("\nRecursion (not bounded by this analysis): " + ", ".join(sorted(nodes.get(t, (t,))[0] for t in all_caveats["recursion"])))
    bound = None
    if all_caveats["indirect"] and worst_image is not None:
        # A call through a pointer may reach any function: bound it by the deepest function of
        # the whole graph, added at the deepest point (one level of indirection).
        deepest_any = max(depth_of(t, nodes, edges)[0] for t, n in nodes.items() if n[1] is not None)
        bound = worst_image + deepest_any
        lines.append(f"\nCalls through pointers are present (virtual calls: force predictors, transports). "
                     f"Bound with one such call at the deepest point reaching the deepest function of the graph "
                     f"({deepest_any:,} B): **{bound:,} B** of {stack_budget:,} B.")
    if all_caveats["dynamic"]:
        lines.append("\nDynamic (unbounded) frames: " + ", ".join(sorted(all_caveats["dynamic"])))
    if all_caveats["unknown"]:
        unk = sorted(all_caveats["unknown"])
        lines.append(f"\nFunctions without call-graph data (toolchain libraries: libm, libgcc, newlib; counted as 0): {len(unk)}: "
                     + ", ".join(unk[:30]) + (" ..." if len(unk) > 30 else ""))
    report = "\n".join(lines) + "\n"
    with open(a.out, "w") as f:
        f.write(report)
    print(report)
    if statics > ram_budget:
        print(f"cocarry image report: statics {statics} B exceed the RAM budget {ram_budget} B", file=sys.stderr)
        return 1
    if worst_image is None:
        print("cocarry image report: no call graph for the reset handler (was -fcallgraph-info=su used?)", file=sys.stderr)
        return 1
    if worst_image > stack_budget or (bound is not None and bound > stack_budget):
        print(f"cocarry image report: worst stack {worst_image} B exceeds the budget {stack_budget} B", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
