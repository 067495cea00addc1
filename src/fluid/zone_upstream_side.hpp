#pragma once
// The upstream side of each face of a porous jump zone, from a patch the flow comes from.
//
// The cells fall into sides: the connected components of the cell graph without the faces of
// every porous jump zone of the case (as PorousJump builds them, porous_jump.hpp). The sides are
// numbered by the least number of zones a path from the patch's cells crosses (breadth-first
// over the zones' faces): the inlet's side is 0, the side behind a filter 1, behind a second
// filter in series 2; a filter and a by-pass valve in parallel branches both lead from side 0 to
// side 1. A face's upstream cell is the one on the side nearer the patch. This orients a curved
// or folded zone face by face, whatever the faces' owner/neighbour order (a Gmsh mesh's is
// arbitrary), where one flow direction for the whole zone would fail.

#include <span>
#include <vector>

#include "core/types.hpp"
#include "mesh/mesh.hpp"

namespace frazil::fluid {

// +1 where the owner of faces[k] is upstream, -1 where its neighbour is. all_zone_faces: the
// faces of every porous jump zone (faces among them). Throws InputError naming the face when its
// two cells are on one side (the zones do not separate the domain there), when its sides are
// equally far from the patch (a loop of zones around a side) or when neither is reached from it.
std::vector<int> upstream_signs(const mesh::Mesh& mesh, std::span<const Index> all_zone_faces,
                                const mesh::Patch& upstream_patch, std::span<const Index> faces);

}  // namespace frazil::fluid
