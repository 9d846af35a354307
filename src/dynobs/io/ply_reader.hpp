#pragma once
/// Reads the PLY subset that dynobs (WritePly, writers.hpp) and the simulator (its static map)
/// write. Throws InputError "file:line: ..." (or "file: ...") for bad input.
#include <array>
#include <cstdint>
#include <istream>
#include <string>
#include <vector>

#include "dynobs/core/types.hpp"

namespace dynobs {

/// Points of a PLY file with their optional per-vertex properties.
struct PlyCloud {
    Cloud points;
    std::vector<std::array<std::uint8_t, 3>> colours;  ///< red, green, blue; empty when absent
    std::vector<std::uint8_t> classes;                 ///< `class`; empty when absent
};

/// Reads a PLY as written by WritePly and the simulator's static map: `format
/// binary_little_endian 1.0` or `ascii 1.0`, a first element `vertex` with scalar properties
/// including x, y, z (any scalar type) and optionally red, green, blue and class (values in
/// 0..255). Elements after `vertex` are ignored.
PlyCloud ReadPly(const std::string& path);

/// ReadPly of a stream opened in binary mode; `name` stands for the file in messages.
PlyCloud ReadPly(std::istream& in, const std::string& name);

}  // namespace dynobs
