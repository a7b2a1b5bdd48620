#include "perception/dnn/dnn_config.hpp"

#include <gtest/gtest.h>

#include "core/config.hpp"
#include "core/error.hpp"
#include "perception/dnn/test_models.hpp"

namespace tango::perception {
namespace {

TEST(DnnConfig, DefaultsAreValidAndMatchTheReference) {
  DnnConfig c;
  EXPECT_NO_THROW(c.validate());
  EXPECT_EQ(c.fastsam.imgsz, 480);               // docs/reference.md §4.1
  EXPECT_DOUBLE_EQ(c.fastsam.confidence, 0.5);   // docs/reference.md §4.1 (eval path)
  EXPECT_DOUBLE_EQ(c.depth_anything.metric_scale, 0.44);  // docs/reference.md §5
  EXPECT_EQ(c.clip.labels.size(), 12u);          // ORN's traversable list, docs/reference.md §3.6
  EXPECT_EQ(c.superpoint.max_keypoints, 2048);   // docs/reference.md §6.1
  EXPECT_DOUBLE_EQ(c.lightglue.filter_threshold, 0.1);
}

TEST(DnnConfig, YamlRoundTrip) {
  DnnConfig c;
  c.fastsam.model = "/m/fs.onnx";
  c.fastsam.swap_rb = true;
  c.depth_anything.output = DepthOutput::kInverse;
  c.clip.labels = {"floor", "rug"};
  c.clip.threshold = 0.3;
  c.superpoint.resize_long_side = 0;
  c.lightglue.model = "";
  const std::string yaml = configToYaml(c);
  DnnConfig back;
  loadYamlText(back, yaml);
  EXPECT_EQ(configToYaml(back), yaml);
  EXPECT_EQ(back.clip.labels, c.clip.labels);
  EXPECT_TRUE(back.fastsam.swap_rb);
  EXPECT_EQ(back.lightglue.model, "");
}

TEST(DnnConfig, BadValuesNameTheKey) {
  DnnConfig c;
  test::expectErrorContaining([&] { loadYamlText(c, "fastsam:\n  imgsz: 481\n"); }, {"fastsam.imgsz = 481"});
  c = DnnConfig{};
  test::expectErrorContaining([&] { loadYamlText(c, "depth_anything:\n  resize: cubic\n"); },
                              {"'depth_anything.resize' = 'cubic': expected one of nearest, bilinear"});
  c = DnnConfig{};
  test::expectErrorContaining([&] { loadYamlText(c, "clip:\n  thresh: 0.2\n"); }, {"clip.thresh"});
  c = DnnConfig{};
  test::expectErrorContaining([&] { loadYamlText(c, "superpoint:\n  model: ''\n"); }, {"superpoint.model is empty"});
  c = DnnConfig{};
  EXPECT_THROW(loadYamlText(c, "lightglue:\n  filter_threshold: 2\n"), Error);
}

}  // namespace
}  // namespace tango::perception
