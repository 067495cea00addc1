#include "coupling/particle_faults.hpp"

#include <fmt/format.h>

namespace frazil::coupling {

namespace {

std::string vec(const Vec3& a) {
  return fmt::format("({:.6g}, {:.6g}, {:.6g})", a[0], a[1], a[2]);
}

}  // namespace

std::optional<ParticleFault> find_particle_fault(std::span<const Vec3> x, std::span<const Vec3> v,
                                                 std::span<const Index> id,
                                                 std::span<const Index> host_by_id,
                                                 const mesh::PointLocator& locator) {
  using Kind = ParticleFault::Kind;
  for (std::size_t p = 0; p < x.size(); ++p) {
    std::optional<Kind> kind;
    if (!x[p].allFinite()) {
      kind = Kind::position_not_finite;
    } else if (!v[p].allFinite()) {
      kind = Kind::velocity_not_finite;
    } else {
      const auto k = static_cast<std::size_t>(id[p]);
      const Index hint = k < host_by_id.size() ? host_by_id[k] : kInvalidIndex;
      if (hint == kInvalidIndex || !locator.contains(hint, x[p])) {
        Index h = hint != kInvalidIndex ? locator.locate_from(x[p], hint) : kInvalidIndex;
        if (h == kInvalidIndex) h = locator.locate(x[p]);
        if (h == kInvalidIndex) kind = Kind::outside_mesh;
      }
    }
    if (kind) return ParticleFault{*kind, id[p], x[p], v[p]};
  }
  return std::nullopt;
}

std::string describe(const ParticleFault& f) {
  switch (f.kind) {
    case ParticleFault::Kind::position_not_finite:
      return fmt::format("particle {} has a non-finite position {} (velocity {})", f.id,
                         vec(f.position), vec(f.velocity));
    case ParticleFault::Kind::velocity_not_finite:
      return fmt::format("particle {} has a non-finite velocity {} at position {}", f.id,
                         vec(f.velocity), vec(f.position));
    case ParticleFault::Kind::outside_mesh:
      break;
  }
  return fmt::format(
      "particle {} is lost outside the mesh: position {} is in no cell and no escape boundary "
      "removed it (velocity {})",
      f.id, vec(f.position), vec(f.velocity));
}

}  // namespace frazil::coupling
