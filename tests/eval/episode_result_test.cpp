#include "eval/episode_result.hpp"

#include <gtest/gtest.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "results_test_util.hpp"

namespace tango::eval {
namespace {

EpisodeResult sample() {
  EpisodeResult r;
  r.key = test::runKey("house0000_ep00", "tango", "no-gt", "hard", "teach", 500);
  r.perception = perception::Backend::kClassical;
  r.start_image = StartImage::kUnknown;
  r.outcome = Outcome::kSuccess;
  r.steps = 87;
  r.lost_fraction = 0.25;
  r.tracked_fraction = 0.125;
  r.localized_fraction = 0.625;
  return r;
}

TEST(EpisodeResult, JsonRoundTripKeepsTheStartImage) {
  const EpisodeResult back = episodeResultFromJson(toJson(sample()));
  EXPECT_EQ(back.key, sample().key);
  EXPECT_EQ(back.start_image, StartImage::kUnknown);
  EXPECT_EQ(back.perception, perception::Backend::kClassical);
  EXPECT_EQ(back.steps, 87);
  EXPECT_DOUBLE_EQ(back.lost_fraction, 0.25);
  EXPECT_DOUBLE_EQ(back.tracked_fraction, 0.125);
  EXPECT_DOUBLE_EQ(back.localized_fraction, 0.625);
  nlohmann::json old = toJson(sample());  // written before the field existed
  old.erase("localized_fraction");
  EXPECT_DOUBLE_EQ(episodeResultFromJson(old).localized_fraction, 0.0);
}

TEST(EpisodeResult, LinesWrittenBeforeTheStartImageFieldReadAsKnown) {
  nlohmann::json j = toJson(sample());
  j.erase("start_image");
  EXPECT_EQ(episodeResultFromJson(j).start_image, StartImage::kKnown);
  j["start_image"] = 3;
  EXPECT_THROW(episodeResultFromJson(j), Error);
  j["start_image"] = "guessed";
  EXPECT_THROW(episodeResultFromJson(j), Error);
}

TEST(EpisodeResult, UnknownModeNamesInALineAreRefusedNamingTheField) {
  for (const char* field : {"controller", "goal_source", "difficulty", "goals", "perception"}) {
    nlohmann::json j = toJson(sample());
    j[field] = "bogus";
    try {
      episodeResultFromJson(j);
      ADD_FAILURE() << field << ": expected tango::Error";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(fmt::format("'{}' = 'bogus': expected one of", field)), std::string::npos)
          << e.what();
    }
  }
  nlohmann::json j = toJson(sample());
  j["goal_source"] = "topological";  // the Navigator's alias reads as no-gt
  EXPECT_EQ(episodeResultFromJson(j).key.goal_source, nav::GoalSourceKind::kTopological);
  EXPECT_EQ(toJson(episodeResultFromJson(j))["goal_source"], "no-gt");
}

}  // namespace
}  // namespace tango::eval
