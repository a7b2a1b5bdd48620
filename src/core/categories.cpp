#include "core/categories.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace tango {

const std::vector<std::string>& traversableCategories() {
  // ORN main.py list (docs/reference.md §3.6); ceilings are not traversable here.
  static const std::vector<std::string> k{"floor",  "flooring",     "floor mat", "floor vent", "carpet", "mat",
                                          "rug",    "doormat",      "shower floor", "pavement", "ground", "tiles"};
  return k;
}

const std::vector<std::string>& badGoalCategories() {
  static const std::vector<std::string> k{"ceiling", "ceiling lower"};
  return k;
}

const std::vector<std::string>& goalCategories() {
  static const std::vector<std::string> k{"chair", "sofa", "bed", "toilet", "tv_monitor", "plant", "table"};
  return k;
}

InstanceCategories::InstanceCategories(const std::vector<std::pair<std::uint32_t, std::string>>& table) {
  for (const auto& [id, category] : table) {
    require(id != 0, "instance categories: id 0 (category '{}'): expected ids >= 1 (0 means no instance)", category);
    require(categories_.emplace(id, category).second, "instance categories: id {} listed twice", id);
  }
}

const std::string* InstanceCategories::categoryOf(std::uint32_t id) const {
  const auto it = categories_.find(id);
  return it == categories_.end() ? nullptr : &it->second;
}

std::vector<std::uint32_t> InstanceCategories::idsOf(const std::vector<std::string>& categories) const {
  std::vector<std::uint32_t> ids;
  for (const auto& [id, category] : categories_)
    if (std::find(categories.begin(), categories.end(), category) != categories.end()) ids.push_back(id);
  std::sort(ids.begin(), ids.end());
  return ids;
}

}  // namespace tango
