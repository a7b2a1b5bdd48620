#include "eval/provenance_check.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "test_util.hpp"

namespace tango::eval {
namespace {

EpisodeResult resultOf(const std::string& commit, const std::string& config_hash) {
  EpisodeResult r;
  r.provenance = {"0.1.0", commit, config_hash, "00000000000000aa", {"gt", "gt", "sensor", "gt"}};
  return r;
}

TEST(ProvenanceCheck, NamesTheFirstDifference) {
  EXPECT_NO_THROW(requireOneProvenance({resultOf("abc1234", "1"), resultOf("abc1234", "1")}, {"a", "b"}));
  EXPECT_NO_THROW(requireOneProvenance(std::vector<EpisodeResult>{}, {}));
  const std::string commits =
      test::errorMessage([] { requireOneProvenance({resultOf("abc1234", "1"), resultOf("def5678", "2")}, {"a", "b"}); });
  EXPECT_NE(commits.find("git commits: a (abc1234) and b (def5678)"), std::string::npos) << commits;
  const std::string configs =
      test::errorMessage([] { requireOneProvenance({resultOf("abc1234", "1"), resultOf("abc1234", "2")}, {"a", "b"}); });
  EXPECT_NE(configs.find("config_hash"), std::string::npos) << configs;
  EXPECT_THROW(requireOneProvenance({resultOf("abc1234", "1")}, {}), Error);  // origins must match
}

TEST(ProvenanceCheck, ResumingWithAnotherBuildIsRefused) {
  const std::vector<EpisodeResult> stored{resultOf("abc1234", "1")};
  EXPECT_NO_THROW(requireResumable(stored, resultOf("abc1234", "1").provenance, "out"));
  EXPECT_NO_THROW(requireResumable({}, resultOf("def5678", "1").provenance, "out"));  // nothing stored yet
  const std::string msg =
      test::errorMessage([&] { requireResumable(stored, resultOf("def5678", "1").provenance, "out"); });
  EXPECT_NE(msg.find("'out' (its results) (abc1234) and this evaluation (def5678)"), std::string::npos) << msg;
}

}  // namespace
}  // namespace tango::eval
