#include "eval/episode_result.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/error.hpp"

namespace tango::eval {
namespace {

EpisodeResult sample() {
  EpisodeResult r;
  r.key = {"house0000_ep00", "tango", "no-gt", "hard", "teach", 500};
  r.perception = "classical";
  r.start_image = "unknown";
  r.outcome = Outcome::kSuccess;
  r.steps = 87;
  r.lost_fraction = 0.25;
  return r;
}

TEST(EpisodeResult, JsonRoundTripKeepsTheStartImage) {
  const EpisodeResult back = episodeResultFromJson(toJson(sample()));
  EXPECT_EQ(back.key, sample().key);
  EXPECT_EQ(back.start_image, "unknown");
  EXPECT_EQ(back.steps, 87);
  EXPECT_DOUBLE_EQ(back.lost_fraction, 0.25);
}

TEST(EpisodeResult, LinesWrittenBeforeTheStartImageFieldReadAsKnown) {
  nlohmann::json j = toJson(sample());
  j.erase("start_image");
  EXPECT_EQ(episodeResultFromJson(j).start_image, "known");
  j["start_image"] = 3;
  EXPECT_THROW(episodeResultFromJson(j), Error);
}

}  // namespace
}  // namespace tango::eval
