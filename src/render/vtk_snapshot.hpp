#pragma once
// A figure snapshot (figure_data.hpp) built from the VTK files a run writes at one time:
// fields/*.vtu (cell data), particles/*.vtp (radius, state) and contacts/*.vtp (line cells with
// "force"), so that `frazil plot` draws its maps from the run's own output.
//
// 2D (every cell a triangle, quad or polygon): the cells are the polygons, x and y the axes.
// 3D: the cells are cut by a plane (plane_cut.hpp); the particles whose spheres the plane meets
// are drawn as the disks it cuts from them (radius √(r² − d²) at the projected centre, d the
// centre's distance to the plane), and the contacts whose two ends lie within the largest
// particle radius of the plane, projected onto it.
//
// Cell fields: every one-component cell array by its own name, and the velocity magnitude
// "velocity_magnitude" from a three-component "velocity"; units from docs/outputs.md
// (field_unit()).

#include <optional>
#include <string>
#include <string_view>

#include "io/vtk_reader.hpp"
#include "render/figure_data.hpp"
#include "render/plane_cut.hpp"

namespace frazil::render {

// Whether the grid holds 3D cells (tetrahedra, hexahedra, wedges, pyramids, polyhedra).
bool is_3d_grid(const io::VtkDataSet& grid);

// The plane through the centre of the grid's bounding box that contains its main axis, drawn
// horizontally, and is normal to the shorter of the box's two other sides (the later axis when
// they are within 1 %: a pipe
// along x gives the plane z = z_centre, drawn in x and y). The main axis is the coordinate axis
// nearest the mean cell velocity ("velocity" cell data), else the box's longest side.
CutPlane mid_plane(const io::VtkDataSet& grid);

// The unit of a field a run writes ("-", "m/s", "Pa", "Pa·s"), or "" for another name.
std::string field_unit(std::string_view name);

struct VtkSnapshotSources {
  double time = 0.0;
  const io::VtkDataSet* fields = nullptr;     // a .vtu, or null
  const io::VtkDataSet* particles = nullptr;  // a .vtp of points with "radius", or null
  const io::VtkDataSet* contacts = nullptr;   // a .vtp of lines with "force", or null
};

// The snapshot; `plane` is used for a 3D grid (mid_plane() if not given) and for 3D particles
// and contacts. InputError naming the array for particles without "radius" or contacts
// without "force".
Snapshot snapshot_from_vtk(const VtkSnapshotSources& sources,
                           const std::optional<CutPlane>& plane = std::nullopt);

}  // namespace frazil::render
