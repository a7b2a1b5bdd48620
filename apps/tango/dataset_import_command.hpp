#pragma once
// `tango dataset import-reference`: a dataset from the TANGO reference implementation's
// episodes (hm3d_iin_val.zip) or a habitat-lab episode file (*.json.gz), in scenes found
// on disk; habitat is not needed.
#include <CLI/CLI.hpp>

namespace tango::app {

// Adds the subcommand to the `dataset` group.
void addImportReferenceCommand(CLI::App* dataset_group);

}  // namespace tango::app
