#include "size_words.hpp"

#include <algorithm>

namespace mortar::interpret::internal {

std::optional<SizeWord> size_word(std::string_view raw) {
  static const std::vector<std::pair<std::string_view, SizeWord>> kWords = {
      {"small", SizeWord::kSmall},       {"smaller", SizeWord::kSmall},     {"little", SizeWord::kSmall},
      {"tiny", SizeWord::kSmall},        {"mini", SizeWord::kSmall},        {"wee", SizeWord::kSmall},
      {"smallest", SizeWord::kSmallest}, {"tiniest", SizeWord::kSmallest},  {"big", SizeWord::kBig},
      {"bigger", SizeWord::kBig},        {"large", SizeWord::kBig},         {"larger", SizeWord::kBig},
      {"huge", SizeWord::kBig},          {"giant", SizeWord::kBig},         {"chunky", SizeWord::kBig},
      {"biggest", SizeWord::kBiggest},   {"largest", SizeWord::kBiggest},
  };
  for (const auto& [w, s] : kWords) {
    if (w == raw) return s;
  }
  return std::nullopt;
}

namespace {

double volume(const scene::Scene& scene, const std::string& name) {
  const auto* o = scene.find(name);
  return o ? o->size.x() * o->size.y() * o->size.z() : 0.0;
}

}  // namespace

std::vector<std::string> pick_by_size(const scene::Scene& scene, const std::vector<std::string>& names,
                                      SizeWord size, int count) {
  if (names.size() < 2) return names;
  std::vector<double> vols;
  for (const auto& n : names) vols.push_back(volume(scene, n));
  std::vector<double> sorted = vols;
  std::sort(sorted.begin(), sorted.end());
  if (size == SizeWord::kSmallest || size == SizeWord::kBiggest) {
    std::vector<std::string> order = names;
    std::stable_sort(order.begin(), order.end(), [&](const std::string& a, const std::string& b) {
      return size == SizeWord::kSmallest ? volume(scene, a) < volume(scene, b) : volume(scene, a) > volume(scene, b);
    });
    order.resize(static_cast<std::size_t>(std::clamp(count, 1, static_cast<int>(order.size()))));
    std::vector<std::string> out;  // scene order
    for (const auto& n : names) {
      if (std::find(order.begin(), order.end(), n) != order.end()) out.push_back(n);
    }
    return out;
  }
  // the widest gap between neighbouring volumes (as a ratio); under 1.3 times they are one size
  double best = 1.3, cut = 0.0;
  for (std::size_t k = 1; k < sorted.size(); ++k) {
    const double ratio = sorted[k - 1] > 0 ? sorted[k] / sorted[k - 1] : 0.0;
    if (ratio > best) best = ratio, cut = (sorted[k] + sorted[k - 1]) / 2;
  }
  if (cut == 0.0) return names;
  std::vector<std::string> out;
  for (std::size_t k = 0; k < names.size(); ++k) {
    if ((size == SizeWord::kSmall) == (vols[k] < cut)) out.push_back(names[k]);
  }
  return out;
}

}  // namespace mortar::interpret::internal
