#pragma once
// On-disk topological maps: a folder (format in docs/map_format.md)
//   MAP/map.json            magic, version, camera, perception, counts, file checksums
//   MAP/graph.json          nodes and edges
//   MAP/segments/NNNNN.json one per teach image: segment boxes, RLE masks, descriptors
//   MAP/images/NNNNN.png    teach RGB (optional)
//   MAP/places/*.npy        place-recognition descriptors and vocabulary (version 2, optional)
//   MAP/.tango-output       marker: "tango-topomap" (core/output_dir.hpp)
// Written atomically (a temporary folder renamed into place); an existing folder is
// replaced only if it is a map. Loading checks every field's type and range and throws
// tango::Error naming the file, the key and the problem; it never crashes on a damaged
// or truncated map.
#include <filesystem>
#include <string>
#include <vector>

#include "topomap/topo_map.hpp"

namespace tango::topomap {

inline constexpr const char* kMapMagic = "tango-topomap";
inline constexpr int kMapVersion = 2;  // written; versions 1 (no place descriptors) and 2 are read

void saveMap(const TopoMap& map, const std::filesystem::path& dir);
TopoMap loadMap(const std::filesystem::path& dir);

// Run-length code of a binary mask, row-major, alternating runs starting with the run
// of zeros (0 if the first pixel is set). decodeRle: tango::Error if the runs do not
// sum to rows·cols.
std::vector<std::uint32_t> encodeRle(const cv::Mat& mask);
cv::Mat decodeRle(const std::vector<std::uint32_t>& counts, int rows, int cols);

}  // namespace tango::topomap
