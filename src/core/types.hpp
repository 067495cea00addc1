#pragma once
// Basic numeric types shared by every module (docs/architecture.md, "Core types").
// Geometry is stored in 3D with z = 0 for 2D meshes; the dimension is a run-time
// property of the mesh, not a template parameter.

#include <cstdint>

#include <Eigen/Core>

namespace frazil {

using Real = double;
using Index = std::int32_t;  // cells, faces, points, particles: 2^31 is plenty per rank
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

inline constexpr Index kInvalidIndex = -1;

}  // namespace frazil
