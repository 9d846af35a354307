#pragma once
/// FrameResult fixtures shared by the tests of the result writers (tracks.csv, classified clouds).
#include "dynobs/pipeline/pipeline.hpp"

namespace dynobs::test {

/// Two objects: a static box and a dynamic one whose Kalman x-y differs from its centroid.
inline FrameResult TwoObjectFrame() {
    FrameResult r;
    r.time_s = 12.25;
    r.filtered = {{1.f, 2.f, 0.5f},
                  {1.2f, 2.4f, 1.5f},
                  {9.f, 9.f, 9.f},
                  {-3.f, 0.5f, 0.2f},
                  {-2.f, 0.7f, 1.8f}};
    r.point_labels = {0, 0, -1, 1, 1};
    TrackedObject wall;
    wall.track_id = 7;
    wall.object_class = ObjectClass::kStatic;
    wall.cluster = MakeCluster(r.filtered, {0, 1});
    wall.filtered_position = {100.0, 100.0};  // must not be used for a static object
    TrackedObject walker;
    walker.track_id = 12;
    walker.object_class = ObjectClass::kDynamic;
    walker.cluster = MakeCluster(r.filtered, {3, 4});
    walker.filtered_position = {-2.4, 0.65};
    walker.velocity = {1.25, -0.5};
    r.objects = {wall, walker};
    return r;
}

}  // namespace dynobs::test
