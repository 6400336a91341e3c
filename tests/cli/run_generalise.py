#!/usr/bin/env python3
"""Runs tests/data/generalise_cases.json through `mortar plan --json` and checks each case.

    python3 tests/cli/run_generalise.py MORTAR [--verbose] [--strict] [--cases FILE] [--scenes FILE]

Each case: scene (a key of generalise_scenes.json), before (earlier turns), say, and what the
last turn must show: status (ok | ask | refuse | notok, or a list of these), answer,
placements (a number or [lo, hi]), contains (words in the message), unmoved / moved (object
names), gap [metres, a, b] (clear gap along the row), colour (every placed object has it),
order [bottom … top] (by final height; unmoved objects where they stand), shift [object,
metres, [ux, uy] or null] (how far, and which way in the world, the object was moved),
side [a, b, [ux, uy]] (a ends on that side of b), edge [object, table, front|back|left|right,
metres] (clear distance from the table edge, within 6 mm: the planner keeps 5 mm from an
edge; front = the edge facing the robot), moved_by [object or null, metres or null, [ux, uy] or
null, back=1] (how far and which way the object, or with null every object placed in both, moved
since `back` turns before: a refinement), turned_by [degrees, back=1] (the objects placed in both
turned that much about their middle, counter-clockwise positive, seen from above).
--cases reads another file of cases (default tests/data/generalise_cases.json), --scenes another
map of scene keys to files (default tests/data/generalise_scenes.json); both from the repo root.
Prints per-category counts; with --strict exits 1 unless every case not marked "gap_known"
passes (the repo's test runs it that way).
"""
import json, math, os, subprocess, sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))


def run(mortar, scene, turns):
    cmd = [mortar, "plan", "--scene", os.path.join(ROOT, scene), "--json"]
    for t in turns:
        cmd += ["--say", t]
    out = subprocess.run(cmd, capture_output=True, text=True, timeout=120).stdout
    lines = [json.loads(l) for l in out.splitlines() if l.strip().startswith("{")]
    return lines


def sizes(scene):
    d = json.load(open(os.path.join(ROOT, scene)))
    return {o["name"]: o.get("size", o.get("dimensions")) for o in d["objects"]}


def objects(scene):
    d = json.load(open(os.path.join(ROOT, scene)))
    return {o["name"]: o for o in d["objects"]}


def status_ok(want, st):
    if isinstance(want, list):
        return any(status_ok(w, st) for w in want)
    return {"ok": st == "ok", "ask": st == "needs_clarification", "refuse": st in ("infeasible", "rejected"),
            "notok": st != "ok"}.get(want, False)


def edge_distance(obj, table, edge, robot_xy):
    """Clear distance from `edge` of `table` to the object's footprint (table frame)."""
    tx, ty = table["pose"]["xyz"][:2]
    yaw = math.radians(table["pose"].get("rpy_deg", [0, 0, 0])[2])
    ux, uy, vx, vy = math.cos(yaw), math.sin(yaw), -math.sin(yaw), math.cos(yaw)
    rx, ry = robot_xy[0] - tx, robot_xy[1] - ty
    # front: the side whose outward normal points most toward the robot
    sides = {"+x": rx * ux + ry * uy, "-x": -(rx * ux + ry * uy), "+y": rx * vx + ry * vy, "-y": -(rx * vx + ry * vy)}
    front = max(sides, key=sides.get)
    turn = {"+x": ("+y", "-x", "-y"), "-y": ("+x", "+y", "-x"), "-x": ("-y", "+x", "+y"), "+y": ("-x", "-y", "+x")}
    # seen from the front, facing the table: right / back / left
    right, back, left = turn[front]
    side = {"front": front, "back": back, "left": left, "right": right}[edge]
    px, py = obj[0] - tx, obj[1] - ty
    lx, ly = px * ux + py * uy, px * vx + py * vy
    half = table["size"][0] / 2 if side[1] == "x" else table["size"][1] / 2
    coord = lx if side[1] == "x" else ly
    return half - (coord if side[0] == "+" else -coord)


