#include "app/runners/deposit_map_output.hpp"

#include <system_error>
#include <unordered_map>

#include <fmt/format.h>

#include "core/error.hpp"
#include "io/pvd_reader.hpp"
#include "io/vtk_polydata.hpp"

namespace frazil::app {

namespace fs = std::filesystem;

DepositMapOutput::DepositMapOutput(const fs::path& results, std::string name,
                                   const mesh::Mesh& mesh, const coupling::ZoneDeposit& deposit)
    : results_(results),
      name_(std::move(name)),
      dim_(mesh.dim()),
      pvd_(results / ("deposit_" + name_ + ".pvd")) {
  std::unordered_map<Index, Index> local;  // mesh point -> point of the map
  const auto faces = deposit.faces();
  const auto normals = deposit.upstream_normals();
  for (std::size_t k = 0; k < faces.size(); ++k) {
    const Index f = faces[k];
    for (const Index p : mesh.face_points(f)) {
      const auto [it, added] = local.emplace(p, static_cast<Index>(points_.size()));
      if (added) points_.push_back(mesh.points()[p]);
      connectivity_.push_back(it->second);
    }
    offsets_.push_back(static_cast<Index>(connectivity_.size()));
    area_.push_back(mesh.face_area(f));
    normal_.push_back(normals[k]);
  }
  fs::create_directories(results / "deposits");
}

void DepositMapOutput::resume(Real t, Real dt) {
  std::vector<io::PvdEntry> kept;
  if (fs::exists(pvd_.path())) {
    for (const io::PvdEntry& e : io::read_pvd(pvd_.path()))
      if (e.time <= t + 0.5 * dt) kept.push_back(e);
  }
  std::error_code ignored;
  fs::remove(pvd_.path(), ignored);
  pvd_ = io::PvdCollection(pvd_.path());
  for (const io::PvdEntry& e : kept) pvd_.add(e.time, e.file, e.part);
  count_ = static_cast<int>(kept.size());
}

void DepositMapOutput::write(Real time, std::span<const Real> face_thickness) {
  if (face_thickness.size() != area_.size()) {
    throw RunError(fmt::format("deposit map {}: {} thickness values for {} zone faces", name_,
                               face_thickness.size(), area_.size()));
  }
  io::FieldSet cells;
  cells.scalars.push_back({"deposit_thickness", face_thickness});
  cells.scalars.push_back({"area", area_});
  cells.vectors.push_back({"normal", normal_});
  const fs::path file = fs::path("deposits") / fmt::format("{}_{:05d}.vtp", name_, count_++);
  if (dim_ == 2) {
    io::write_vtp_lines(results_ / file, points_, connectivity_, cells);
  } else {
    io::write_vtp_polygons(results_ / file, points_, connectivity_, offsets_, cells);
  }
  pvd_.add(time, file);
}

}  // namespace frazil::app
