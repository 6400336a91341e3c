#!/usr/bin/env python3
"""Writes the small scenes of tests/data/scenes_gen9b (issue 9, session 8: names that collide with
words, colours said by likeness, quantities said in many ways). Run it from this folder; the JSON
files are committed."""
import os, sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from scene_kit import on, robot, table, write  # noqa: E402

brick = [0.215, 0.1025, 0.065]
cube = [0.05, 0.05, 0.05]

# A: a yard whose surfaces are named like grammar and pattern words: "Row A", "Tower 2",
# "Line 3", "Base", "Left Pallet", "Pallet B"; eight numbered bricks, four lettered blocks.
row_a = table("Row_A", [1.2, 0.6, 0.75], [0.0, 1.1, 0], 0.0, label="row A")
tower_2 = table("Tower_2", [0.8, 0.6, 0.75], [1.15, 0.1, 0], 90.0, label="tower 2")
base = table("Base", [0.5, 0.5, 0.75], [0.95, 0.95, 0], 0.0, label="base")
line_3 = table("Line_3", [0.5, 0.5, 0.75], [-0.95, 0.95, 0], 0.0, label="line 3")
left = table("Left_Pallet", [0.8, 0.6, 0.15], [-1.15, 0.1, 0], 0.0, type="pallet", label="left pallet")
pal_b = table("Pallet_B", [0.8, 0.6, 0.15], [0.0, -1.1, 0], 0.0, type="pallet", label="pallet B")
objs = [row_a, tower_2, base, line_3, left, pal_b]
k = 1
for row in range(4):
    for col in range(2):
        objs.append(on("brick_%d" % k, "brick", brick, left, (-0.13 + col * 0.26, -0.21 + row * 0.14),
                       color="red", material="clay"))
        k += 1
for i, (letter, c) in enumerate([("A", "red"), ("B", "blue"), ("C", "green"), ("D", "yellow")]):
    objs.append(on("block_" + letter, "block", [0.06, 0.06, 0.06], pal_b, (-0.27 + i * 0.18, 0.0), color=c,
                   material="wood"))
write("named_yard.json", "Surfaces named Row A, Tower 2, Line 3, Base; bricks on the left pallet, blocks on pallet B",
      robot("kuka_kr60_3", [0.0, 0.0, 0.0], 90.0), objs)

# B: two trays of 5 cm cubes in plain colours, an empty work table: colours said by likeness
# must find them on whichever tray holds them.
work = table("Work_Table", [1.3, 0.7, 0.75], [0.0, 1.15, 0], 0.0, label="work table")
lt = table("Left_Tray", [0.6, 0.5, 0.6], [-1.15, 0.1, 0], 0.0, type="tray", label="left tray")
rt = table("Right_Tray", [0.6, 0.5, 0.6], [1.15, 0.1, 0], 90.0, type="tray", label="right tray")
objs = [work, lt, rt]
left_colours = ["red", "red", "blue", "blue", "white", "white"]
right_colours = ["green", "green", "yellow", "black", "grey", "brown", "orange", "purple"]
k = 1
for i, c in enumerate(left_colours):
    objs.append(on("block_%d" % k, "block", cube, lt, (-0.2 + (i % 3) * 0.2, -0.1 + (i // 3) * 0.2), color=c,
                   material="wood"))
    k += 1
for i, c in enumerate(right_colours):
    objs.append(on("block_%d" % k, "block", cube, rt, (-0.21 + (i % 4) * 0.14, -0.1 + (i // 4) * 0.2), color=c,
                   material="wood"))
    k += 1
write("two_trays.json", "Two trays of coloured cubes, an empty work table",
      robot("kuka_kr60_3", [0.0, 0.0, 0.0], 90.0), objs)

# C: a depot: twelve red bricks on a pallet, ten 5 cm blocks (blue and white by turns) in a bin,
# an empty build table.
build = table("Build_Table", [1.3, 0.7, 0.75], [0.0, 1.15, 0], 0.0, label="build table")
pallet = table("Brick_Pallet", [0.8, 0.6, 0.15], [1.2, -0.1, 0], 90.0, type="pallet", label="brick pallet")
bin_ = table("Block_Bin", [0.6, 0.5, 0.5], [-1.15, 0.1, 0], 0.0, type="bin", label="block bin")
objs = [build, pallet, bin_]
k = 1
for row in range(4):
    for col in range(3):
        objs.append(on("brick_%d" % k, "brick", brick, pallet, (-0.24 + col * 0.24, -0.2 + row * 0.13),
                       color="red", material="clay"))
        k += 1
for i in range(10):
    objs.append(on("block_%d" % (i + 1), "block", cube, bin_, (-0.24 + (i % 5) * 0.12, -0.08 + (i // 5) * 0.16),
                   color="blue" if i % 2 == 0 else "white", material="wood"))
write("depot.json", "Twelve bricks on a pallet, ten blocks in a bin, an empty build table",
      robot("kuka_kr60_3", [0.0, 0.0, 0.0], 90.0), objs)

# D: a rack called Stack 2 and a pallet called Pile 1 (names that are also verbs), a top and a
# bottom shelf (names with direction words).
st = table("Stack_2", [0.8, 0.6, 0.15], [1.2, -0.1, 0], 90.0, type="rack", label="stack 2")
pile = table("Pile_1", [0.8, 0.6, 0.15], [-1.15, 0.1, 0], 0.0, type="pallet", label="pile 1")
top = table("Top_Shelf", [1.2, 0.5, 0.9], [0.0, 1.15, 0], 0.0, type="shelf", label="top shelf")
low = table("Bottom_Shelf", [1.2, 0.5, 0.5], [0.0, -1.15, 0], 0.0, type="shelf", label="bottom shelf")
objs = [st, pile, top, low]
k = 1
for r in range(3):
    for c in range(2):
        objs.append(on("brick_%d" % k, "brick", brick, st, (-0.13 + c * 0.26, -0.14 + r * 0.14), color="red",
                       material="clay"))
        k += 1
for i, c in enumerate(["red", "blue", "green", "white", "black", "yellow"]):
    objs.append(on("block_%d" % (i + 1), "block", [0.06, 0.06, 0.06], pile, (-0.25 + i * 0.1, 0.0), color=c,
                   material="wood"))
write("verb_names.json", "A rack called Stack 2, a pallet called Pile 1, a top and a bottom shelf",
      robot("kuka_kr60_3", [0.0, 0.0, 0.0], 90.0), objs)
