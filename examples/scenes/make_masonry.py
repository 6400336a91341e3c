#!/usr/bin/env python3
"""Writes examples/scenes/masonry_yard.json: a KR 60-3 with a deep build table in front of it,
two brick tables either side and, behind it, a cut table holding half bricks, queen closers
and a lintel (issue 14: bonds with cut bricks, a bonded corner, an opening under a lintel).
Everything lies within 1.8 m of the robot's axis. Run it from this folder; the JSON is
committed."""
import os, sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tests", "data"))
from scene_kit import on, robot, table, write  # noqa: E402

brick = [0.215, 0.1025, 0.065]
half = [0.1025, 0.1025, 0.065]     # a half brick: cut to fit two with a 10 mm joint
closer = [0.215, 0.046, 0.065]     # a queen closer: cut along its length
lintel = [1.115, 0.1025, 0.065]    # a concrete lintel one course high

build = table("Build_Table", [1.9, 0.8, 0.75], [1.1, 0.0, 0], -90.0, label="build table")
left = table("Brick_Table_A", [1.2, 0.8, 0.75], [0.0, -1.2, 0], 0.0, label="brick table A")
right = table("Brick_Table_B", [1.2, 0.8, 0.75], [0.0, 1.2, 0], 0.0, label="brick table B")
cuts = table("Cut_Table", [0.8, 1.4, 0.75], [-1.1, 0.0, 0], 0.0, label="cut table")
objs = [build, left, right, cuts]
k = 1
for t in (left, right):
    for row in range(5):
        for col in range(4):
            objs.append(on("brick_%d" % k, "brick", brick, t, (-0.375 + col * 0.25, -0.3 + row * 0.15),
                           color="red", material="clay"))
            k += 1
k = 1
for col in range(2):
    for row in range(9):
        objs.append(on("half_%d" % k, "brick", half, cuts, (-0.33 + col * 0.14, -0.6 + row * 0.15),
                       color="red", material="clay", label="half brick"))
        k += 1
for row in range(8):
    objs.append(on("closer_%d" % (row + 1), "brick", closer, cuts, (0.02, -0.525 + row * 0.15),
                   color="red", material="clay", label="queen closer"))
objs.append(on("lintel_1", "lintel", lintel, cuts, (0.27, 0.0), 90.0, color="grey", material="concrete"))
write("masonry_yard.json", "Masonry yard: whole bricks, half bricks, queen closers and a lintel",
      robot("kuka_kr60_3", [0.0, 0.0, 0.0]), objs)
