#pragma once
/// The record structure of a ROS 1 bag (format 2.0, http://wiki.ros.org/Bags/Format/2.0), checked
/// before librosbag reads it. librosbag trusts every length and offset in the file: a corrupt
/// one makes it allocate gigabytes or read past its buffers (fuzz/fuzz_bag.cpp found both). This
/// walks what rosbag::Bag::open and a View read: the file header, the index (connection and
/// chunk info records), each chunk's header and index records, and the records inside each
/// uncompressed chunk; every length, count and offset must lie within the file, its chunk or its
/// header. Compressed chunks (lz4, bz2) are checked up to their uncompressed size, not inside.
#include <string>

namespace dynobs::ros1 {

/// InputError "path: a truncated or corrupt bag (at byte N of SIZE: ...)" for the first record
/// that does not fit. A bag without an index (index_pos 0) passes: librosbag says so itself.
void CheckBagStructure(const std::string& path);

}  // namespace dynobs::ros1
