// Current Gmsh model -> frazil mesh (model_to_mesh.hpp).

#include "mesh_gmsh/model_to_mesh.hpp"

#include <gmsh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <span>
#include <sstream>
#include <unordered_map>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "mesh/cell_builder.hpp"
#include "mesh_gmsh/element_types.hpp"
#include "mesh_gmsh/point_cells.hpp"

namespace frazil::mesh_gmsh::detail {

namespace {

using mesh::CellType;
using Tag = std::size_t;

constexpr Index kPad = std::numeric_limits<Index>::max();
using FaceKey = std::array<Index, 4>;
struct FaceKeyHash {
  std::size_t operator()(const FaceKey& k) const {
    std::size_t h = 1469598103934665603ull;
    for (Index v : k)
      h = (h ^ static_cast<std::size_t>(static_cast<std::uint32_t>(v))) * 1099511628211ull;
    return h;
  }
};
FaceKey key_of(std::span<const Index> pts) {
  FaceKey k{kPad, kPad, kPad, kPad};
  std::copy(pts.begin(), pts.end(), k.begin());
  std::sort(k.begin(), k.end());
  return k;
}

// A dimension d-1 physical group and what it becomes.
struct Group {
  std::string name;
  std::optional<PatchSpec> spec;
  Index patch = kInvalidIndex;
  Index zone = kInvalidIndex;
  bool has_role() const { return patch != kInvalidIndex || zone != kInvalidIndex; }
};
// Where a hashed face came from.
struct FaceRef {
  Index group;
  Tag element;
  int entity;
};

// The fluid cells as read from Gmsh, before orientation.
struct RawCells {
  std::vector<int> type;
  std::vector<Tag> element;
  std::vector<int> entity;
  std::vector<Index> offset{0};
  std::vector<Tag> nodes;
};

class Converter {
 public:
  explicit Converter(const ModelToMeshOptions& o) : opt_(o) {}

  mesh::Mesh run() {
    dim_ = mesh_dimension(SourceLocation{opt_.source});
    read_cells(fluid_entities());
    number_nodes();
    build_cells();
    read_groups();
    return build();
  }

 private:
  [[noreturn]] void fail(const std::string& message) const {
    throw InputError(message, SourceLocation{opt_.source});
  }
  std::string entity_text(int dim, int tag) const {
    return "entity (dimension " + std::to_string(dim) + ", tag " + std::to_string(tag) + ")";
  }

  std::string group_name(int dim, int tag) const {
    std::string name;
    gmsh::model::getPhysicalName(dim, tag, name);
    return name.empty() ? "group_" + std::to_string(tag) : name;
  }

  std::vector<int> fluid_entities() {
    gmsh::vectorpair groups;
    gmsh::model::getPhysicalGroups(groups, dim_);
    std::vector<int> entities;
    int chosen = -1;
    if (!opt_.fluid_region.empty()) {
      for (const auto& [d, tag] : groups) {
        if (group_name(d, tag) == opt_.fluid_region) chosen = tag;
      }
      if (chosen < 0) {
        fail("no physical group '" + opt_.fluid_region + "' of dimension " + std::to_string(dim_) +
             " (the fluid region); groups: " + group_list(groups));
      }
    } else if (groups.size() == 1) {
      chosen = groups[0].second;
    } else if (groups.size() > 1) {
      fail("several physical groups of dimension " + std::to_string(dim_) + " (" +
           group_list(groups) + "); choose the fluid region");
    }
    if (chosen >= 0) {
      gmsh::model::getEntitiesForPhysicalGroup(dim_, chosen, entities);
    } else {
      gmsh::vectorpair all;
      gmsh::model::getEntities(all, dim_);
      for (const auto& dt : all) entities.push_back(dt.second);
    }
    std::sort(entities.begin(), entities.end());
    entities.erase(std::unique(entities.begin(), entities.end()), entities.end());
    return entities;
  }
  std::string group_list(const gmsh::vectorpair& groups) const {
    std::string s;
    for (const auto& [d, tag] : groups) s += (s.empty() ? "'" : ", '") + group_name(d, tag) + "'";
    return s.empty() ? "none" : s;
  }

  void read_cells(const std::vector<int>& entities) {
    for (int e : entities) {
      std::vector<int> types;
      std::vector<std::vector<Tag>> elems, nodes;
      gmsh::model::mesh::getElements(types, elems, nodes, dim_, e);
      for (std::size_t i = 0; i < types.size(); ++i) {
        const TypeInfo info = *supported_type(types[i]);
        const std::size_t n = static_cast<std::size_t>(info.n_nodes);
        if (nodes[i].size() != elems[i].size() * n) {
          fail("inconsistent element data in " + entity_text(dim_, e));
        }
        for (std::size_t k = 0; k < elems[i].size(); ++k) {
          raw_.type.push_back(types[i]);
          raw_.element.push_back(elems[i][k]);
          raw_.entity.push_back(e);
          raw_.nodes.insert(raw_.nodes.end(), nodes[i].begin() + static_cast<std::ptrdiff_t>(k * n),
                            nodes[i].begin() + static_cast<std::ptrdiff_t>((k + 1) * n));
          raw_.offset.push_back(static_cast<Index>(raw_.nodes.size()));
        }
      }
    }
    if (raw_.type.empty())
      fail("the fluid region has no elements of dimension " + std::to_string(dim_));
  }

