#include "topomap/localizer.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace tango::topomap {

void LocalizerConfig::validate(const ConfigKey& key) const {
  require(loc_radius >= 1, "{} = {}: expected >= 1", key("loc_radius"), loc_radius);
  require(reloc_rad_add >= 0, "{} = {}: expected >= 0", key("reloc_rad_add"), reloc_rad_add);
  require(reloc_rad_max >= loc_radius, "{} = {}: expected >= {} ({})", key("reloc_rad_max"), reloc_rad_max,
          key("loc_radius"), loc_radius);
  require(subsample_ref >= 1, "{} = {}: expected >= 1", key("subsample_ref"), subsample_ref);
  require(min_num_matches >= 0, "{} = {}: expected >= 0", key("min_num_matches"), min_num_matches);
  require(history_size >= 1, "{} = {}: expected >= 1", key("history_size"), history_size);
}

std::vector<std::shared_ptr<const perception::FrameFeatures>> extractMapFeatures(
    const TopoMap& map, const perception::SegmentMatcher& matcher) {
  std::vector<std::shared_ptr<const perception::FrameFeatures>> out;
  out.reserve(static_cast<std::size_t>(map.imageCount()));
  for (int i = 0; i < map.imageCount(); ++i) {
    Observation obs;
    if (!map.images.empty()) obs.rgb = map.images[i];
    out.push_back(matcher.extract(obs, map.segments[i]));
  }
  return out;
}

Localizer::Localizer(const TopoMap& map, const perception::SegmentMatcher& matcher,
                     std::vector<std::shared_ptr<const perception::FrameFeatures>> map_features, int goal_image,
                     const LocalizerConfig& config, std::optional<int> start_image)
    : map_(&map), matcher_(&matcher), features_(std::move(map_features)), goal_image_(goal_image), config_(config) {
  config_.validate();
  const int n = map.imageCount();
  require(static_cast<int>(features_.size()) == n, "localizer: {} map features for {} images", features_.size(), n);
  for (const auto& f : features_) require(f != nullptr, "localizer: missing map image features");
  require(goal_image >= 0 && goal_image < n, "localizer: goal image {} outside 0..{}", goal_image, n - 1);
  if (start_image) {
    require(*start_image >= 0 && *start_image < n, "localizer: start image {} outside 0..{}", *start_image, n - 1);
    estimate_ = std::min(*start_image, goal_image);
  } else {
    search_all_ = true;
  }
  votes_.assign(static_cast<std::size_t>(n), 0);
  searched_.assign(static_cast<std::size_t>(n), 0);
}

LocalizeResult Localizer::localize(const Observation& query, const perception::Segments& segments) {
  return localize(*matcher_->extract(query, segments), segments);
}

void Localizer::matchWindow(const perception::FrameFeatures& query, const perception::Segments& segments, int begin,
                            int end, std::vector<NodeMatch>& out) {
  for (int i = begin; i < end; i += config_.subsample_ref) {
    if (searched_[i]) continue;
    searched_[i] = 1;
    const int first = map_->graph.firstNode(i);
    // match_area = False for localisation (docs/reference.md §6.2, goal_gen.match_area).
    for (const auto& m : matcher_->match(query, segments, *features_[i], map_->segments[i], false))
      if (m.target >= 0 && m.target < map_->graph.nodeCountOf(i)) out.push_back({m.source, first + m.target});
  }
}

LocalizeResult Localizer::localize(const perception::FrameFeatures& query, const perception::Segments& segments) {
  LocalizeResult result;
  result.image = estimate_;
  if (segments.empty()) {  // docs/reference.md §8.2 step 7: the reference leaves None and crashes later
    result.status = LocalizeStatus::kNoSegments;
    return result;
  }
  std::fill(searched_.begin(), searched_.end(), 0);
  const int ub_cap = goal_image_ + 1;
  auto window = [&](int diameter, int& lb, int& ub) {
    lb = std::max(0, estimate_ - diameter / 2);
    ub = std::min(lb + diameter, ub_cap);
  };
  int lb = 0, ub = ub_cap;
  if (!search_all_) window(2 * config_.loc_radius, lb, ub);
  matchWindow(query, segments, lb, ub, result.matches);
  result.status = LocalizeStatus::kLocalized;
  // Relocalisation (docs/reference.md §8.2 step 6, with the reference's crash fixed, §18.13): widen
  // until matched, the window stops growing, or the radius limit is reached.
  int diameter = 2 * config_.loc_radius;
  while (static_cast<int>(result.matches.size()) <= config_.min_num_matches && !search_all_ &&
         diameter < 2 * config_.reloc_rad_max && config_.reloc_rad_add > 0) {
    diameter = std::min(diameter + 2 * config_.reloc_rad_add, 2 * config_.reloc_rad_max);
    int nlb, nub;
    window(diameter, nlb, nub);
    if (nlb == lb && nub == ub) break;
    lb = nlb, ub = nub;
    matchWindow(query, segments, lb, ub, result.matches);
    result.status = LocalizeStatus::kRelocalized;
  }
  result.window_begin = lb;
  result.window_end = ub;
  if (static_cast<int>(result.matches.size()) <= config_.min_num_matches) {
    result.status = LocalizeStatus::kLost;
    result.matches.clear();
    return result;
  }
  search_all_ = false;
  std::vector<int> nodes;
  nodes.reserve(result.matches.size());
  for (const auto& m : result.matches) nodes.push_back(m.node);
  history_.push_back(std::move(nodes));
  while (static_cast<int>(history_.size()) > config_.history_size) history_.pop_front();
  // Mode of the matched nodes' images over the history; smallest image on ties.
  std::fill(votes_.begin(), votes_.end(), 0);
  for (const auto& step : history_)
    for (int node : step) ++votes_[map_->graph.node(node).image];
  estimate_ = static_cast<int>(std::max_element(votes_.begin(), votes_.end()) - votes_.begin());
  result.image = estimate_;
  return result;
}

}  // namespace tango::topomap
