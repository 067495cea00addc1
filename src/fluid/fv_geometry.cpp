#include "fluid/fv_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"

namespace frazil::fluid {

FvGeometry build_fv_geometry(const mesh::Mesh& mesh) {
  const Index nf = mesh.n_faces();
  const Index ni = mesh.n_internal_faces();
  FvGeometry g;
  g.coeff.resize(static_cast<std::size_t>(nf));
  g.t_vec.resize(static_cast<std::size_t>(nf));
  g.weight.assign(static_cast<std::size_t>(nf), 1.0);
  g.r_owner.resize(static_cast<std::size_t>(nf));
  g.r_neighbour.assign(static_cast<std::size_t>(nf), Vec3::Zero());
  g.wall_distance.assign(static_cast<std::size_t>(nf), 0.0);
  g.skew.assign(static_cast<std::size_t>(nf), Vec3::Zero());
  for (Index f = 0; f < nf; ++f) {
    const Vec3& s = mesh.face_area_vector(f);
    const Vec3& xf = mesh.face_centroid(f);
    const Vec3& xp = mesh.cell_centroid(mesh.owner(f));
    const bool internal = f < ni;
    const Vec3 d = internal ? Vec3(mesh.cell_centroid(mesh.neighbour(f)) - xp) : Vec3(xf - xp);
    const Real ds = d.dot(s);
    if (!(ds > 0.0)) {
      throw InputError("fluid: face " + std::to_string(f) + " has d.S = " + std::to_string(ds) +
                       " <= 0 (inverted or degenerate cell)");
    }
    const Real c = s.squaredNorm() / ds;
    g.coeff[f] = c;
    g.t_vec[f] = s - c * d;
    g.r_owner[f] = xf - xp;
    if (internal) {
      const Vec3& xn = mesh.cell_centroid(mesh.neighbour(f));
      g.r_neighbour[f] = xf - xn;
      const Real w = s.dot(xn - xf) / ds;
      g.weight[f] = w;
      const Vec3 skew = xf - (w * xp + (1.0 - w) * xn);
      if (skew.squaredNorm() > 1e-20 * d.squaredNorm()) g.skew[f] = skew;
      const Real cos_angle = std::clamp(ds / (d.norm() * s.norm()), -1.0, 1.0);
      g.max_non_orthogonality = std::max(g.max_non_orthogonality, std::acos(cos_angle));
    } else {
      g.wall_distance[f] = ds / s.norm();
    }
  }
  return g;
}

}  // namespace frazil::fluid