def where_then(turn, objs):
    return {p["object"]: p["to"] for p in (turn.get("placements") or [])} if turn else {}


def moved_by(case, lines, objs):
    nm, dist, u = case["moved_by"][:3]
    back = case["moved_by"][3] if len(case["moved_by"]) > 3 else 1
    if len(lines) <= back: return ["no earlier turn"]
    now, then = where_then(lines[-1], objs), where_then(lines[-1 - back], objs)
    names = [nm] if nm else [n for n in now if n in then]
    if not names: return ["nothing placed in both turns"]
    why = []
    for n in names:
        if n not in now or n not in then: return ["%s not placed in both turns" % n]
        d = [now[n]["xyz"][0] - then[n]["xyz"][0], now[n]["xyz"][1] - then[n]["xyz"][1]]
        h = math.hypot(*d)
        if dist is not None and abs(h - dist) > 0.003: why.append("%s moved %.3f m" % (n, h))
        if u and (h < 0.005 or d[0] * u[0] + d[1] * u[1] < 0.8 * h): why.append("%s moved toward %.2f,%.2f" % (n, d[0], d[1]))
        if why: break
    return why


def turned_by(case, lines):
    deg = case["turned_by"][0]
    back = case["turned_by"][1] if len(case["turned_by"]) > 1 else 1
    if len(lines) <= back: return ["no earlier turn"]
    now, then = where_then(lines[-1], {}), where_then(lines[-1 - back], {})
    names = [n for n in now if n in then]
    if len(names) < 2: return ["fewer than two objects placed in both turns"]
    mid = lambda w: [sum(w[n]["xyz"][k] for n in names) / len(names) for k in (0, 1)]
    m0, m1 = mid(then), mid(now)
    a = math.radians(deg)
    for n in names:
        x, y = then[n]["xyz"][0] - m0[0], then[n]["xyz"][1] - m0[1]
        want = [x * math.cos(a) - y * math.sin(a), x * math.sin(a) + y * math.cos(a)]
        got = [now[n]["xyz"][0] - m1[0], now[n]["xyz"][1] - m1[1]]
        if math.hypot(want[0] - got[0], want[1] - got[1]) > 0.01: return ["%s not turned %d degrees" % (n, deg)]
    return []