  // Compact point ids in increasing node tag; coordinates from Gmsh.
  void number_nodes() {
    used_ = raw_.nodes;
    std::sort(used_.begin(), used_.end());
    used_.erase(std::unique(used_.begin(), used_.end()), used_.end());
    std::vector<Tag> tags;
    std::vector<double> coord, param;
    gmsh::model::mesh::getNodes(tags, coord, param, -1, -1, false, false);
    std::unordered_map<Tag, std::size_t> where;
    where.reserve(tags.size());
    for (std::size_t i = 0; i < tags.size(); ++i) where.emplace(tags[i], i);
    points_.resize(used_.size());
    Real extent = 0.0;
    for (std::size_t p = 0; p < used_.size(); ++p) {
      const auto it = where.find(used_[p]);
      if (it == where.end()) {
        const std::size_t c = first_cell_with_node(used_[p]);
        fail("element " + std::to_string(raw_.element[c]) + " of " +
             entity_text(dim_, raw_.entity[c]) + " refers to node " + std::to_string(used_[p]) +
             ", which is not defined");
      }
      const double* x = coord.data() + 3 * it->second;
      points_[p] = opt_.scale * Vec3(x[0], x[1], x[2]);
      extent = std::max(extent, points_[p].cwiseAbs().maxCoeff());
    }
    if (dim_ == 2) {
      for (std::size_t p = 0; p < used_.size(); ++p) {
        if (std::abs(points_[p].z()) > 1e-12 * std::max(extent, Real(1e-300))) {
          fail("a 2D mesh must lie in the plane z = 0; node " + std::to_string(used_[p]) +
               " has z = " + std::to_string(points_[p].z()));
        }
        points_[p].z() = 0.0;
      }
    }
  }
  std::size_t first_cell_with_node(Tag node) const {
    for (std::size_t c = 0; c < raw_.type.size(); ++c) {
      for (Index k = raw_.offset[c]; k < raw_.offset[c + 1]; ++k) {
        if (raw_.nodes[k] == node) return c;
      }
    }
    return 0;
  }
  Index compact(Tag tag) const {
    const auto it = std::lower_bound(used_.begin(), used_.end(), tag);
    if (it == used_.end() || *it != tag) return kInvalidIndex;
    return static_cast<Index>(it - used_.begin());
  }

  // Orientation and node order (model_to_mesh.hpp, step 3).
  void build_cells() {
    std::vector<Index> p;
    for (std::size_t c = 0; c < raw_.type.size(); ++c) {
      p.clear();
      for (Index k = raw_.offset[c]; k < raw_.offset[c + 1]; ++k)
        p.push_back(compact(raw_.nodes[k]));
      const TypeInfo info = *supported_type(raw_.type[c]);
      auto x = [&](int i) -> const Vec3& { return points_[p[i]]; };
      if (dim_ == 2) {
        Real area2 = 0.0;
        for (std::size_t i = 0; i < p.size(); ++i) {
          const Vec3& a = points_[p[i]];
          const Vec3& b = points_[p[(i + 1) % p.size()]];
          area2 += a.x() * b.y() - b.x() * a.y();
        }
        if (area2 < 0.0) std::reverse(p.begin(), p.end());
      } else {
        const bool quad_base = info.cell == CellType::hexahedron || info.cell == CellType::pyramid;
        const int n_base = quad_base ? 4 : 3;
        const Vec3 normal = quad_base ? Vec3((x(2) - x(0)).cross(x(3) - x(1)))
                                      : Vec3((x(1) - x(0)).cross(x(2) - x(0)));
        Vec3 base = Vec3::Zero(), rest = Vec3::Zero();
        for (int i = 0; i < n_base; ++i) base += x(i);
        for (int i = n_base; i < info.n_nodes; ++i) rest += x(i);
        base /= n_base;
        rest /= (info.n_nodes - n_base);
        const bool positive = normal.dot(rest - base) >= 0.0;
        auto permute = [&p](std::initializer_list<int> order) {
          std::vector<Index> q;
          for (int i : order) q.push_back(p[i]);
          p = q;
        };
        switch (info.cell) {
          case CellType::tetra:
            if (!positive) permute({0, 2, 1, 3});
            break;
          case CellType::hexahedron:
            if (!positive) permute({0, 3, 2, 1, 4, 7, 6, 5});
            break;
          case CellType::pyramid:
            if (!positive) permute({0, 3, 2, 1, 4});
            break;
          case CellType::wedge:
            if (positive) permute({0, 2, 1, 3, 5, 4});  // Gmsh prism -> VTK wedge
            break;
          default:
            break;
        }
      }
      cells_.add(info.cell, std::span<const Index>(p));
    }
  }

