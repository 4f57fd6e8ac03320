#!/usr/bin/env python3
"""Checks that every file includes only headers of its own layer and of the
layers below it, and that the tracer library includes no GL, window, ImGui or
MPI header. The build enforces the same for the files each target compiles
(cmake/tracelab_layer.cmake); this also covers headers that only a higher
layer happens to include. Exit 1 with one line per offending include."""
import pathlib
import re
import sys

TRACER = ["tracer/base", "tracer/geometry", "tracer/scene", "tracer/schedule",
          "tracer/accel", "tracer/image", "tracer/render"]
# Each layer and the layers it may include (itself included), as linked in
# tracer/CMakeLists.txt and app/CMakeLists.txt.
ALLOWED = {
    "tracer/base": ["tracer/base"],
    "tracer/geometry": ["tracer/geometry", "tracer/base"],
    "tracer/scene": ["tracer/scene", "tracer/geometry", "tracer/base"],
    "tracer/schedule": ["tracer/schedule", "tracer/base"],
    "tracer/accel": ["tracer/accel", "tracer/scene", "tracer/geometry", "tracer/schedule",
                     "tracer/base"],
    "tracer/image": ["tracer/image", "tracer/base"],
    "tracer/render": TRACER,
    "app/io": ["app/io"] + TRACER,
    "app/bench": ["app/bench", "app/io"] + TRACER,
    "app/viewer": ["app/viewer", "app/io"] + TRACER,
    "app/distributed": ["app/distributed", "app/io"] + TRACER,
    "app/display": ["app/display", "app/viewer", "app/io"] + TRACER,
    "app/window": ["app/window", "app/display", "app/viewer", "app/io"] + TRACER,
    "app/cli": ["app/cli", "app/bench", "app/distributed", "app/window", "app/display",
                "app/viewer", "app/io"] + TRACER,
}
FORBIDDEN_IN_TRACER = re.compile(r"#include\s*<(GL/|GLFW/|imgui|backends/|mpi)")
PROJECT_INCLUDE = re.compile(r'#include\s*"((?:tracer|app)/[a-z_]+)/[^"]+"')


def main() -> int:
    root = pathlib.Path(__file__).resolve().parent.parent
    problems = []
    for layer, allowed in ALLOWED.items():
        for path in sorted((root / layer).glob("*")):
            if path.suffix not in (".h", ".cpp"):
                continue
            for number, line in enumerate(path.read_text().splitlines(), 1):
                where = f"{path.relative_to(root)}:{number}"
                match = PROJECT_INCLUDE.search(line)
                if match and match.group(1) not in allowed:
                    problems.append(f"{where}: {layer} includes {match.group(1)}, a layer above "
                                    f"or beside it ({line.strip()})")
                if layer.startswith("tracer/") and FORBIDDEN_IN_TRACER.search(line):
                    problems.append(f"{where}: the tracer library includes a GL, window, ImGui "
                                    f"or MPI header ({line.strip()})")
    folders = {str(p.relative_to(root)) for p in root.glob("tracer/*") if p.is_dir()}
    folders |= {str(p.relative_to(root)) for p in root.glob("app/*") if p.is_dir()}
    for folder in sorted(folders - ALLOWED.keys()):
        problems.append(f"{folder}: a folder with no layer in scripts/check_layers.py")
    for problem in problems:
        print(problem)
    print(f"check_layers: {len(ALLOWED)} layers, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
