#!/usr/bin/env python3
"""Runs tests/data/generalise_cases.json through `mortar plan --json --batch` and checks each case.

    python3 tests/cli/run_generalise.py MORTAR [--verbose] [--strict] [--cases FILE] [--scenes FILE]

Each case: scene (a key of generalise_scenes.json), before (earlier turns), say, and what the
last turn must show: status (ok | ask | refuse | notok, or a list of these), answer,
placements (a number or [lo, hi]), contains (words in the message), unmoved / moved (object
names), gap [metres, a, b] (clear gap along the row), colour (every placed object has it),
order [bottom … top] (by final height; unmoved objects where they stand), shift [object,
metres, [ux, uy] or null] (how far, and which way in the world, the object was moved),
side [a, b, [ux, uy]] (a ends on that side of b), edge [object, table, front|back|left|right,
metres] (clear distance from the table edge, within 6 mm: the planner keeps 5 mm from an
edge; front = the edge facing the robot), offset [a, b, metres, [ux, uy]] (a's centre from b's
along that world direction, as centre distance or clear gap, within 1 cm), swapped [a, b]
(each ends within 1 cm of where the other stood), alternate row | checker | courses (the
colours of the placed objects alternate along the row, between grid neighbours, or course by
course), long_axis along | across (each placed object's long side along the row of centres, or
across it), on_table [table, n] (n placements stand on that table), changed [n, dir] (against
the turn before: n objects moved or removed, each the extreme one of the earlier plan toward
dir [ux, uy, uz]), removed n (the plan lost n placements against the turn before), moved_by [object or null, metres or null, [ux, uy] or
null, back=1] (how far and which way the object, or with null every object placed in both, moved
since `back` turns before: a refinement), turned_by [degrees, back=1] (the objects placed in both
turned that much about their middle, counter-clockwise positive, seen from above), runs [ux, uy]
(the row of placed centres runs that way in the world), row_gap metres (every clear gap between
row neighbours), flush [table, edge, edge …] (the placed footprints reach those edges of the table's
own frame, within 6 mm of the planner's 5 mm margin), level true (objects standing on the same level have equal tops:
nothing floats above a lower neighbour), at_xy [[x, y, z?], …] (a placement's centre within 1 cm of each
point, and within 3 mm of z when given: where a continued course goes), z_levels [z, …] (every placed
centre within 3 mm of one of these heights: new courses at the standing wall's course height),
column [object, n] (n placements stand over that object's centre, within 1 cm, above it: a tower
continued where it stands), top object (that object ends highest of all).
centre [table, dx, dy] (the middle of what stands on the
table, between its extreme centres, that far from the table's centre in its own frame, within
6 mm; null for an axis not checked), unchanged true (the last turn left the placements of the turn before: all or none).
on_table may also be a list of [table, n] pairs.
Keys of the ninth round (tests/data/gen9d_cases.json): before_ok true (every earlier turn was
ok), kept true (the plan is exactly the turn before's), same_as k (the plan is exactly turn k's,
0 = nothing planned; turns count from 1), moved_n [n, metres or null, [ux, uy] or null] (against
the turn before: exactly n of the objects placed in both moved, each that far that way in the
world, the rest stayed within 2 mm), swapped_since [a, b] (each ends within 1 cm of where the
other stood the turn before), spacing closer | wider (the mean distance between nearest
neighbours shrank or grew against the turn before), grid [table, a, b] (the placed centres, in
the table's frame, take a distinct positions along one axis and b along the other, either way
round, one level), grid_gap metres (the clear gap between grid neighbours along both axes),
stacks [n, h] (n towers of h objects each, by footprint), courses n or [n, …] (distinct heights
of the placed objects), centred [table, metres] (the placed footprint's centre within that of the
table's top centre).
--cases reads another file of cases (default tests/data/generalise_cases.json), --scenes another
map of scene keys to files (default tests/data/generalise_scenes.json); both from the repo root.
Every case is its own conversation from a fresh session, as a separate `mortar plan` would be;
the cases on one scene are planned in one `mortar plan --batch` run (a process per case cost more
than most plans). Prints per-category counts; with --strict exits 1 unless every case not marked
"gap_known" passes (the repo's test runs it that way).
"""
import json, math, os, subprocess, sys, tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))


