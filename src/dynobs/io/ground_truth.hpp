#pragma once
/// The ground-truth files of a simulated dataset, DATASET/gt/ (docs/scenario-format.md): written
/// by the simulator's writer (sim_io/sim_writer.hpp) and read by the evaluation
/// (report/eval_io.hpp), which therefore share these definitions without linking each other.

namespace dynobs {

/// The columns of gt/objects.csv, in order (its first line).
inline constexpr const char* kObjectsCsvHeader =
    "frame,time,id,class,x,y,z,vx,vy,visible_fraction,in_fov";
/// Depth PNG scale of gt/depth/: a stored value v is v / kDepthPngScale metres (1 mm steps, up
/// to 65.5 m).
inline constexpr double kDepthPngScale = 1000.0;

}  // namespace dynobs