  // Hash every d-1 element of a physical group that touches the fluid (step 4), then give the
  // group its patch or zone (step 5).
  void read_groups() {
    gmsh::vectorpair groups;
    gmsh::model::getPhysicalGroups(groups, dim_ - 1);
    if (opt_.roles_from_case && !groups.empty()) {
      point_cells_.emplace(static_cast<Index>(points_.size()), cells_.offset, cells_.points);
    }
    for (const auto& [d, tag] : groups) {
      const std::string name = group_name(d, tag);
      const Index g = static_cast<Index>(groups_.size());
      groups_.push_back({name, given_spec(name)});
      Placement placement;
      std::vector<int> entities;
      gmsh::model::getEntitiesForPhysicalGroup(d, tag, entities);
      for (int e : entities) {
        std::vector<int> types;
        std::vector<std::vector<Tag>> elems, nodes;
        gmsh::model::mesh::getElements(types, elems, nodes, d, e);
        for (std::size_t i = 0; i < types.size(); ++i) {
          const std::size_t n = static_cast<std::size_t>(supported_type(types[i])->n_nodes);
          std::array<Index, 4> pts{};
          placement.elements += elems[i].size();
          for (std::size_t k = 0; k < elems[i].size(); ++k) {
            bool in_fluid = true;
            for (std::size_t j = 0; j < n; ++j) {
              pts[j] = compact(nodes[i][k * n + j]);
              in_fluid = in_fluid && pts[j] != kInvalidIndex;
            }
            if (!in_fluid) continue;
            placement.touches = true;
            const std::span<const Index> face(pts.data(), n);
            const FaceRef ref{g, elems[i][k], e};
            if (point_cells_) placement.add(point_cells_->count_cells_with(face), ref);
            const auto [it, inserted] = faces_.emplace(key_of(face), ref);
            if (!inserted && it->second.group != g) {
              const std::string other = groups_[it->second.group].name;
              fail(it->second.element == elems[i][k]
                       ? "element " + std::to_string(elems[i][k]) + " of " + entity_text(d, e) +
                             " is in the physical groups '" + other + "' and '" + name +
                             "'; a face may be in one group only"
                       : "element " + std::to_string(elems[i][k]) + " of group '" + name +
                             "' and element " + std::to_string(it->second.element) + " of group '" +
                             other + "' are the same face; a face may be in one group only");
            }
          }
        }
      }
      assign_role(groups_.back(), placement);
    }
  }

  // A group's spec from the caller's mapping, or from the naming convention unless the case
  // gives the roles.
  std::optional<PatchSpec> given_spec(const std::string& name) const {
    if (!opt_.roles_from_case) return resolve_spec(opt_.groups, name);
    const auto it = opt_.groups.find(name);
    if (it == opt_.groups.end()) return std::nullopt;
    return it->second;
  }

  // Where a group's elements lie (counted only when the case gives the roles).
  struct Placement {
    std::size_t elements = 0;
    bool touches = false;  // some element has all its nodes in the fluid
    std::optional<FaceRef> first_boundary, first_internal;
    void add(int n_cells, const FaceRef& ref) {
      if (n_cells == 1 && !first_boundary) first_boundary = ref;
      if (n_cells >= 2 && !first_internal) first_internal = ref;
    }
  };

  // Step 5: an explicit or conventional spec decides; else, when the case gives the roles, the
  // faces do (boundary: a wall patch, internal: a face zone without role); else the group stays
  // without a role, an error once one of its faces is met.
  void assign_role(Group& grp, const Placement& placement) {
    if (!placement.touches) {
      if (opt_.unplaced != nullptr) opt_.unplaced->push_back({grp.name, placement.elements});
      return;
    }
    if (grp.spec) {
      if (grp.spec->is_zone()) {
        add_zone(grp, grp.spec->zone_role);
      } else {
        add_patch(grp, grp.spec->kind, grp.spec->interaction);
      }
      return;
    }
    if (!opt_.roles_from_case) return;
    if (placement.first_boundary && placement.first_internal) {
      fail("physical group '" + grp.name + "' has both boundary faces (" +
           element_text(*placement.first_boundary) + ") and internal faces (" +
           element_text(*placement.first_internal) +
           "); a group must be either a boundary patch or a zone of internal faces");
    }
    if (placement.first_boundary) {
      add_patch(grp, mesh::PatchKind::wall, mesh::ParticleInteraction::block);
    } else if (placement.first_internal) {
      add_zone(grp, "");
    }
  }
  void add_patch(Group& grp, mesh::PatchKind kind, mesh::ParticleInteraction interaction) {
    grp.patch = static_cast<Index>(patches_.size());
    patches_.push_back({grp.name, kind, interaction, 0, 0});
  }
  void add_zone(Group& grp, const std::string& role) {
    grp.zone = static_cast<Index>(zones_.size());
    zones_.push_back({grp.name, role, {}});
  }

