#pragma once
// The two sides of a face zone: cells grouped by the connected components of the cell graph
// with the zone's faces taken out (union-find over the other internal faces). A zone that spans
// the flow passage (a filter across a channel or pipe, a closed strainer) leaves its faces'
// owner and neighbour in different components, whatever the zone's shape: this is how a screen
// that is curved or folded is oriented face by face, where a single normal or a test against
// one point would fail. fluid/porous_jump.cpp uses the same construction to tell on which side
// of its zone each cell lies.

#include <span>
#include <vector>

#include "mesh/mesh.hpp"

namespace frazil::mesh {

// side[c] for every cell: the smallest cell id of c's component without the zone faces, so two
// cells are on the same side if and only if their labels are equal. zone_faces: internal faces.
std::vector<Index> zone_sides(const Mesh& mesh, std::span<const Index> zone_faces);

// True if the zone separates every one of its faces' owner from its neighbour.
bool zone_separates(const Mesh& mesh, std::span<const Index> zone_faces,
                    std::span<const Index> side);

}  // namespace frazil::mesh
