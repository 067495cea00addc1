// VTK output read back by VTK itself: each file is checked by check_vtk.py, run with Debian's
// /usr/bin/python3 (python3-vtk9), against expectations this test writes as JSON: counts, cell
// types, data arrays (names, components, values), cell volumes against the mesh's (analytically
// tested) volumes, and VTK-side face orientation, which proves the node orders match VTK's.

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "io/base64.hpp"
#include "io/pvd_collection.hpp"
#include "io/vtk_polydata.hpp"
#include "io/vtk_unstructured.hpp"
#include "mesh/cell_builder.hpp"
#include "mesh/mesh.hpp"

namespace frazil::io {
namespace {

namespace fs = std::filesystem;
using mesh::CellType;
using mesh::Mesh;

const char* kPython = "/usr/bin/python3";

bool python_has_vtk() {
  static const bool ok = [] {
    const std::string cmd =
        std::string(kPython) + " -c 'import vtkmodules.vtkIOXML' > /dev/null 2>&1";
    return std::system(cmd.c_str()) == 0;
  }();
  return ok;
}

class VtkTest : public ::testing::Test {
 public:
  void SetUp() override {
    if (!python_has_vtk()) GTEST_SKIP() << kPython << " cannot import vtk (python3-vtk9)";
    dir_ = fs::temp_directory_path() /
           ("frazil_io_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!HasFailure() && !dir_.empty()) fs::remove_all(dir_);
  }
  // Queues `file` with its JSON expectations; verify() checks all queued files in one run of
  // check_vtk.py (one interpreter start per test: importing VTK takes a while).
  void check(const fs::path& file, const std::string& json) {
    pending_ += (pending_.empty() ? "[" : ",") + std::string("{\"file\":\"") + file.string() +
                "\",\"expect\":" + json + "}";
  }
  void verify() {
    ASSERT_FALSE(pending_.empty());
    const fs::path manifest = dir_ / "manifest.json";
    std::ofstream(manifest) << pending_ << "]";
    pending_.clear();
    const std::string cmd = std::string(kPython) + " " + FRAZIL_SOURCE_DIR +
                            "/tests/unit/io/check_vtk.py " + manifest.string() + " 2>&1";
    FILE* pipe = popen(cmd.c_str(), "r");
    ASSERT_NE(pipe, nullptr);
    std::string output;
    char buf[512];
    while (std::fgets(buf, sizeof buf, pipe)) output += buf;
    const int status = pclose(pipe);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << output;
  }
  const fs::path& dir() const { return dir_; }
  void write_and_check_mesh(const Mesh& m, const std::string& stem);

 private:
  fs::path dir_;
  std::string pending_;
};

std::string json_list(const std::vector<double>& v) {
  std::ostringstream s;
  s.precision(17);
  s << "[";
  for (std::size_t i = 0; i < v.size(); ++i) s << (i ? "," : "") << v[i];
  s << "]";
  return s.str();
}

// Expectations for a mesh with a scalar cell field, a vector cell field and a point field.
std::string mesh_expectations(const Mesh& m, const std::vector<double>& scalar,
                              const std::vector<Vec3>& vec, const std::vector<double>& pfield) {
  std::vector<double> types, volumes, flat;
  for (Index c = 0; c < m.n_cells(); ++c) {
    types.push_back(static_cast<double>(m.cell_type(c)));
    volumes.push_back(m.cell_volume(c));
  }
  for (const Vec3& v : vec) flat.insert(flat.end(), {v.x(), v.y(), v.z()});
  std::ostringstream s;
  s << "{\"kind\":\"vtu\",\"n_points\":" << m.n_points() << ",\"n_cells\":" << m.n_cells()
    << ",\"cell_types\":" << json_list(types) << ",\"cell_volumes\":" << json_list(volumes)
    << ",\"check_orientation\":true,\"cell_arrays\":{\"pressure\":" << json_list(scalar)
    << ",\"velocity\":" << json_list(flat) << "},\"point_arrays\":{\"phi\":" << json_list(pfield)
    << "},\"n_components\":{\"velocity\":3}}";
  return s.str();
}

void VtkTest::write_and_check_mesh(const Mesh& m, const std::string& stem) {
  std::vector<double> p(static_cast<std::size_t>(m.n_cells()));
  std::vector<Vec3> u(static_cast<std::size_t>(m.n_cells()));
  for (Index c = 0; c < m.n_cells(); ++c) {
    const Vec3& x = m.cell_centroid(c);
    p[c] = 1.5 + x.x() - 2.0 * x.y() * x.y();
    u[c] = Vec3(x.y(), -x.x(), 0.25 * c);
  }
  std::vector<double> phi(static_cast<std::size_t>(m.n_points()));
  for (Index i = 0; i < m.n_points(); ++i) phi[i] = m.points()[i].norm();
  FieldSet cells{{{"pressure", p}}, {{"velocity", u}}, {}};
  FieldSet points{{{"phi", phi}}, {}, {}};
  for (VtkEncoding e : {VtkEncoding::ascii, VtkEncoding::base64, VtkEncoding::appended}) {
    const fs::path file = dir() / (stem + "_" + std::to_string(static_cast<int>(e)) + ".vtu");
    write_vtu(file, m, cells, points, {e});
    check(file, mesh_expectations(m, p, u, phi));
  }
}

TEST(Base64, Rfc4648Vectors) {
  auto enc = [](const std::string& s) {
    return base64_encode(std::as_bytes(std::span<const char>(s.data(), s.size())));
  };
  EXPECT_EQ(enc(""), "");
  EXPECT_EQ(enc("f"), "Zg==");
  EXPECT_EQ(enc("fo"), "Zm8=");
  EXPECT_EQ(enc("foo"), "Zm9v");
  EXPECT_EQ(enc("foob"), "Zm9vYg==");
  EXPECT_EQ(enc("fooba"), "Zm9vYmE=");
  EXPECT_EQ(enc("foobar"), "Zm9vYmFy");
}

mesh::Patch walls() {
  return {"walls", mesh::PatchKind::wall, mesh::ParticleInteraction::block, 0, 0};
}
auto all_walls = [](std::span<const Index>) { return Index{0}; };

TEST_F(VtkTest, ChannelQuadsAndTriangles) {
  write_and_check_mesh(mesh::make_channel_2d({2.0, 1.0, 6, 3}), "quads");
  write_and_check_mesh(mesh::make_channel_2d({2.0, 1.0, 6, 3, 2.0, true}), "triangles");
  verify();
}

TEST_F(VtkTest, Mixed2DWithPolygon) {
  mesh::CellList cells;
  const std::vector<Vec3> pts = {{0, 0, 0},   {1, 0, 0},     {1, 1, 0},     {0, 1, 0},
                                 {2, 0.5, 0}, {1.5, 1.8, 0}, {0.5, 2.3, 0}, {-0.3, 1.7, 0}};
  cells.add(CellType::quad, {0, 1, 2, 3});
  cells.add(CellType::triangle, {1, 4, 2});
  cells.add(CellType::polygon, {3, 2, 5, 6, 7});
  const Mesh m = mesh::build_mesh_from_cells(2, pts, cells, {walls()}, all_walls);
  ASSERT_EQ(m.cell_type(2), CellType::polygon);
  write_and_check_mesh(m, "mixed2d");
  verify();
}

TEST_F(VtkTest, Mixed3DStandardShapes) {
  // Unit hex, a pyramid on its top, a wedge on its +x side, a tet on the wedge's y = 1 side.
  const std::vector<Vec3> pts = {{0, 0, 0},       {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                 {0, 0, 1},       {1, 0, 1}, {1, 1, 1}, {0, 1, 1},
                                 {0.5, 0.5, 1.6}, {2, 0, 0}, {2, 1, 0}, {1.3, 1.8, 0.3}};
  mesh::CellList cells;
  cells.add(CellType::hexahedron, {0, 1, 2, 3, 4, 5, 6, 7});
  cells.add(CellType::pyramid, {4, 5, 6, 7, 8});
  // Wedge: triangle (1, 9, 5) at y = 0 (right-hand normal -y, away from the top as VTK wants)
  // and (2, 10, 6) at y = 1.
  cells.add(CellType::wedge, {1, 9, 5, 2, 10, 6});
  cells.add(CellType::tetra, {2, 6, 10, 11});
  const Mesh m = mesh::build_mesh_from_cells(3, pts, cells, {walls()}, all_walls);
  ASSERT_EQ(m.n_internal_faces(), 3);
  write_and_check_mesh(m, "mixed3d");
  verify();
}

TEST_F(VtkTest, PolyhedronAndTets) {
  std::vector<Vec3> pts;
  for (int layer = 0; layer < 2; ++layer) {
    for (int k = 0; k < 6; ++k) {
      const Real t = k * 3.14159265358979323846 / 3;
      pts.emplace_back(std::cos(t), std::sin(t), 2.0 * layer);
    }
  }
  std::vector<std::vector<Index>> faces = {{5, 4, 3, 2, 1, 0}, {6, 7, 8, 9, 10, 11}};
  for (Index k = 0; k < 6; ++k) {
    faces.push_back({k, Index((k + 1) % 6), Index((k + 1) % 6 + 6), Index(k + 6)});
  }
  const Mesh prism = Mesh::from_topology(
      3, pts, faces, std::vector<Index>(8, 0), {},
      {{"walls", mesh::PatchKind::wall, mesh::ParticleInteraction::block, 0, 8}}, {});
  ASSERT_EQ(prism.cell_type(0), CellType::polyhedron);
  write_and_check_mesh(prism, "polyhedron");
  write_and_check_mesh(mesh::make_box_3d({Vec3(0, 0, 0), Vec3(1, 2, 1), 2, 2, 2, true}), "tets");
  write_and_check_mesh(mesh::make_box_3d({Vec3(0, 0, 0), Vec3(1, 2, 1), 2, 3, 2}), "hexes");
  verify();
}

TEST_F(VtkTest, ParticlesAndContactNetwork) {
  const std::vector<Vec3> x = {{0, 0, 0}, {1, 0.5, 0}, {2, 1, 0.5}, {0.5, 2, 1}};
  const std::vector<Real> radius = {0.1, 0.2, 0.15, 0.05};
  const std::vector<Vec3> v = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
  const std::vector<Vec3> fc = {{0, 0, 0}, {2, 0, 0}, {0, -3, 0}, {0, 0, 4}};
  const std::vector<std::int32_t> state = {0, 1, 2, 1};
  FieldSet pd{{{"radius", radius}}, {{"velocity", v}, {"contact_force", fc}}, {{"state", state}}};
  for (VtkEncoding e : {VtkEncoding::ascii, VtkEncoding::base64, VtkEncoding::appended}) {
    const fs::path file = dir() / ("particles_" + std::to_string(static_cast<int>(e)) + ".vtp");
    write_vtp_points(file, x, pd, {e});
    check(file,
          "{\"kind\":\"vtp\",\"n_points\":4,\"n_cells\":4,\"cell_types\":[1,1,1,1],"
          "\"point_arrays\":{\"radius\":[0.1,0.2,0.15,0.05],\"state\":[0,1,2,1],"
          "\"velocity\":[1,0,0,0,1,0,0,0,1,1,1,1],"
          "\"contact_force\":[0,0,0,2,0,0,0,-3,0,0,0,4]},"
          "\"n_components\":{\"velocity\":3,\"contact_force\":3}}");
    const std::vector<Index> pairs = {0, 1, 1, 2, 3, 0};
    const std::vector<Real> force = {1.5, 2.5, 0.25};
    const fs::path lines = dir() / ("contacts_" + std::to_string(static_cast<int>(e)) + ".vtp");
    write_vtp_lines(lines, x, pairs, FieldSet{{{"force", force}}, {}, {}}, {}, {e});
    check(lines,
          "{\"kind\":\"vtp\",\"n_points\":4,\"n_cells\":3,\"cell_types\":[3,3,3],"
          "\"cell_arrays\":{\"force\":[1.5,2.5,0.25]}}");
  }
  verify();
}

TEST_F(VtkTest, PvdCollectionRewrittenEachStep) {
  const Mesh m = mesh::make_channel_2d({1.0, 1.0, 3, 3});
  PvdCollection pvd(dir() / "fields.pvd");
  for (int step = 0; step < 3; ++step) {
    const fs::path file = dir() / "fields" / ("step_" + std::to_string(step) + ".vtu");
    write_vtu(file, m);
    pvd.add(0.5 * step, file);
    // After every step the collection on disk is complete and lists exactly the steps so far.
    std::string times = "[";
    for (int k = 0; k <= step; ++k) times += (k ? "," : "") + std::to_string(0.5 * k);
    // Snapshot the .pvd as it is now (same folder, so its relative file names still resolve).
    const fs::path snapshot = dir() / ("fields_after_" + std::to_string(step) + ".pvd");
    fs::copy_file(pvd.path(), snapshot);
    check(snapshot, "{\"kind\":\"pvd\",\"times\":" + times + "]}");
  }
  verify();
  EXPECT_EQ(pvd.entries().back().file, "fields/step_2.vtu");
  // No temporary files are left behind by the atomic writes.
  for (const auto& e : fs::recursive_directory_iterator(dir())) {
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
  }
}

TEST_F(VtkTest, Errors) {
  const Mesh m = mesh::make_channel_2d({1.0, 1.0, 2, 2});
  const std::vector<Real> wrong(3, 0.0);
  EXPECT_THROW(write_vtu(dir() / "bad.vtu", m, FieldSet{{{"p", wrong}}, {}, {}}), RunError);
  EXPECT_FALSE(fs::exists(dir() / "bad.vtu"));
  // A folder where the file should go: the rename fails, the target is untouched.
  fs::create_directories(dir() / "taken.vtu" / "x");
  EXPECT_THROW(write_vtu(dir() / "taken.vtu", m), RunError);
  const std::vector<Index> odd = {0, 1, 2};
  const std::vector<Vec3> x(3, Vec3::Zero());
  EXPECT_THROW(write_vtp_lines(dir() / "l.vtp", x, odd), RunError);
}

}  // namespace
}  // namespace frazil::io
