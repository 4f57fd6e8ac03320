#!/usr/bin/env python3
"""Splits a Whitted frame's instructions (Ir) the way `tracelab bench --tables
frame` splits its time, from a callgrind profile of `tracelab render`:

  valgrind --tool=callgrind --dump-instr=no --callgrind-out-file=cg.out \\
      build/app/tracelab render SCENE --width 256 --height 192 --stage wide -o x.png
  scripts/callgrind_frame_split.py cg.out 'WideBvh<8>'     # or EmbreeScene

The frame is the render job's inclusive cost (Renderer::render_frame's
lambda, every thread), without the scene load, the build and the PNG. Each
traversal row is the inclusive cost of the structure's entry point; ray
generation is Camera::primary_ray; encoding is the powf of encode_channel
(its clamp and conversion are inlined into the job and stay in the
remainder). Shading is the remainder. Where a packet call is Accel's default
(one by one through the single-ray call) its rays would count twice: the
script says so instead of printing a wrong share.
"""
import re
import subprocess
import sys


def inclusive_costs(profile):
    text = subprocess.run(
        ["callgrind_annotate", "--inclusive=yes", "--threshold=100", profile],
        capture_output=True, text=True, check=True).stdout
    costs = []
    for line in text.splitlines():
        match = re.match(r"\s*([\d,]+) \(.*?\)\s+(.*)", line)
        if match:
            costs.append((int(match.group(1).replace(",", "")), match.group(2)))
    return costs


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    costs = inclusive_costs(sys.argv[1])
    structure = re.escape(sys.argv[2])

    def ir(pattern):
        return sum(cost for cost, name in costs if re.search(pattern, name))

    frame = ir(r"Renderer::render_frame\(.*\)::\{lambda.*operator\(\)")
    if frame == 0:
        sys.exit("callgrind_frame_split: no Renderer::render_frame job in " + sys.argv[1])
    if ir(r"tracer::Accel::(closest_hit|occluded)_packet\(") > 0:
        sys.exit("callgrind_frame_split: Accel's default packet calls trace one by one "
                 "through the single-ray calls; their rays would count twice")
    parts = [
        ("ray generation (Camera::primary_ray)", ir(r"tracer::Camera::primary_ray\(int, int\)")),
        ("primary traversal (closest_hit_packet)", ir(structure + r"::closest_hit_packet\(")),
        ("shadow traversal (occluded, occluded_packet)", ir(structure + r"::occluded(_packet)?\(")),
        ("secondary traversal (closest_hit)", ir(structure + r"::closest_hit\(")),
        ("encoding (encode_channel's powf)", ir(r"e_powf\.c:__powf")),
    ]
    print("| part | Ir | share |\n|---|---:|---:|")
    for label, cost in parts:
        print(f"| {label} | {cost:,} | {100.0 * cost / frame:.1f}% |")
    rest = frame - sum(cost for _, cost in parts)
    print(f"| shading (remainder) | {rest:,} | {100.0 * rest / frame:.1f}% |")
    print(f"| frame (the render job) | {frame:,} | 100.0% |")


if __name__ == "__main__":
    main()
