"""Writes the execution tests' route scenes (run from tests/data: python3 make_execute_scenes.py):
  execute_rack_beside_robot.json  bricks on a low table behind the robot and a tall rack between
      them and the target, where axis 1 must turn past the rack (it turns the long way: the
      short way is beyond its ±185° limit);
  execute_blocks_beside_tall.json  small blocks on a bench with a taller block standing near
      the middle, where the gripper's jaws hang over a small block's sides."""
import math
from scene_kit import table, on, robot, write

BRICK = [0.215, 0.1025, 0.065]

def polar(r, deg):
    return [round(r * math.cos(math.radians(deg)), 6), round(r * math.sin(math.radians(deg)), 6)]

# Behind the robot on its right (-125°), the target in front; the rack at -60° stands in the way
# of every sweep at working height, 1.25 m tall (below the home posture's gripper).
supply = table("Low_Table", [0.6, 0.5, 0.40], polar(1.30, -125) + [0], yaw=-125)
target = table("Table_2", [0.8, 0.6, 0.75], [1.20, 0.0, 0], yaw=0)
rack = table("Rack", [0.9, 0.35, 1.25], polar(1.15, -60) + [0], yaw=30, type="rack")
bricks = [on(f"brick_{i + 1}", "brick", BRICK, supply, (-0.12 + 0.24 * (i % 2), -0.12 + 0.12 * (i // 2)), color="red")
          for i in range(4)]
write("execute_rack_beside_robot.json", "Rack beside the robot between supply and target (execute test)",
      robot("kuka_kr60_3", [0, 0, 0]), [supply, target, rack] + bricks)

bench = table("Bench", [1.2, 0.7, 0.80], [1.20, 0.0, 0])
small = [on(f"block_{i + 1}", "block", [0.05, 0.05, 0.05], bench, (0.20 + 0.09 * (i % 3), 0.20 - 0.09 * (i // 3)),
            color="blue") for i in range(6)]
tall = on("tall_block", "block", [0.10, 0.10, 0.10], bench, (0.0, 0.04), color="grey")
write("execute_blocks_beside_tall.json", "Small blocks and a taller one on a bench (execute test)",
      robot("kuka_kr60_3", [0, 0, 0]), [bench, tall] + small)
