#pragma once
// Saved controller inputs and outputs, for debugging a step from a robot's or simulator's
// logs (`tango control step`) and for Python users.
#include <filesystem>
#include <opencv2/core/mat.hpp>
#include <string>

#include "control/control_types.hpp"

namespace tango::control {

enum class ArrayKind {
  kDepth,        // → CV_32FC1 metres: .npy f4/f8 (metres) or u2 (millimetres), 16-bit PNG (× png_depth_scale), float TIFF
  kTraversable,  // → CV_8UC1 0/1: .npy bool/integer, 8/16-bit PNG (nonzero = traversable)
  kGoalMask,     // → CV_32FC1 costs: .npy float/integer, 8/16-bit PNG values, float TIFF
  kInstances,    // → CV_32SC1 ids: .npy integer, 8/16-bit PNG
};

// Reads one input array by its extension (.npy, .png, .tif/.tiff) and converts it to what
// ControlInput expects. tango::Error naming the file on a missing or corrupt file, more
// than one channel, or a type that does not fit `kind`. png_depth_scale: metres per unit
// of a 16-bit depth PNG or u2 npy (0.001: millimetres); tango::Error unless finite and > 0.
cv::Mat loadControlArray(const std::filesystem::path& path, ArrayKind kind, double png_depth_scale = 0.001);

// Reads RoboHop's segment input into `input`: an (N, 3) float .npy or a text file with one
// "cost x y" line per segment (x = col, y = row; '#' starts a comment; any other
// non-blank line is a tango::Error naming it) → input.segments;
// an integer image of the goal mask's size (.npy or .png) → input.instances.
void loadSegmentsInput(const std::filesystem::path& path, ControlInput& input);

// A JSON summary of one step (command, acting controller and why, goal, path, counts);
// `cells` adds the planned cells and smoothed poses.
std::string controlOutputJson(const ControlOutput& out, bool cells = true);
// The same as a few human-readable lines.
std::string controlOutputText(const ControlOutput& out);

}  // namespace tango::control