def run_batch(mortar, scene, conversations):
    """Plans every conversation (a list of turns) on `scene` in one `mortar plan --batch` run, each
    from a fresh session; the JSON lines of each conversation, in order."""
    with tempfile.NamedTemporaryFile("w", suffix=".jsonl", delete=False) as f:
        for turns in conversations:
            f.write(json.dumps(turns) + "\n")
    try:
        cmd = [mortar, "plan", "--scene", os.path.join(ROOT, scene), "--json", "--batch", f.name]
        out = subprocess.run(cmd, capture_output=True, text=True, timeout=1200).stdout
    finally:
        os.unlink(f.name)
    lines = [[] for _ in conversations]
    for l in out.splitlines():
        if l.strip().startswith("{"):
            j = json.loads(l)
            lines[j["conversation"]].append(j)
    return lines


def run_cases(mortar, cases, scenes):
    """The JSON lines of every case, in the order of `cases`: one batch run per scene."""
    by_scene = {}
    for i, c in enumerate(cases):
        by_scene.setdefault(scenes[c["scene"]], []).append(i)
    lines = [None] * len(cases)
    for scene, idx in by_scene.items():
        got = run_batch(mortar, scene, [cases[i].get("before", []) + [cases[i]["say"]] for i in idx])
        for i, g in zip(idx, got):
            lines[i] = g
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
            "infeasible": st == "infeasible", "rejected": st == "rejected", "notok": st != "ok"}.get(want, False)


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


def footprint_long_axis(p, sz):
    yaw = math.radians(p["to"].get("rpy_deg", [0, 0, 0])[2]) if "rpy_deg" in p["to"] else 0.0
    if "rpy_deg" not in p["to"] and "yaw_deg" in p["to"]:
        yaw = math.radians(p["to"]["yaw_deg"])
    a = (math.cos(yaw), math.sin(yaw))
    return a if sz[0] >= sz[1] else (-a[1], a[0])


def row_direction(pts):
    xs, ys = [q[0] for q in pts], [q[1] for q in pts]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    sxx = sum((x - mx) ** 2 for x in xs); syy = sum((y - my) ** 2 for y in ys)
    sxy = sum((x - mx) * (y - my) for x, y in zip(xs, ys))
    ang = 0.5 * math.atan2(2 * sxy, sxx - syy)
    return (math.cos(ang), math.sin(ang))


def table_frame(t, q):
    """World point q in the frame of table t: (x, y) from its centre along its own axes."""
    tx, ty = t["pose"]["xyz"][:2]
    yaw = math.radians(t["pose"].get("rpy_deg", [0, 0, 0])[2])
    dx, dy = q[0] - tx, q[1] - ty
    return dx * math.cos(yaw) + dy * math.sin(yaw), -dx * math.sin(yaw) + dy * math.cos(yaw)


def on_top_of(t, q):
    lx, ly = table_frame(t, q)
    return abs(lx) <= t["size"][0] / 2 and abs(ly) <= t["size"][1] / 2 and q[2] > t["pose"]["xyz"][2]


def centre_checks(case, pl, objs, lines):
    """centre [table, dx, dy]: the middle of the placements on that table (between the extreme
    centres) lies dx, dy from the table's centre in its own frame, within 6 mm. unchanged true:
    the last turn's placements are those of the turn before (a turn that failed as a whole)."""
    why = []
    if "centre" in case:
        nm, dx, dy = case["centre"]
        pts = [table_frame(objs[nm], p["to"]["xyz"]) for p in pl if on_top_of(objs[nm], p["to"]["xyz"])]
        if not pts: return ["nothing placed on %s" % nm]
        mx = (min(q[0] for q in pts) + max(q[0] for q in pts)) / 2
        my = (min(q[1] for q in pts) + max(q[1] for q in pts)) / 2
        if (dx is not None and abs(mx - dx) > 0.006) or (dy is not None and abs(my - dy) > 0.006):
            why.append("middle %.3f, %.3f from the centre of %s" % (mx, my, nm))
    if case.get("unchanged"):
        prev = lines[-2].get("placements") if len(lines) > 1 else []
        if (prev or []) != (lines[-1].get("placements") or []): why.append("the plan changed")
    return why


