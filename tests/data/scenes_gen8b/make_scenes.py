#!/usr/bin/env python3
"""Writes the scenes of tests/data/scenes_gen8b (issue 9, session 7: line directions, continuing
a standing wall, sizes said every way, follow-up transformations, several clauses, status words,
spacing and edges, mixed sizes). Run it from this folder; the JSON files are committed."""
import os, sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from scene_kit import on, robot, table, write  # noqa: E402

brick = [0.215, 0.1025, 0.065]

# A: a site: a wall table in front of the robot (its front edge faces the robot) with a standing
# wall of one course of three bricks, 10 mm joints; an empty second table to the right; a pallet
# of spare bricks; a rack of studs and a rack of noggins.
t1 = table("Table_1", [1.4, 0.7, 0.75], [0.0, 1.15, 0], 0.0, label="table 1")
t2 = table("Table_2", [1.2, 0.8, 0.75], [1.35, 0.35, 0], 0.0, label="table 2")
pallet = table("Brick_Pallet", [0.8, 0.6, 0.15], [-1.2, 0.1, 0], 90.0, type="pallet", label="brick pallet")
studs = table("Stud_Rack", [1.1, 0.45, 0.6], [0.3, -1.15, 0], 0.0, type="rack", label="stud rack")
objs = [t1, t2, pallet, studs]
for i in range(3):
    objs.append(on("wall_brick_%d" % (i + 1), "brick", brick, t1, (-0.225 + i * 0.225, 0.1),
                   color="red", material="clay"))
k = 1
for layer in range(2):
    for row in range(4):
        for col in range(3):
            objs.append(on("brick_%d" % k, "brick", brick, pallet, (-0.24 + col * 0.24, -0.2 + row * 0.13),
                           z=0.15 + layer * 0.065, color="yellow" if k in (23, 24) else "red", material="clay",
                           on_name="Brick_Pallet" if layer == 0 else "brick_%d" % (k - 12)))
            k += 1
for i in range(4):
    objs.append(on("stud_%d" % (i + 1), "stud", [0.6, 0.089, 0.038], studs, (-0.2, -0.15 + i * 0.1),
                   color="pale", material="timber"))
for i in range(4):
    objs.append(on("noggin_%d" % (i + 1), "noggin", [0.3, 0.089, 0.038], studs, (0.35, -0.15 + i * 0.1),
                   color="pale", material="timber"))
write("site.json", "A wall table with a course of three, an empty table 2, a brick pallet, a rack of studs and noggins",
      robot("kuka_kr60_3", [0.0, 0.0, 0.0], 90.0), objs)

# B: a tabletop in the style of the public corpora: one table, eight blocks of eight colours, six
# small blocks of two heights (40 and 60 mm) and a grey block near the front left.
tt = table("Play_Table", [1.2, 0.8, 0.75], [0.0, 1.05, 0], 0.0, label="table")
objs = [tt]
colours = ["red", "blue", "green", "yellow", "orange", "purple", "black", "pink"]
for i, c in enumerate(colours):
    objs.append(on("%s_block" % c, "block", [0.05, 0.05, 0.05], tt, (-0.5 + i * 0.12, 0.3),
                   color=c, material="plastic"))
for i in range(6):
    h = 0.04 if i % 2 else 0.06
    objs.append(on("small_block_%d" % (i + 1), "block", [0.04, 0.04, h], tt, (0.52, -0.3 + i * 0.1),
                   color="white", material="wood", label="small block"))
objs.append(on("grey_block", "block", [0.08, 0.08, 0.08], tt, (-0.4, -0.2), color="grey", material="concrete"))
write("tabletop.json", "One table with eight coloured blocks, six small blocks of two heights and a grey block",
      robot("kuka_kr60_3", [0.0, 0.0, 0.0], 90.0), objs)
