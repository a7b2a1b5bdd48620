#include "control/control_io.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "control/tango_controller.hpp"
#include "control/test_scene.hpp"
#include "core/error.hpp"
#include "core/npy.hpp"
#include "test_util.hpp"

namespace tango::control {
namespace {

TEST(LoadControlArray, ConvertsEachFormatToTheControllerTypes) {
  const auto dir = tango::test::tempDir("arrays");
  cv::Mat mm(4, 5, CV_16UC1, cv::Scalar(1500));
  cv::imwrite((dir / "depth.png").string(), mm);
  const cv::Mat d = loadControlArray(dir / "depth.png", ArrayKind::kDepth);
  EXPECT_EQ(d.type(), CV_32FC1);
  EXPECT_FLOAT_EQ(d.at<float>(2, 3), 1.5f);  // millimetres → metres

  cv::Mat f64(4, 5, CV_64FC1, cv::Scalar(2.25));
  writeNpy(dir / "depth.npy", f64);
  EXPECT_FLOAT_EQ(loadControlArray(dir / "depth.npy", ArrayKind::kDepth).at<float>(0, 0), 2.25f);

  cv::Mat tiff(4, 5, CV_32FC1, cv::Scalar(3.5f));
  cv::imwrite((dir / "depth.tiff").string(), tiff);
  EXPECT_FLOAT_EQ(loadControlArray(dir / "depth.tiff", ArrayKind::kDepth).at<float>(1, 1), 3.5f);

  cv::Mat t(4, 5, CV_8UC1, cv::Scalar(0));
  t.at<std::uint8_t>(1, 2) = 255;
  cv::imwrite((dir / "trav.png").string(), t);
  const cv::Mat tr = loadControlArray(dir / "trav.png", ArrayKind::kTraversable);
  EXPECT_EQ(tr.type(), CV_8UC1);
  EXPECT_EQ(tr.at<std::uint8_t>(1, 2), 1);
  EXPECT_EQ(cv::countNonZero(tr), 1);

  cv::Mat g(4, 5, CV_32SC1, cv::Scalar(99));
  writeNpy(dir / "goal.npy", g);
  const cv::Mat gm = loadControlArray(dir / "goal.npy", ArrayKind::kGoalMask);
  EXPECT_EQ(gm.type(), CV_32FC1);
  EXPECT_EQ(gm.at<float>(3, 4), 99.f);
}

TEST(LoadControlArray, RejectsWrongFilesWithTheirName) {
  const auto dir = tango::test::tempDir("bad");
  EXPECT_THROW(loadControlArray(dir / "missing.npy", ArrayKind::kDepth), Error);
  tango::test::writeBytes(dir / "x.txt", "hello");
  EXPECT_THROW(loadControlArray(dir / "x.txt", ArrayKind::kDepth), Error);
  tango::test::writeBytes(dir / "corrupt.npy", "\x93NUMPY garbage");
  EXPECT_THROW(loadControlArray(dir / "corrupt.npy", ArrayKind::kDepth), Error);
  writeNpy(dir / "rgb.npy", cv::Mat(4, 5, CV_8UC3, cv::Scalar(1, 2, 3)));
  try {
    loadControlArray(dir / "rgb.npy", ArrayKind::kTraversable);
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("rgb.npy"), std::string::npos);
  }
  writeNpy(dir / "u8depth.npy", cv::Mat(4, 5, CV_8UC1, cv::Scalar(1)));
  EXPECT_THROW(loadControlArray(dir / "u8depth.npy", ArrayKind::kDepth), Error);
  writeNpy(dir / "ftrav.npy", cv::Mat(4, 5, CV_32FC1, cv::Scalar(1)));
  EXPECT_THROW(loadControlArray(dir / "ftrav.npy", ArrayKind::kTraversable), Error);
}

TEST(LoadSegmentsInput, ListsAndInstanceImages) {
  const auto dir = tango::test::tempDir("segs");
  tango::test::writeBytes(dir / "segs.txt", "# cost x y\n2 100 50\n\n4, 250, 80  # second\n");
  ControlInput in;
  loadSegmentsInput(dir / "segs.txt", in);
  ASSERT_TRUE(in.segments.has_value());
  ASSERT_EQ(in.segments->size(), 2u);
  EXPECT_EQ((*in.segments)[1].x, 250.0);

  cv::Mat list(2, 3, CV_32FC1);
  list.at<float>(0, 0) = 1;
  list.at<float>(1, 2) = 7;
  writeNpy(dir / "segs.npy", list);
  ControlInput in2;
  loadSegmentsInput(dir / "segs.npy", in2);
  ASSERT_TRUE(in2.segments.has_value());
  EXPECT_EQ((*in2.segments)[1].y, 7.0);

  writeNpy(dir / "ids.npy", cv::Mat(6, 8, CV_32SC1, cv::Scalar(3)));
  ControlInput in3;
  loadSegmentsInput(dir / "ids.npy", in3);
  EXPECT_FALSE(in3.segments.has_value());
  EXPECT_EQ(in3.instances.type(), CV_32SC1);

  tango::test::writeBytes(dir / "bad.txt", "1 2\n");
  EXPECT_THROW(loadSegmentsInput(dir / "bad.txt", in), Error);
}

// Before: an unparsable line was skipped as if it were blank, so a damaged file steered.
TEST(LoadSegmentsInput, EveryNonBlankLineMustParse) {
  const auto dir = tango::test::tempDir("segs_bad");
  ControlInput in;
  for (const char* text : {"1 100 50\nhello world\n", "1 100 50\nabc 1 2\n", "nan 1 2\n", "1 2 3 4\n", "1\n",
                           "1 100 50\n\x01\x02\n"}) {
    tango::test::writeBytes(dir / "bad.txt", text);
    EXPECT_THROW(loadSegmentsInput(dir / "bad.txt", in), Error) << text;
  }
  tango::test::writeBytes(dir / "ok.txt", "  \t\n# only a comment\n1 2 3 # trailing\r\n");
  loadSegmentsInput(dir / "ok.txt", in);
  EXPECT_EQ(in.segments->size(), 1u);
  EXPECT_THROW(loadSegmentsInput("/dev/zero", in), Error);
  EXPECT_THROW(loadSegmentsInput(dir, in), Error);  // a folder
}

// Before: --depth-scale 0 (or negative) was accepted and zeroed every depth.
TEST(LoadControlArray, DepthScaleMustBePositive) {
  const auto dir = tango::test::tempDir("scale");
  writeNpy(dir / "mm.npy", cv::Mat(4, 5, CV_16UC1, cv::Scalar(1500)));
  EXPECT_FLOAT_EQ(loadControlArray(dir / "mm.npy", ArrayKind::kDepth, 0.001).at<float>(0, 0), 1.5f);
  for (double scale : {0.0, -0.001, std::nan(""), std::numeric_limits<double>::infinity()})
    EXPECT_THROW(loadControlArray(dir / "mm.npy", ArrayKind::kDepth, scale), Error) << scale;
}

TEST(ControlOutputJson, SummarisesTheStep) {
  test::Scene s;
  s.boxes = {{-2.5, -2.0, 2.0, 2.5, 1.0, 0.0f}};
  const Intrinsics k = Intrinsics::fromConfig(CameraConfig{});
  TangoController c(TangoControllerConfig{}, k);
  const ControlOutput out = c.step(test::render(s, k).input());
  const auto j = nlohmann::json::parse(controlOutputJson(out));
  EXPECT_EQ(j["acting"], "tango");
  EXPECT_EQ(j["reason"], "tango_path");
  EXPECT_DOUBLE_EQ(j["command"]["yaw_rad"].get<double>(), out.command.yaw_rad);
  EXPECT_EQ(j["tango"]["cells"].size(), out.tango.cells.size());
  EXPECT_EQ(j["tango"]["goal"]["cell"]["col"], out.tango.goal.cell.col);
  EXPECT_NE(controlOutputText(out).find("controller: tango"), std::string::npos);
}

}  // namespace
}  // namespace tango::control
