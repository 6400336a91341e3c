#!/usr/bin/env python3
"""Writes examples/scenes/curved_site.json: curves and rings (issue 14). A long curve table stands
in front of the KR 60-3 with its front edge toward the robot, so a quarter circle laid on it
curves round the robot at about the radius it is laid at; 24 bricks 200 x 80 x 60 mm on the
supply table (narrow enough that 12 of them turn a quarter circle with joints within 12 mm on
the outside face) and 12 concrete blocks on a cart for a ring on the round work table. Run it
from the repository root; the JSON file is committed."""
import os, sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tests", "data"))
from scene_kit import on, robot, table, write  # noqa: E402

brick = [0.2, 0.08, 0.06]
block = [0.1, 0.1, 0.1]
curve = table("Curve_Table", [2.6, 0.7, 0.75], [1.34, 0.0, 0], -90.0, color="grey", label="curve table")
supply = table("Table_1", [1.0, 0.8, 0.75], [0.1, -1.3, 0], 0.0, color="grey", label="supply table")
cart = table("Cart", [0.6, 0.5, 0.6], [-0.8, 1.3, 0], 0.0, type="cart", label="block cart")
work = table("Work_Table", [0.9, 0.9, 0.75], [0.1, 1.35, 0], 0.0, color="grey", label="round work table")
objs = [curve, supply, cart, work]
k = 1
for row in range(6):
    for col in range(4):
        objs.append(on("brick_%d" % k, "brick", brick, supply, (-0.345 + col * 0.23, -0.3 + row * 0.12),
                       color="red", material="clay", mass=1.9))
        k += 1
k = 1
for row in range(3):
    for col in range(4):
        objs.append(on("block_%d" % k, "block", block, cart, (-0.21 + col * 0.14, -0.14 + row * 0.14),
                       color="grey", material="concrete", mass=2.0))
        k += 1
out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "curved_site.json")
write(out, "Curves and rings (issue 14)", robot("kuka_kr60_3", [0, 0, 0]), objs)
