#include "fluid/mls_gradient.hpp"

#include <algorithm>

namespace frazil::fluid {
namespace {

// The face integral takes the degree-p side values only: no Gauss-point gradients, no jump rows.
MlsReconstructionOptions values_only(MlsReconstructionOptions options) {
  options.values_only = true;
  return options;
}

}  // namespace

MlsFaceIntegralGradient::MlsFaceIntegralGradient(const mesh::Mesh& mesh,
                                                 const MlsReconstructionOptions& options,
                                                 const std::vector<unsigned char>& dirichlet)
    : mesh_(&mesh), dirichlet_(dirichlet), rec_(mesh, values_only(options), dirichlet) {}

MlsField MlsFaceIntegralGradient::columns(std::span<const Real> cell_values,
                                          std::span<const Real> boundary_values) const {
  const Index nc = mesh_->n_cells();
  const Index ni = mesh_->n_internal_faces();
  MlsField field;
  field.values.resize(static_cast<std::size_t>(rec_.n_columns()));
  std::copy(cell_values.begin(), cell_values.begin() + nc, field.values.begin());
  for (Index e = 0; e < rec_.n_extra(); ++e) {
    field.values[nc + e] = boundary_values[rec_.extra_face(e) - ni];
  }
  rec_.prepare(field);
  return field;
}

void MlsFaceIntegralGradient::face_jumps(std::span<const Real> cell_values,
                                         std::span<const Real> boundary_values,
                                         std::span<Real> jump) const {
  const MlsField field = columns(cell_values, boundary_values);
  const auto& qd = rec_.quadrature();
  for (Index f = 0; f < mesh_->n_internal_faces(); ++f) {
    Real j = 0.0;
    for (Index q = qd.offset[f]; q < qd.offset[f + 1]; ++q) {
      j += qd.weights[q] * (rec_.value_right(q, field) - rec_.value_left(q, field));
    }
    jump[f] = j;
  }
}

void MlsFaceIntegralGradient::apply(std::span<const Real> cell_values,
                                    std::span<const Real> boundary_values,
                                    std::span<Vec3> grad) const {
  const mesh::Mesh& m = *mesh_;
  const Index nc = m.n_cells();
  const Index ni = m.n_internal_faces();
  const MlsField field = columns(cell_values, boundary_values);
  std::fill(grad.begin(), grad.begin() + nc, Vec3::Zero());
  const auto& qd = rec_.quadrature();
  for (Index f = 0; f < m.n_faces(); ++f) {
    Real phi = 0.0;
    const bool fixed = f >= ni && dirichlet_[static_cast<std::size_t>(f - ni)] != 0;
    if (fixed) {
      phi = boundary_values[f - ni];
    } else {
      for (Index q = qd.offset[f]; q < qd.offset[f + 1]; ++q) {
        const Real left = rec_.value_left(q, field);
        phi += qd.weights[q] * (f < ni ? 0.5 * (left + rec_.value_right(q, field)) : left);
      }
    }
    const Vec3 s = phi * m.face_area_vector(f);
    grad[m.owner(f)] += s;
    if (f < ni) grad[m.neighbour(f)] -= s;
  }
  for (Index c = 0; c < nc; ++c) grad[c] /= m.cell_volume(c);
}

}  // namespace frazil::fluid
