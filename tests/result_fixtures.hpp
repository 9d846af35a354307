#pragma once
/// A frame's results and a camera built by hand, for the tests of what the front ends publish
/// (test_result_content, test_ros_conversions, test_ros2_output).
#include "dynobs/pipeline/pipeline.hpp"

namespace dynobs::test {

/// A 320x240 rectified camera, fx = fy = 300, baseline 0.12 m.
inline PinholeCamera TestCamera() {
    PinholeCamera c;
    c.fx = c.fy = 300.0;
    c.cx = 160.0;
    c.cy = 120.0;
    c.width = 320;
    c.height = 240;
    c.baseline_m = 0.12;
    return c;
}

/// At 2.5 s: a person (track 7, the first two of three points, moving at (0.8, -0.1) m/s), a
/// point of no cluster, and a lost track 3 predicted at (4, 1).
inline FrameResult TwoObjectResult() {
    FrameResult r;
    r.time_s = 2.5;
    r.filtered = {{1.f, 2.f, 0.5f}, {1.1f, 2.f, 1.5f}, {5.f, 0.f, 1.f}};
    r.point_labels = {0, 0, -1};
    TrackedObject person;
    person.track_id = 7;
    person.object_class = ObjectClass::kPerson;
    person.cluster = MakeCluster(r.filtered, {0, 1});
    person.filtered_position = {1.05, 2.0};
    person.velocity = {0.8, -0.1};
    person.covariance = Eigen::Matrix4d::Identity() * 0.01;
    r.objects.push_back(person);
    MovingObject lost;
    lost.track_id = 3;
    lost.position = {4.0, 1.0};
    lost.lost = true;
    r.lost.push_back(lost);
    return r;
}

}  // namespace dynobs::test
