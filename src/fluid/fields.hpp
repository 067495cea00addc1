#pragma once
// Cell and face fields of the fluid solver: contiguous arrays indexed by cell (or face) id,
// one std::vector per vector component (docs/architecture.md, "Core types"). In 2D the z
// component exists and stays zero.

#include <array>
#include <vector>

#include "core/types.hpp"

namespace frazil::fluid {

using ScalarField = std::vector<Real>;
using GradientField = std::vector<Vec3>;

struct VectorField {
  std::array<std::vector<Real>, 3> c;

  VectorField() = default;
  explicit VectorField(Index n, const Vec3& value = Vec3::Zero()) {
    for (int i = 0; i < 3; ++i) c[i].assign(static_cast<std::size_t>(n), value[i]);
  }
  Index size() const { return static_cast<Index>(c[0].size()); }
  Vec3 at(Index k) const { return {c[0][k], c[1][k], c[2][k]}; }
  void set(Index k, const Vec3& v) {
    for (int i = 0; i < 3; ++i) c[i][k] = v[i];
  }
  std::vector<Real>& operator[](int i) { return c[i]; }
  const std::vector<Real>& operator[](int i) const { return c[i]; }
};

}  // namespace frazil::fluid
