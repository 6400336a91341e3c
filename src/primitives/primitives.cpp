#include "mortar/primitives/primitives.hpp"

#include <array>

#include "mortar/primitives/json_schema.hpp"
#include "mortar/scene/frames.hpp"

namespace mortar::primitives {

namespace internal {
extern const char* const kSchemaText;
}

namespace {

using nlohmann::json;

constexpr std::array<std::pair<Anchor, const char*>, 13> kAnchors = {{
    {Anchor::kCenter, "center"},
    {Anchor::kLeftEdge, "left_edge"},
    {Anchor::kRightEdge, "right_edge"},
    {Anchor::kFrontEdge, "front_edge"},
    {Anchor::kBackEdge, "back_edge"},
    {Anchor::kFrontLeftCorner, "front_left_corner"},
    {Anchor::kFrontRightCorner, "front_right_corner"},
    {Anchor::kBackLeftCorner, "back_left_corner"},
    {Anchor::kBackRightCorner, "back_right_corner"},
    {Anchor::kLeftSide, "left_side"},
    {Anchor::kRightSide, "right_side"},
    {Anchor::kFrontSide, "front_side"},
    {Anchor::kBackSide, "back_side"},
}};

const JsonSchema& compiled_schema() {
  static const JsonSchema s(schema());
  return s;
}

std::string str(const json& o, const char* key, const std::string& fallback = "") {
  return o.contains(key) ? o[key].get<std::string>() : fallback;
}

Selection read_selection(const json& j) {
  Selection s;
  const std::string by = j["by"].get<std::string>();
  if (by == "task") s.by = Selection::By::kTask;
  if (by == "objects") s.by = Selection::By::kObjects;
  if (by == "type") s.by = Selection::By::kType;
  if (by == "except") s.by = Selection::By::kExcept;
  if (by == "layer") s.by = Selection::By::kLayer;
  if (by == "colour") s.by = Selection::By::kColour;
  if (by == "part") s.by = Selection::By::kPart;
  s.side = str(j, "side");
  s.end = str(j, "end");
  s.count = j.value("count", 0);
  s.half = j.value("half", false);
  s.task = str(j, "task");
  if (j.contains("objects")) s.objects = j["objects"].get<std::vector<std::string>>();
  s.type = str(j, "type");
  s.layer = j.value("layer", 0);
  s.colour = str(j, "colour");
  return s;
}

Filter read_filter(const json& j) {
  Filter f;
  if (!j.is_object()) return f;
  f.colour = str(j, "colour");
  f.material = str(j, "material");
  return f;
}

std::optional<EdgeOffset> read_edge(const json& j, const char* key) {
  if (!j.contains(key)) return std::nullopt;
  EdgeOffset e;
  e.edge = edge_from_string(j[key]["edge"].get<std::string>()).value_or(Edge::kCenter);
  e.offset = j[key].value("offset_m", 0.0);
  return e;
}

std::vector<std::string> names(const json& j, const char* key) {
  return j.contains(key) ? j[key].get<std::vector<std::string>>() : std::vector<std::string>{};
}

void read_task(const json& j, Task& t, Anchor default_anchor, const char* anchor_key = "anchor") {
  t.source = str(j, "source");
  t.target = str(j, "target");
  t.object_type = str(j, "object_type");
  t.anchor = anchor_from_string(str(j, anchor_key, to_string(default_anchor))).value_or(default_anchor);
  t.objects = names(j, "objects");
  if (j.contains("filter")) t.filter = read_filter(j["filter"]);
  t.exclude = names(j, "exclude");
  if (j.contains("position")) {
    t.position.x = read_edge(j["position"], "x");
    t.position.y = read_edge(j["position"], "y");
  }
  if (j.contains("beside")) {
    const json& b = j["beside"];
    Beside bs{b["object"].get<std::string>(), b["side"].get<std::string>(), std::nullopt};
    if (b.contains("gap_m")) bs.gap = b["gap_m"].get<double>();
    t.beside = bs;
  }
  t.fit = j.value("fit", true);
}

std::optional<double> opt_number(const json& j, const char* key) {
  if (!j.contains(key)) return std::nullopt;
  return j[key].get<double>();
}

std::optional<PlacedRef> read_placed(const json& j, const char* key) {
  if (!j.contains(key)) return std::nullopt;
  const json& r = j[key];
  PlacedRef out;
  out.which = str(r, "which");
  out.index = r.value("index", 0);
  out.back = r.value("back", 1);
  if (out.which.empty() && out.index == 0) out.which = "last";
  return out;
}

json placed_json(const PlacedRef& r) {
  json j = json::object();
  if (!r.which.empty()) j["which"] = r.which;
  if (r.which.empty()) j["index"] = r.index;
  if (r.back != 1) j["back"] = r.back;
  return j;
}

// Names a primitive refers to, with their paths, for the scene check.
void check_name(const scene::Scene& scene, const json& j, const char* key, const std::string& path,
                Diagnostics& diag, bool frame_ok = false) {
  if (!j.contains(key)) return;
  const std::string name = j[key].get<std::string>();
  if (frame_ok && (name == scene::kRobotFrame || name == scene::kWorldFrame)) return;
  if (!scene.find(name)) {
    diag.add(path + "." + key, "\"" + name + "\" is not an object in the scene");
  }
}

// Semantic rules the schema cannot say: names exist, required combinations hold.
void check_semantics(const json& p, const scene::Scene& scene, const std::string& path,
                     Diagnostics& diag) {
  const std::string op = p["op"].get<std::string>();
  for (const char* key : {"source", "target", "of", "on_top_of", "next_to", "bottom", "top", "structure", "on"}) {
    check_name(scene, p, key, path, diag);
  }
  if (p.contains("beside")) check_name(scene, p["beside"], "object", path + ".beside", diag);
  if (p.contains("about") && p["about"].is_string()) check_name(scene, p, "about", path, diag);
  for (const char* key : {"frame", "toward", "away_from"}) check_name(scene, p, key, path, diag, true);
  for (const char* list : {"objects", "exclude"}) {
    if (!p.contains(list)) continue;
    for (std::size_t i = 0; i < p[list].size(); ++i) {
      const std::string n = p[list][i].get<std::string>();
      if (!scene.find(n)) {
        diag.add(path + "." + list + "[" + std::to_string(i) + "]",
                 "\"" + n + "\" is not an object in the scene");
      }
    }
  }
  if (p.contains("selection")) {
    const json& s = p["selection"];
    const std::string by = s["by"].get<std::string>();
    if (by == "task" && !s.contains("task")) diag.add(path + ".selection.task", "is missing (by task needs one: WALL, GRID, …)");
    if (by == "objects" && !s.contains("objects")) diag.add(path + ".selection.objects", "is missing (by objects needs names)");
    if (by == "type" && !s.contains("type")) diag.add(path + ".selection.type", "is missing (by type needs a type word)");
    if (by == "except" && !s.contains("objects")) diag.add(path + ".selection.objects", "is missing (by except needs the names to leave out)");
    if (by == "layer" && s.value("layer", 0) == 0) diag.add(path + ".selection.layer", "is missing (by layer needs 1 for the bottom course, -1 for the top)");
    if (by == "colour" && !s.contains("colour")) diag.add(path + ".selection.colour", "is missing (by colour needs a colour word)");
    if (by == "part" && s.contains("side") == s.contains("end"))
      diag.add(path + ".selection", "by part needs exactly one of side (left, right, front, back) or end (first, last)");
    if (by == "part" && s.contains("count") == s.value("half", false))
      diag.add(path + ".selection", "by part needs either count or half: true");
    if (s.contains("objects")) {
      for (std::size_t i = 0; i < s["objects"].size(); ++i) {
        const std::string n = s["objects"][i].get<std::string>();
        if (!scene.find(n)) {
          diag.add(path + ".selection.objects[" + std::to_string(i) + "]",
                   "\"" + n + "\" is not an object in the scene");
        }
      }
    }
  }
  if (op == "MOVE" || op == "OFFSET") {
    const int ways = p.contains("direction") + p.contains("toward") + p.contains("away_from");
    if (ways != 1) {
      diag.add(path, "a move needs exactly one of direction, toward or away_from");
    }
    if (!p.contains("magnitude_m") && !p.contains("amount")) {
      diag.add(path, "a move needs a magnitude_m (metres) or an amount (a vague word)");
    }
    if (p.contains("direction") && p.contains("frame")) {
      const std::string f = p["frame"].get<std::string>();
      const std::string kind = f == "world" ? "world" : (f == "robot" ? "robot" : "object");
      if (!scene::word_vector(kind, p["direction"].get<std::string>())) {
        diag.add(path + ".direction", "\"" + p["direction"].get<std::string>() +
                                          "\" is a compass word: it needs frame \"world\"");
      }
    }
  }
  if (op == "PLACE") {
    const bool by_name = p.contains("objects");
    const bool by_count = p.contains("count") || p.contains("source");
    if (by_name == by_count) {
      diag.add(path, "a PLACE names its objects, or gives a source and a count, not both");
    }
    if (!p.contains("target") && !p.contains("on_top_of") && !p.contains("next_to") &&
        !p.contains("on_top_of_placed") && !p.contains("next_to_placed")) {
      diag.add(path, "a PLACE needs a target, on_top_of or next_to");
    }
    if (p.contains("side") && !p.contains("next_to") && !p.contains("next_to_placed")) {
      diag.add(path + ".side", "goes with next_to");
    }
  }
  if (op == "WALL") {
    if (!p.contains("layers") && !p.contains("height_m")) diag.add(path + ".layers", "is missing (a wall needs layers or height_m)");
    if (!p.contains("per_layer") && !p.contains("length_m")) diag.add(path + ".per_layer", "is missing (a wall needs per_layer or length_m)");
  }
  if (op == "STACK" && !p.contains("count") && !p.contains("height_m") && !p.contains("objects")) {
    diag.add(path + ".count", "is missing (a stack needs a count, height_m or objects)");
  }
  if (op == "LINEAR") {
    if (!p.contains("count") && !p.contains("objects")) diag.add(path + ".count", "is missing (a row needs a count or objects)");
    const std::string sp = str(p, "spacing");
    if (sp == "fixed" && !p.contains("spacing_m")) diag.add(path + ".spacing_m", "is missing (fixed spacing needs spacing_m)");
    if (sp == "gap" && !p.contains("gap_m")) diag.add(path + ".gap_m", "is missing (spacing gap needs gap_m)");
  }
  if (op == "PLACE" && p.contains("gap_m") && !p.contains("next_to")) diag.add(path + ".gap_m", "goes with next_to");
  if (op == "BUILD_MODEL" && !scene.target_structure()) {
    diag.add(path, "the scene has no building model to build: name an IFC file in the scene's \"building_model\" "
                   "(or give its \"target_structure\")");
  }
  if (op == "ARC") {
    const int said = p.contains("count") + p.contains("radius_m") + p.contains("angle_deg");
    if (said < 2) diag.add(path, "an ARC needs two of count, radius_m and angle_deg (a ring: angle_deg 360 and one more)");
    if (str(p, "form", "wall") == "row" && p.contains("joint_gap_m")) diag.add(path + ".joint_gap_m", "goes with form wall; a row has gap_m");
    if (str(p, "form", "wall") == "wall" && p.contains("gap_m")) diag.add(path + ".gap_m", "goes with form row; a wall has joint_gap_m");
  }
  if (op == "STEPPED") {
    const std::string shape = str(p, "shape");
    const bool sized = p.contains("count") || p.contains(shape == "stairs" ? "steps" : "base");
    if (!sized) diag.add(path + (shape == "stairs" ? ".steps" : ".base"), std::string("is missing (") +
                         (shape == "stairs" ? "stairs need steps or a count)" : "a " + shape + " needs base or a count)"));
    if (shape == "stairs" && p.contains("base")) diag.add(path + ".base", "goes with a pyramid or a racked_end; stairs have steps");
    if (shape != "stairs" && p.contains("steps")) diag.add(path + ".steps", "goes with stairs; a " + shape + " has base");
    if (shape == "racked_end" && !p.contains("layers")) diag.add(path + ".layers", "is missing (a racked_end wall needs its courses)");
  }
  if (op == "CONTINUE") {
    const int amounts = p.contains("add_layers") + p.contains("add_count") + p.contains("to_layers") +
                        p.contains("to_count") + p.contains("to_height_m") + p.contains("add_height_m");
    if (amounts > 1) diag.add(path, "a CONTINUE says at most one of add_layers, add_count, to_layers, to_count, to_height_m, add_height_m");
    if (p.contains("end") && !p.contains("add_count"))
      diag.add(path + ".end", "goes with add_count (how many more at that end of the row or wall)");
  }
}

json normalized_selection(const Selection& s) {
  static constexpr std::array<const char*, 8> kBy = {"all", "task", "objects", "type", "except", "layer", "colour", "part"};
  json j = {{"by", kBy[static_cast<std::size_t>(s.by)]}};
  using By = Selection::By;
  if (s.by == By::kTask || (s.by == By::kLayer && !s.task.empty())) j["task"] = s.task;
  if (s.by == By::kObjects || s.by == By::kExcept) j["objects"] = s.objects;
  if (s.by == By::kType) j["type"] = s.type;
  if (s.by == By::kLayer) j["layer"] = s.layer;
  if (s.by == By::kPart) {
    if (!s.side.empty()) j["side"] = s.side;
    if (!s.end.empty()) j["end"] = s.end;
    if (s.half) j["half"] = true;
    else j["count"] = s.count;
  }
  if (!s.colour.empty()) j["colour"] = s.colour;
  return j;
}

json filter_json(const Filter& f) {
  json j = json::object();
  if (!f.colour.empty()) j["colour"] = f.colour;
  if (!f.material.empty()) j["material"] = f.material;
  return j;
}

json edge_json(const EdgeOffset& e) { return {{"edge", to_string(e.edge)}, {"offset_m", e.offset}}; }

std::string along_text(Along a) { return a == Along::kLeftRight ? "left_right" : "front_back"; }

json task_json(const char* op, const Task& t) {
  json j = {{"op", op}, {"target", t.target}, {"anchor", to_string(t.anchor)}};
  if (!t.source.empty()) j["source"] = t.source;
  if (!t.object_type.empty()) j["object_type"] = t.object_type;
  if (!t.objects.empty()) j["objects"] = t.objects;
  if (!t.filter.empty()) j["filter"] = filter_json(t.filter);
  if (!t.exclude.empty()) j["exclude"] = t.exclude;
  if (!t.position.empty()) {
    json pos = json::object();
    if (t.position.x) pos["x"] = edge_json(*t.position.x);
    if (t.position.y) pos["y"] = edge_json(*t.position.y);
    j["position"] = pos;
  }
  if (t.beside) {
    j["beside"] = {{"object", t.beside->object}, {"side", t.beside->side}};
    if (t.beside->gap) j["beside"]["gap_m"] = *t.beside->gap;
  }
  if (!t.fit) j["fit"] = false;
  return j;
}

struct Normalizer {
  json operator()(const Wall& w) const {
    json j = task_json("WALL", w);
    j.update({{"bond", to_string(w.bond)}, {"joint_gap_m", w.joint_gap},
              {"along", along_text(w.along)}, {"approach", "z_down"}});
    if (w.layers > 0) j["layers"] = w.layers;
    if (w.per_layer > 0) j["per_layer"] = w.per_layer;
    if (w.height_m) j["height_m"] = *w.height_m;
    if (w.length_m) j["length_m"] = *w.length_m;
    if (w.bed_joint > 0) j["bed_joint_m"] = w.bed_joint;
    if (w.corner) {
      j["corner"] = {{"at", w.corner->at_right ? "right" : "left"}, {"return_per_layer", w.corner->return_per_layer}};
    }
    if (w.opening) {
      j["opening"] = {{"width_m", w.opening->width}};
      if (w.opening->height) j["opening"]["height_m"] = *w.opening->height;
      if (w.opening->from_left) j["opening"]["from_left_m"] = *w.opening->from_left;
    }
    return j;
  }
  json operator()(const Grid& g) const {
    json j = task_json("GRID", g);
    j.update({{"rows", g.rows}, {"columns", g.columns}, {"gap_m", g.gap}});
    if (g.pitch_m) j["pitch_m"] = *g.pitch_m;
    return j;
  }
  json operator()(const Linear& l) const {
    json j = task_json("LINEAR", l);
    j.erase("anchor");
    static constexpr std::array<const char*, 4> kSpacing = {"even", "fixed", "gap", "touching"};
    j.update({{"count", l.count}, {"spacing", kSpacing[static_cast<std::size_t>(l.spacing_kind)]},
              {"orientation", l.parallel ? "parallel" : "perpendicular"},
              {"along", along_text(l.along)}, {"start", to_string(l.anchor)}});
    if (l.spacing_kind == Spacing::kFixed) j["spacing_m"] = l.spacing;
    if (l.spacing_kind == Spacing::kGap) j["gap_m"] = l.gap;
    if (l.span_full) j["span"] = "full";
    return j;
  }
  json operator()(const Stack& s) const {
    json j = task_json("STACK", s);
    if (s.count > 0) j["count"] = s.count;
    if (s.height_m) j["height_m"] = *s.height_m;
    if (!s.bottom.empty()) j["bottom"] = s.bottom;
    if (!s.top.empty()) j["top"] = s.top;
    return j;
  }
  json operator()(const Place& p) const {
    json j = task_json("PLACE", p);
    if (p.target.empty()) j.erase("target");
    if (!p.objects.empty()) j["objects"] = p.objects;
    if (p.count > 0) j["count"] = p.count;
    if (!p.on_top_of.empty()) j["on_top_of"] = p.on_top_of;
    if (!p.next_to.empty()) j["next_to"] = p.next_to;
    if (!p.side.empty()) j["side"] = p.side;
    if (p.gap) j["gap_m"] = *p.gap;
    if (p.on_top_of_placed) j["on_top_of_placed"] = placed_json(*p.on_top_of_placed);
    if (p.next_to_placed) j["next_to_placed"] = placed_json(*p.next_to_placed);
    return j;
  }
  json operator()(const Continue& c) const {
    json j = {{"op", "CONTINUE"}, {"structure", c.structure}};
    if (c.add_layers > 0) j["add_layers"] = c.add_layers;
    if (c.add_count > 0) j["add_count"] = c.add_count;
    if (c.to_layers > 0) j["to_layers"] = c.to_layers;
    if (c.to_count > 0) j["to_count"] = c.to_count;
    if (c.to_height_m) j["to_height_m"] = *c.to_height_m;
    if (c.add_height_m) j["add_height_m"] = *c.add_height_m;
    if (!c.end.empty()) j["end"] = c.end;
    if (!c.object_type.empty()) j["object_type"] = c.object_type;
    if (!c.source.empty()) j["source"] = c.source;
    if (!c.filter.empty()) j["filter"] = filter_json(c.filter);
    return j;
  }
  json operator()(const Query& q) const {
    json j = {{"op", "QUERY"}, {"ask", to_string(q.ask)}};
    if (q.about) j["about"] = normalized_selection(*q.about);
    if (!q.on.empty()) j["on"] = q.on;
    if (q.layers > 0) j["layers"] = q.layers;
    if (q.count > 0) j["count"] = q.count;
    return j;
  }
  json operator()(const Move& m) const {
    json j = {{"op", "MOVE"}, {"selection", normalized_selection(m.selection)},
              {"magnitude_m", m.magnitude}};
    if (!m.direction.empty()) j["direction"] = m.direction;
    if (!m.toward.empty()) j["toward"] = m.toward;
    if (!m.away_from.empty()) j["away_from"] = m.away_from;
    if (!m.amount.empty()) j["amount"] = m.amount;
    if (!m.frame.empty()) j["frame"] = m.frame;
    return j;
  }
  json operator()(const Rotate& r) const {
    return {{"op", "ROTATE"}, {"selection", normalized_selection(r.selection)},
            {"angle_deg", rad_to_deg(r.angle)}, {"axis", "vertical"},
            {"pivot", r.group_pivot ? "group" : "each"}};
  }
  json operator()(const Align& a) const {
    json j = {{"op", "ALIGN"}, {"selection", normalized_selection(a.selection)}, {"to", a.to}};
    if (!a.of.empty()) j["of"] = a.of;
    return j;
  }
  json operator()(const BuildModel& b) const {
    json j = task_json("BUILD_MODEL", b);
    j.erase("object_type");
    j.erase("objects");
    j.erase("beside");
    if (b.courses > 0) j["courses"] = b.courses;
    if (!b.shifts.empty()) {
      json shifts = json::array();
      for (const auto& s : b.shifts) shifts.push_back({{"direction", s.direction}, {"magnitude_m", s.magnitude}});
      j["shifts"] = shifts;
    }
    j["size_tolerance_m"] = b.size_tolerance;
    return j;
  }
  json operator()(const Arc& a) const {
    json j = task_json("ARC", a);
    j.update({{"layers", a.layers}, {"form", a.wall ? "wall" : "row"},
              {"bond", a.bond == Bond::kStack ? "stack" : "running"}, {"opens", a.opens}});
    if (a.count > 0) j["count"] = a.count;
    if (a.radius_m) j["radius_m"] = *a.radius_m;
    if (a.angle_deg) j["angle_deg"] = *a.angle_deg;
    if (a.joint_gap) j["joint_gap_m"] = *a.joint_gap;
    if (!a.wall) j["gap_m"] = a.gap;
    return j;
  }
  json operator()(const Stepped& s) const {
    json j = task_json("STEPPED", s);
    j.update({{"shape", to_string(s.shape)}, {"joint_gap_m", s.joint_gap}, {"along", along_text(s.along)}});
    if (s.base > 0) j["base"] = s.base;
    if (s.steps > 0) j["steps"] = s.steps;
    if (s.layers > 0) j["layers"] = s.layers;
    if (s.count > 0) j["count"] = s.count;
    if (s.reverse) j["reverse"] = true;
    return j;
  }
  json operator()(const Undo& u) const { return {{"op", "UNDO"}, {"steps", u.steps}}; }
  json operator()(const Reset&) const { return {{"op", "RESET"}}; }
};

Primitive read_primitive(const json& p) {
  const std::string op = p["op"].get<std::string>();
  if (op == "WALL") {
    Wall w;
    read_task(p, w, Anchor::kCenter);
    w.layers = p.value("layers", 0);
    w.per_layer = p.value("per_layer", 0);
    w.height_m = opt_number(p, "height_m");
    w.length_m = opt_number(p, "length_m");
    w.bond = bond_from_string(str(p, "bond", "stack")).value_or(Bond::kStack);
    w.joint_gap = p.value("joint_gap_m", 0.0);
    w.bed_joint = p.value("bed_joint_m", 0.0);
    if (p.contains("corner")) {
      const json& c = p["corner"];
      w.corner = Corner{str(c, "at", "left") == "right", c["return_per_layer"].get<int>()};
    }
    if (p.contains("opening")) {
      const json& o = p["opening"];
      w.opening = Opening{o["width_m"].get<double>(), opt_number(o, "height_m"), opt_number(o, "from_left_m")};
    }
    w.along = str(p, "along", "left_right") == "front_back" ? Along::kFrontBack : Along::kLeftRight;
    return w;
  }
  if (op == "GRID") {
    Grid g;
    read_task(p, g, Anchor::kCenter);
    g.rows = p["rows"].get<int>();
    g.columns = p["columns"].get<int>();
    g.gap = p.value("gap_m", 0.02);
    g.pitch_m = opt_number(p, "pitch_m");
    return g;
  }
  if (op == "LINEAR") {
    Linear l;
    read_task(p, l, Anchor::kLeftEdge, "start");
    l.count = p.value("count", static_cast<int>(l.objects.size()));
    const std::string sp = str(p, "spacing", p.contains("spacing_m") ? "fixed" : p.contains("gap_m") ? "gap" : "even");
    l.spacing_kind = sp == "fixed" ? Spacing::kFixed : sp == "gap" ? Spacing::kGap
                     : sp == "touching" ? Spacing::kTouching : Spacing::kEven;
    l.spacing = p.value("spacing_m", 0.0);
    l.gap = p.value("gap_m", 0.0);
    l.span_full = str(p, "span") == "full";
    l.parallel = str(p, "orientation", "parallel") == "parallel";
    l.along = str(p, "along", "left_right") == "front_back" ? Along::kFrontBack : Along::kLeftRight;
    return l;
  }
  if (op == "STACK") {
    Stack s;
    read_task(p, s, Anchor::kCenter);
    s.count = p.value("count", p.contains("height_m") ? 0 : static_cast<int>(s.objects.size()));
    s.height_m = opt_number(p, "height_m");
    s.bottom = str(p, "bottom");
    s.top = str(p, "top");
    return s;
  }
  if (op == "PLACE") {
    Place pl;
    read_task(p, pl, Anchor::kCenter);
    pl.count = p.value("count", pl.objects.empty() ? 1 : 0);
    pl.on_top_of = str(p, "on_top_of");
    pl.next_to = str(p, "next_to");
    pl.side = str(p, "side");
    pl.gap = opt_number(p, "gap_m");
    pl.on_top_of_placed = read_placed(p, "on_top_of_placed");
    pl.next_to_placed = read_placed(p, "next_to_placed");
    return pl;
  }
  if (op == "MOVE" || op == "OFFSET") {
    Move m;
    m.selection = read_selection(p["selection"]);
    m.direction = str(p, "direction");
    m.toward = str(p, "toward");
    m.away_from = str(p, "away_from");
    m.amount = str(p, "amount");
    m.magnitude = p.contains("magnitude_m") ? p["magnitude_m"].get<double>()
                                            : amount_to_metres(m.amount).value_or(0.0);
    m.frame = str(p, "frame");
    return m;
  }
  if (op == "ROTATE") {
    Rotate r;
    r.selection = read_selection(p["selection"]);
    r.angle = deg_to_rad(p["angle_deg"].get<double>());
    r.group_pivot = str(p, "pivot", "each") == "group";
    return r;
  }
  if (op == "ALIGN") {
    Align a;
    a.selection = read_selection(p["selection"]);
    a.to = p["to"].get<std::string>();
    a.of = str(p, "of");
    return a;
  }
  if (op == "CONTINUE") {
    Continue c;
    c.structure = p["structure"].get<std::string>();
    c.add_layers = p.value("add_layers", 0);
    c.add_count = p.value("add_count", 0);
    c.to_layers = p.value("to_layers", 0);
    c.to_count = p.value("to_count", 0);
    c.to_height_m = opt_number(p, "to_height_m");
    c.add_height_m = opt_number(p, "add_height_m");
    c.end = str(p, "end");
    c.object_type = str(p, "object_type");
    c.source = str(p, "source");
    if (p.contains("filter")) c.filter = read_filter(p["filter"]);
    return c;
  }
  if (op == "QUERY") {
    Query q;
    q.ask = ask_from_string(p["ask"].get<std::string>()).value_or(Ask::kCount);
    if (p.contains("about")) {
      if (p["about"].is_string()) {
        Selection s;
        s.by = Selection::By::kObjects;
        s.objects = {p["about"].get<std::string>()};
        q.about = s;
      } else {
        q.about = read_selection(p["about"]);
      }
    }
    q.on = str(p, "on");
    q.layers = p.value("layers", 0);
    q.count = p.value("count", 0);
    return q;
  }
  if (op == "BUILD_MODEL") {
    BuildModel b;
    read_task(p, b, Anchor::kCenter);
    b.courses = p.value("courses", 0);
    if (p.contains("shifts")) {
      for (const auto& s : p["shifts"]) b.shifts.push_back({s["direction"].get<std::string>(), s["magnitude_m"].get<double>()});
    }
    b.size_tolerance = p.value("size_tolerance_m", 0.005);
    return b;
  }
  if (op == "ARC") {
    Arc a;
    read_task(p, a, Anchor::kCenter);
    a.count = p.value("count", 0);
    a.layers = p.value("layers", 1);
    a.radius_m = opt_number(p, "radius_m");
    a.angle_deg = opt_number(p, "angle_deg");
    a.wall = str(p, "form", "wall") == "wall";
    a.joint_gap = opt_number(p, "joint_gap_m");
    a.gap = p.value("gap_m", 0.02);
    a.bond = str(p, "bond", "stack") == "running" ? Bond::kRunning : Bond::kStack;
    a.opens = str(p, "opens", "backward");
    return a;
  }
  if (op == "STEPPED") {
    Stepped s;
    read_task(p, s, Anchor::kCenter);
    const std::string shape = str(p, "shape", "pyramid");
    s.shape = shape == "stairs" ? StepShape::kStairs : shape == "racked_end" ? StepShape::kRackedEnd : StepShape::kPyramid;
    s.base = p.value("base", 0);
    s.steps = p.value("steps", 0);
    s.layers = p.value("layers", 0);
    s.count = p.value("count", 0);
    s.joint_gap = p.value("joint_gap_m", 0.0);
    s.along = str(p, "along", "left_right") == "front_back" ? Along::kFrontBack : Along::kLeftRight;
    s.reverse = p.value("reverse", false);
    return s;
  }
  if (op == "UNDO") return Undo{p.value("steps", 1)};
  return Reset{};
}

}  // namespace

constexpr std::array<std::pair<Edge, const char*>, 5> kEdges = {{
    {Edge::kLeft, "left"}, {Edge::kRight, "right"}, {Edge::kFront, "front"}, {Edge::kBack, "back"},
    {Edge::kCenter, "center"}}};
constexpr std::array<std::pair<Ask, const char*>, 13> kAsks = {{
    {Ask::kRoomForMore, "room_for_more"}, {Ask::kHeight, "height"}, {Ask::kCount, "count"},
    {Ask::kRemaining, "remaining"}, {Ask::kFits, "fits"}, {Ask::kReach, "reach"}, {Ask::kWhich, "which"},
    {Ask::kColour, "colour"}, {Ask::kSize, "size"}, {Ask::kWhere, "where"}, {Ask::kExists, "exists"},
    {Ask::kContents, "contents"}, {Ask::kLayers, "layers"}}};

std::string to_string(Edge e) {
  for (const auto& [k, v] : kEdges) {
    if (k == e) return v;
  }
  return "center";
}

std::optional<Edge> edge_from_string(std::string_view s) {
  for (const auto& [k, v] : kEdges) {
    if (s == v) return k;
  }
  return std::nullopt;
}

std::string to_string(StepShape s) {
  return s == StepShape::kStairs ? "stairs" : s == StepShape::kRackedEnd ? "racked_end" : "pyramid";
}

std::string to_string(Ask a) {
  for (const auto& [k, v] : kAsks) {
    if (k == a) return v;
  }
  return "count";
}

std::optional<Ask> ask_from_string(std::string_view s) {
  for (const auto& [k, v] : kAsks) {
    if (s == v) return k;
  }
  return std::nullopt;
}

std::string to_string(Anchor a) {
  for (const auto& [k, v] : kAnchors) {
    if (k == a) return v;
  }
  return "center";
}

std::optional<Anchor> anchor_from_string(std::string_view s) {
  for (const auto& [k, v] : kAnchors) {
    if (s == v) return k;
  }
  return std::nullopt;
}

namespace {
constexpr std::pair<Bond, const char*> kBonds[] = {
    {Bond::kStack, "stack"}, {Bond::kRunning, "running"}, {Bond::kEnglish, "english"}, {Bond::kFlemish, "flemish"}};
}  // namespace

std::string to_string(Bond b) {
  for (const auto& [k, v] : kBonds) {
    if (k == b) return v;
  }
  return "stack";
}

std::optional<Bond> bond_from_string(std::string_view s) {
  for (const auto& [k, v] : kBonds) {
    if (s == v) return k;
  }
  return std::nullopt;
}

const std::string& schema_text() {
  static const std::string text(internal::kSchemaText);
  return text;
}

const json& schema() {
  static const json j = json::parse(schema_text());
  return j;
}

std::optional<double> amount_to_metres(std::string_view amount) {
  if (amount == "tiny") return 0.01;
  if (amount == "slightly") return 0.02;
  if (amount == "a_bit") return 0.03;
  if (amount == "somewhat") return 0.05;
  if (amount == "a_lot") return 0.20;
  return std::nullopt;
}

std::optional<Program> parse_program(const json& j, const scene::Scene& scene, Diagnostics& diag) {
  if (!compiled_schema().validate(j, "primitives", diag)) return std::nullopt;
  for (std::size_t i = 0; i < j.size(); ++i) {
    check_semantics(j[i], scene, "primitives[" + std::to_string(i) + "]", diag);
  }
  if (!diag.empty()) return std::nullopt;
  Program prog;
  prog.normalized = json::array();
  for (const auto& p : j) {
    prog.items.push_back(read_primitive(p));
    prog.normalized.push_back(std::visit(Normalizer{}, prog.items.back()));
  }
  return prog;
}

json to_json(const Primitive& p) { return std::visit(Normalizer{}, p); }

json to_json(const std::vector<Primitive>& items) {
  json j = json::array();
  for (const auto& p : items) j.push_back(to_json(p));
  return j;
}

Program make_program(std::vector<Primitive> items) {
  Program prog;
  prog.normalized = to_json(items);
  prog.items = std::move(items);
  return prog;
}

std::string op_name(const Primitive& p) { return operations()[p.index()].name; }

bool is_task(const Primitive& p) {
  return operations()[p.index()].kind == OpKind::kTask;
}

}  // namespace mortar::primitives
