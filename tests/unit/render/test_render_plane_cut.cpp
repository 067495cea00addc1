// Plane cuts of 3D meshes for the map figures (render/plane_cut.hpp, render/vtk_snapshot.hpp):
// the cut polygons of a box of tetrahedra or hexahedra tile the box's cross-section exactly
// (area, no cell counted twice when the plane holds mesh faces), each polygon lies in the cell
// whose value it carries, read back from a .vtu written by frazil; particles are cut to the disks
// the plane meets; the default plane contains the flow direction.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "io/vtk_polydata.hpp"
#include "io/vtk_reader.hpp"
#include "io/vtk_unstructured.hpp"
#include "mesh/mesh.hpp"
#include "mesh/point_locator.hpp"
#include "render/plane_cut.hpp"
#include "render/vtk_snapshot.hpp"

namespace frazil::render {
namespace {

namespace fs = std::filesystem;

double polygon_area(const Polygons2D& p, Index c) {
  double a = 0.0;
  const Index b = p.offsets[c], e = p.offsets[c + 1];
  for (Index k = b; k < e; ++k) {
    const auto& x = p.points[k];
    const auto& y = p.points[k + 1 < e ? k + 1 : b];
    a += x[0] * y[1] - y[0] * x[1];
  }
  return 0.5 * a;
}

std::array<double, 2> polygon_centre(const Polygons2D& p, Index c) {
  std::array<double, 2> m{0.0, 0.0};
  for (Index k = p.offsets[c]; k < p.offsets[c + 1]; ++k) {
    m[0] += p.points[k][0];
    m[1] += p.points[k][1];
  }
  const double n = static_cast<double>(p.offsets[c + 1] - p.offsets[c]);
  return {m[0] / n, m[1] / n};
}

io::VtkDataSet written_and_read(const mesh::Mesh& m, const std::string& stem) {
  std::vector<double> code(static_cast<std::size_t>(m.n_cells()));
  std::vector<Vec3> u(code.size(), Vec3(0.0, 0.0, 0.3));  // flow along z
  for (Index c = 0; c < m.n_cells(); ++c) code[c] = c;
  const fs::path file =
      fs::temp_directory_path() / (stem + "_" + std::to_string(::getpid()) + ".vtu");
  io::write_vtu(file, m, io::FieldSet{{{"code", code}}, {{"velocity", u}}, {}});
  io::VtkDataSet d = io::read_vtk_xml(file);
  fs::remove(file);
  return d;
}

// The box [0, 1] x [0, 2] x [0, 3], 2 x 3 x 4 hexahedra or 6 tetrahedra each.
void check_box_cuts(bool tetrahedra) {
  const mesh::Mesh m = mesh::make_box_3d({Vec3(0, 0, 0), Vec3(1, 2, 3), 2, 3, 4, tetrahedra});
  const io::VtkDataSet grid = written_and_read(m, tetrahedra ? "tet_box" : "hex_box");
  const mesh::PointLocator locator(m);
  ASSERT_TRUE(is_3d_grid(grid));
  // Normal to y through y = 0.7 (between grid lines), and through y = 2/3 and y = 4/3 (grid
  // lines: faces lie in the plane); normal to x at a grid line and off it.
  for (const auto& [axis, at, area] :
       std::vector<std::tuple<int, double, double>>{{1, 0.7, 3.0},
                                                    {1, 2.0 / 3.0, 3.0},
                                                    {1, 4.0 / 3.0, 3.0},
                                                    {0, 0.5, 6.0},
                                                    {0, 0.123, 6.0},
                                                    {2, 0.75, 2.0}}) {
    SCOPED_TRACE("axis " + std::to_string(axis) + " at " + std::to_string(at));
    Vec3 o(0.5, 1.0, 1.5);
    o[axis] = at;
    const CutPlane plane = CutPlane::normal_to_axis(axis, o);
    const Snapshot s = snapshot_from_vtk({0.0, &grid, nullptr, nullptr}, plane);
    ASSERT_GT(s.mesh.n_cells(), 0);
    double total = 0.0;
    const CellField* code = s.find_field("code");
    ASSERT_NE(code, nullptr);
    ASSERT_EQ(code->values.size(), static_cast<std::size_t>(s.mesh.n_cells()));
    for (Index c = 0; c < s.mesh.n_cells(); ++c) {
      const double a = polygon_area(s.mesh, c);
      EXPECT_GT(a, 0.0) << "polygon " << c << " is not counter-clockwise";
      total += a;
      // The polygon's centre, back in 3D, lies in the cell whose value it carries.
      const auto uv = polygon_centre(s.mesh, c);
      const Vec3 x = plane.origin + uv[0] * plane.u + uv[1] * plane.v;
      const Index cell = static_cast<Index>(code->values[c]);
      EXPECT_TRUE(locator.contains(cell, x)) << "polygon " << c;
    }
    EXPECT_NEAR(total, area, 1e-12);
    const CellField* speed = s.find_field("velocity_magnitude");
    ASSERT_NE(speed, nullptr);
    EXPECT_DOUBLE_EQ(speed->values.front(), 0.3);
  }
}

TEST(PlaneCut, TetrahedraTileTheCrossSection) {
  check_box_cuts(true);
}
TEST(PlaneCut, HexahedraTileTheCrossSection) {
  check_box_cuts(false);
}

TEST(PlaneCut, ConvexHullDropsInnerAndRepeatedPoints) {
  const auto h = convex_hull({{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0.5}, {1, 0}, {0.5, 0}});
  ASSERT_EQ(h.size(), 4u);
  EXPECT_EQ(h[0], (std::array<double, 2>{0, 0}));
  EXPECT_EQ(h[1], (std::array<double, 2>{1, 0}));
  EXPECT_EQ(h[2], (std::array<double, 2>{1, 1}));
  EXPECT_EQ(convex_hull({{0, 0}, {1, 1}, {2, 2}}).size(), 2u);  // collinear: no polygon
}

TEST(PlaneCut, MidPlaneContainsTheFlowAndParticlesAreCutToDisks) {
  // A duct 1 x 1 x 3 along z, flow along z: the plane contains z, through the centre.
  const mesh::Mesh m = mesh::make_box_3d({Vec3(0, 0, 0), Vec3(1, 1, 3), 2, 2, 3, true});
  const io::VtkDataSet grid = written_and_read(m, "duct");
  const CutPlane mid = mid_plane(grid);
  EXPECT_NEAR(std::abs(mid.normal.z()), 0.0, 0.0);
  EXPECT_EQ(mid.u, Vec3(0, 0, 1));  // the flow direction drawn horizontally
  EXPECT_EQ(mid.origin, Vec3(0.5, 0.5, 1.5));
  // Particles at distances 0, 0.6 r and 1.2 r from the plane.
  const double r = 0.1;
  const std::vector<Vec3> x = {mid.origin, mid.origin + 0.6 * r * mid.normal + 0.2 * mid.u,
                               mid.origin + 1.2 * r * mid.normal};
  const std::vector<double> radius(3, r);
  const fs::path file = fs::temp_directory_path() / ("cut_" + std::to_string(::getpid()) + ".vtp");
  io::write_vtp_points(file, x, io::FieldSet{{{"radius", radius}}, {}, {}});
  const io::VtkDataSet cloud = io::read_vtk_xml(file);
  fs::remove(file);
  const Snapshot s = snapshot_from_vtk({1.0, &grid, &cloud, nullptr});
  ASSERT_EQ(s.particles.size(), 2u);
  EXPECT_NEAR(s.particles.radius[0], r, 1e-15);
  EXPECT_NEAR(s.particles.radius[1], 0.8 * r, 1e-15);
  EXPECT_NEAR(s.particles.centre[1][0], 0.2, 1e-15);
  EXPECT_EQ(s.x_label, "z");
}

}  // namespace
}  // namespace frazil::render
