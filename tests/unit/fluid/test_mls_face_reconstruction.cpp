// MLS face reconstruction (src/fluid/mls_face_reconstruction.hpp, method.md §1.7, §1.10):
// fed exact cell averages of a polynomial of degree <= p (and, on Dirichlet faces, its point
// values at the boundary Gauss points), the owner- and neighbour-side values and the Gauss-point
// gradients reproduce that polynomial exactly at every face Gauss point — 2D graded and jittered
// quads, split and jittered triangles, 3D hexahedra and Kuhn tetrahedra, p = 1..3, with and
// without Dirichlet boundary nodes (and, for p = 3 in 2D, quartic Gauss-point gradients
// reproducing degree 4). The cell averages come from quadratures written here
// (independent of the module's moment computation). A polynomial of degree p + 1 is not
// reproduced (the check is not vacuous). Built on it: the face-integral pressure gradient
// (mls_gradient.hpp) gives the exact cell average of the gradient of such a polynomial, and the
// face mass-flux correction (mls_flux_correction.hpp) turns linearly interpolated fluxes into the
// exact face integrals rho int u.n dS.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "../mesh/mesh_test_helpers.hpp"
#include "convergence_fit.hpp"
#include "core/error.hpp"
#include "fluid/mls_face_reconstruction.hpp"
#include "fluid/mls_flux_correction.hpp"
#include "fluid/mls_gradient.hpp"