def pattern_checks(case, pl, objs, prev, why):
    colour = lambda p: objs.get(p["object"], {}).get("color")
    alt = case.get("alternate")
    if alt and len(pl) >= 2:
        if len({colour(p) for p in pl}) < 2: why.append("one colour only")
        elif alt == "row":
            u = row_direction([p["to"]["xyz"] for p in pl])
            seq = sorted(pl, key=lambda p: p["to"]["xyz"][0] * u[0] + p["to"]["xyz"][1] * u[1])
            if any(colour(a) == colour(b) for a, b in zip(seq, seq[1:])): why.append("colours do not alternate")
        elif alt == "courses":
            zs = {}
            for p in pl: zs.setdefault(round(p["to"]["xyz"][2], 2), set()).add(colour(p))
            cs = [zs[z] for z in sorted(zs)]
            if any(len(c) != 1 for c in cs) or any(a == b for a, b in zip(cs, cs[1:])):
                why.append("courses not alternating: %s" % cs)
        elif alt == "checker":
            pos = [p["to"]["xyz"] for p in pl]
            near = min(math.hypot(a[0] - b[0], a[1] - b[1]) for i, a in enumerate(pos) for b in pos[i + 1:])
            for i, a in enumerate(pl):
                for b in pl[i + 1:]:
                    d = math.hypot(a["to"]["xyz"][0] - b["to"]["xyz"][0], a["to"]["xyz"][1] - b["to"]["xyz"][1])
                    if d < near * 1.2 and colour(a) == colour(b):
                        why.append("neighbours %s and %s share a colour" % (a["object"], b["object"])); return
    if "long_axis" in case and len(pl) >= 2:
        u = row_direction([p["to"]["xyz"] for p in pl])
        for p in pl:
            a = footprint_long_axis(p, objs[p["object"]]["size"])
            c = abs(a[0] * u[0] + a[1] * u[1])
            if (case["long_axis"] == "along") != (c > 0.7):
                why.append("%s not laid %s the row" % (p["object"], case["long_axis"])); break
    if "on_table" in case:
        # [table, n], or a list of such pairs
        wanted = case["on_table"] if isinstance(case["on_table"][0], list) else [case["on_table"]]
        for nm, n in wanted:
            got = sum(1 for p in pl if on_top_of(objs[nm], p["to"]["xyz"]))
            if got != n: why.append("%d placements on %s" % (got, nm))
    before = {p["object"]: p["to"]["xyz"] for p in (prev.get("placements") or [])} if prev else {}
    now = {p["object"]: p["to"]["xyz"] for p in pl}
    if "removed" in case:
        if not prev or len(before) - len(now) != case["removed"]:
            why.append("removed %d" % (len(before) - len(now)))
    if "changed" in case:
        n, d = case["changed"]
        ch = [o for o in before if o not in now or math.dist(before[o], now[o]) > 0.002]
        if len(ch) != n: why.append("%d objects changed" % len(ch))
        elif before:
            key = lambda o: sum(a * b for a, b in zip(before[o], d))
            best = sorted(before, key=key, reverse=True)[:n]
            if sorted(best) != sorted(ch): why.append("changed %s, not the extreme %s" % (ch, best))


def half_extent(p, sz, u):
    """Half the footprint of placement p along the world direction u."""
    yaw = math.radians((p["to"].get("rpy_deg") or [0, 0, 0])[2])
    a, b = (math.cos(yaw), math.sin(yaw)), (-math.sin(yaw), math.cos(yaw))
    return abs(a[0] * u[0] + a[1] * u[1]) * sz[0] / 2 + abs(b[0] * u[0] + b[1] * u[1]) * sz[1] / 2


