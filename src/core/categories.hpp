#pragma once
// Object categories: the reference's category lists (docs/reference.md §3.6) and the instance id →
// category table that ground-truth back-ends use instead of the simulator scene, so
// perception, topomap and nav never depend on the simulator.
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

namespace tango {

const std::vector<std::string>& traversableCategories();  // floor, rug, carpet, ...
const std::vector<std::string>& badGoalCategories();      // ceiling, ceiling lower
const std::vector<std::string>& goalCategories();         // chair, sofa, bed, toilet, tv_monitor, plant, table, ...

// Instance id (>= 1, as in instance images) → category. Built from a simulator scene
// (eval::World) or from a robot's own labels.
class InstanceCategories {
 public:
  InstanceCategories() = default;
  // tango::Error on id 0 or an id listed twice.
  explicit InstanceCategories(const std::vector<std::pair<std::uint32_t, std::string>>& table);

  // nullptr if the id is unknown.
  const std::string* categoryOf(std::uint32_t id) const;
  // Ids whose category is in `categories`, ascending.
  std::vector<std::uint32_t> idsOf(const std::vector<std::string>& categories) const;
  std::size_t size() const { return categories_.size(); }
  bool empty() const { return categories_.empty(); }

 private:
  std::unordered_map<std::uint32_t, std::string> categories_;
};

}  // namespace tango
