#!/usr/bin/env python3
"""Writes the small scenes of tests/data/scenes_genp (GEN-P's own test scenes for issue 9:
rearranging on the only surface, continuing what stands, questions, refusals). Run it from
this folder; the JSON files are committed."""
import json, math

import os, sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from scene_kit import on, robot, table, write  # noqa: E402

# A: the deck table is the only surface; six pavers bunched at its left end.
deck = table("Deck_Table", [1.1, 0.55, 0.72], [1.35, 0.1, 0], 0.0, label="deck table", material="timber")
pav = [0.2, 0.1, 0.04]
objs = [deck]
k = 1
for row in range(2):
    for col in range(3):
        objs.append(on("paver_%d" % k, "paver", pav, deck, (-0.44 + col * 0.105, -0.12 + row * 0.21), 90.0,
                       color="grey", material="concrete"))
        k += 1
write("deck_pavers.json", "Deck table, the only surface, six pavers bunched at its left end",
      robot("kuka_kr60_3", [0.0, -0.2, 0.0]), objs)

# B: a play table with coloured blocks close together, nothing else to put them on.
play = table("Play_Table", [0.8, 0.6, 0.74], [0.9, 0.3, 0], 0.0, label="play table", material="wood")
cube = [0.05, 0.05, 0.05]
blk = [0.08, 0.05, 0.05]
objs = [play,
        on("red_block_1", "block", blk, play, (-0.25, -0.15), color="red", material="wood"),
        on("red_block_2", "block", blk, play, (-0.15, -0.15), color="red", material="wood"),
        on("yellow_cube", "cube", cube, play, (0.05, -0.18), color="yellow", material="wood"),
        on("green_cube", "cube", cube, play, (0.15, 0.10), color="green", material="wood"),
        on("orange_cube", "cube", cube, play, (0.208, 0.10), color="orange", material="wood"),
        on("blue_cube", "cube", cube, play, (-0.30, 0.18), color="blue", material="wood"),
        on("pink_cube", "cube", cube, play, (0.30, -0.05), color="pink", material="wood")]
write("play_table_blocks.json", "Play table with coloured blocks and cubes, no other surface",
      robot("kuka_kr60_3", [0.2, -0.5, 0.0], 40.0), objs)

# C: a wall and a tower already standing, their spares elsewhere (and one loose block beside
# the tower on its stand), beams on a rack.
build = table("Build_Table", [1.2, 0.6, 0.75], [1.3, 0.75, 0], 0.0, label="build table")
cart = table("Brick_Cart", [0.8, 0.5, 0.6], [1.2, -0.8, 0], 0.0, type="cart", label="brick cart")
stand = table("Tower_Stand", [0.5, 0.5, 0.7], [-0.2, 1.3, 0], 0.0, label="tower stand")
shelf = table("Block_Shelf", [0.6, 0.4, 0.8], [-0.3, -1.2, 0], 0.0, type="shelf", label="block shelf")
rack = table("Beam_Rack", [1.2, 0.4, 0.5], [-1.3, 0.1, 0], 90.0, type="rack", label="beam rack")
brick = [0.215, 0.1025, 0.065]
objs = [build, cart, stand, shelf, rack]
k = 1
for course in range(2):
    for i in range(3):
        objs.append(on("brick_%d" % k, "brick", brick, build, (-0.22 + i * 0.225, 0.0),
                       z=0.75 + course * 0.065, color="red", material="clay",
                       on_name="Build_Table" if course == 0 else "brick_%d" % (k - 3)))
        k += 1
for row in range(2):
    for col in range(3):
        objs.append(on("brick_%d" % k, "brick", brick, cart, (-0.25 + col * 0.25, -0.1 + row * 0.2),
                       color="red", material="clay"))
        k += 1
bl = [0.1, 0.1, 0.1]
for i in range(3):
    objs.append(on("block_%d" % (i + 1), "block", bl, stand, (0.0, 0.0), z=0.7 + i * 0.1,
                   on_name="Tower_Stand" if i == 0 else "block_%d" % i, color="grey", material="concrete"))
objs.append(on("block_4", "block", bl, stand, (0.17, -0.17), color="grey", material="concrete"))
for i in range(4):
    objs.append(on("block_%d" % (i + 5), "block", bl, shelf, (-0.2 + i * 0.13, 0.0), color="grey",
                   material="concrete"))
for i in range(3):
    objs.append(on("beam_%d" % (i + 1), "beam", [0.9, 0.09, 0.045], rack, (0.0, -0.12 + i * 0.12),
                   color="yellow", material="timber"))
write("stand_and_cart.json", "A wall and a tower standing, spare bricks on a cart, spare blocks on a shelf",
      robot("kuka_kr60_3", [0.0, 0.0, 0.0]), objs)

# D: a narrow bench, a small table, a pallet of bricks, beams; a UR10e that reaches less high.
bench = table("Long_Bench", [1.4, 0.3, 0.75], [0.0, 0.75, 0], 0.0, label="long bench")
small = table("Small_Table", [0.6, 0.45, 0.75], [0.75, 0.0, 0], 90.0, label="small table")
pallet = table("Brick_Pallet", [0.8, 0.6, 0.15], [0.0, -0.8, 0], 0.0, type="pallet", label="brick pallet")
rack = table("Timber_Rack", [1.0, 0.3, 0.6], [-0.8, 0.0, 0], 90.0, type="rack", label="timber rack")
objs = [bench, small, pallet, rack]
k = 1
for layer in range(2):
    for row in range(3):
        for col in range(3):
            objs.append(on("brick_%d" % k, "brick", brick, pallet, (-0.25 + col * 0.25, -0.15 + row * 0.15),
                           z=0.15 + layer * 0.065, color="red", material="clay",
                           on_name="Brick_Pallet" if layer == 0 else "brick_%d" % (k - 9)))
            k += 1
for i in range(2):
    objs.append(on("beam_%d" % (i + 1), "beam", [0.8, 0.09, 0.045], rack, (0.0, -0.07 + i * 0.14),
                   color="yellow", material="timber"))
write("narrow_site.json", "Narrow bench, small table, a pallet of bricks and two beams; a UR10e on a stand",
      robot("ur10e", [0.0, 0.0, 0.75]), objs)
