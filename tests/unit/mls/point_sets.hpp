#pragma once
// Test point clouds for the MLS tests (tests/unit/mls and tests/verification/mls).
//
// All clouds fill the unit square / cube [0, 1]^d with spacing h = 1/n:
//   structured  cell centres of an n^d grid of squares / cubes;
//   jittered    the same, each coordinate moved by a uniform random ±30 % of h;
//   simplex     centroids of the triangles of the n^2 squares split along a diagonal
//               (2 per square), or of the 6 Kuhn tetrahedra of each of the n^3 cubes.
// A brute-force k-nearest search gives reference stencils independent of the kd-tree.

#include <algorithm>
#include <array>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "core/types.hpp"

namespace frazil::mls::testing {

enum class CloudKind { structured, jittered, simplex };

inline std::string cloud_name(CloudKind k) {
  switch (k) {
    case CloudKind::structured:
      return "structured";
    case CloudKind::jittered:
      return "jittered";
    case CloudKind::simplex:
      return "simplex";
  }
  return "?";
}

inline std::vector<Vec3> make_cloud(int dim, CloudKind kind, int n, unsigned seed = 7) {
  std::vector<Vec3> pts;
  const Real h = 1.0 / n;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<Real> jitter(-0.3 * h, 0.3 * h);
  const int nz = dim == 3 ? n : 1;
  for (int k = 0; k < nz; ++k) {
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        const Vec3 lo(i * h, j * h, dim == 3 ? k * h : 0.0);
        if (kind != CloudKind::simplex) {
          Vec3 c = lo + Vec3(0.5 * h, 0.5 * h, dim == 3 ? 0.5 * h : 0.0);
          if (kind == CloudKind::jittered) {
            c.x() += jitter(rng);
            c.y() += jitter(rng);
            if (dim == 3) c.z() += jitter(rng);
          }
          pts.push_back(c);
        } else if (dim == 2) {
          // Split along the diagonal (0,0)-(1,1): triangles {00, 10, 11} and {00, 11, 01}.
          const Vec3 v00 = lo, v10 = lo + Vec3(h, 0, 0), v11 = lo + Vec3(h, h, 0),
                     v01 = lo + Vec3(0, h, 0);
          pts.push_back((v00 + v10 + v11) / 3.0);
          pts.push_back((v00 + v11 + v01) / 3.0);
        } else {
          // Kuhn subdivision: one tetrahedron per permutation of the axes, along the path
          // 000 → e_a → e_a + e_b → 111.
          std::array<int, 3> perm = {0, 1, 2};
          do {
            Vec3 v = lo;
            Vec3 sum = v;
            for (int s = 0; s < 3; ++s) {
              v[perm[s]] += h;
              sum += v;
            }
            pts.push_back(sum / 4.0);
          } while (std::next_permutation(perm.begin(), perm.end()));
        }
      }
    }
  }
  return pts;
}

// Indices of the k points nearest to q (brute force, ties broken by index).
inline std::vector<Index> brute_knn(const std::vector<Vec3>& pts, const Vec3& q, int k) {
  std::vector<Index> idx(pts.size());
  std::iota(idx.begin(), idx.end(), 0);
  k = std::min<int>(k, static_cast<int>(pts.size()));
  std::partial_sort(idx.begin(), idx.begin() + k, idx.end(), [&](Index a, Index b) {
    const Real da = (pts[a] - q).squaredNorm(), db = (pts[b] - q).squaredNorm();
    return da < db || (da == db && a < b);
  });
  idx.resize(k);
  return idx;
}

inline std::vector<Vec3> gather(const std::vector<Vec3>& pts, const std::vector<Index>& ids) {
  std::vector<Vec3> out;
  out.reserve(ids.size());
  for (Index i : ids) out.push_back(pts[i]);
  return out;
}

// x^α (α = exponents) and its derivative D^β, exact.
inline Real monomial_derivative(const std::array<int, 3>& a, const std::array<int, 3>& b,
                                const Vec3& x) {
  Real v = 1.0;
  for (int k = 0; k < 3; ++k) {
    if (b[k] > a[k]) return 0.0;
    for (int t = 0; t < b[k]; ++t) v *= a[k] - t;
    for (int t = 0; t < a[k] - b[k]; ++t) v *= x[k];
  }
  return v;
}

}  // namespace frazil::mls::testing
