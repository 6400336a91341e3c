// The table of operations: one row per op, the words people use for it and where it is
// planned. The interpreter reads its nouns and verbs from here; the planner's dispatch follows
// the Primitive variant, whose order this table mirrors.
#include <algorithm>

#include "mortar/primitives/primitives.hpp"

namespace mortar::primitives {

const std::vector<Operation>& operations() {
  static const std::vector<Operation> kTable = {
      {"WALL", {"wall", "course", "courses", "bond", "brickwork", "english bond", "flemish bond", "door opening"},
       {"build", "lay", "wall", "brick", "erect", "put up"}, OpKind::kTask, "WALL",
       "plan/tasks.cpp expand(Wall); bonds, corner, opening: plan/masonry.cpp expand_bonded"},
      {"GRID", {"grid", "array", "matrix", "rows and columns", "checkerboard"},
       {"arrange", "lay out", "grid", "set out"}, OpKind::kTask, "GRID", "plan/tasks.cpp expand(Grid)"},
      {"LINEAR", {"row", "line", "column", "file", "series"},
       {"line up", "lay out", "space", "spread", "set out", "arrange"}, OpKind::kTask, "LINEAR",
       "plan/tasks.cpp expand(Linear)"},
      {"STACK", {"stack", "tower", "pile", "column", "heap"},
       {"stack", "pile", "tower", "put on top", "build up"}, OpKind::kTask, "STACK",
       "plan/tasks.cpp expand(Stack)"},
      {"PLACE", {"place", "spot"}, {"put", "place", "set", "move", "bring", "lay", "drop", "give"},
       OpKind::kTask, "PLACE", "plan/place.cpp expand(Place)"},
      {"MOVE", {"offset", "shift"}, {"move", "shift", "slide", "push", "nudge", "offset", "bump"},
       OpKind::kRefinement, "MOVE", "plan/refine.cpp refine(Move)"},
      {"ROTATE", {"turn", "rotation"}, {"rotate", "turn", "spin", "twist", "swing"},
       OpKind::kRefinement, "ROTATE", "plan/refine.cpp refine(Rotate)"},
      {"ALIGN", {"alignment"}, {"align", "line up with", "square up", "flush", "centre", "center"},
       OpKind::kRefinement, "ALIGN", "plan/refine.cpp refine(Align)"},
      {"UNDO", {}, {"undo", "go back", "revert", "take back"}, OpKind::kControl, "UNDO",
       "session/session.cpp (the state history)"},
      {"RESET", {}, {"reset", "start over", "clear", "scrap"}, OpKind::kControl, "RESET",
       "session/session.cpp (the state history)"},
      {"CONTINUE", {"more", "another course", "another layer", "the rest"},
       {"continue", "finish", "carry on", "add", "extend", "raise", "keep going", "complete"},
       OpKind::kTask, "CONTINUE", "plan/continue.cpp expand(Continue)"},
      {"QUERY", {"room", "height", "how many", "which", "question"},
       {"is there", "how", "which", "what", "can", "will", "does"}, OpKind::kQuery, "QUERY",
       "plan/query.cpp answer(Query), by the session"},
      {"BUILD_MODEL", {"building model", "ifc model", "model"},
       {"build", "construct", "set out", "follow"}, OpKind::kTask, "BUILD_MODEL",
       "plan/from_model.cpp expand(BuildModel)"},
      {"ARC", {"arc", "curve", "ring", "circle", "curved wall", "semicircle"},
       {"curve", "bend", "lay in an arc", "ring"}, OpKind::kTask, "ARC", "plan/arc.cpp expand(Arc)"},
      {"STEPPED", {"pyramid", "stairs", "staircase", "racked end", "stepped end"},
       {"step", "rack back", "build up in steps"}, OpKind::kTask, "STEPPED", "plan/stepped.cpp expand(Stepped)"},
  };
  return kTable;
}

const Operation* find_operation(std::string_view name) {
  const auto& t = operations();
  auto it = std::find_if(t.begin(), t.end(), [&](const Operation& o) { return o.name == name; });
  return it == t.end() ? nullptr : &*it;
}

}  // namespace mortar::primitives
