// write_gltf: bakes a recorded Flight and its meshes into one glTF 2.0 file (.glb, or .gltf with
// its buffer and textures embedded), in metres (`scale` metres per scene unit). What goes in and
// how each part moves is in docs/export.md: the house, the balloons and the birds are nodes with
// linear translation and rotation keys (a balloon's scale steps from 0 while it is not in the
// world); the strings and curtains are skinned meshes, one joint per string point or cloth
// particle; the birds' wing poses are two morph targets with animated weights. The same flight
// gives the same bytes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "export/export_meshes.hpp"
#include "export/flight.hpp"

namespace lahaut::exporter {

struct WriteOptions {
  double scale = 1.0;   // metres per scene unit
  bool binary = true;   // .glb; false: .gltf (JSON, buffer as a data URI)
  std::string version;  // Lahaut's, into asset.extras
  double fps = 30.0;
};

// What the file holds, for the command's summary and the tests.
struct GltfStats {
  int nodes = 0, balloons = 0, strings = 0, birds = 0, curtains = 0, frames = 0, canopy_frames = 0;
  size_t buffer_bytes = 0;
};

std::vector<unsigned char> write_gltf(const Flight& flight, const ExportMeshes& meshes, const WriteOptions& options,
                                      GltfStats* stats = nullptr);

// The string tubes' radius and sides (scene units): thin, but drawn by every renderer.
inline constexpr float kStringRadius = 0.008f;
inline constexpr int kStringSides = 5;

}  // namespace lahaut::exporter
