// `tango eval merge DIR... --out DIR`: the results folders of an evaluation's shards
// (tango eval --shard I/N) as one folder with the full report.
#include <cstdio>
#include <filesystem>
#include <memory>

#include "command_registry.hpp"
#include "core/error.hpp"
#include "eval/report.hpp"
#include "eval/results_merge.hpp"
#include "eval/results_store.hpp"

namespace tango::app {
namespace {

struct MergeOptions {
  std::vector<std::string> dirs;
  std::string out;
};

// Registered after "eval" (the registry is ordered by name), so the subcommand exists.
const CommandRegistrar kRegistrar("eval.merge", [](CLI::App& app) {
  auto o = std::make_shared<MergeOptions>();
  auto* merge = app.get_subcommand("eval")->add_subcommand(
      "merge", "combine the results folders of an evaluation's shards into one (refuses mixed provenance)");
  merge->add_option("dirs", o->dirs, "results folders (tango eval --shard I/N --out DIR)")->required();
  merge->add_option("--out", o->out, "merged results folder (new)")->required();
  merge->callback([o] {
    std::vector<std::filesystem::path> dirs(o->dirs.begin(), o->dirs.end());
    const eval::MergeSummary s = eval::mergeResults(dirs, o->out);
    std::printf("merged %d runs from %d folders into %s\n", s.runs, s.folders, o->out.c_str());
    std::printf("%s", eval::summaryMarkdown(eval::groupResults(
                          eval::readResults(std::filesystem::path(o->out) / "results.jsonl"))).c_str());
  });
});

}  // namespace
}  // namespace tango::app
