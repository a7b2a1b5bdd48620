#include "eval/record_selection.hpp"

#include <algorithm>
#include <charconv>

#include "core/error.hpp"
#include "eval/run_selection.hpp"

namespace tango::eval {

bool RecordSelection::recordsUpfront(const std::string& episode_id, int rank) const {
  return rank < first_episodes || std::find(episodes.begin(), episodes.end(), episode_id) != episodes.end();
}

RecordSelection parseRecordSelection(const std::string& text) {
  require(!text.empty(), "--record '': expected failures, ID,ID,... or a number of episodes");
  RecordSelection r;
  if (text == "failures") {
    r.failures = true;
    return r;
  }
  int n = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), n);
  if (ec == std::errc() && end == text.data() + text.size()) {
    require(n >= 0, "--record {}: expected a number of episodes >= 0", text);
    r.first_episodes = n;
    return r;
  }
  r.episodes = parseEpisodeList(text);  // the same ID,... syntax as --episodes
  return r;
}

RecordSelection recordSelectionOf(const EvalConfig& config) {
  return {config.record_episodes, config.record_ids, config.record_failures};
}

}  // namespace tango::eval
