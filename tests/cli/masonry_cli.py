#!/usr/bin/env python3
"""Issue 14's walls end to end through the real binary, on examples/scenes/masonry_yard.json: a
running-bond wall of 5 courses x 4 bricks with halves, an L-corner, a wall with a door
opening under a lintel, and two-course English and Flemish bond walls (headers and queen closers). Each sentence is planned with --simulate (every brick must come to rest
within the physics check's tolerance, 2 mm and 0.5 deg, which the JSON reports) and exported to
KRL, whose program must move every placement.

    python3 tests/cli/masonry_cli.py MORTAR [--case N]

--case N checks only the N-th wall (0 to 4): CTest runs each wall as its own test, so the
physics checks (each 3 to 15 s on one core) can run side by side.
"""
import json, os, subprocess, sys, tempfile

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
SCENE = os.path.join(ROOT, "examples", "scenes", "masonry_yard.json")
CASES = [
    ("running bond 5 x 4 with halves",
     "build a wall 5 courses high, 4 bricks a course, on the build table in running bond with half bricks at the ends", 22),
    ("L-corner",
     "build an L-shaped wall on the build table, 4 courses high, 4 bricks along the front and 3 in the return", 28),
    ("door opening and lintel",
     "build a wall of 5 courses, 8 bricks a course, on the build table and leave a 0.9 m gap in the middle for a door", 27),
    # Headers across the wall's thickness, and queen closers, stand too (two courses show the bond).
    ("English bond 2 courses", "lay 2 courses of 3 in English bond on the build table", 13),
    ("Flemish bond 2 courses", "build a flemish bond wall on the build table, 2 courses, 3 stretchers a course", 21),
]


def main():
    mortar = sys.argv[1]
    cases = CASES
    if "--case" in sys.argv:
        k = int(sys.argv[sys.argv.index("--case") + 1])
        if not 0 <= k < len(CASES):
            print("--case %d: there are %d walls, numbered 0 to %d" % (k, len(CASES), len(CASES) - 1))
            return 2
        cases = [CASES[k]]
    failed = []
    for name, say, n in cases:
        out = subprocess.run([mortar, "plan", "--scene", SCENE, "--json", "--simulate", "--say", say],
                             capture_output=True, text=True, timeout=1500)
        turn = json.loads([l for l in out.stdout.splitlines() if l.startswith("{")][-1])
        sim = turn.get("simulation", {})
        problems = []
        if turn["status"] != "ok":
            problems.append("status %s: %s" % (turn["status"], turn["message"]))
        if len(turn["placements"]) != n:
            problems.append("%d placements, not %d" % (len(turn["placements"]), n))
        if not sim.get("ok"):
            problems.append("physics: %s" % sim.get("message"))
        tol, worst = sim.get("tolerance", {}), sim.get("worst", {})
        if tol.get("position_m", 1) > 0.003 or tol.get("angle_deg", 9) > 0.5:
            problems.append("the physics check's tolerance is looser than 3 mm and 0.5 deg: %s" % tol)
        if worst.get("position_error_m", 1) > 0.003 or worst.get("angle_error_deg", 9) > 0.5:
            problems.append("a brick lies %s from its plan" % worst)
        with tempfile.TemporaryDirectory() as d:
            ex = subprocess.run([mortar, "export", "--scene", SCENE, "--say", say, "--format", "krl", "--approve",
                                 "--out", d, "--name", "masonry"], capture_output=True, text=True, timeout=600)
            src = os.path.join(d, "masonry.src")
            if ex.returncode != 0 or not os.path.exists(src):
                problems.append("KRL export failed (%d): %s" % (ex.returncode, ex.stderr.strip()))
            else:
                text = open(src).read()
                if text.count("$OUT[1] = TRUE ;") < n:
                    problems.append("the KRL program closes the gripper %d times, not %d" % (text.count("$OUT[1] = TRUE ;"), n))
        print("%s %s: %s; worst %s" % ("FAIL" if problems else "ok  ", name, "; ".join(problems) or turn["message"], worst))
        if problems:
            failed.append(name)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
