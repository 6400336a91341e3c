#!/usr/bin/env python3
"""Writes the small scenes of tests/data/scenes_gen8a (issue 9, session 8: choosing which objects:
sizes, exclusions, colour likeness, supplies, the rest, standing structures, descriptions). Run
it from this folder; the JSON files are committed."""
import os, sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from scene_kit import on, robot, table, write  # noqa: E402

brick = [0.215, 0.1025, 0.065]

# A: one bench of blocks of two sizes: six 5 cm blocks and two 10 cm blocks (a grey and a blue
# one), and a side table; the bench's front edge faces the robot.
bench = table("Bench", [1.2, 0.7, 0.75], [0.0, 1.05, 0], 0.0, label="bench")
side = table("Side_Table", [0.8, 0.6, 0.75], [1.2, 0.1, 0], 90.0, label="side table")
objs = [bench, side]
small = [0.05, 0.05, 0.05]
for i, c in enumerate(["red", "white", "yellow", "black", "green", "orange"]):
    objs.append(on("block_%d" % (i + 1), "block", small, bench, (-0.45 + i * 0.12, 0.2), color=c, material="wood"))
for i, c in enumerate(["grey", "blue"]):
    objs.append(on("block_%d" % (i + 7), "block", [0.1, 0.1, 0.1], bench, (0.25 + i * 0.2, -0.05), color=c,
                   material="wood"))
write("mixed_bench.json", "A bench of six small and two big blocks, a side table",
      robot("kuka_kr60_3", [0.0, 0.0, 0.0], 90.0), objs)

# B: two supplies that hold 16 bricks between them: a pallet of ten red ones, a cart of six
# yellow ones; an empty build table.
build = table("Table_1", [1.3, 0.7, 0.75], [0.0, 1.15, 0], 0.0, label="table 1")
pallet = table("Clay_Pallet", [0.8, 0.6, 0.15], [1.2, -0.1, 0], 90.0, type="pallet", label="clay pallet")
cart = table("Brick_Cart", [0.6, 0.5, 0.6], [-1.15, 0.1, 0], 0.0, type="cart", label="brick cart")
objs = [build, pallet, cart]
k = 1
for row in range(4):
    for col in range(3):
        if k > 10:
            break
        objs.append(on("brick_%d" % k, "brick", brick, pallet, (-0.24 + col * 0.24, -0.2 + row * 0.13),
                       color="red", material="clay"))
        k += 1
for row in range(3):
    for col in range(2):
        objs.append(on("brick_%d" % k, "brick", brick, cart, (-0.13 + col * 0.26, -0.14 + row * 0.14),
                       color="yellow", material="clay"))
        k += 1
write("two_supplies_16.json", "A pallet of ten red bricks, a cart of six yellow ones, an empty table",
      robot("kuka_kr60_3", [0.0, 0.0, 0.0], 90.0), objs)

# C: two tables, a wall of two courses of four standing on Table 2, a pallet of twelve bricks.
t1 = table("Table_1", [1.3, 0.7, 0.75], [0.0, 1.15, 0], 0.0, label="table 1")
t2 = table("Table_2", [1.3, 0.7, 0.75], [1.2, 0.1, 0], 90.0, label="table 2")
pal = table("Brick_Pallet", [0.8, 0.6, 0.15], [0.0, -1.1, 0], 0.0, type="pallet", label="brick pallet")
objs = [t1, t2, pal]
k = 1
for course in range(2):
    for i in range(4):
        objs.append(on("brick_%d" % k, "brick", brick, t2, (-0.3375 + i * 0.225, 0.0), z=0.75 + course * 0.065,
                       on_name="Table_2" if course == 0 else "brick_%d" % (k - 4), color="red", material="clay"))
        k += 1
for row in range(4):
    for col in range(3):
        objs.append(on("brick_%d" % k, "brick", brick, pal, (-0.24 + col * 0.24, -0.2 + row * 0.13),
                       color="red", material="clay"))
        k += 1
write("wall_two_tables.json", "Table 1 empty, a wall of two courses of four on Table 2, a pallet of bricks",
      robot("kuka_kr60_3", [0.0, 0.0, 0.0], 90.0), objs)

# D: a bench turned a quarter: its own right edge (+x) lies toward the robot's left, so the
# bench's frame and the robot's view disagree.
turned = table("Bench", [1.2, 0.6, 0.75], [1.0, 0.0, 0], 90.0, label="bench")
objs = [turned]
for i, (c, x) in enumerate([("red", -0.45), ("white", -0.15), ("green", 0.15), ("blue", 0.45)]):
    objs.append(on("block_%d" % (i + 1), "block", [0.06, 0.06, 0.06], turned, (x, 0.0), color=c, material="wood"))
write("turned_bench.json", "A bench turned a quarter, four blocks in a row on it",
      robot("kuka_kr60_3", [0.0, 0.0, 0.0], 0.0), objs)
