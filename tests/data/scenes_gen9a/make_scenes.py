#!/usr/bin/env python3
"""Writes the scenes of tests/data/scenes_gen9a (issue 9, session 8: several tasks in one turn,
and long rambling turns with fillers, asides and self-corrections). Run it from this folder; the
JSON files are committed."""
import os, sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from scene_kit import on, robot, table, write  # noqa: E402

brick = [0.215, 0.1025, 0.065]

# A: a joinery shop: two empty benches (bench 1 in front of the robot, bench 2 to its right), a
# pallet of grey bricks (two white ones on top), a rack of posts and planks.
b1 = table("Bench_1", [1.3, 0.7, 0.75], [0.0, 1.15, 0], 0.0, label="bench 1")
b2 = table("Bench_2", [1.0, 0.8, 0.75], [1.3, 0.3, 0], 0.0, label="bench 2")
pallet = table("Pallet", [0.8, 0.6, 0.15], [-1.25, 0.2, 0], 90.0, type="pallet", label="pallet")
rack = table("Rack", [1.0, 0.45, 0.6], [0.2, -1.2, 0], 0.0, type="rack", label="rack")
objs = [b1, b2, pallet, rack]
k = 1
for layer in range(2):
    for row in range(3):
        for col in range(3):
            objs.append(on("brick_%d" % k, "brick", brick, pallet, (-0.25 + col * 0.25, -0.15 + row * 0.15),
                           z=0.15 + layer * 0.065, color="white" if k in (17, 18) else "grey", material="clay",
                           on_name="Pallet" if layer == 0 else "brick_%d" % (k - 9)))
            k += 1
for i in range(3):
    objs.append(on("post_%d" % (i + 1), "post", [0.5, 0.07, 0.07], rack, (-0.2, -0.15 + i * 0.12),
                   color="brown", material="oak"))
for i in range(3):
    objs.append(on("plank_%d" % (i + 1), "plank", [0.3, 0.1, 0.025], rack, (0.3, -0.15 + i * 0.13),
                   color="pale", material="pine"))
write("shop.json", "Two empty benches, a pallet of grey bricks with two white ones, a rack of posts and planks",
      robot("kuka_kr60_3", [0.0, 0.0, 0.0], 90.0), objs)

# B: a desk in the style of the public corpora: one table, six cubes of six colours along its
# back, 15 cm apart, three brown boxes at its front right.
desk = table("Desk", [1.1, 0.7, 0.75], [0.0, 1.0, 0], 0.0, label="desk")
objs = [desk]
for i, c in enumerate(["red", "green", "blue", "yellow", "white", "black"]):
    objs.append(on("%s_cube" % c, "cube", [0.05, 0.05, 0.05], desk, (-0.38 + i * 0.15, 0.25),
                   color=c, material="plastic"))
for i in range(3):
    objs.append(on("box_%d" % (i + 1), "box", [0.1, 0.07, 0.05], desk, (0.45, -0.25 + i * 0.12),
                   color="brown", material="cardboard"))
write("desk.json", "One desk with six coloured cubes along its back and three boxes at its front right",
      robot("kuka_kr60_3", [0.0, 0.0, 0.0], 90.0), objs)

# C: a cell of three tables: table A holds six blue and six orange blocks in two rows, tables B
# and C (to the left and right of A) are empty.
ta = table("Table_A", [1.0, 0.6, 0.75], [0.0, 1.1, 0], 0.0, label="table A")
tb = table("Table_B", [0.8, 0.6, 0.75], [-1.15, 0.6, 0], 0.0, label="table B")
tc = table("Table_C", [0.8, 0.6, 0.75], [1.15, 0.6, 0], 0.0, label="table C")
objs = [ta, tb, tc]
for i in range(6):
    objs.append(on("blue_%d" % (i + 1), "block", [0.06, 0.06, 0.06], ta, (-0.35 + i * 0.14, 0.15),
                   color="blue", material="wood"))
    objs.append(on("orange_%d" % (i + 1), "block", [0.06, 0.06, 0.06], ta, (-0.35 + i * 0.14, -0.1),
                   color="orange", material="wood"))
write("cell.json", "Table A with six blue and six orange blocks, empty tables B and C on either side",
      robot("kuka_kr60_3", [0.0, 0.0, 0.0], 90.0), objs)