def check(case, last, scene, lines=None):
    why = []
    st = last.get("status")
    want = case.get("status", "ok")
    if want == "notok":
        if st == "ok" and last.get("placements"): why.append("planned anyway")
    elif not status_ok(want, st):
        why.append("status %s" % st)
    if case.get("answer") and not last.get("answer"): why.append("not answered")
    pl = last.get("placements") or []
    n = case.get("placements")
    if st == "ok" and n is not None:
        lo, hi = (n, n) if isinstance(n, int) else n
        if not lo <= len(pl) <= hi: why.append("%d placements" % len(pl))
    objs = objects(scene)
    final = {p["object"]: p["to"]["xyz"] for p in pl}
    where = lambda name: final.get(name, objs[name]["pose"]["xyz"] if name in objs else None)
    if st == "ok" and "colour" in case:
        off = [p["object"] for p in pl if objs.get(p["object"], {}).get("color") != case["colour"]]
        if off: why.append("not %s: %s" % (case["colour"], ", ".join(off[:3])))
    if st == "ok" and "order" in case:
        zs = [where(nm)[2] if where(nm) else None for nm in case["order"]]
        if None in zs or any(zs[i] >= zs[i + 1] for i in range(len(zs) - 1)):
            why.append("order %s" % sorted(case["order"], key=lambda nm: where(nm)[2] if where(nm) else 0))
    if st == "ok" and "shift" in case:
        nm, dist, u = case["shift"]
        if nm not in final: why.append("%s not moved" % nm)
        else:
            a = objs[nm]["pose"]["xyz"]
            d = [final[nm][0] - a[0], final[nm][1] - a[1]]
            if dist is not None and abs(math.hypot(*d) - dist) > 0.003: why.append("moved %.3f m" % math.hypot(*d))
            if u and d[0] * u[0] + d[1] * u[1] < 0.8 * math.hypot(*d): why.append("moved toward %.2f,%.2f" % tuple(d))
    if st == "ok" and "side" in case:
        a_, b_, u = case["side"]
        pa, pb = where(a_), where(b_)
        if not pa or not pb or (pa[0] - pb[0]) * u[0] + (pa[1] - pb[1]) * u[1] < 0.02:
            why.append("%s not on that side of %s" % (a_, b_))
    if st == "ok" and "edge" in case:
        nm, table, edge, dist = case["edge"]
        robot = json.load(open(os.path.join(ROOT, scene)))["robot"]["base"]["xyz"]
        sz = objs[nm]["size"]
        got = edge_distance(where(nm), objs[table], edge, robot) - min(sz[0], sz[1]) / 2
        if abs(got - dist) > 0.006: why.append("%.3f m from the %s edge" % (got, edge))
    if st == "ok" and "moved_by" in case: why += moved_by(case, lines or [last], objs)
    if st == "ok" and "turned_by" in case: why += turned_by(case, lines or [last])
    msg = last.get("message", "").lower()
    for w in case.get("contains", []):
        if w.lower() not in msg: why.append("no %r" % w)
    moved = {p["object"] for p in pl}
    for n in case.get("unmoved", []):
        if n in moved: why.append("%s moved" % n)
    for n in case.get("moved", []):
        if n not in moved: why.append("%s not moved" % n)
    if "gap" in case and st == "ok":
        g, a, b = case["gap"]
        pos = {p["object"]: p["to"]["xyz"] for p in pl}
        if a in pos and b in pos:
            sz = sizes(scene)
            dx, dy = abs(pos[a][0] - pos[b][0]), abs(pos[a][1] - pos[b][1])
            d = max(dx, dy)
            # the extent along the row: the longer size of each object laid that way is unknown;
            # compare the clear gap for either of the object's horizontal sizes
            ok = any(abs(d - (sz[a][k] + sz[b][k]) / 2 - g) < 0.004 for k in (0, 1))
            if not ok: why.append("centre distance %.3f" % d)
        else:
            why.append("%s/%s not placed" % (a, b))
    return why


def main():
    mortar = sys.argv[1]
    verbose = "--verbose" in sys.argv
    strict = "--strict" in sys.argv
    path = os.path.join(ROOT, "tests", "data", "generalise_cases.json")
    if "--cases" in sys.argv:
        path = os.path.join(ROOT, sys.argv[sys.argv.index("--cases") + 1])
    cases = json.load(open(path))
    scenes_path = os.path.join(ROOT, "tests", "data", "generalise_scenes.json")
    if "--scenes" in sys.argv:
        scenes_path = os.path.join(ROOT, sys.argv[sys.argv.index("--scenes") + 1])
    scenes = json.load(open(scenes_path))
    per, bad = {}, []
    for c in cases:
        scene = scenes[c["scene"]]
        lines = run(mortar, scene, c.get("before", []) + [c["say"]])
        why = check(c, lines[-1], scene, lines) if lines else ["no output"]
        k = per.setdefault(c["cat"], [0, 0])
        k[1] += 1
        if not why:
            k[0] += 1
        elif not c.get("gap_known"):
            bad.append(c["id"])
        if verbose and why:
            print("FAIL %s: %r -> %s | %s" % (c["id"], c["say"], "; ".join(why),
                                              (lines[-1].get("message", "") if lines else "")[:200]))
    for cat in sorted(per):
        print("category %d: %d/%d" % (cat, per[cat][0], per[cat][1]))
    print("%d passed, %d failed" % (sum(v[0] for v in per.values()), sum(v[1] - v[0] for v in per.values())))
    if strict and bad:
        print("unexpected failures: " + ", ".join(bad))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
