#!/usr/bin/env python3
"""Writes the small scenes of tests/data/scenes_gen9c (issue 9, session 8: continuing what stands,
rows along edges and on centres, ordered stacks, refusals in the user's terms). Run it from this
folder; the JSON files are committed."""
import os, sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from scene_kit import on, robot, table, write  # noqa: E402

brick = [0.215, 0.1025, 0.065]
block = [0.1, 0.1, 0.1]

# A: a yard with work under way. The robot faces +x. A bench turned so that its front faces the
# robot carries a stack-bond wall of five bricks a course, its second course only three bricks
# long (the left three, seen from the robot); a stand carries a tower of three blue blocks. Spare
# bricks on a pallet behind the robot's right, spare blocks in a crate.
bench = table("Build_Bench", [1.5, 0.7, 0.75], [1.15, 0.0, 0], -90.0, label="build bench")
stand = table("Tower_Stand", [0.5, 0.5, 0.7], [0.2, 1.1, 0], 0.0, label="stand")
pallet = table("Brick_Pallet", [1.0, 0.8, 0.15], [0.0, -1.15, 0], 0.0, type="pallet", label="brick pallet")
crate = table("Block_Crate", [0.5, 0.5, 0.4], [1.0, -1.2, 0], 0.0, type="bin", label="crate")
objs = [bench, stand, pallet, crate]
k = 1
for course, n in ((0, 5), (1, 3)):
    for i in range(n):
        objs.append(on("wall_brick_%d" % k, "brick", brick, bench, (-0.45 + i * 0.225, 0.0), z=0.75 + course * 0.065,
                       on_name="Build_Bench" if course == 0 else "wall_brick_%d" % (k - 5), color="red",
                       material="clay"))
        k += 1
for i in range(3):
    objs.append(on("tower_block_%d" % (i + 1), "block", block, stand, (0.0, 0.0), z=0.7 + i * 0.1,
                   on_name="Tower_Stand" if i == 0 else "tower_block_%d" % i, color="blue", material="wood"))
k = 1
for row in range(3):
    for col in range(4):
        objs.append(on("spare_brick_%d" % k, "brick", brick, pallet, (-0.36 + col * 0.24, -0.26 + row * 0.26),
                       color="red", material="clay"))
        k += 1
for i, (c, xy) in enumerate([("blue", (-0.12, -0.12)), ("blue", (0.12, -0.12)), ("yellow", (-0.12, 0.12)),
                             ("green", (0.12, 0.12))]):
    objs.append(on("spare_block_%d" % (i + 1), "block", block, crate, xy, color=c, material="wood"))
write("yard_wip.json", "A half-built wall on the build bench, a tower of three on the stand, spares on a pallet and in a crate",
      robot("kuka_kr60_3", [0.0, 0.0, 0.0], 0.0), objs)

# B: one work table and nothing else: nine blocks of three sizes and nine colours in a cluster in
# its middle. The robot faces +y, the table's front faces the robot.
work = table("Work_Table", [1.4, 0.8, 0.78], [0.0, 1.05, 0], 0.0, label="work table")
objs = [work]
sizes = [("large", 0.1), ("medium", 0.07), ("small", 0.05)]
colours = [["red", "blue", "green"], ["yellow", "white", "orange"], ["black", "purple", "grey"]]
k = 1
for r, (word, s) in enumerate(sizes):
    for c, col in enumerate(colours[r]):
        objs.append(on("%s_block" % col, "block", [s, s, s], work, (-0.15 + c * 0.15, 0.12 - r * 0.12),
                       color=col, material="wood"))
        k += 1
write("only_table.json", "One work table with nine blocks of three sizes on it, no other surface",
      robot("kuka_kr60_3", [0.0, 0.0, 0.0], 90.0), objs)

# C: a shop with an empty layout table in front of the robot (robot faces +x, the table is not
# turned: its own front edge faces -y, its left edge faces the robot), a cart of fourteen bricks,
# a pallet of six square pavers, and a shelf out of the robot's reach.
lay = table("Layout_Table", [1.2, 0.9, 0.75], [1.35, 0.25, 0], 0.0, label="layout table")
cart = table("Brick_Cart", [0.8, 0.6, 0.6], [0.0, -1.15, 0], 0.0, type="cart", label="brick cart")
pav = table("Paver_Pallet", [0.8, 0.6, 0.15], [0.0, 1.2, 0], 0.0, type="pallet", label="paver pallet")
shelf = table("Far_Shelf", [0.6, 0.4, 0.9], [3.4, 0.0, 0], 0.0, type="shelf", label="far shelf")
objs = [lay, cart, pav, shelf]
k = 1
for row in range(4):
    for col in range(3):
        objs.append(on("brick_%d" % k, "brick", brick, cart, (-0.24 + col * 0.24, -0.21 + row * 0.14),
                       color="red", material="clay"))
        k += 1
for i in range(2):
    objs.append(on("brick_%d" % k, "brick", brick, cart, (-0.24 + i * 0.24, -0.21), z=0.6 + 0.065,
                   on_name="brick_%d" % (1 + i), color="yellow", material="clay"))
    k += 1
for i in range(6):
    objs.append(on("paver_%d" % (i + 1), "paver", [0.2, 0.2, 0.04], pav, (-0.25 + (i % 3) * 0.25, -0.12 + (i // 3) * 0.24),
                   color="grey", material="concrete"))
write("rows_shop.json", "An empty layout table, a cart of fourteen bricks (two yellow ones lie on red ones), a pallet of six pavers, a shelf out of reach",
      robot("kuka_kr60_3", [0.0, 0.0, 0.0], 0.0), objs)
