#pragma once
// The steps of one turn in an order the robot can follow (issue 9: sequences, "E on A and A on F").
#include <nlohmann/json.hpp>

namespace mortar::interpret::internal {

// "Put E on A and A on F": said in that order, A could not be picked up once E lies on it. A step
// that moves an object an earlier step of the same turn puts something on goes before that step,
// so every object is moved before anything is stacked on it; the objects end where the words say.
void in_workable_order(nlohmann::json& prog);

}  // namespace mortar::interpret::internal
