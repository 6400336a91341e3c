#include "refine_repeat.hpp"

namespace mortar::interpret::internal {

bool repeats_last_change(const Analysis& a) {
  return a.has("more") || a.has("again") || a.has("further") || a.has_raw("another") || a.has_seq("as far") ||
         a.has_seq("as much") || a.has_seq("same distance") || a.has_seq("once more");
}

double repeat_factor(const Analysis& a) {
  const bool far = a.has_seq("as far") || a.has_seq("as much") || a.has_raw("distance") || a.has_raw("that");
  if (a.has_raw("twice") || a.has_raw("double")) return 2.0;
  if (a.has_raw("thrice") || a.has_seq("three times")) return 3.0;
  if (a.has_raw("half") && far) return 0.5;
  return 1.0;
}

}  // namespace mortar::interpret::internal
