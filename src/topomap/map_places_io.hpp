#pragma once
// The place-recognition part of a map folder (format version 2, docs/map_format.md):
//   map.json "places": {"kind": "vlad" | "dnn", "dims": D, "words": K (vlad)} or null
//   places/descriptors.npy  float32 [image_count, D], one row per map image
//   places/vocabulary.npy   float32 [K, D / K] (vlad only)
// Used by map_io.cpp; files go through its size + checksum list like every other file.
#include <functional>
#include <nlohmann/json_fwd.hpp>
#include <string>

#include "topomap/topo_map.hpp"

namespace tango::topomap {

// Writes the place files through `put(relative path, bytes)`; returns map.json's "places" value.
nlohmann::json savePlaces(const PlaceData& places, const std::function<void(const std::string&, const std::string&)>& put);

// Reads them back from map.json's "places" value and `read(relative path)` (checked bytes).
// tango::Error naming the field or file when anything disagrees (kind, sizes, finite values).
PlaceData loadPlaces(const nlohmann::json& places, const std::function<std::string(const std::string&)>& read,
                     int image_count);

}  // namespace tango::topomap
