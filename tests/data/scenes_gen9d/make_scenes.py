#!/usr/bin/env python3
"""Writes the scenes of tests/data/scenes_gen9d (issue 9, session 8: refinements across turns in a
table's, the robot's and another object's frame, sizes said many ways, grids and stacks). The
frames disagree on purpose: in the yard the robot is turned 45 degrees and table 1 is turned so
that its left is the world's +y; table 2 is turned 20 degrees. Run it from this folder; the JSON
files are committed."""
import os, sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from scene_kit import on, robot, table, write  # noqa: E402

brick = [0.215, 0.1025, 0.065]

# A: a yard: the work table (table 1) ahead of the robot, its front edge facing it; a side table
# (table 2) turned 20 degrees with four coloured cubes; a pallet of 24 bricks in three layers.
t1 = table("Table_1", [1.2, 0.8, 0.75], [1.2, 0.0, 0], -90.0, label="work table")
t2 = table("Table_2", [1.0, 0.7, 0.75], [-0.2, -1.2, 0], 20.0, label="side table")
pallet = table("Brick_Pallet", [0.8, 0.6, 0.15], [-0.1, 1.25, 0], 0.0, type="pallet", label="pallet")
objs = [t1, t2, pallet]
k = 1
for layer in range(3):
    for row in range(2):
        for col in range(4):
            objs.append(on("brick_%d" % k, "brick", brick, pallet, (-0.27 + col * 0.18, -0.13 + row * 0.26),
                           yaw=90.0, z=0.15 + layer * 0.065, color="red", material="clay",
                           on_name="Brick_Pallet" if layer == 0 else "brick_%d" % (k - 8)))
            k += 1
for i, c in enumerate(["red", "blue", "green", "yellow"]):
    objs.append(on("%s_cube" % c, "cube", [0.06, 0.06, 0.06], t2, (-0.3 + i * 0.12, 0.2), color=c, material="wood"))
write("yard.json", "A work table ahead of a turned robot, a side table turned 20 degrees with four cubes, a pallet of 24 bricks",
      robot("kuka_kr60_3", [0.0, 0.0, 0.0], 45.0), objs)

# B: a desk, the only surface, turned so that its front edge faces the robot (its left is the
# world's +y, its forward the world's +x): twelve 5 cm blocks, three of each of four colours, in
# its back right corner, and a tray near the front left.
desk = table("Desk", [1.1, 0.75, 0.72], [0.95, 0.1, 0], -90.0, label="desk")
objs = [desk]
colours = ["red", "blue", "green", "yellow"]
for i in range(12):
    objs.append(on("block_%d" % (i + 1), "block", [0.05, 0.05, 0.05], desk,
                   (0.2 + (i % 4) * 0.09, 0.12 + (i // 4) * 0.09), color=colours[i % 4], material="plastic"))
objs.append(on("Tray", "tray", [0.2, 0.15, 0.02], desk, (-0.4, -0.25), color="black", material="plastic"))
write("desk.json", "One desk with twelve blocks of four colours in its back right corner and a tray",
      robot("kuka_kr60_3", [0.0, 0.0, 0.0], 0.0), objs)