  std::string face_text(std::span<const Index> fp) const {
    std::string s = "face (nodes";
    for (Index p : fp) {
      s.push_back(' ');
      s.append(std::to_string(used_[p]));
    }
    s.push_back(')');
    return s;
  }
  std::string owner_text(std::span<const Index> fp) const {
    for (Index c = 0; c < cells_.size(); ++c) {
      const auto begin = cells_.points.begin() + cells_.offset[c];
      const auto end = cells_.points.begin() + cells_.offset[c + 1];
      if (std::all_of(fp.begin(), fp.end(),
                      [&](Index p) { return std::find(begin, end, p) != end; })) {
        return "element " + std::to_string(raw_.element[c]) + " of " +
               entity_text(dim_, raw_.entity[c]);
      }
    }
    return "an element";
  }
  std::string element_text(const FaceRef& ref) const {
    return "element " + std::to_string(ref.element) + " of " + entity_text(dim_ - 1, ref.entity);
  }
  [[noreturn]] void fail_unknown_kind(const Group& g, const FaceRef& ref) const {
    fail("physical group '" + g.name + "' (" + element_text(ref) +
         ") has no known kind: its name does not start with inlet, outlet, wall, symmetry or "
         "filter, and no mapping for it was given");
  }

  mesh::Mesh build() {
    auto boundary = [this](std::span<const Index> fp) -> Index {
      const auto it = faces_.find(key_of(fp));
      if (it == faces_.end() && groups_.empty()) {
        fail(std::string("the mesh has no physical groups of dimension ") +
             (dim_ == 3 ? "2 (Physical Surface)" : "1 (Physical Curve)") +
             " to name its patches; every boundary face must belong to a patch group");
      }
      if (it == faces_.end()) {
        fail("boundary " + face_text(fp) + " of " + owner_text(fp) +
             " is in no physical group; every boundary face must belong to a patch group");
      }
      const Group& g = groups_[it->second.group];
      if (!g.has_role()) fail_unknown_kind(g, it->second);
      if (g.zone != kInvalidIndex) {
        fail("face zone group '" + g.name + "' has a face on the boundary (" +
             element_text(it->second) + "); a zone must be made of internal faces");
      }
      return g.patch;
    };
    auto zone = [this](std::span<const Index> fp) -> Index {
      const auto it = faces_.find(key_of(fp));
      if (it == faces_.end()) return kInvalidIndex;
      const Group& g = groups_[it->second.group];
      if (!g.has_role()) fail_unknown_kind(g, it->second);
      if (g.patch != kInvalidIndex) {
        fail("patch group '" + g.name + "' has an internal face (" + element_text(it->second) +
             "); a patch must lie on the boundary (use a name starting with 'filter', or map it "
             "to a zone, for internal faces)");
      }
      return g.zone;
    };
    try {
      return mesh::build_mesh_from_cells(dim_, std::move(points_), cells_, std::move(patches_),
                                         boundary, std::move(zones_), zone);
    } catch (const InputError& e) {
      if (!e.where().file.empty()) throw;
      fail(e.message() + " (cell ids count the fluid elements in file order from 0)");
    }
  }

  const ModelToMeshOptions& opt_;
  int dim_ = -1;
  RawCells raw_;
  std::vector<Tag> used_;  // compact point id -> Gmsh node tag
  std::vector<Vec3> points_;
  mesh::CellList cells_;
  std::vector<Group> groups_;
  std::vector<mesh::Patch> patches_;
  std::vector<mesh::FaceZone> zones_;
  std::unordered_map<FaceKey, FaceRef, FaceKeyHash> faces_;
  std::optional<PointCells> point_cells_;  // built when the case gives the roles
};

}  // namespace

mesh::Mesh model_to_mesh(const ModelToMeshOptions& options) {
  return Converter(options).run();
}

void check_scale(Real scale, const SourceLocation& where) {
  if (!(std::isfinite(scale) && scale > 0.0)) {
    std::ostringstream value;
    value << scale;
    throw InputError("the mesh scale factor must be finite and > 0, got " + value.str(), where);
  }
}

}  // namespace frazil::mesh_gmsh::detail
