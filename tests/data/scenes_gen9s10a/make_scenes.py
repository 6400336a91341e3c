#!/usr/bin/env python3
"""Writes the scenes of tests/data/gen9s10a_cases.json (issue 9, session 10, fixer A):

- letter_desk.json: one desk facing the robot with six 5 cm cubes named A to F (the names collide
  with the article "a"), in a row along its back half.
- sizes_bench.json: one bench with small (5 cm) and big (9 cm) blocks whose colours repeat across
  the sizes (a red and a blue of each size), so "the red one" needs a group to say which.

    python3 tests/data/scenes_gen9s10a/make_scenes.py
"""
import json, os

HERE = os.path.dirname(os.path.abspath(__file__))
ROBOT = {"model": "kuka_kr60_3", "base": {"xyz": [0.0, 0.0, 0.0], "rpy_deg": [0, 0, 90.0]},
         "tool": {"xyz": [0, 0, 0.2], "rpy_deg": [0, 0, 0]}}


def table(name, label):
    return {"name": name, "type": "table", "size": [1.1, 0.7, 0.75],
            "pose": {"xyz": [0.0, 1.0, 0.375], "rpy_deg": [0, 0, 0.0]}, "label": label}


def block(name, kind, colour, edge, x, y, on):
    return {"name": name, "type": kind, "size": [edge, edge, edge],
            "pose": {"xyz": [x, y, 0.75 + edge / 2], "rpy_deg": [0, 0, 0.0]}, "on": on, "color": colour,
            "material": "wood"}


def letter_desk():
    colours = ["red", "blue", "green", "yellow", "purple", "orange"]
    objs = [table("Desk", "desk")]
    for k, c in enumerate(colours):
        objs.append(block("ABCDEF"[k], "cube", c, 0.05, -0.375 + 0.15 * k, 1.2, "Desk"))
    return {"name": "One desk with six cubes named A to F", "robot": ROBOT, "objects": objs}


def sizes_bench():
    objs = [table("Bench", "bench")]
    small = [("red", -0.4), ("blue", -0.28), ("white", -0.16)]
    big = [("red", 0.05), ("blue", 0.2), ("black", 0.35)]
    for k, (c, x) in enumerate(small):
        objs.append(block("block_%d" % (k + 1), "block", c, 0.05, x, 1.2, "Bench"))
    for k, (c, x) in enumerate(big):
        objs.append(block("block_%d" % (k + 4), "block", c, 0.09, x, 1.2, "Bench"))
    return {"name": "One bench with three small and three big blocks, red and blue in both sizes", "robot": ROBOT,
            "objects": objs}


for name, scene in (("letter_desk", letter_desk()), ("sizes_bench", sizes_bench())):
    with open(os.path.join(HERE, name + ".json"), "w") as f:
        json.dump(scene, f, indent=1)
        f.write("\n")