namespace frazil::fluid {
namespace {

// u = sum_{|a| <= deg} c_a x^a with fixed, unequal coefficients; gradient analytic.
struct Poly {
  int deg;
  Real operator()(const Vec3& x) const { return eval(x, -1); }
  // k = -1: value; k = 0..2: d/dx_k.
  Real eval(const Vec3& x, int k) const {
    Real s = 0.0;
    int n = 0;
    for (int t = 0; t <= deg; ++t) {
      for (int a = t; a >= 0; --a) {
        for (int b = t - a; b >= 0; --b) {
          const int c = t - a - b;
          const Real coef = 0.3 + 0.17 * n - 0.05 * n * n / (1.0 + n);
          ++n;
          const int e[3] = {a, b, c};
          Real v = coef;
          for (int d = 0; d < 3; ++d) {
            int ed = e[d];
            if (d == k) {
              if (ed == 0) {
                v = 0.0;
                break;
              }
              v *= ed;
              --ed;
            }
            v *= std::pow(x[d], ed);
          }
          s += v;
        }
      }
    }
    return s;
  }
};

// Gauss-Legendre on [0, 1], 4 points (exact to degree 7).
const Real kGl[4][2] = {{0.0694318442029737, 0.1739274225687269},
                        {0.3300094782075719, 0.3260725774312731},
                        {0.6699905217924281, 0.3260725774312731},
                        {0.9305681557970263, 0.1739274225687269}};

// 3D cell average: axis-aligned hexahedra by the tensor Gauss rule on the bounding box,
// tetrahedra by the collapsed (Duffy) tensor rule.
Real cell_average_3d(const mesh::Mesh& m, Index c, const Poly& f) {
  const auto pts = m.cell_points(c);
  const auto& X = m.points();
  Real sum = 0.0, vol = 0.0;
  if (pts.size() == 4) {
    const Vec3 A = X[pts[0]], B = X[pts[1]], C = X[pts[2]], D = X[pts[3]];
    for (const auto& ga : kGl) {
      for (const auto& gb : kGl) {
        for (const auto& gc : kGl) {
          const Real a = ga[0], b = gb[0], cc = gc[0];
          const Real x1 = a, x2 = (1 - a) * b, x3 = (1 - a) * (1 - b) * cc;
          const Real w = ga[1] * gb[1] * gc[1] * (1 - a) * (1 - a) * (1 - b);
          sum += w * f(A + x1 * (B - A) + x2 * (C - A) + x3 * (D - A));
          vol += w;
        }
      }
    }
    return sum / vol;
  }
  Vec3 lo = X[pts[0]], hi = X[pts[0]];
  for (const Index p : pts) {
    lo = lo.cwiseMin(X[p]);
    hi = hi.cwiseMax(X[p]);
  }
  for (const auto& ga : kGl) {
    for (const auto& gb : kGl) {
      for (const auto& gc : kGl) {
        const Vec3 x(lo.x() + ga[0] * (hi.x() - lo.x()), lo.y() + gb[0] * (hi.y() - lo.y()),
                     lo.z() + gc[0] * (hi.z() - lo.z()));
        const Real w = ga[1] * gb[1] * gc[1];
        sum += w * f(x);
        vol += w;
      }
    }
  }
  return sum / vol;
}

MlsField field_of(const mesh::Mesh& m, const MlsFaceReconstruction& rec, const Poly& f) {
  MlsField field;
  std::vector<Real>& v = field.values;
  v.resize(static_cast<std::size_t>(rec.n_columns()));
  for (Index c = 0; c < m.n_cells(); ++c) {
    v[c] = m.dim() == 2 ? testing::cell_average(m, c, f) : cell_average_3d(m, c, f);
  }
  for (Index e = 0; e < rec.n_extra(); ++e) v[m.n_cells() + e] = f(rec.extra_point(e));
  rec.prepare(field);
  return field;
}

// Largest error of left/right values and gradients over all Gauss points, relative to
// max(1, |exact|).
struct MaxErr {
  Real value = 0.0, grad = 0.0;
};
MaxErr reconstruction_error(const mesh::Mesh& m, const MlsFaceReconstruction& rec, const Poly& f) {
  const MlsField v = field_of(m, rec, f);
  const auto& qd = rec.quadrature();
  MaxErr e;
  for (Index fc = 0; fc < m.n_faces(); ++fc) {
    for (Index q = qd.offset[fc]; q < qd.offset[fc + 1]; ++q) {
      const Vec3& x = qd.points[q];
      const Real u = f(x);
      const Real sc = std::max(1.0, std::abs(u));
      e.value = std::max(e.value, std::abs(rec.value_left(q, v) - u) / sc);
      if (fc < m.n_internal_faces()) {
        e.value = std::max(e.value, std::abs(rec.value_right(q, v) - u) / sc);
      }
      const Vec3 g = rec.gradient(q, v);
      for (int k = 0; k < m.dim(); ++k) {
        const Real gk = f.eval(x, k);
        e.grad = std::max(e.grad, std::abs(g[k] - gk) / std::max(1.0, std::abs(gk)));
      }
    }
  }
  return e;
}

struct Case {
  std::string name;
  int degree;
};

mesh::Mesh make_mesh(const std::string& name) {
  if (name == "quads") return mesh::make_channel_2d({1.0, 1.0, 9, 8, 1.3, false, std::nullopt});
  if (name == "jittered_quads") {
    return mesh::testing::jittered(
        mesh::make_channel_2d({1.0, 1.0, 10, 10, 1.0, false, std::nullopt}), 0.025, 7);
  }
  if (name == "triangles") {
    return mesh::make_channel_2d({1.0, 1.0, 8, 8, 1.0, true, std::nullopt});
  }
  if (name == "jittered_triangles") {
    return mesh::testing::jittered(mesh::make_channel_2d({1.0, 1.0, 9, 9, 1.0, true, std::nullopt}),
                                   0.025, 3);
  }
  if (name == "hexes") return mesh::make_box_3d({Vec3::Zero(), Vec3(1, 1, 1), 5, 5, 5});
  return mesh::make_box_3d({Vec3::Zero(), Vec3(1, 1, 1), 3, 3, 3, true});
}

class MlsFaceReconstructionTest : public ::testing::TestWithParam<Case> {};

TEST_P(MlsFaceReconstructionTest, ReproducesPolynomialsOfDegreeP) {
  const Case& c = GetParam();
  const mesh::Mesh m = make_mesh(c.name);
  for (const unsigned char dirichlet : {0, 1}) {
    const std::vector<unsigned char> mask(static_cast<std::size_t>(m.n_boundary_faces()),
                                          dirichlet);
    MlsReconstructionOptions opt;
    opt.degree = c.degree;
    opt.point_gradients = true;
    const MlsFaceReconstruction rec(m, opt, mask);
    EXPECT_TRUE(rec.cell_stats().all_at_requested_degree()) << describe(rec.cell_stats());
    EXPECT_TRUE(rec.gauss_stats().all_at_requested_degree()) << describe(rec.gauss_stats());
    EXPECT_EQ(rec.n_extra(), dirichlet ? rec.quadrature().offset[m.n_faces()] -
                                             rec.quadrature().offset[m.n_internal_faces()]
                                       : 0);
    for (int deg = 0; deg <= c.degree; ++deg) {
      const MaxErr e = reconstruction_error(m, rec, Poly{deg});
      EXPECT_LT(e.value, 1e-9) << "degree " << deg << " dirichlet " << int(dirichlet);
      EXPECT_LT(e.grad, 1e-8) << "degree " << deg << " dirichlet " << int(dirichlet);
    }
    // Not vacuous: a polynomial one degree higher is not reproduced.
    const MaxErr e = reconstruction_error(m, rec, Poly{c.degree + 1});
    EXPECT_GT(e.value, 1e-6) << "degree " << c.degree + 1;
  }
}

// A non-polynomial field of n_columns() values (phase shifts it), not yet prepared.
MlsField arbitrary_field(const MlsFaceReconstruction& rec, Real phase = 0.0) {
  MlsField field;
  field.values.resize(static_cast<std::size_t>(rec.n_columns()));
  for (std::size_t k = 0; k < field.values.size(); ++k) {
    field.values[k] = std::sin(1.0 + 0.7 * static_cast<Real>(k) + phase);
  }
  return field;
}

// Every other boundary face Dirichlet, and the jump term (eta = 4/3) with the solver's p = 2
// setting (cubic gradients on tie-complete stencils, fluid_solver.cpp).
std::vector<unsigned char> every_other_face(const mesh::Mesh& m) {
  std::vector<unsigned char> mask(static_cast<std::size_t>(m.n_boundary_faces()), 0);
  for (std::size_t k = 0; k < mask.size(); k += 2) mask[k] = 1;
  return mask;
}
MlsReconstructionOptions solver_options(int degree) {
  MlsReconstructionOptions opt;
  opt.degree = degree;
  opt.gradient_damping = 4.0 / 3.0;
  if (degree == 2) {
    opt.gradient_degree = 3;
    opt.complete_ties = true;
  }
  return opt;
}

// The default face rows (the point rows summed with the quadrature weights, the solver's form)
// give the face mean of the point gradients, jump term included: to round-off for any field,
// and so the exact face mean of the gradient of a polynomial of degree <= p. They hold fewer
// coefficients than the point rows where a face has several points (they share most of their
// stencil nodes). Asking a face-row reconstruction for a point gradient is a logic error.
TEST_P(MlsFaceReconstructionTest, FaceRowsGiveTheMeanOfThePointGradients) {
  const Case& c = GetParam();
  const mesh::Mesh m = make_mesh(c.name);
  const std::vector<unsigned char> mask = every_other_face(m);
  MlsReconstructionOptions opt = solver_options(c.degree);
  const MlsFaceReconstruction faces(m, opt, mask);
  opt.point_gradients = true;
  const MlsFaceReconstruction points(m, opt, mask);
  std::printf("%s p = %d: gradient rows hold %ld coefficients per face, %ld per point\n",
              c.name.c_str(), c.degree, static_cast<long>(faces.gradient_nonzeros()),
              static_cast<long>(points.gradient_nonzeros()));
  if (faces.n_gauss() > m.n_faces()) {
    EXPECT_LT(faces.gradient_nonzeros(), points.gradient_nonzeros());
  } else {  // one point per face (2D, p = 1): the same rows
    EXPECT_EQ(faces.gradient_nonzeros(), points.gradient_nonzeros());
  }
  EXPECT_THROW(faces.gradient(0, MlsField{}), std::logic_error);
  MlsField field = arbitrary_field(faces);
  faces.prepare(field);
  Real diff = 0.0, scale = 0.0;
  for (Index f = 0; f < m.n_faces(); ++f) {
    const Vec3 g = points.face_gradient(f, field);
    diff = std::max(diff, (faces.face_gradient(f, field) - g).norm());
    scale = std::max(scale, g.norm());
  }
  EXPECT_LT(diff, 1e-13 * scale) << "largest face-mean gradient " << scale;
  const Poly poly{c.degree};
  const MlsField exact = field_of(m, faces, poly);
  const auto& qd = faces.quadrature();
  Real err = 0.0;
  for (Index f = 0; f < m.n_faces(); ++f) {
    Vec3 g = Vec3::Zero();
    for (Index q = qd.offset[f]; q < qd.offset[f + 1]; ++q) {
      for (int k = 0; k < m.dim(); ++k) g[k] += qd.weights[q] * poly.eval(qd.points[q], k);
    }
    err = std::max(err, (faces.face_gradient(f, exact) - g).norm() / std::max(1.0, g.norm()));
  }
  EXPECT_LT(err, 1e-8) << "degree " << c.degree;
}

// Three fields prepared in one pass over the rows, and their face gradients from one pass over
// the face row, are those of one call per field, to the bit (the solver's velocity components;
// p = 2 with the jump rows and the cubic gradients).
TEST_P(MlsFaceReconstructionTest, FieldsPreparedTogetherAreThoseOfOneCallEach) {
  const Case& c = GetParam();
  const mesh::Mesh m = make_mesh(c.name);
  const std::vector<unsigned char> mask = every_other_face(m);
  MlsReconstructionOptions opt = solver_options(c.degree);
  const MlsFaceReconstruction rec(m, opt, mask);
  std::array<MlsField, 3> together, single;
  for (int i = 0; i < 3; ++i) {
    together[i] = arbitrary_field(rec, 2.1 * i);
    single[i].values = together[i].values;
    rec.prepare(single[i]);
  }
  rec.prepare(together);
  for (int i = 0; i < 3; ++i) {
    ASSERT_EQ(together[i].derivatives, single[i].derivatives) << i;
    ASSERT_EQ(together[i].high_derivatives, single[i].high_derivatives) << i;
  }
  std::array<Vec3, 3> g;
  for (Index f = 0; f < m.n_faces(); ++f) {
    rec.face_gradients(f, together, g);
    for (int i = 0; i < 3; ++i) ASSERT_EQ(g[i], rec.face_gradient(f, single[i])) << f << " " << i;
  }
  std::array<MlsField, 4> too_many;
  EXPECT_THROW(rec.prepare(too_many), std::logic_error);
}

INSTANTIATE_TEST_SUITE_P(Meshes, MlsFaceReconstructionTest,
                         ::testing::Values(Case{"quads", 1}, Case{"quads", 2}, Case{"quads", 3},
                                           Case{"jittered_quads", 2}, Case{"jittered_quads", 3},
                                           Case{"triangles", 2}, Case{"triangles", 3},
                                           Case{"jittered_triangles", 2},
                                           Case{"jittered_triangles", 3}, Case{"hexes", 2},
                                           Case{"hexes", 3}, Case{"tets", 2}),
                         [](const auto& info) {
                           return info.param.name + "_p" + std::to_string(info.param.degree);
                         });

TEST(MlsFaceReconstruction, CellMomentsOfAUnitSquareCell) {
  // One cell [0,1]^2 (a 1 x 1 channel): <(x - 1/2)^2> = 1/12, <(x-1/2)(y-1/2)> = 0.
  const mesh::Mesh m = mesh::make_channel_2d({1.0, 1.0, 1, 1, 1.0, false, std::nullopt});
  const std::vector<Real> mu = cell_central_moments(m, 3);
  ASSERT_EQ(mu.size(), 10u);
  const Real expected[10] = {1, 0, 0, 1.0 / 12, 0, 1.0 / 12, 0, 0, 0, 0};
  for (int k = 0; k < 10; ++k) EXPECT_NEAR(mu[k], expected[k], 1e-14) << k;
}

// values_only (the pressure's face-integral gradient) skips the Gauss-point gradients and the
// jump rows but leaves the side values as they are, to the bit: hexes and quads with the
// solver's p = 2 setting (cubic gradients and jump rows, fluid_solver.cpp) and p = 3.
TEST(MlsFaceReconstruction, ValuesOnlyKeepsTheSideValues) {
  for (const char* name : {"hexes", "jittered_quads"}) {
    const mesh::Mesh m = make_mesh(name);
    std::vector<unsigned char> mask(static_cast<std::size_t>(m.n_boundary_faces()), 0);
    for (std::size_t k = 0; k < mask.size(); k += 2) mask[k] = 1;
    for (const int p : {2, 3}) {
      MlsReconstructionOptions opt;
      opt.degree = p;
      if (p == 2) {
        opt.gradient_degree = 3;
        opt.complete_ties = true;
        opt.gradient_damping = 4.0 / 3.0;
      }
      const MlsFaceReconstruction full(m, opt, mask);
      opt.values_only = true;
      const MlsFaceReconstruction values(m, opt, mask);
      EXPECT_GT(full.gauss_stats().n_points, 0);
      EXPECT_EQ(values.gauss_stats().n_points, 0);
      ASSERT_EQ(values.n_columns(), full.n_columns());
      MlsField field = arbitrary_field(full), field_full;
      field_full.values = field.values;
      values.prepare(field);
      full.prepare(field_full);
      for (Index q = 0; q < full.n_gauss(); ++q) {
        ASSERT_EQ(values.value_left(q, field), full.value_left(q, field_full))
            << name << " q " << q;
        ASSERT_EQ(values.value_right(q, field), full.value_right(q, field_full))
            << name << " q " << q;
      }
    }
  }
}

TEST(MlsFaceReconstruction, RejectsBadInput) {
  const mesh::Mesh m = mesh::make_channel_2d({1.0, 1.0, 4, 4, 1.0, false, std::nullopt});
  const std::vector<unsigned char> mask(static_cast<std::size_t>(m.n_boundary_faces()), 0);
  MlsReconstructionOptions opt;
  opt.degree = 4;
  EXPECT_THROW(MlsFaceReconstruction(m, opt, mask), InputError);
  opt.degree = 2;
  EXPECT_THROW(MlsFaceReconstruction(m, opt, std::vector<unsigned char>(3, 0)), InputError);
  // A field of the wrong size cannot be prepared.
  const MlsFaceReconstruction rec(m, opt, mask);
  MlsField short_field;
  short_field.values.assign(static_cast<std::size_t>(rec.n_columns()) - 1, 0.0);
  EXPECT_THROW(rec.prepare(short_field), InputError);
  opt.degree = 3;
  opt.gradient_degree = 5;
  EXPECT_THROW(MlsFaceReconstruction(m, opt, mask), InputError);
  // Quartic gradients are 2D only (the 3D cell moments are exact to degree 3).
  const mesh::Mesh box = mesh::make_box_3d({Vec3::Zero(), Vec3(1, 1, 1), 3, 3, 3});
  opt.gradient_degree = 4;
  EXPECT_THROW(MlsFaceReconstruction(
                   box, opt,
                   std::vector<unsigned char>(static_cast<std::size_t>(box.n_boundary_faces()), 0)),
               InputError);
}

// p = 3 with quartic Gauss-point gradients (gradient_degree = 4, the 2D solver setting,
// fluid_solver.cpp): the gradients reproduce every polynomial of degree <= 4 at all Gauss points,
// with and without Dirichlet nodes, and not one of degree 5.
TEST(MlsFaceReconstruction, QuarticGaussPointGradients) {
  for (const std::string name : {"quads", "jittered_triangles"}) {
    const mesh::Mesh m = make_mesh(name);
    for (const unsigned char dirichlet : {0, 1}) {
      const std::vector<unsigned char> mask(static_cast<std::size_t>(m.n_boundary_faces()),
                                            dirichlet);
      MlsReconstructionOptions opt;
      opt.degree = 3;
      opt.gradient_degree = 4;
      opt.point_gradients = true;
      const MlsFaceReconstruction rec(m, opt, mask);
      EXPECT_TRUE(rec.gauss_stats().all_at_requested_degree()) << describe(rec.gauss_stats());
      for (int deg = 0; deg <= 5; ++deg) {
        const Poly f{deg};
        const MlsField v = field_of(m, rec, f);
        Real err = 0.0;
        for (Index q = 0; q < rec.n_gauss(); ++q) {
          const Vec3& x = rec.quadrature().points[q];
          const Vec3 g = rec.gradient(q, v);
          for (int k = 0; k < 2; ++k) {
            err = std::max(err,
                           std::abs(g[k] - f.eval(x, k)) / std::max(1.0, std::abs(f.eval(x, k))));
          }
        }
        if (deg <= 4) {
          EXPECT_LT(err, 1e-8) << name << " degree " << deg << " dirichlet " << int(dirichlet);
        } else {
          EXPECT_GT(err, 1e-6) << name << " degree " << deg << " dirichlet " << int(dirichlet);
        }
      }
    }
  }
}

TEST(MlsFaceIntegralGradient, ExactCellAverageOfTheGradient) {
  const mesh::Mesh m = mesh::testing::jittered(
      mesh::make_channel_2d({1.0, 1.0, 10, 10, 1.0, false, std::nullopt}), 0.025, 5);
  const Index ni = m.n_internal_faces();
  for (const int p : {2, 3}) {
    for (const unsigned char dirichlet : {0, 1}) {
      // Fixed-value faces carry one (centroid) value per face, also at their Gauss-point MLS
      // nodes: exact for a constant boundary value only (mls_gradient.hpp); free faces use the
      // degree-p one-sided polynomial.
      const Poly f{dirichlet ? 0 : p};
      const std::vector<unsigned char> mask(static_cast<std::size_t>(m.n_boundary_faces()),
                                            dirichlet);
      MlsReconstructionOptions opt;
      opt.degree = p;
      const MlsFaceIntegralGradient op(m, opt, mask);
      std::vector<Real> cells(static_cast<std::size_t>(m.n_cells()));
      for (Index c = 0; c < m.n_cells(); ++c) cells[c] = testing::cell_average(m, c, f);
      std::vector<Real> bnd(static_cast<std::size_t>(m.n_boundary_faces()));
      for (Index fc = ni; fc < m.n_faces(); ++fc) bnd[fc - ni] = f(m.face_centroid(fc));
      std::vector<Vec3> grad(static_cast<std::size_t>(m.n_cells()));
      op.apply(cells, bnd, grad);
      for (Index c = 0; c < m.n_cells(); ++c) {
        for (int k = 0; k < 2; ++k) {
          const Real exact =
              testing::cell_average(m, c, [&](const Vec3& x) { return f.eval(x, k); });
          EXPECT_NEAR(grad[c][k], exact, 1e-9 * std::max(1.0, std::abs(exact)))
              << "p " << p << " cell " << c << " k " << k;
        }
      }
    }
  }
  // Not vacuous: a cubic is not differentiated exactly at p = 2.
  const Poly cubic{3};
  MlsReconstructionOptions opt;
  opt.degree = 2;
  const MlsFaceIntegralGradient op(
      m, opt, std::vector<unsigned char>(static_cast<std::size_t>(m.n_boundary_faces()), 0));
  std::vector<Real> cells(static_cast<std::size_t>(m.n_cells()));
  for (Index c = 0; c < m.n_cells(); ++c) cells[c] = testing::cell_average(m, c, cubic);
  std::vector<Vec3> grad(static_cast<std::size_t>(m.n_cells()));
  op.apply(cells, std::vector<Real>(static_cast<std::size_t>(m.n_boundary_faces()), 0.0), grad);
  Real worst = 0.0;
  for (Index c = 0; c < m.n_cells(); ++c) {
    const Real exact = testing::cell_average(m, c, [&](const Vec3& x) { return cubic.eval(x, 0); });
    worst = std::max(worst, std::abs(grad[c][0] - exact));
  }
  EXPECT_GT(worst, 1e-6);
}

TEST(MlsFluxCorrection, RejectsANullReconstruction) {
  EXPECT_THROW(MlsFluxCorrection(std::shared_ptr<const MlsFaceReconstruction>()), InputError);
}

TEST(MlsFluxCorrection, LinearFluxesBecomeExactFaceIntegrals) {
  const mesh::Mesh m = mesh::make_channel_2d({1.0, 1.0, 9, 8, 1.3, false, std::nullopt});
  const FvGeometry geom = build_fv_geometry(m);
  const Index ni = m.n_internal_faces();
  const Real rho = 1.7;
  for (const int p : {2, 3}) {
    // u = (f, g) with polynomials of degree p; the cell field is their exact cell averages.
    const Poly fx{p};
    auto fy = [&](const Vec3& x) { return 0.5 * fx(Vec3(x.y(), x.x(), 0.0)) - 0.2; };
    auto uex = [&](const Vec3& x) { return Vec3(fx(x), fy(x), 0.0); };
    VectorField h(m.n_cells());
    for (Index c = 0; c < m.n_cells(); ++c) {
      h[0][c] = testing::cell_average(m, c, fx);
      h[1][c] = testing::cell_average(m, c, fy);
    }
    BoundaryConditions bcs(m);
    for (const auto& patch : m.patches()) {
      bcs.set(patch.name, PatchBc::velocity_inlet([&](const Vec3& x, Real) { return uex(x); }));
    }
    const BoundaryFaceData bd = evaluate_boundary(m, bcs, 0.0);
    std::vector<Real> flux(static_cast<std::size_t>(m.n_faces()));
    for (Index f = 0; f < m.n_faces(); ++f) {
      const Vec3 uf = f < ni ? Vec3(geom.weight[f] * h.at(m.owner(f)) +
                                    (1.0 - geom.weight[f]) * h.at(m.neighbour(f)))
                             : bd.velocity[f - ni];
      flux[f] = rho * uf.dot(m.face_area_vector(f));
    }
    MlsReconstructionOptions opt;
    opt.degree = p;
    const MlsFluxCorrection corr(m, opt);
    // On a shared reconstruction of the same options and mask (FluidSolver's set-up) the
    // correction is the same, to the bit.
    const MlsFluxCorrection shared(std::make_shared<const MlsFaceReconstruction>(
        m, opt, std::vector<unsigned char>(static_cast<std::size_t>(m.n_boundary_faces()), 0)));
    std::vector<Real> flux_shared = flux;
    corr.apply(m, geom, rho, h, bd, &bcs, 0.0, flux);
    shared.apply(m, geom, rho, h, bd, &bcs, 0.0, flux_shared);
    EXPECT_EQ(flux_shared, flux) << "p " << p;
    // Exact face integral by 3-point Gauss-Legendre along the edge (degree 5).
    const Real gl[3][2] = {{0.5 - 0.5 * std::sqrt(0.6), 5.0 / 18},
                           {0.5, 8.0 / 18},
                           {0.5 + 0.5 * std::sqrt(0.6), 5.0 / 18}};
    for (Index f = 0; f < m.n_faces(); ++f) {
      const auto fp = m.face_points(f);
      const Vec3 a = m.points()[fp[0]], b = m.points()[fp[1]];
      Real exact = 0.0;
      for (const auto& q : gl)
        exact += q[1] * rho * uex(a + q[0] * (b - a)).dot(m.face_area_vector(f));
      EXPECT_NEAR(flux[f], exact, 1e-10) << "p " << p << " face " << f;
    }
  }
}

}  // namespace
}  // namespace frazil::fluid
