// Scoped Gmsh API session (session.hpp).

#include "mesh_gmsh/session.hpp"

#include <gmsh.h>

namespace frazil::mesh_gmsh::detail {

namespace {
std::mutex& gmsh_mutex() {
  static std::mutex m;
  return m;
}
}  // namespace

GmshSession::GmshSession() : lock_(gmsh_mutex()) {
  gmsh::initialize(0, nullptr, /*readConfigFiles=*/false);
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::option::setNumber("General.AbortOnError", 2);
  gmsh::option::setNumber("General.NumThreads", 1);
  gmsh::logger::start();
}

GmshSession::~GmshSession() {
  try {
    gmsh::logger::stop();
    gmsh::finalize();
  } catch (...) {
    // Nothing sensible to do while unwinding; Gmsh's state is discarded with the process.
  }
}

std::string GmshSession::last_error() {
  std::string error;
  try {
    gmsh::logger::getLastError(error);
  } catch (...) {
    error.clear();
  }
  return error;
}

int add_physical_group(int dim, const std::vector<int>& tags, const std::string& name) {
  const int group = gmsh::model::addPhysicalGroup(dim, tags);
  gmsh::model::setPhysicalName(dim, group, name);
  return group;
}

}  // namespace frazil::mesh_gmsh::detail
