#pragma once
// Settings of the localiser (localizer.hpp) and its temporal filter over the teach index
// (index_filter.hpp). Defaults: the reference's window (docs/reference.md §8.1) and what
// docs/topomap.md measures for place recognition and the filter.
#include "core/config_key.hpp"
#include "core/enum_names.hpp"

namespace tango::topomap {

// The temporal filter over the teach index (index_filter.hpp).
enum class IndexFilterKind {
  kBayes,  // a belief over the teach images with a motion prior
  kVote,   // the reference's mode over the last history_size matched images
};
// What one image's matches weigh in the bayes filter.
enum class FilterEvidence {
  kVotes,     // the keypoint matches its matched segments share
  kSegments,  // the matched query segments (images behind see them all, so it lags)
};
const EnumNames<IndexFilterKind>& enumNames(IndexFilterKind);
const EnumNames<FilterEvidence>& enumNames(FilterEvidence);

struct LocalizerConfig {
  int loc_radius = 4;       // window diameter = 2·loc_radius images (docs/reference.md §8.1)
  int reloc_rad_add = 2;    // each relocalisation grows the radius by this
  int reloc_rad_max = 15;   // ... up to this radius
  int subsample_ref = 1;    // stride over the window's images
  int min_num_matches = 0;  // lost ⇔ matched pairs <= this
  int history_size = 8;     // vote filter: steps of matched nodes in the mode vote
  // Place recognition (place_index.hpp), when the map has it: with an unknown start and when
  // the window search is lost, the most similar map images are verified by segment matching.
  int place_candidates = 5;     // images verified per global search (0 = place recognition off)
  int place_min_matches = 2;    // a candidate is verified with at least this many segment matches
  // Frame-to-frame tracking: when the map search is lost, the view's segments that match the
  // previous view's inherit its segments' map nodes, for at most this many steps after the
  // map last matched (0 = off, the reference; docs/results.md, "Frame-to-frame tracking").
  int track_steps = 30;
  // Temporal filter over the teach index (index_filter.hpp).
  IndexFilterKind filter = IndexFilterKind::kBayes;
  int motion_backward_images = 1;  // bayes: the estimate may move back this many images per step
  int motion_forward_images = 2;   // bayes: ... and forward this many
  double motion_stay = 0.7;        // bayes: probability of staying at the same image in one step
  double motion_backward = 0.1;    // bayes: probability of moving back (forward gets the rest)
  FilterEvidence evidence = FilterEvidence::kVotes;  // bayes: what an image's matches weigh
  double match_weight = 0.05;      // bayes: log-likelihood added per vote (or per matched segment); docs/results.md
  double uniform_mixing = 0.01;    // bayes: belief mixed with uniform each step (recovers from a wrong peak)
  void validate(const ConfigKey& key = {}) const;
  template <class V>
  void visit(V&& v) {
    v("loc_radius", loc_radius, "localisation window radius, images");
    v("reloc_rad_add", reloc_rad_add, "radius added per relocalisation attempt, images");
    v("reloc_rad_max", reloc_rad_max, "largest relocalisation radius, images");
    v("subsample_ref", subsample_ref, "stride over the window's images");
    v("min_num_matches", min_num_matches, "lost when matched pairs <= this");
    v("history_size", history_size, "vote filter: steps of matched nodes voting for the image");
    v("place_candidates", place_candidates, "map images verified per place-recognition search (0 = off)");
    v("place_min_matches", place_min_matches, "segment matches that verify a place candidate");
    v("track_steps", track_steps, "lost in the map: inherit nodes from the previous view for at most this many steps (0 = off)");
    v("filter", filter, "temporal filter over the teach index (vote: the reference's mode over history_size steps)");
    v("motion_backward_images", motion_backward_images, "bayes: largest move back per step, images");
    v("motion_forward_images", motion_forward_images, "bayes: largest move forward per step, images");
    v("motion_stay", motion_stay, "bayes: probability of staying at the image");
    v("motion_backward", motion_backward, "bayes: probability of moving back");
    v("evidence", evidence, "bayes: what weighs an image's matches: votes (their shared keypoint matches) or segments (matched query segments)");
    v("match_weight", match_weight, "bayes: log-likelihood per matched segment (or vote)");
    v("uniform_mixing", uniform_mixing, "bayes: uniform share mixed into the belief per step");
  }
};

}  // namespace tango::topomap
