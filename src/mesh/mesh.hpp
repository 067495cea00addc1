#pragma once
// Face-based unstructured mesh in 2D or 3D (docs/architecture.md, "Mesh"; contract in
// docs/notes/mesh-api.md).
//
// Topology as in OpenFOAM: points, faces as point lists (edges in 2D), an owner cell per face
// and a neighbour cell per internal face; cells are implied. Faces are ordered internal first,
// then boundary faces grouped by patch. Every face's point order makes its area vector S_f point
// from owner to neighbour (outward on boundary faces); in 2D the owner lies to the LEFT of the
// edge p0 -> p1 and S_f = (dy, -dx, 0).
//
// Geometry (computed once, in from_topology):
//   2D: polygon area and centroid by the shoelace formula over the counter-clockwise vertices,
//       edge midpoints and normals.
//   3D: face area vector and centroid from the triangle fan around the face's geometric centre
//       (mean of its points); cell volume and centroid by pyramid (tetrahedron) decomposition
//       of that fan from the mean of the face centroids. Both are exact for the polyhedron whose
//       faces are the fan triangles, hence exact for planar faces and consistent (cells close
//       exactly) for non-planar ones. Reference: OpenFOAM primitiveMeshFaceCentresAndAreas /
//       primitiveMeshCellCentresAndVols use the same decomposition.
// Load checks (checks.cpp) run in from_topology and throw frazil::InputError naming the cell,
// face or point at fault.
//
// Storage is CSR (offset + index arrays) throughout; nothing is vector<vector> internally.

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

#include "core/types.hpp"

namespace frazil::mesh {

enum class PatchKind { inlet, outlet, wall, symmetry };
enum class ParticleInteraction { block, escape, stick };

// Boundary faces [start, start + size) of the mesh's face list.
struct Patch {
  std::string name;
  PatchKind kind;
  ParticleInteraction interaction;
  Index start;
  Index size;
};

// A set of internal faces with a role; role "filter" marks the ideal filter.
struct FaceZone {
  std::string name;
  std::string role;
  std::vector<Index> faces;
};

// Cell shapes. The numeric values are the VTK cell type ids (vtkCellType.h).
enum class CellType : int {
  triangle = 5,
  polygon = 7,
  quad = 9,
  tetra = 10,
  hexahedron = 12,
  wedge = 13,  // prism
  pyramid = 14,
  polyhedron = 42,
};
std::string_view cell_type_name(CellType type);
std::string_view patch_kind_name(PatchKind kind);
std::string_view interaction_name(ParticleInteraction interaction);

class Mesh {
 public:
  Mesh() = default;

  int dim() const { return dim_; }
  Index n_points() const { return static_cast<Index>(points_.size()); }
  Index n_cells() const { return static_cast<Index>(cell_volume_.size()); }
  Index n_faces() const { return static_cast<Index>(owner_.size()); }
  Index n_internal_faces() const { return static_cast<Index>(neighbour_.size()); }
  Index n_boundary_faces() const { return n_faces() - n_internal_faces(); }
  bool is_boundary_face(Index f) const { return f >= n_internal_faces(); }

  const std::vector<Vec3>& points() const { return points_; }  // z = 0 in 2D
  // 2 points (an edge) in 2D; ordered so that S_f points owner -> neighbour.
  std::span<const Index> face_points(Index f) const {
    return {face_point_.data() + face_offset_[f],
            static_cast<std::size_t>(face_offset_[f + 1] - face_offset_[f])};
  }
  Index owner(Index f) const { return owner_[f]; }
  // kInvalidIndex on boundary faces.
  Index neighbour(Index f) const { return f < n_internal_faces() ? neighbour_[f] : kInvalidIndex; }
  // Faces of cell c, in increasing face id.
  std::span<const Index> cell_faces(Index c) const {
    return {cell_face_.data() + cell_face_offset_[c],
            static_cast<std::size_t>(cell_face_offset_[c + 1] - cell_face_offset_[c])};
  }
  // 2D: polygon vertices, counter-clockwise. 3D: tetra/hexahedron/wedge/pyramid in VTK node
  // order (vtkCellType.h conventions), general polyhedra: each point once, in first-seen order.
  std::span<const Index> cell_points(Index c) const {
    return {cell_point_.data() + cell_point_offset_[c],
            static_cast<std::size_t>(cell_point_offset_[c + 1] - cell_point_offset_[c])};
  }
  // Face-neighbour cells of c (CSR adjacency; one entry per internal face of c, same order as
  // the internal faces in cell_faces(c)).
  std::span<const Index> cell_cells(Index c) const {
    return {cell_cell_.data() + cell_cell_offset_[c],
            static_cast<std::size_t>(cell_cell_offset_[c + 1] - cell_cell_offset_[c])};
  }
  CellType cell_type(Index c) const { return cell_type_[c]; }

  const Vec3& cell_centroid(Index c) const { return cell_centroid_[c]; }
  Real cell_volume(Index c) const { return cell_volume_[c]; }  // area in 2D
  const Vec3& face_centroid(Index f) const { return face_centroid_[f]; }
  // |S_f| = face area (edge length in 2D); points owner -> neighbour (outward on boundary).
  const Vec3& face_area_vector(Index f) const { return face_area_vector_[f]; }
  Real face_area(Index f) const { return face_area_[f]; }

