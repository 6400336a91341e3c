"""Helpers the scene scripts of tests/data/scenes_*/make_scenes.py share: tables, objects resting
on a support (in its frame), the robot, and writing a scene file."""
import json, math

def table(name, size, xyz, yaw=0.0, **kw):
    o = {"name": name, "type": kw.pop("type", "table"), "size": size,
         "pose": {"xyz": [xyz[0], xyz[1], size[2] / 2], "rpy_deg": [0, 0, yaw]}}
    o.update(kw)
    return o

def on(name, typ, size, support, local, yaw=0.0, z=None, **kw):
    """An object resting on `support` (a dict) at local (x, y) of its top face."""
    sx, sy = local
    a = math.radians(support["pose"]["rpy_deg"][2])
    cx, cy, cz = support["pose"]["xyz"]
    top = cz + support["size"][2] / 2 if z is None else z
    wx = cx + sx * math.cos(a) - sy * math.sin(a)
    wy = cy + sx * math.sin(a) + sy * math.cos(a)
    o = {"name": name, "type": typ, "size": size,
         "pose": {"xyz": [round(wx, 6), round(wy, 6), round(top + size[2] / 2, 6)],
                  "rpy_deg": [0, 0, support["pose"]["rpy_deg"][2] + yaw]},
         "on": kw.pop("on_name", support["name"])}
    o.update(kw)
    return o

def robot(model, xyz, yaw=0.0):
    return {"model": model, "base": {"xyz": xyz, "rpy_deg": [0, 0, yaw]},
            "tool": {"xyz": [0, 0, 0.2], "rpy_deg": [0, 0, 0]}}

def write(fname, name, rob, objects):
    json.dump({"name": name, "robot": rob, "objects": objects}, open(fname, "w"), indent=1)
