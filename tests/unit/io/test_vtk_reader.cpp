// The VTK reader (io/vtk_reader.hpp, io/pvd_reader.hpp) against frazil's own writers in every
// encoding (what is written comes back, bit for bit), against files written by VTK's own
// python writers (write_vtk_reference.py, every data mode and header type, values checked
// against the formulas the script documents), and against damaged files.

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "io/base64.hpp"
#include "io/pvd_collection.hpp"
#include "io/pvd_reader.hpp"
#include "io/vtk_polydata.hpp"
#include "io/vtk_reader.hpp"
#include "io/vtk_unstructured.hpp"
#include "mesh/mesh.hpp"

namespace frazil::io {
namespace {

namespace fs = std::filesystem;

fs::path test_dir() {
  const fs::path d =
      fs::temp_directory_path() / ("frazil_vtk_reader_" + std::to_string(::getpid()) + "_" +
                                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(Base64Decode, Rfc4648VectorsAndErrors) {
  auto dec = [](std::string_view s) {
    const auto b = base64_decode(s);
    return b ? std::string(reinterpret_cast<const char*>(b->data()), b->size()) : "<invalid>";
  };
  EXPECT_EQ(dec(""), "");
  EXPECT_EQ(dec("Zg=="), "f");
  EXPECT_EQ(dec("Zm8="), "fo");
  EXPECT_EQ(dec("Zm9v"), "foo");
  EXPECT_EQ(dec("Zm9vYg=="), "foob");
  EXPECT_EQ(dec("Zm9v\n YmFy"), "foobar");
  EXPECT_EQ(dec("Zm9v*mFy"), "<invalid>");
  EXPECT_EQ(dec("Zm9vY"), "<invalid>");
}

const char* encoding_name(VtkEncoding e) {
  return e == VtkEncoding::ascii ? "ascii" : e == VtkEncoding::base64 ? "base64" : "appended";
}

TEST(VtkReader, ReadsBackFrazilsGridInEveryEncoding) {
  const mesh::Mesh m = mesh::make_channel_2d({2.0, 1.0, 5, 3, 2.0, true});  // triangles
  std::vector<double> alpha(static_cast<std::size_t>(m.n_cells()));
  std::vector<Vec3> u(alpha.size());
  std::vector<std::int32_t> flag(alpha.size());
  for (Index c = 0; c < m.n_cells(); ++c) {
    alpha[c] = std::sqrt(2.0) * c - 1.0 / 3.0;  // digits that ascii must keep
    u[c] = Vec3(c, -0.1 * c, 1e-300 * c);
    flag[c] = static_cast<std::int32_t>(c % 3) - 1;
  }
  std::vector<double> phi(static_cast<std::size_t>(m.n_points()));
  for (Index p = 0; p < m.n_points(); ++p) phi[p] = std::exp(0.1 * p);
  const FieldSet cells{{{"solid_fraction", alpha}}, {{"velocity", u}}, {{"flag", flag}}};
  const FieldSet points{{{"phi", phi}}, {}, {}};
  const fs::path dir = test_dir();
  for (const VtkEncoding e : {VtkEncoding::ascii, VtkEncoding::base64, VtkEncoding::appended}) {
    SCOPED_TRACE(encoding_name(e));
    const fs::path file = dir / (std::string(encoding_name(e)) + ".vtu");
    write_vtu(file, m, cells, points, {e});
    const VtkDataSet d = read_vtk_xml(file);
    EXPECT_EQ(d.type, "UnstructuredGrid");
    ASSERT_EQ(d.points.size(), static_cast<std::size_t>(m.n_points()));
    for (Index p = 0; p < m.n_points(); ++p) {
      EXPECT_EQ(d.points[p].x(), m.points()[p].x());
      EXPECT_EQ(d.points[p].y(), m.points()[p].y());
      EXPECT_EQ(d.points[p].z(), 0.0);
    }
    ASSERT_EQ(d.cells.size(), static_cast<std::size_t>(m.n_cells()));
    for (Index c = 0; c < m.n_cells(); ++c) {
      const auto cp = m.cell_points(c);
      EXPECT_EQ(d.cells.points_of(c), std::vector<std::int64_t>(cp.begin(), cp.end()));
      EXPECT_EQ(d.cells.types[c], 5);  // VTK_TRIANGLE
    }
    const VtkArray* a = d.find_cell_array("solid_fraction");
    const VtkArray* v = d.find_cell_array("velocity");
    const VtkArray* f = d.find_cell_array("flag");
    const VtkArray* q = d.find_point_array("phi");
    ASSERT_TRUE(a && v && f && q);
    EXPECT_EQ(v->components, 3);
    for (Index c = 0; c < m.n_cells(); ++c) {
      EXPECT_EQ(a->values[c], alpha[c]);
      for (int k = 0; k < 3; ++k) EXPECT_EQ(v->values[3 * c + k], u[c][k]);
      EXPECT_EQ(f->values[c], flag[c]);
    }
    for (Index p = 0; p < m.n_points(); ++p) EXPECT_EQ(q->values[p], phi[p]);
    EXPECT_EQ(d.find_cell_array("pressure"), nullptr);
  }
}

TEST(VtkReader, ReadsBackFrazilsParticlesAndContacts) {
  const std::vector<Vec3> x = {{0.1, 0.2, 0.3}, {-1.0, 2.0, 1e-7}, {5.0, 6.0, 7.0}};
  const std::vector<double> r = {1e-4, 2e-4, 1.5e-4};
  const std::vector<std::int32_t> state = {0, 1, 2};
  const std::vector<Index> ends = {0, 1, 1, 2};
  const std::vector<double> force = {3.5, 0.25};
  const fs::path dir = test_dir();
  for (const VtkEncoding e : {VtkEncoding::ascii, VtkEncoding::base64, VtkEncoding::appended}) {
    SCOPED_TRACE(encoding_name(e));
    write_vtp_points(dir / "p.vtp", x, FieldSet{{{"radius", r}}, {}, {{"state", state}}}, {e});
    const VtkDataSet p = read_vtk_xml(dir / "p.vtp");
    EXPECT_EQ(p.type, "PolyData");
    ASSERT_EQ(p.points.size(), 3u);
    EXPECT_EQ(p.verts.size(), 3u);
    EXPECT_EQ(p.points[1], x[1]);
    EXPECT_EQ(p.find_point_array("radius")->values, r);
    EXPECT_EQ(p.find_point_array("state")->values, std::vector<double>({0, 1, 2}));

    write_vtp_lines(dir / "c.vtp", x, ends, FieldSet{{{"force", force}}, {}, {}}, {}, {e});
    const VtkDataSet c = read_vtk_xml(dir / "c.vtp");
    ASSERT_EQ(c.lines.size(), 2u);
    EXPECT_EQ(c.lines.points_of(1), std::vector<std::int64_t>({1, 2}));
    EXPECT_EQ(c.find_cell_array("force")->values, force);
  }
}

TEST(VtkReader, ReadsFilesWrittenByVtkItself) {
  const fs::path dir = test_dir();
  const std::string cmd = std::string("/usr/bin/python3 ") + FRAZIL_SOURCE_DIR +
                          "/tests/unit/io/write_vtk_reference.py " + dir.string();
  if (std::system("/usr/bin/python3 -c 'import vtkmodules.vtkIOXML' > /dev/null 2>&1") != 0) {
    GTEST_SKIP() << "/usr/bin/python3 cannot import vtk (python3-vtk9)";
  }
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  int files = 0;
  for (const char* mode : {"ascii", "binary", "raw", "appended64"}) {
    for (const char* header : {"UInt32", "UInt64"}) {
      const std::string tag = std::string(mode) + "_" + header;
      SCOPED_TRACE(tag);
      const VtkDataSet g = read_vtk_xml(dir / ("grid_" + tag + ".vtu"));
      ASSERT_EQ(g.points.size(), 12u);
      for (int i = 0; i < 12; ++i) {
        EXPECT_EQ(g.points[i], Vec3(i, i * i / 10.0, -i));
      }
      ASSERT_EQ(g.cells.size(), 3u);
      EXPECT_EQ(g.cells.types, std::vector<int>({10, 10, 12}));
      EXPECT_EQ(g.cells.points_of(1), std::vector<std::int64_t>({1, 2, 3, 4}));
      EXPECT_EQ(g.cells.points_of(2), std::vector<std::int64_t>({4, 5, 6, 7, 8, 9, 10, 11}));
      const VtkArray* alpha = g.find_cell_array("alpha");
      const VtkArray* vel = g.find_cell_array("velocity");
      const VtkArray* state = g.find_cell_array("state");
      const VtkArray* phi = g.find_point_array("phi");
      ASSERT_TRUE(alpha && vel && state && phi);
      ASSERT_EQ(vel->components, 3);
      for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(alpha->values[c], 0.5 * c + 0.125);
        EXPECT_EQ(vel->values[3 * c + 0], c);
        EXPECT_EQ(vel->values[3 * c + 1], -c);
        EXPECT_EQ(vel->values[3 * c + 2], 2 * c);
        EXPECT_EQ(state->values[c], c - 1);
      }
      for (int i = 0; i < 12; ++i) EXPECT_EQ(phi->values[i], 1.5 * i);

      const VtkDataSet p = read_vtk_xml(dir / ("cloud_" + tag + ".vtp"));
      ASSERT_EQ(p.points.size(), 5u);
      EXPECT_EQ(p.verts.size(), 5u);
      ASSERT_EQ(p.lines.size(), 2u);
      EXPECT_EQ(p.lines.points_of(1), std::vector<std::int64_t>({2, 4}));
      for (int i = 0; i < 5; ++i) {
        EXPECT_EQ(p.points[i], Vec3(0.1 * i, 0.2 * i, 0.3 * i));
        EXPECT_EQ(p.find_point_array("radius")->values[i], 1e-4 * (i + 1));
        EXPECT_EQ(p.find_point_array("state")->values[i], i % 3);
      }
      EXPECT_EQ(p.find_cell_array("force")->values, std::vector<double>({0, 0, 0, 0, 0, 2.5, 7.5}));
      files += 2;
    }
  }
  EXPECT_EQ(files, 16);
}

TEST(VtkReader, RefusesDamagedOrCompressedFiles) {
  const mesh::Mesh m = mesh::make_channel_2d({1.0, 1.0, 2, 2});
  std::vector<double> alpha(4, 0.5);
  const std::string good = vtu_content(m, FieldSet{{{"solid_fraction", alpha}}, {}, {}}, {}, {});
  EXPECT_NO_THROW(parse_vtk_xml(good, "good.vtu"));
  // Truncated inside the appended block.
  EXPECT_THROW(parse_vtk_xml(good.substr(0, good.size() - 60), "cut.vtu"), InputError);
  // A compressed file.
  std::string zipped = good;
  zipped.replace(zipped.find("header_type"), 0, "compressor=\"vtkZLibDataCompressor\" ");
  try {
    parse_vtk_xml(zipped, "zipped.vtu");
    ADD_FAILURE() << "a compressed file was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("compressed"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("zipped.vtu"), std::string::npos) << e.what();
  }
  // A cell array shorter than the cells.
  const std::string ascii =
      vtu_content(m, FieldSet{{{"solid_fraction", alpha}}, {}, {}}, {}, {VtkEncoding::ascii});
  std::string short_array = ascii;
  const std::size_t at = short_array.find("Name=\"solid_fraction\"");
  const std::size_t value = short_array.find("0.5", at);
  short_array.erase(value, 4);
  EXPECT_THROW(parse_vtk_xml(short_array, "short.vtu"), InputError);
  // Not a number in ascii data.
  std::string word = ascii;
  word.replace(word.find("0.5", at), 3, "abc");
  EXPECT_THROW(parse_vtk_xml(word, "word.vtu"), InputError);
  EXPECT_THROW(parse_vtk_xml("<html></html>", "page.html"), InputError);
}

TEST(PvdReader, ReadsCollectionsFrazilWritesAndFindsTheNearestTime) {
  const fs::path dir = test_dir();
  PvdCollection pvd(dir / "fields.pvd");
  pvd.add(0.25, "fields/fields_00000.vtu");
  pvd.add(0.5, dir / "fields" / "fields_00001.vtu");
  pvd.add(1.0, "fields/fields_00002.vtu");
  const std::vector<PvdEntry> e = read_pvd(dir / "fields.pvd");
  ASSERT_EQ(e.size(), 3u);
  EXPECT_EQ(e[1].time, 0.5);
  EXPECT_EQ(e[1].file, dir / "fields" / "fields_00001.vtu");
  EXPECT_EQ(e[2].file, dir / "fields/fields_00002.vtu");
  EXPECT_EQ(nearest_entry(e, 0.7)->time, 0.5);
  EXPECT_EQ(nearest_entry(e, 0.8)->time, 1.0);
  EXPECT_EQ(nearest_entry(e, -5.0)->time, 0.25);
  EXPECT_FALSE(nearest_entry({}, 1.0));
  std::ofstream(dir / "bad.pvd") << "<VTKFile type=\"Collection\"><Collection>"
                                    "<DataSet timestep=\"x\" file=\"a.vtu\"/></Collection>"
                                    "</VTKFile>";
  EXPECT_THROW(read_pvd(dir / "bad.pvd"), InputError);
  EXPECT_THROW(read_pvd(dir / "missing.pvd"), InputError);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace frazil::io