def row_checks(case, pl, objs, scene):
    """runs, row_gap, flush and level (see the module's text)."""
    why = []
    pts = [p["to"]["xyz"] for p in pl]
    if "runs" in case:
        u = row_direction(pts) if len(pl) >= 2 else (0.0, 0.0)
        if len(pl) < 2 or abs(u[0] * case["runs"][0] + u[1] * case["runs"][1]) < 0.9:
            why.append("row runs %.2f,%.2f" % u)
    if "row_gap" in case and len(pl) >= 2:
        u = row_direction(pts)
        seq = sorted(pl, key=lambda p: p["to"]["xyz"][0] * u[0] + p["to"]["xyz"][1] * u[1])
        for a, b in zip(seq, seq[1:]):
            d = (b["to"]["xyz"][0] - a["to"]["xyz"][0]) * u[0] + (b["to"]["xyz"][1] - a["to"]["xyz"][1]) * u[1]
            g = d - half_extent(a, objs[a["object"]]["size"], u) - half_extent(b, objs[b["object"]]["size"], u)
            if abs(g - case["row_gap"]) > 0.004:
                why.append("clear gap %.3f between %s and %s" % (g, a["object"], b["object"])); break
    if "flush" in case and pl:
        # in the table's own frame (CONTRACT §2: its left edge is -x, its front edge -y)
        table, edges = case["flush"][0], case["flush"][1:]
        t = objs[table]
        yaw = math.radians(t["pose"].get("rpy_deg", [0, 0, 0])[2])
        for e in edges:
            n = {"left": (-1, 0), "right": (1, 0), "front": (0, -1), "back": (0, 1)}[e]
            u = (math.cos(yaw) * n[0] - math.sin(yaw) * n[1], math.sin(yaw) * n[0] + math.cos(yaw) * n[1])
            half = t["size"][0] / 2 if n[0] else t["size"][1] / 2
            out = lambda q: (q[0] - t["pose"]["xyz"][0]) * u[0] + (q[1] - t["pose"]["xyz"][1]) * u[1]
            gap = min(half - out(p["to"]["xyz"]) - half_extent(p, objs[p["object"]]["size"], u) for p in pl)
            if abs(gap - 0.005) > 0.006: why.append("%.3f m from the %s edge" % (gap, e))
    if case.get("level"):
        levels = {}
        for p in pl:
            h = objs[p["object"]]["size"][2]
            levels.setdefault(round(p["to"]["xyz"][2] - h / 2, 3), []).append(p["to"]["xyz"][2] + h / 2)
        for bottom, tops in levels.items():
            if max(tops) - min(tops) > 0.002:
                why.append("tops differ by %.3f m on the level at %.3f m" % (max(tops) - min(tops), bottom)); break
    return why


def standing_checks(case, pl, objs, where):
    """at_xy, z_levels, column and top (see the module's text)."""
    why = []
    for q in case.get("at_xy", []):
        if not any(math.hypot(p["to"]["xyz"][0] - q[0], p["to"]["xyz"][1] - q[1]) < 0.01 and
                   (len(q) < 3 or abs(p["to"]["xyz"][2] - q[2]) < 0.003) for p in pl):
            why.append("nothing placed at %s" % q); break
    if "z_levels" in case:
        off = [p["object"] for p in pl if not any(abs(p["to"]["xyz"][2] - z) < 0.003 for z in case["z_levels"])]
        if off: why.append("%s off the course heights" % ", ".join(off[:3]))
    if "column" in case:
        base, n = case["column"]
        b = where(base)
        over = [p for p in pl if p["object"] != base and math.hypot(p["to"]["xyz"][0] - b[0], p["to"]["xyz"][1] - b[1]) < 0.01
                and p["to"]["xyz"][2] > b[2]]
        if len(over) != n: why.append("%d placements over %s" % (len(over), base))
    if "top" in case:
        names = set(p["object"] for p in pl) | {case["top"]}
        hi = max(names, key=lambda nm: where(nm)[2])
        if hi != case["top"]: why.append("%s on top, not %s" % (hi, case["top"]))
    return why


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


def local_xy(t, q):
    """q's (x, y) in table t's frame."""
    yaw = math.radians(t["pose"].get("rpy_deg", [0, 0, 0])[2])
    dx, dy = q[0] - t["pose"]["xyz"][0], q[1] - t["pose"]["xyz"][1]
    return dx * math.cos(yaw) + dy * math.sin(yaw), -dx * math.sin(yaw) + dy * math.cos(yaw)


