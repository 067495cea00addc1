#pragma once
// The deposit thickness map of a deposit monitor's filter zone, for ParaView and `frazil plot`
// (docs/outputs.md): deposit_<name>.pvd, one deposits/<name>_<k>.vtp per snapshot, of the zone's
// faces (2D: the segments as line cells, z = 0; 3D: the face polygons) with the cell arrays
//   deposit_thickness  m, the thickness of the deposit standing on that face as the monitor
//                      defines it (coupling/zone_deposit.hpp, face_thickness), so that
//                      sum(deposit_thickness * area) / sum(area) is the monitor's thickness_mean
//   area               m^2 (m in 2D: per unit depth), the face's area
//   normal             the face's unit normal towards the particles' side
// A snapshot writes the map of the monitor's last measurement (runners/coupled.cpp writes one
// where the monitor measured at that step).

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "coupling/zone_deposit.hpp"
#include "io/pvd_collection.hpp"
#include "mesh/mesh.hpp"

namespace frazil::app {

class DepositMapOutput {
 public:
  // The mesh must outlive the object.
  DepositMapOutput(const std::filesystem::path& results, std::string name, const mesh::Mesh& mesh,
                   const coupling::ZoneDeposit& deposit);

  // A restart at time t: keeps the entries of the existing .pvd up to t (within dt / 2), drops
  // those after, and numbers the next file after the kept ones.
  void resume(Real t, Real dt);
  // Writes the map of face_thickness (one value per zone face, in deposit.faces() order).
  void write(Real time, std::span<const Real> face_thickness);

  const std::string& name() const { return name_; }

 private:
  std::filesystem::path results_;
  std::string name_;
  int dim_;
  std::vector<Vec3> points_;
  std::vector<Index> connectivity_, offsets_;  // polygons (3D) or segment ends (2D)
  std::vector<Real> area_;
  std::vector<Vec3> normal_;
  io::PvdCollection pvd_;
  int count_ = 0;
};

}  // namespace frazil::app
