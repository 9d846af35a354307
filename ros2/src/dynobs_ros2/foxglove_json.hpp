#pragma once
/// Foxglove's own schemas (https://docs.foxglove.dev/docs/visualization/message-schemas) for
/// what they show better than the ROS messages: foxglove.SceneUpdate for the markers (boxes,
/// labels, arrows, discs, trails as 3-D primitives) and foxglove.Grid for the cost layers; the
/// messages in JSON (MCAP message encoding `json`), each schema as its JSON Schema (schema
/// encoding `jsonschema`), written here from the public definitions of the fields.
#include <cstdint>
#include <string>
#include <vector>

#include "dynobs/core/cost_grid.hpp"
#include "dynobs/messages/result_markers.hpp"

namespace dynobs::ros2 {

/// The JSON Schema of foxglove.Grid: timestamp, frame_id, pose, column_count, cell_size,
/// row_stride, cell_stride, fields (foxglove.PackedElementField), data (base64).
const std::string& FoxgloveGridSchema();
/// The JSON Schema of foxglove.SceneUpdate: deletions (foxglove.SceneEntityDeletion) and
/// entities (foxglove.SceneEntity with every primitive: arrows, cubes, spheres, cylinders,
/// lines, triangles, texts, models).
const std::string& FoxgloveSceneUpdateSchema();

/// A cost layer as foxglove.Grid JSON in `frame_id` at `time_ns`: one int8 field "occupancy"
/// (OccupancyValues: 0..100, -1 never observed), cell (0, 0) at the layer's origin, rows along
/// world y, cells of resolution_m.
std::string FoxgloveGridJson(const GridLayer& layer, std::uint64_t time_ns,
                             const std::string& frame_id);
/// The markers of a frame (ResultMarkers) as foxglove.SceneUpdate JSON in `frame_id` at
/// `time_ns`: a DELETEALL marker becomes a deletion of every entity, each other marker one
/// entity "NS/ID" with its primitive (cube, text, arrow, cylinder, line strip).
std::string FoxgloveSceneJson(const std::vector<SceneMarker>& markers, std::uint64_t time_ns,
                              const std::string& frame_id);

/// `bytes` in base64 (RFC 4648, with padding), as JSON carries a bytes field.
std::string Base64(const std::uint8_t* bytes, std::size_t size);

}  // namespace dynobs::ros2
