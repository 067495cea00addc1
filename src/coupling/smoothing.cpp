#include "coupling/smoothing.hpp"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include "core/error.hpp"

namespace frazil::coupling {

struct DiffusionSmoother::Impl {
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<Real>> ldlt;
  Eigen::VectorXd volume;
};

DiffusionSmoother::DiffusionSmoother(const mesh::Mesh& mesh, Real bandwidth)
    : impl_(std::make_unique<Impl>()), mesh_(&mesh) {
  if (!(bandwidth > 0)) throw InputError("coupling: smoothing bandwidth must be > 0");
  const Index n = mesh.n_cells();
  std::vector<char> blocked(static_cast<std::size_t>(mesh.n_faces()), 0);
  for (const mesh::FaceZone& z : mesh.face_zones())
    if (z.role == "filter")
      for (Index f : z.faces) blocked[static_cast<std::size_t>(f)] = 1;
  const Real dtau = bandwidth * bandwidth / 4;
  std::vector<Eigen::Triplet<Real>> t;
  t.reserve(static_cast<std::size_t>(n + 4 * mesh.n_internal_faces()));
  impl_->volume.resize(n);
  for (Index c = 0; c < n; ++c) {
    impl_->volume[c] = mesh.cell_volume(c);
    t.emplace_back(c, c, mesh.cell_volume(c));
  }
  for (Index f = 0; f < mesh.n_internal_faces(); ++f) {
    if (blocked[static_cast<std::size_t>(f)]) continue;
    const Index P = mesh.owner(f), N = mesh.neighbour(f);
    const Real tf =
        dtau * mesh.face_area(f) / (mesh.cell_centroid(N) - mesh.cell_centroid(P)).norm();
    t.emplace_back(P, P, tf);
    t.emplace_back(N, N, tf);
    t.emplace_back(P, N, -tf);
    t.emplace_back(N, P, -tf);
  }
  Eigen::SparseMatrix<Real> A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  impl_->ldlt.compute(A);
  if (impl_->ldlt.info() != Eigen::Success)
    throw RunError("coupling: factorisation of the smoothing matrix failed");
}

DiffusionSmoother::~DiffusionSmoother() = default;

void DiffusionSmoother::smooth(std::vector<Real>& a) const {
  const Index n = static_cast<Index>(impl_->volume.size());
  Eigen::Map<Eigen::VectorXd> av(a.data(), n);
  const Eigen::VectorXd rhs = impl_->volume.cwiseProduct(av);
  const Eigen::VectorXd x = impl_->ldlt.solve(rhs);
  av = x;
}

}  // namespace frazil::coupling