def clusters(values, tol=0.012):
    """The distinct values, neighbours within tol counted as one."""
    out = []
    for v in sorted(values):
        if not out or v - out[-1][-1] > tol: out.append([v])
        else: out[-1].append(v)
    return [sum(c) / len(c) for c in out]


def placed_same(a, b):
    pa = {p["object"]: p["to"]["xyz"] for p in (a.get("placements") or [])} if a else {}
    pb = {p["object"]: p["to"]["xyz"] for p in (b.get("placements") or [])} if b else {}
    return pa.keys() == pb.keys() and all(math.dist(pa[k], pb[k]) < 0.001 for k in pa)


def nearest_mean(pts):
    if len(pts) < 2: return 0.0
    return sum(min(math.dist(p[:2], q[:2]) for q in pts if q is not p) for p in pts) / len(pts)


def round9_checks(case, lines, objs):
    """The keys of the ninth round (see the module's text); lines are the conversation's turns."""
    why, last = [], lines[-1]
    prev = lines[-2] if len(lines) > 1 else None
    pl = last.get("placements") or []
    pts = [p["to"]["xyz"] for p in pl]
    if case.get("before_ok"):
        bad = [i + 1 for i, t in enumerate(lines[:-1]) if t.get("status") != "ok"]
        if bad: why.append("earlier turn %s not ok: %s" % (bad[0], lines[bad[0] - 1].get("message", "")[:120]))
    if case.get("kept") and not placed_same(last, prev): why.append("plan changed")
    if "same_as" in case:
        k = case["same_as"]
        if not placed_same(last, lines[k - 1] if k > 0 else None): why.append("plan not as after turn %d" % k)
    if last.get("status") != "ok": return why
    before = {p["object"]: p["to"]["xyz"] for p in (prev.get("placements") or [])} if prev else {}
    now = {p["object"]: p["to"]["xyz"] for p in pl}
    if "moved_n" in case:
        n, dist, u = case["moved_n"]
        both = [o for o in now if o in before]
        moved = [o for o in both if math.dist(now[o], before[o]) > 0.002]
        if len(moved) != n: why.append("%d objects moved" % len(moved))
        for o in moved:
            d = [now[o][0] - before[o][0], now[o][1] - before[o][1]]
            h = math.hypot(*d)
            if dist is not None and abs(h - dist) > 0.003: why.append("%s moved %.3f m" % (o, h)); break
            if u and d[0] * u[0] + d[1] * u[1] < 0.8 * h: why.append("%s moved toward %.2f,%.2f" % (o, d[0], d[1])); break
    if "swapped_since" in case:
        a, b = case["swapped_since"]
        if a not in now or b not in now or a not in before or b not in before or \
           math.dist(now[a][:2], before[b][:2]) > 0.01 or math.dist(now[b][:2], before[a][:2]) > 0.01:
            why.append("%s and %s not swapped" % (a, b))
    if "spacing" in case:
        m0, m1 = nearest_mean(list(before.values())), nearest_mean(pts)
        if len(before) != len(now) or (m1 < m0 - 0.003) != (case["spacing"] == "closer") or abs(m1 - m0) <= 0.003:
            why.append("spacing %.3f -> %.3f" % (m0, m1))
    if "courses" in case:
        want = case["courses"] if isinstance(case["courses"], list) else [case["courses"]]
        got = len(clusters([q[2] for q in pts], 0.005))
        if got not in want: why.append("%d courses" % got)
    if "grid" in case and pts:
        t, a, b = objs[case["grid"][0]], case["grid"][1], case["grid"][2]
        loc = [local_xy(t, q) for q in pts]
        nx, ny = len(clusters([q[0] for q in loc])), len(clusters([q[1] for q in loc]))
        if sorted((nx, ny)) != sorted((a, b)) or len(pts) != a * b or len(clusters([q[2] for q in pts], 0.005)) != 1:
            why.append("grid %d x %d of %d" % (nx, ny, len(pts)))
        elif "grid_gap" in case:
            t_yaw = math.radians(t["pose"].get("rpy_deg", [0, 0, 0])[2])
            for k, xs in ((0, clusters([q[0] for q in loc])), (1, clusters([q[1] for q in loc]))):
                if len(xs) < 2: continue
                u = (math.cos(t_yaw), math.sin(t_yaw)) if k == 0 else (-math.sin(t_yaw), math.cos(t_yaw))
                ext = 2 * half_extent(pl[0], objs[pl[0]["object"]]["size"], u)
                g = (xs[1] - xs[0]) - ext
                if abs(g - case["grid_gap"]) > 0.004: why.append("grid gap %.3f" % g); break
    if "stacks" in case:
        n, h = case["stacks"]
        towers = []
        for q in pts:
            for tw in towers:
                if math.dist(tw[0][:2], q[:2]) < 0.01: tw.append(q); break
            else: towers.append([q])
        if len(towers) != n or any(len(tw) != h for tw in towers):
            why.append("towers of %s" % sorted(len(tw) for tw in towers))
    if "centred" in case and pl:
        t, tol = objs[case["centred"][0]], case["centred"][1]
        loc = [local_xy(t, q) for q in pts]
        yaw = math.radians(t["pose"].get("rpy_deg", [0, 0, 0])[2])
        ux, vy = (math.cos(yaw), math.sin(yaw)), (-math.sin(yaw), math.cos(yaw))
        lo = [min(l[k] - half_extent(p, objs[p["object"]]["size"], (ux, vy)[k]) for l, p in zip(loc, pl)) for k in (0, 1)]
        hi = [max(l[k] + half_extent(p, objs[p["object"]]["size"], (ux, vy)[k]) for l, p in zip(loc, pl)) for k in (0, 1)]
        c = [(lo[k] + hi[k]) / 2 for k in (0, 1)]
        if math.hypot(*c) > tol: why.append("centre %.3f,%.3f off the table's" % tuple(c))
    return why


