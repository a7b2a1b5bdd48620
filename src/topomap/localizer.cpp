#include "topomap/localizer.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace tango::topomap {

const EnumNames<IndexFilterKind>& enumNames(IndexFilterKind) {
  static const EnumNames<IndexFilterKind> k("localizer filter",
                                            {{IndexFilterKind::kBayes, "bayes"}, {IndexFilterKind::kVote, "vote"}});
  return k;
}

const EnumNames<FilterEvidence>& enumNames(FilterEvidence) {
  static const EnumNames<FilterEvidence> k("localizer evidence",
                                           {{FilterEvidence::kVotes, "votes"}, {FilterEvidence::kSegments, "segments"}});
  return k;
}

void LocalizerConfig::validate(const ConfigKey& key) const {
  require(loc_radius >= 1, "{} = {}: expected >= 1", key("loc_radius"), loc_radius);
  require(reloc_rad_add >= 0, "{} = {}: expected >= 0", key("reloc_rad_add"), reloc_rad_add);
  require(reloc_rad_max >= loc_radius, "{} = {}: expected >= {} ({})", key("reloc_rad_max"), reloc_rad_max,
          key("loc_radius"), loc_radius);
  require(subsample_ref >= 1, "{} = {}: expected >= 1", key("subsample_ref"), subsample_ref);
  require(min_num_matches >= 0, "{} = {}: expected >= 0", key("min_num_matches"), min_num_matches);
  require(place_candidates >= 0 && place_candidates <= 1000, "{} = {}: expected in [0, 1000]", key("place_candidates"),
          place_candidates);
  require(place_min_matches >= 1, "{} = {}: expected >= 1", key("place_min_matches"), place_min_matches);
  require(track_steps >= 0 && track_steps <= 1000, "{} = {}: expected in [0, 1000]", key("track_steps"), track_steps);
  require(history_size >= 1, "{} = {}: expected >= 1", key("history_size"), history_size);
  require(motion_backward_images >= 0 && motion_backward_images <= 100,
          "{} = {}: expected in [0, 100]", key("motion_backward_images"), motion_backward_images);
  require(motion_forward_images >= 0 && motion_forward_images <= 100,
          "{} = {}: expected in [0, 100]", key("motion_forward_images"), motion_forward_images);
  require(std::isfinite(motion_stay) && motion_stay >= 0 && motion_stay <= 1,
          "{} = {}: expected in [0, 1]", key("motion_stay"), motion_stay);
  require(std::isfinite(motion_backward) && motion_backward >= 0 && motion_stay + motion_backward <= 1,
          "{} = {}: expected in [0, 1 - {}]", key("motion_backward"), motion_backward, key("motion_stay"));
  require(motion_backward == 0 || motion_backward_images > 0,
          "{} = {}: expected 0 when {} = 0", key("motion_backward"), motion_backward,
          key("motion_backward_images"));
  require(motion_stay + motion_backward == 1 || motion_forward_images > 0,
          "{} = 0: expected {} + {} = 1", key("motion_forward_images"), key("motion_stay"),
          key("motion_backward"));
  require(std::isfinite(match_weight) && match_weight > 0 && match_weight <= 50,
          "{} = {}: expected in (0, 50]", key("match_weight"), match_weight);
  require(std::isfinite(uniform_mixing) && uniform_mixing >= 0 && uniform_mixing < 1,
          "{} = {}: expected in [0, 1)", key("uniform_mixing"), uniform_mixing);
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

MapLocalizationData prepareLocalization(const TopoMap& map, const perception::SegmentMatcher& matcher) {
  MapLocalizationData data;
  data.features = extractMapFeatures(map, matcher);
  data.places = makePlaceIndex(map, data.features);
  return data;
}

// One step's query and what it matched so far.
struct Localizer::Search {
  const Observation& obs;
  std::shared_ptr<const perception::FrameFeatures> query;  // kept by the track
  const perception::Segments& segments;
  std::vector<NodeMatch> matches;
};

Localizer::Localizer(const TopoMap& map, const perception::SegmentMatcher& matcher,
                     std::vector<std::shared_ptr<const perception::FrameFeatures>> map_features, int goal_image,
                     const LocalizerConfig& config, std::optional<int> start_image,
                     std::shared_ptr<const PlaceIndex> places)
    : map_(&map), matcher_(&matcher), features_(std::move(map_features)), goal_image_(goal_image), config_(config),
      places_(std::move(places)) {
  config_.validate();
  const int n = map.imageCount();
  require(static_cast<int>(features_.size()) == n, "localizer: {} map features for {} images", features_.size(), n);
  for (const auto& f : features_) require(f != nullptr, "localizer: missing map image features");
  require(goal_image >= 0 && goal_image < n, "localizer: goal image {} outside 0..{}", goal_image, n - 1);
  require(!places_ || places_->imageCount() == n, "localizer: place index of {} images for a map of {}",
          places_ ? places_->imageCount() : 0, n);
  filter_ = makeIndexFilter(config_, goal_image + 1);
  if (start_image) {
    require(*start_image >= 0 && *start_image < n, "localizer: start image {} outside 0..{}", *start_image, n - 1);
    filter_->reset(std::min(*start_image, goal_image));
    started_ = true;
  }
  counts_.assign(static_cast<std::size_t>(goal_image + 1), 0);
  searched_.assign(static_cast<std::size_t>(n), 0);
}

LocalizeResult Localizer::localize(const Observation& query, const perception::Segments& segments) {
  return localize(query, matcher_->extract(query, segments), segments);
}

LocalizeResult Localizer::localize(std::shared_ptr<const perception::FrameFeatures> query,
                                   const perception::Segments& segments) {
  return localize(Observation{}, std::move(query), segments);
}

void Localizer::matchWindow(Search& s, int begin, int end) {
  for (int i = begin; i < end; i += config_.subsample_ref) {
    if (searched_[i]) continue;
    searched_[i] = 1;
    const int first = map_->graph.firstNode(i);
    // match_area = False for localisation (docs/reference.md §6.2, goal_gen.match_area).
    for (const auto& m : matcher_->match(*s.query, s.segments, *features_[i], map_->segments[i], false)) {
      if (m.target < 0 || m.target >= map_->graph.nodeCountOf(i)) continue;
      s.matches.push_back({m.source, first + m.target, m.votes});
      ++counts_[i];
    }
  }
}

bool Localizer::placeSearch(Search& s, LocalizeResult& result) {
  if (!places_ || config_.place_candidates == 0) return false;
  result.place_search = true;
  const std::vector<float> descriptor = places_->describe(s.obs, *s.query);
  if (std::all_of(descriptor.begin(), descriptor.end(), [](float x) { return x == 0.f; })) return false;
  const auto candidates = places_->rank(descriptor, config_.place_candidates, goal_image_ + 1);
  for (const auto& c : candidates) matchWindow(s, c.image, c.image + 1);
  // The verified candidate with the most matches (the more similar one on ties).
  int best = -1;
  for (const auto& c : candidates)
    if (counts_[c.image] >= config_.place_min_matches && (best < 0 || counts_[c.image] > counts_[best]))
      best = c.image;
  // Matches far from the best candidate (or of unverified ones) are most likely wrong.
  std::size_t kept = 0;
  for (std::size_t k = 0; k < s.matches.size(); ++k) {
    const int image = map_->graph.node(s.matches[k].node).image;
    if (best < 0 || std::abs(image - best) > config_.loc_radius) {
      --counts_[image];
      continue;
    }
    s.matches[kept++] = s.matches[k];
  }
  s.matches.resize(kept);
  if (best < 0 || static_cast<int>(kept) <= config_.min_num_matches) return false;
  filter_->reset(best);
  return true;
}

void Localizer::windowSearch(Search& s, LocalizeResult& result) {
  const int ub_cap = goal_image_ + 1;
  const int estimate = filter_->estimate();
  auto window = [&](int diameter, int& lb, int& ub) {
    lb = std::max(0, estimate - diameter / 2);
    ub = std::min(lb + diameter, ub_cap);
  };
  int lb = 0, ub = 0;
  window(2 * config_.loc_radius, lb, ub);
  matchWindow(s, lb, ub);
  result.status = LocalizeStatus::kLocalized;
  result.window_begin = lb;
  result.window_end = ub;
  const auto lost = [&] { return static_cast<int>(s.matches.size()) <= config_.min_num_matches; };
  if (!lost()) return;
  // Lost in the window: place recognition over the whole map first.
  if (placeSearch(s, result)) {
    result.status = LocalizeStatus::kRelocalized;
    result.window_begin = 0;
    result.window_end = ub_cap;
    return;
  }
  // Relocalisation (docs/reference.md §8.2 step 6, with the reference's crash fixed, §18.13): widen
  // until matched, the window stops growing, or the radius limit is reached.
  int diameter = 2 * config_.loc_radius;
  while (lost() && diameter < 2 * config_.reloc_rad_max && config_.reloc_rad_add > 0) {
    diameter = std::min(diameter + 2 * config_.reloc_rad_add, 2 * config_.reloc_rad_max);
    int nlb, nub;
    window(diameter, nlb, nub);
    if (nlb == lb && nub == ub) break;
    lb = nlb, ub = nub;
    matchWindow(s, lb, ub);
    result.status = LocalizeStatus::kRelocalized;
  }
  result.window_begin = lb;
  result.window_end = ub;
  if (!lost()) filter_->relocalize(static_cast<int>(std::max_element(counts_.begin(), counts_.end()) - counts_.begin()));
}

bool Localizer::trackSearch(const Search& s, LocalizeResult& result) {
  if (!track_ || track_->age >= config_.track_steps) return false;
  // match_area as in mapping: neighbouring views see an object at about the same size.
  // A segment inherits every node of its match (the goal mask takes the cheapest).
  std::vector<NodeMatch> inherited;
  for (const auto& m : matcher_->match(*s.query, s.segments, *track_->features, track_->segments, true))
    for (const auto& t : track_->matches)
      if (t.query_segment == m.target) inherited.push_back({m.source, t.node, t.votes});
  if (static_cast<int>(inherited.size()) <= config_.min_num_matches) return false;
  result.status = LocalizeStatus::kTracked;
  result.matches = std::move(inherited);
  return true;
}

LocalizeResult Localizer::localize(const Observation& obs, std::shared_ptr<const perception::FrameFeatures> features,
                                   const perception::Segments& segments) {
  LocalizeResult result = matchAndFilter(obs, std::move(features), segments);
  result.confidence = estimateConfidence(*filter_);
  return result;
}

LocalizeResult Localizer::matchAndFilter(const Observation& obs,
                                         std::shared_ptr<const perception::FrameFeatures> features,
                                         const perception::Segments& segments) {
  require(features != nullptr, "localizer: no query features");
  LocalizeResult result;
  result.image = filter_->estimate();
  if (segments.empty()) {  // docs/reference.md §8.2 step 7: the reference leaves None and crashes later
    result.status = LocalizeStatus::kNoSegments;
    if (track_) ++track_->age;
    return result;
  }
  std::fill(searched_.begin(), searched_.end(), 0);
  std::fill(counts_.begin(), counts_.end(), 0);
  Search s{obs, std::move(features), segments, {}};
  const int ub_cap = goal_image_ + 1;
  if (started_) {
    windowSearch(s, result);
  } else {
    // Unknown start: place recognition; the whole map when there is none, or on the first
    // step when it verified nothing.
    result.status = LocalizeStatus::kLocalized;
    result.window_begin = 0;
    result.window_end = ub_cap;
    if (!placeSearch(s, result) && (first_step_ || !places_)) {
      matchWindow(s, 0, ub_cap);
      if (static_cast<int>(s.matches.size()) > config_.min_num_matches) filter_->clear();
    }
    first_step_ = false;
  }
  if (static_cast<int>(s.matches.size()) <= config_.min_num_matches) {
    std::fill(counts_.begin(), counts_.end(), 0);
    if (started_) filter_->step(counts_);  // the motion prior still applies; tracking adds no evidence
    result.image = filter_->estimate();
    if (trackSearch(s, result)) {
      track_ = Track{s.query, s.segments, result.matches, track_->age + 1};
    } else {
      result.status = LocalizeStatus::kLost;
      if (track_) ++track_->age;
    }
    return result;
  }
  started_ = true;
  // The filter's evidence per image: matched segments, or their votes (bayes, evidence = votes).
  const bool votes = config_.filter == IndexFilterKind::kBayes && config_.evidence == FilterEvidence::kVotes;
  std::fill(counts_.begin(), counts_.end(), 0);
  for (const NodeMatch& m : s.matches) counts_[map_->graph.node(m.node).image] += votes ? m.votes : 1;
  result.image = filter_->step(counts_);
  result.matches = std::move(s.matches);
  if (config_.track_steps > 0) track_ = Track{s.query, s.segments, result.matches, 0};  // off: no per-step copy
  return result;
}

}  // namespace tango::topomap
