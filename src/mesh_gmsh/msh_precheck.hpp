#pragma once
// Structure check of a Gmsh .msh file before Gmsh reads it (Gmsh reference manual, section
// "MSH file format": version 4.1, and the legacy version 2.2; ASCII or binary).
//
// Gmsh's reader trusts what a file declares: a count larger than the data, an element naming a
// node that does not exist or a block size of 10^18 can make it abort, loop or read past its
// buffers. This check reads the sections the reader relies on, without Gmsh, and throws
// frazil::InputError naming the file at the first inconsistency:
//
// - $MeshFormat first: version 4.1 or 2.2, file type 0 (ASCII) or 1 (binary), data size 8 (the
//   size of a size_t in binary files), and for binary files the integer 1 of the machine that
//   wrote it, which must be little-endian like this one;
// - each section closed by its $End marker; a file that ends inside a section is a
//   "truncated file";
// - $PhysicalNames: as many "dimension tag "name"" lines as declared;
// - $Entities (4.1): the declared numbers of points, curves, surfaces and volumes, each with its
//   bounding box, physical tags and (but points) bounding entities;
// - $Nodes (one section): as many nodes as declared, in blocks adding up to the count (4.1);
//   tags >= 1, each used once and, in 4.1, within the header's range; finite coordinates;
// - $Elements (one section, after $Nodes): as many elements as declared, of Gmsh element types
//   1-31, 92 or 93, each with its type's number of nodes, every node a tag of $Nodes;
// - any other section ($Periodic, $NodeData, $Comments, ...) is skipped to its $End marker.
//
// Errors in ASCII files give the line and column of the offending token; in binary files the
// message names the section, block and record and the byte offset.

#include <filesystem>
#include <string>
#include <string_view>

namespace frazil::mesh_gmsh {

// Checks the bytes of a .msh file; `source` names the file in messages.
void precheck_msh(std::string_view bytes, const std::string& source);

// Reads `file` and checks it as above; InputError naming the file if it cannot be read.
void precheck_msh_file(const std::filesystem::path& file);

}  // namespace frazil::mesh_gmsh
