// Writes the seed corpus of every harness into OUT/<harness>/: valid files made by
// tango's own writers (or the test fixtures' hand-written meshes), plus the bad inputs
// that crashed, hung or were accepted before (issue 15), so each run starts from both.
// Usage: fuzz_seeds OUT SOURCE_DIR
#include <fmt/format.h>

#include <cmath>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "core/atomic_file.hpp"
#include "core/config.hpp"
#include "core/npy.hpp"
#include "eval/eval_config.hpp"
#include "fuzz_util.hpp"
#include "sim/dataset.hpp"
#include "sim/mesh_fixtures.hpp"
#include "sim/reference_fixtures.hpp"
#include "topomap/map_io.hpp"
#include "topomap/synthetic_teach_run.hpp"
#include "topomap/teach_run.hpp"

namespace fs = std::filesystem;
using tango::fuzz::writeFile;

namespace {

std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// An npy file with a hand-made header (the crashes were in header parsing).
std::string npyWithHeader(const std::string& dict, std::size_t data_bytes) {
  std::string header = dict + "\n";
  std::string out = "\x93NUMPY";
  out.push_back('\x01');
  out.push_back('\x00');
  out.push_back(static_cast<char>(header.size() & 0xff));
  out.push_back(static_cast<char>((header.size() >> 8) & 0xff));
  return out + header + std::string(data_bytes, '\0');
}

void npySeeds(const fs::path& out) {
  int n = 0;
  for (int type : {CV_32FC1, CV_64FC1, CV_16UC1, CV_8UC1, CV_32SC1, CV_8UC3}) {
    cv::Mat a(6, 8, type);
    cv::randu(a, 0, 50);
    tango::writeNpy(out / fmt::format("valid_{}.npy", n++), a);
  }
  writeFile(out / "long_spaces.npy", npyWithHeader("{'descr': '<f4', 'fortran_order': False, 'shape': (2, 2)," +
                                                       std::string(60000, ' ') + "}", 16));
  writeFile(out / "long_descr.npy", npyWithHeader("{'descr': '" + std::string(30000, 'f') + "', 'fortran_order': False, "
                                                  "'shape': (2, 2), }", 16));
  writeFile(out / "negative_shape.npy", npyWithHeader("{'descr': '<f4', 'fortran_order': False, 'shape': (-2, -2), }", 16));
  writeFile(out / "huge_shape.npy", npyWithHeader("{'descr': '<f8', 'fortran_order': False, 'shape': (1048575, 1048575, 4), }", 0));
  writeFile(out / "big_endian.npy", npyWithHeader("{'descr': '>f4', 'fortran_order': False, 'shape': (2, 2), }", 16));
}

void imageSeeds(const fs::path& out) {
  cv::Mat rgb(12, 16, CV_8UC3), depth(12, 16, CV_16UC1), f(12, 16, CV_32FC1);
  cv::randu(rgb, 0, 255);
  cv::randu(depth, 0, 5000);
  cv::randu(f, 0, 10);
  tango::writeImageAtomic(out / "rgb.png", rgb);
  tango::writeImageAtomic(out / "depth.png", depth);
  tango::writeImageAtomic(out / "mask.png", cv::Mat(12, 16, CV_8UC1, cv::Scalar(1)));
  tango::writeImageAtomic(out / "float.tiff", f);
  tango::writeImageAtomic(out / "rgb.jpg", rgb);
  // A valid PNG whose header claims 100000 x 100000 pixels.
  std::string png = readAll(out / "mask.png");
  for (int i = 0; i < 2; ++i) png.replace(16 + 4 * i, 4, std::string("\x00\x01\x86\xa0", 4));
  writeFile(out / "huge_header.png", png);
}

void mapSeeds(const fs::path& out, const fs::path& scratch) {
  tango::topomap::SyntheticTeachConfig c;
  c.image_count = 3;
  c.width = 48;
  c.height = 32;
  c.step_px = 8;
  const auto s = tango::topomap::makeSyntheticTeachRun(c);
  tango::topomap::TeachRun run;
  run.frames = s.frames;
  run.camera.width = c.width;
  run.camera.height = c.height;
  run.goal_instance_id = s.goal_instance_id;
  tango::topomap::TopoMap map =
      tango::topomap::buildMapForTeachRun(run, tango::perception::perceptionPreset("gt"), {}, {});
  map.images.clear();
  const fs::path dir = scratch / "seed_map";
  fs::remove_all(dir);
  tango::topomap::saveMap(map, dir);
  std::string all = readAll(dir / "map.json");
  all += std::string(tango::fuzz::kPartSeparator) + readAll(dir / "graph.json");
  for (int i = 0; i < map.imageCount(); ++i)
    all += std::string(tango::fuzz::kPartSeparator) + readAll(dir / fmt::format("segments/{:05d}.json", i));
  writeFile(out / "valid_map", all);
  // The bbox whose x + width overflowed the bounds check.
  nlohmann::json seg = nlohmann::json::parse(readAll(dir / "segments/00000.json"));
  seg["segments"][0]["bbox"] = {2147483647, 0, 2147483647, 1};
  std::string bad = readAll(dir / "map.json") + std::string(tango::fuzz::kPartSeparator) + readAll(dir / "graph.json") +
                    std::string(tango::fuzz::kPartSeparator) + seg.dump();
  writeFile(out / "bbox_overflow", bad);
}

void episodeSeeds(const fs::path& out) {
  tango::sim::Episode e;
  e.id = "fuzz_ep";
  for (int i = 0; i < 3; ++i) e.teach_poses.push_back({tango::Vec3d(0.25 * i, 0, 0), 0.0});
  e.teach_geodesic_m = {0.5, 0.25, 0.0};
  e.goal_position = e.teach_poses.back().position;
  e.goal_instance_id = 7;
  e.goal_category = "chair";
  e.start_easy = {1, 0.25};
  e.start_hard = {0, 0.5};
  e.alt_goal = tango::sim::AltGoal{9, "sofa", 1, tango::Vec3d(1, 0, 1), 2.5};
  const std::string episode = tango::sim::episodeToJson(e).dump(1);
  writeFile(out / "episode", std::string(1, '\0') + episode);
  nlohmann::json traversal = tango::sim::episodeToJson(e);
  traversal["id"] = "../../../x";
  writeFile(out / "episode_traversal", std::string(1, '\0') + traversal.dump());
  const nlohmann::json dataset = {{"format", "tango-dataset"}, {"version", tango::sim::kDatasetFormatVersion},
                                  {"seed", 0}, {"houses", 1}, {"episodes_per_house", 1}, {"house_seeds", {5}},
                                  {"skipped_house_seeds", nlohmann::json::array()}, {"episodes", {"fuzz_ep"}},
                                  {"config", nlohmann::json::object()}};
  writeFile(out / "dataset", std::string(1, '\1') + dataset.dump(1));
}

void configSeeds(const fs::path& out, const fs::path& source) {
  tango::eval::EvalConfig config;
  const std::string sep(tango::fuzz::kPartSeparator);
  writeFile(out / "defaults", tango::configToYaml(config) + sep + "tango.kp=0.3" + sep + "controllers=[robohop,tango]");
  writeFile(out / "paper", readAll(source / "configs/tango.yaml"));
  writeFile(out / "newline_injection", "max_steps: 100\n" + sep + "max_steps=1\nthreads: 5");
  writeFile(out / "list_for_scalar", "max_steps: [1, 2]\ntango: {kp: {a: 1}}\n");
  writeFile(out / "stray_flow_end", ", 2]\ntaa: 1}}\b");  // yaml-cpp's LoadAll looped on it
}

void textSeeds(const fs::path& hm3d, const fs::path& segments) {
  writeFile(hm3d / "table.txt", "HM3D Semantic Annotations\n1,D5C4B6,\"wall\",0\n2,1A2B3C,\"chair, office\",1\n\n"
                                "3,abcdef,\"floor\",-1\r\n");
  writeFile(segments / "segments.txt", "# cost x y\n0.5 100 120\n1.5, 10, 20\n99 3 4\n\n2 319 239\n");
  writeFile(segments / "far_centroid.txt", "0.5 1e22 120\n1.5 10 20\n");
}

void meshSeeds(const fs::path& out, const fs::path& source, const fs::path& scratch) {
  const std::vector<tango::test::Box> boxes{{"Floor_1", {0, -0.1f, 0}, {4, 0, 4}, {200, 200, 200}},
                                            {"chair_2", {1, 0, 1}, {1.5f, 0.8f, 1.5f}, {180, 40, 40}}};
  // The harness picks the extension from the first byte: 0 obj, 1 ply, 2 dae, 3 gltf, 4 glb.
  const fs::path dir = scratch / "seed_meshes";
  fs::create_directories(dir);
  tango::test::writeObj(dir / "m.obj", boxes);
  tango::test::writePly(dir / "m.ply", boxes);
  tango::test::writeDae(dir / "m.dae", boxes);
  tango::test::writeGltf(dir / "m.gltf", boxes, false);
  tango::test::writeGltf(dir / "m.glb", boxes, true);
  const char* names[] = {"m.obj", "m.ply", "m.dae", "m.gltf", "m.glb"};
  for (char k = 0; k < 5; ++k) writeFile(out / names[int(k)], std::string(1, k) + readAll(dir / names[int(k)]));
  for (const auto& e : fs::directory_iterator(source / "tests/fuzz/seeds/mesh"))
    writeFile(out / e.path().filename(), std::string(1, '\x02') + readAll(e.path()));
}

// Byte 0 = reference agent_states.npy, 1 = habitat-lab episode JSON (episode_import_fuzz).
void episodeImportSeeds(const fs::path& out) {
  const double s = std::sqrt(0.5);
  writeFile(out / "agent_states.npy",
            std::string(1, '\0') + tango::test::agentStatesNpy({{1, 0.1f, 2}, {1, 0.1f, 2}, {1.5f, 0.1f, 2}},
                                                               {{1, 0, 0, 0}, {s, 0, s, 0}, {s, 0, s, 0}}));
  writeFile(out / "habitat.json", std::string(1, '\1') + R"({"episodes": [
    {"episode_id": 7, "scene_id": "hm3d/val/00800-TEEsavR23oF/TEEsavR23oF.basis.glb", "start_position": [1, 0.1, 2],
     "start_rotation": [0, 0.7071, 0, 0.7071], "goals": [{"position": [3, 0.1, 4], "object_id": "12",
     "view_points": [{"agent_state": {"position": [3, 0.1, 3]}}]}]},
    {"episode_id": "12", "scene_id": "TEEsavR23oF.glb", "start_position": [0, 0, 0], "start_rotation": [0, 0, 0, 1],
     "goal_object_id": "42", "object_category": "chair"},
    {"episode_id": 3, "scene_id": "TEEsavR23oF.glb", "start_position": [0, 0, 0], "start_rotation": [0, 0, 0, 1],
     "object_category": "bed"}],
  "goals": {"TEEsavR23oF.glb_42": {"position": [5, 0.5, 5], "object_id": 42}},
  "goals_by_category": {"TEEsavR23oF.glb_bed": [{"position": [9, 0.4, 9], "object_id": "7"}]}})");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: fuzz_seeds OUT SOURCE_DIR\n");
    return 2;
  }
  const fs::path out = argv[1], source = argv[2];
  const fs::path scratch = tango::fuzz::scratchDir();
  for (const char* h : {"npy", "image", "map", "episode", "config", "hm3d_semantic", "segments_text", "mesh",
                        "episode_import"})
    fs::create_directories(out / h);
  npySeeds(out / "npy");
  imageSeeds(out / "image");
  mapSeeds(out / "map", scratch);
  episodeSeeds(out / "episode");
  configSeeds(out / "config", source);
  textSeeds(out / "hm3d_semantic", out / "segments_text");
  meshSeeds(out / "mesh", source, scratch);
  episodeImportSeeds(out / "episode_import");
  std::printf("seed corpora written to %s\n", out.c_str());
  return 0;
}
