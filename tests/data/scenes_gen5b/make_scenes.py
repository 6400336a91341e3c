#!/usr/bin/env python3
"""Writes the small scenes of tests/data/scenes_gen5b (issue 9, session 5: supplies told apart
by colour, sorting on the only table, spacing words, questions, second-turn refinements). Run
it from this folder; the JSON files are committed."""
import json, math

import os, sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from scene_kit import on, robot, table, write  # noqa: E402

brick = [0.215, 0.1025, 0.065]

# A: two supplies told apart by colour: a pallet of red bricks, a stand of yellow bricks, a
# crate of grey concrete blocks with two red blocks among them; an empty build table in front
# of the robot (its front edge faces the robot, so table and robot directions agree).
build = table("Build_Table", [1.3, 0.7, 0.75], [0.0, 1.15, 0], 0.0, label="build table")
pallet = table("Red_Pallet", [0.8, 0.6, 0.15], [1.2, -0.1, 0], 90.0, type="pallet", label="red pallet")
stand = table("Yellow_Stand", [0.6, 0.5, 0.6], [-1.15, 0.1, 0], 0.0, type="stand", label="yellow stand")
crate = table("Block_Crate", [0.5, 0.4, 0.5], [0.2, -1.1, 0], 0.0, type="crate", label="block crate")
objs = [build, pallet, stand, crate]
k = 1
for row in range(4):
    for col in range(3):
        # two yellow ones among the red: yellow then spans both supplies
        objs.append(on("brick_%d" % k, "brick", brick, pallet, (-0.24 + col * 0.24, -0.2 + row * 0.13),
                       color="yellow" if k in (11, 12) else "red", material="clay"))
        k += 1
for row in range(4):
    for col in range(2):
        objs.append(on("brick_%d" % k, "brick", brick, stand, (-0.13 + col * 0.26, -0.18 + row * 0.12),
                       color="yellow", material="clay"))
        k += 1
bl = [0.1, 0.1, 0.1]
cols = ["grey", "grey", "red", "grey", "red", "grey"]
for i, c in enumerate(cols):
    objs.append(on("block_%d" % (i + 1), "block", bl, crate, (-0.16 + (i % 3) * 0.16, -0.08 + (i // 3) * 0.16),
                   color=c, material="concrete"))
write("two_supplies.json", "A pallet of red bricks, a stand of yellow bricks, a crate of blocks, an empty build table",
      robot("kuka_kr60_3", [0.0, 0.0, 0.0], 90.0), objs)

# B: a single sorting table: a row of ten small coloured blocks near its back edge and two tiles
# at its front right; the robot faces the table's back edge (robot left = table left).
sort = table("Sort_Table", [1.2, 0.8, 0.75], [0.0, 1.05, 0], 0.0, label="sorting table")
small = [0.05, 0.05, 0.05]
objs = [sort]
colours = ["red", "blue", "green", "yellow", "blue", "red", "green", "blue", "yellow", "red"]
for i, c in enumerate(colours):
    objs.append(on("%s_block_%d" % (c, i + 1), "block", small, sort, (-0.45 + i * 0.1, 0.28),
                   color=c, material="plastic"))
for i in range(2):
    objs.append(on("tile_%d" % (i + 1), "tile", [0.1, 0.1, 0.012], sort, (0.3 + i * 0.15, -0.28),
                   color="white", material="ceramic"))
write("sorting_table.json", "One sorting table: ten small coloured blocks in a row, two tiles",
      robot("kuka_kr60_3", [0.0, 0.0, 0.0], 90.0), objs)

# C: a partly built wall (one course of four, 10 mm joints) on a wall table to the robot's
# left-front, a cart of spare bricks, a plinth with a column of three blocks. The robot faces
# +x: its left is the wall table's back, its forward the table's right.
wall = table("Wall_Table", [1.4, 0.7, 0.75], [0.1, 1.15, 0], 0.0, label="wall table")
cart = table("Brick_Cart", [0.8, 0.5, 0.6], [1.25, -0.2, 0], 90.0, type="cart", label="brick cart")
plinth = table("Plinth", [0.4, 0.4, 0.7], [0.3, -1.1, 0], 0.0, type="plinth", label="plinth")
objs = [wall, cart, plinth]
k = 1
for i in range(4):
    objs.append(on("brick_%d" % k, "brick", brick, wall, (-0.3375 + i * 0.225, 0.0), color="red", material="clay"))
    k += 1
for layer in range(2):
    for row in range(2):
        for col in range(4):
            objs.append(on("brick_%d" % k, "brick", brick, cart, (-0.3 + col * 0.2, -0.12 + row * 0.24), 90.0,
                           z=0.6 + layer * 0.065, color="red", material="clay",
                           on_name="Brick_Cart" if layer == 0 else "brick_%d" % (k - 8)))
            k += 1
for i in range(3):
    objs.append(on("block_%d" % (i + 1), "block", bl, plinth, (0.0, 0.0), z=0.7 + i * 0.1,
                   on_name="Plinth" if i == 0 else "block_%d" % i, color="grey", material="concrete"))
write("partial_wall.json", "A wall table with one course of four, a cart of spare bricks, a column on a plinth",
      robot("kuka_kr60_3", [0.0, 0.0, 0.0], 0.0), objs)