  const std::vector<Patch>& patches() const { return patches_; }
  Index patch_of_face(Index f) const;                    // kInvalidIndex for internal faces
  const Patch* find_patch(std::string_view name) const;  // nullptr if none
  const std::vector<FaceZone>& face_zones() const { return zones_; }
  const FaceZone* find_zone(std::string_view role) const;  // nullptr if none

  // Angle (rad) between d and S_f; d = x_N - x_P on internal faces, x_f - x_P on boundary faces.
  Real non_orthogonality(Index f) const { return non_orthogonality_[f]; }
  // |x_f - x_i| / |d|, x_i the point where the line x_P + t d crosses the face plane (OpenFOAM
  // definition). Boundary faces: x_i is x_P moved along the face normal onto the face plane.
  Real skewness(Index f) const { return skewness_[f]; }
  Real total_volume() const { return total_volume_; }

  // Built from raw topology; computes geometry and runs the load checks (throws InputError).
  // owner has one entry per face (n_faces); neighbour one per internal face (n_internal).
  static Mesh from_topology(int dim, std::vector<Vec3> points,
                            std::vector<std::vector<Index>> faces,  // internal first, then by patch
                            std::vector<Index> owner, std::vector<Index> neighbour,
                            std::vector<Patch> patches, std::vector<FaceZone> zones);
  // Same, with faces already in CSR form: face f has points
  // face_point[face_offset[f] .. face_offset[f+1]). Preferred for large meshes.
  static Mesh from_csr(int dim, std::vector<Vec3> points, std::vector<Index> face_offset,
                       std::vector<Index> face_point, std::vector<Index> owner,
                       std::vector<Index> neighbour, std::vector<Patch> patches,
                       std::vector<FaceZone> zones);

 private:
  // Stages of from_csr, one per file: topology checks and cell CSR (mesh.cpp), geometry
  // (geometry_2d.cpp / geometry_3d.cpp), cell shapes (cell_types.cpp), checks (checks.cpp).
  void check_topology() const;
  void build_cell_faces();
  void compute_geometry_2d();
  void compute_geometry_3d();
  void classify_cells();
  void compute_quality();
  void check_geometry() const;

  int dim_ = 0;
  std::vector<Vec3> points_;
  std::vector<Index> face_offset_{0};
  std::vector<Index> face_point_;
  std::vector<Index> owner_;
  std::vector<Index> neighbour_;
  std::vector<Index> cell_face_offset_{0};
  std::vector<Index> cell_face_;
  std::vector<Index> cell_point_offset_{0};
  std::vector<Index> cell_point_;
  std::vector<Index> cell_cell_offset_{0};
  std::vector<Index> cell_cell_;
  std::vector<CellType> cell_type_;
  std::vector<Vec3> cell_centroid_;
  std::vector<Real> cell_volume_;
  std::vector<Vec3> face_centroid_;
  std::vector<Vec3> face_area_vector_;
  std::vector<Real> face_area_;
  std::vector<Real> non_orthogonality_;
  std::vector<Real> skewness_;
  std::vector<Patch> patches_;
  std::vector<Index> face_patch_;  // per boundary face (index f - n_internal)
  std::vector<FaceZone> zones_;
  Real total_volume_ = 0.0;
};

// Gauss points on faces for polynomial degree p = 1..3 (method.md §1.8): CSR over faces,
// weights are fractions of |S_f| (sum to 1 per face). Face f has points
// points[offset[f] .. offset[f+1]).
struct FaceQuadrature {
  std::vector<Index> offset;
  std::vector<Vec3> points;
  std::vector<Real> weights;
};
FaceQuadrature face_quadrature(const Mesh&, int degree);

// Generators (src/mesh/generators/*): quads/hexes and split triangles/tets; filter zone at x.
// Channel [0, length] x [0, height]; grading_y = height of the top cell row / height of the
// bottom row (geometric progression, blockMesh simpleGrading convention). filter_x is snapped
// to the nearest interior grid line x = i * length / nx, 1 <= i <= nx - 1.
// Patches: inlet (x=0, inlet, escape), outlet (x=L, outlet, escape), bottom and top (wall, block).
struct ChannelSpec {
  Real length, height;
  Index nx, ny;
  Real grading_y = 1.0;
  bool triangles = false;
  std::optional<Real> filter_x = std::nullopt;
};
Mesh make_channel_2d(const ChannelSpec&);
// Box [lo, hi]; patches inlet (x = lo.x), outlet (x = hi.x, escape), walls (the four others).
// tetrahedra: each hex split into 6 tets along its main diagonal (Kuhn), conforming.
struct BoxSpec {
  Vec3 lo, hi;
  Index nx, ny, nz;
  bool tetrahedra = false;
  std::optional<Real> filter_x = std::nullopt;
};
Mesh make_box_3d(const BoxSpec&);

}  // namespace frazil::mesh