def check(case, last, scene, lines=None):
    prev = lines[-2] if lines and len(lines) > 1 else None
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
    if st == "ok" and "offset" in case:
        a_, b_, dist, u = case["offset"]
        pa, pb = where(a_), where(b_)
        along = (pa[0] - pb[0]) * u[0] + (pa[1] - pb[1]) * u[1]
        sz_a, sz_b = objs[a_]["size"], objs[b_]["size"]
        half = lambda sz: abs(sz[0] * u[0]) / 2 + abs(sz[1] * u[1]) / 2
        if min(abs(along - dist), abs(along - half(sz_a) - half(sz_b) - dist)) > 0.01:
            why.append("%s %.3f m from %s that way" % (a_, along, b_))
    if st == "ok" and "swapped" in case:
        a_, b_ = case["swapped"]
        if math.dist(where(a_)[:2], objs[b_]["pose"]["xyz"][:2]) > 0.01 or \
           math.dist(where(b_)[:2], objs[a_]["pose"]["xyz"][:2]) > 0.01:
            why.append("%s and %s not swapped" % (a_, b_))
    if st == "ok": pattern_checks(case, pl, objs, prev, why)
    if st == "ok": why += row_checks(case, pl, objs, scene)
    if st == "ok": why += standing_checks(case, pl, objs, where)
    if st == "ok" and "centre" in case: why += centre_checks({"centre": case["centre"]}, pl, objs, lines or [last])
    if case.get("unchanged"): why += centre_checks({"unchanged": True}, pl, objs, lines or [last])
    if st == "ok" and "moved_by" in case: why += moved_by(case, lines or [last], objs)
    if st == "ok" and "turned_by" in case: why += turned_by(case, lines or [last])
    why += round9_checks(case, lines or [last], objs)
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
    for c, lines in zip(cases, run_cases(mortar, cases, scenes)):
        scene = scenes[c["scene"]]
        why = check(c, lines[-1], scene, lines) if lines else ["no output"]
        k = per.setdefault(c["cat"], [0, 0])
        k[1] += 1
        if not why:
            k[0] += 1
        elif not c.get("gap_known"):
            bad.append(c["id"])
        # A failure the strict run counts is always printed: its id, its sentence and what broke.
        if why and (verbose or (strict and not c.get("gap_known"))):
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
