// Load-time geometric checks (OpenFOAM checkMesh, geometry part), run by Mesh::from_csr after
// the geometry: every error is a frazil::InputError naming the cell or face and what is wrong.
//   closed cells:   |sum_f s_cf S_f| <= kClosedTolerance * sum_f |S_f|   (s_cf = +1 owner, -1
//                   neighbour): an open cell or a face listed with the wrong orientation fails;
//   positive volume: V_c > 0 (an inverted cell, all faces reversed, passes the first test);
//   orientation:    d . S_f > 0 on internal faces, d = x_N - x_P (S_f points owner -> neighbour);
//   non-degenerate faces: |S_f| > 0.

#include <cmath>
#include <sstream>
#include <string>

#include "core/error.hpp"
#include "mesh/mesh.hpp"

namespace frazil::mesh {

namespace {
constexpr Real kClosedTolerance = 1e-10;

std::string show(const Vec3& v) {
  std::ostringstream s;
  s.precision(6);
  s << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return s.str();
}

std::string num(Real x) {
  std::ostringstream s;
  s.precision(6);
  s << x;
  return s.str();
}
}  // namespace

void Mesh::check_geometry() const {
  const Index nf = n_faces();
  for (Index f = 0; f < nf; ++f) {
    if (!(face_area_[f] > 0.0)) {
      throw InputError("mesh: face " + std::to_string(f) + " is degenerate (area " +
                       num(face_area_[f]) + ")");
    }
  }
  const Index nc = n_cells();
  for (Index c = 0; c < nc; ++c) {
    Vec3 sum = Vec3::Zero();
    Real scale = 0.0;
    for (Index f : cell_faces(c)) {
      sum += owner_[f] == c ? face_area_vector_[f] : Vec3(-face_area_vector_[f]);
      scale += face_area_[f];
    }
    if (!(sum.norm() <= kClosedTolerance * scale)) {
      throw InputError("mesh: cell " + std::to_string(c) +
                       " is not closed (open, or a face is inconsistently oriented): " +
                       "|sum of outward face area vectors| = " + num(sum.norm()) + " > " +
                       num(kClosedTolerance) + " x " + num(scale) + " (sum " + show(sum) + ")");
    }
    if (!(cell_volume_[c] > 0.0)) {
      throw InputError("mesh: cell " + std::to_string(c) + " is inverted or degenerate (volume " +
                       num(cell_volume_[c]) + " <= 0): its faces point inwards");
    }
  }
  for (Index f = 0; f < n_internal_faces(); ++f) {
    const Vec3 d = cell_centroid_[neighbour_[f]] - cell_centroid_[owner_[f]];
    if (!(d.dot(face_area_vector_[f]) > 0.0)) {
      throw InputError("mesh: face " + std::to_string(f) + " is inconsistently oriented: its " +
                       "area vector " + show(face_area_vector_[f]) + " does not point from " +
                       "owner cell " + std::to_string(owner_[f]) + " to neighbour cell " +
                       std::to_string(neighbour_[f]) + " (d = " + show(d) + ")");
    }
  }
}

}  // namespace frazil::mesh
