#!/usr/bin/env python3
"""The folders' include rules: every #include of a passid header (or of a third-party library
that only some folders may use) must follow ALLOWED below, and the folders must form no cycle.

Usage: check_layering.py <source root> [--graph]   (exit 1 on a violation; --graph prints the
folder -> folder graph found in the includes)."""
import os
import re
import sys

# passid header prefix -> the folder that owns it
OWNER = {
    "config": "config", "dynamics": "dynamics", "qp": "qp", "wbc": "wbc",
    "scenario": "scenario", "planning": "planning", "control": "control",
    "run_analysis": "run_analysis", "dds": "dds", "wbc_messages": "wbc_messages",
    "passivity_monitor": "passivity_monitor", "sim_bridge": "sim_bridge",
    "controller": "controller", "planner_bridge": "planner_bridge", "inprocess": "inprocess",
    "cli": "services", "view": "services", "estimation": "estimation",
}
# third-party headers that only some folders may include
EXTERNAL = [
    (re.compile(r"^yaml-cpp/"), "yaml-cpp"),
    (re.compile(r"^octomap/"), "octomap"),
    (re.compile(r"^(Bullet\w*/|LinearMath/|btBullet)"), "bullet"),
    (re.compile(r"^(fastdds|fastrtps|fastcdr)/"), "fastdds"),
    (re.compile(r"^passid_msgs/"), "msgs"),
    (re.compile(r"^boost/(beast|asio)"), "beast"),
]

# folder -> what it may include (besides itself). Arrows point down only.
ALLOWED = {
    "config": {"yaml-cpp"},
    "dynamics": set(),
    "qp": set(),
    "wbc": {"dynamics", "qp", "config"},
    "scenario": {"config", "wbc"},
    "planning": {"scenario", "wbc", "dynamics", "config", "octomap"},
    "estimation": {"dynamics", "config"},
    "control": {"wbc", "scenario", "dynamics", "config", "estimation"},
    "run_analysis": {"scenario", "planning", "wbc", "dynamics", "config"},
    "dds": {"config", "msgs", "fastdds"},
    "wbc_messages": {"wbc", "dynamics", "estimation", "msgs"},
    "passivity_monitor": {"dds", "config", "msgs", "fastdds"},
    "sim_bridge": {"dynamics", "scenario", "config", "dds", "wbc_messages", "run_analysis",
                   "msgs", "bullet", "fastdds"},
    "controller": {"control", "wbc", "dynamics", "scenario", "config", "dds", "wbc_messages",
                   "estimation",
                   "msgs", "fastdds"},
    "planner_bridge": {"planning", "scenario", "wbc", "dynamics", "config", "dds",
                       "wbc_messages", "msgs", "fastdds"},
    "inprocess": {"sim_bridge", "control", "planning", "run_analysis", "scenario", "wbc",
                  "passivity_monitor", "estimation",
                  "dynamics", "config"},
    "services": set(OWNER.values()) | {"msgs", "fastdds", "beast"},
}
# The rules of the house, said once more as what must never appear (ALLOWED already excludes
# them; a change of ALLOWED that broke one of them fails here).
FORBIDDEN = [
    ({"dynamics", "qp", "wbc", "scenario", "planning", "control", "run_analysis", "config",
      "estimation"},
     {"dds", "msgs", "fastdds", "wbc_messages", "controller", "planner_bridge"},
     "math and control libraries never include DDS"),
    ({"passivity_monitor"}, {"wbc", "control", "controller"}, "the monitor never includes wbc"),
    ({"sim_bridge"}, {"controller", "control", "wbc", "estimation"},
     "the plant never includes controller code"),
    ({"estimation"}, {"wbc", "control", "scenario", "sim_bridge"},
     "the estimator reads sensors only: no controller, no plant"),
    ({"controller"}, {"planning", "planner_bridge", "sim_bridge", "bullet"},
     "the controller process contains no planning code and no Bullet"),
]

# Folders allowed yaml-cpp besides components/config (none: config is the one reader).
YAML_PENDING = set()

INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([^>"]+)[>"]')


def folder_of(rel):
    parts = rel.split(os.sep)
    if parts[0] == "components" and len(parts) > 2:
        return parts[1]
    if parts[0] in ("sim_bridge", "services"):
        return parts[0]
    return None


def target_of(header):
    m = re.match(r"^passid/(\w+)/", header)
    if m:
        return OWNER.get(m.group(1), "?" + m.group(1))
    for pattern, name in EXTERNAL:
        if pattern.match(header):
            return name
    return None


def main():
    root = sys.argv[1]
    edges = {}  # (from, to) -> first "file:line"
    for base in ("components", "sim_bridge", "services"):
        for dirpath, _, files in os.walk(os.path.join(root, base)):
            for name in files:
                if not name.endswith((".hpp", ".cpp", ".h")):
                    continue
                path = os.path.join(dirpath, name)
                rel = os.path.relpath(path, root)
                src = folder_of(rel)
                if src is None:
                    continue
                with open(path, encoding="utf-8") as f:
                    for lineno, line in enumerate(f, 1):
                        m = INCLUDE.match(line)
                        if not m:
                            continue
                        dst = target_of(m.group(1))
                        if dst is None or dst == src:
                            continue
                        edges.setdefault((src, dst), f"{rel}:{lineno}")
    errors = []
    for (src, dst), where in sorted(edges.items()):
        if src not in ALLOWED:
            errors.append(f"{where}: folder '{src}' has no entry in the layering table")
        elif dst == "yaml-cpp" and src in YAML_PENDING:
            pass
        elif dst not in ALLOWED[src]:
            errors.append(f"{where}: {src} may not include {dst}")
        for froms, tos, rule in FORBIDDEN:
            if src in froms and dst in tos:
                errors.append(f"{where}: {src} -> {dst} breaks the rule: {rule}")
    # cycles among the passid folders
    graph = {}
    for (src, dst) in edges:
        if dst in ALLOWED:
            graph.setdefault(src, set()).add(dst)
    state = {}

    def visit(node, stack):
        state[node] = 1
        for nxt in sorted(graph.get(node, ())):
            if state.get(nxt) == 1:
                cycle = stack[stack.index(nxt):] + [nxt] if nxt in stack else [node, nxt]
                errors.append("folder cycle: " + " -> ".join(cycle))
            elif state.get(nxt) is None:
                visit(nxt, stack + [nxt])
        state[node] = 2

    for node in sorted(graph):
        if state.get(node) is None:
            visit(node, [node])
    if "--graph" in sys.argv:
        for src in sorted(graph):
            print(f"{src} -> {', '.join(sorted(graph[src]))}")
    for e in errors:
        print("layering: " + e)
    print(f"layering: {len(edges)} folder dependencies checked, {len(errors)} violations")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
