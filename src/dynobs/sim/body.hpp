#pragma once
/// The agents' bodies as primitives in their body frame (x forward along the heading, y left,
/// z up, feet on the floor at z = 0): the articulated person and the object shapes.
#include <Eigen/Core>
#include <vector>

#include "dynobs/sim/scene.hpp"

namespace dynobs::sim {

/// A primitive at `centre` with the frame's axes (instance 0 until the caller tags it).
Primitive Centred(Shape shape, const Eigen::Vector3d& centre, const Eigen::Vector3d& size,
                  const Texture& texture);

/// The parts of `agent` at path state `sample`, in the body frame; `centre` receives the
/// ground-truth point: the person's torso (upper-body) centre, the object's centre. A person is
/// 11 parts whose limbs swing with phase 2 pi distance / stride_m; a sphere rolls.
std::vector<Primitive> AgentParts(const Agent& agent, const PathSample& sample,
                                  Eigen::Vector3d* centre);

}  // namespace dynobs::sim
