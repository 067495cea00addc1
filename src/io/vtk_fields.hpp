#pragma once
// Plain-array field descriptions for the VTK writers: a name and a span over caller-owned data
// (one value per cell or per point). Any module can hand its arrays to io without io knowing
// its types, and without modules depending on each other.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/types.hpp"

namespace frazil::io {

struct ScalarField {
  std::string name;
  std::span<const Real> values;
};
struct VectorField {  // written as 3 components (z = 0 in 2D)
  std::string name;
  std::span<const Vec3> values;
};
struct IntField {  // e.g. particle state, ids
  std::string name;
  std::span<const std::int32_t> values;
};

struct FieldSet {
  std::vector<ScalarField> scalars;
  std::vector<VectorField> vectors;
  std::vector<IntField> ints;
  bool empty() const { return scalars.empty() && vectors.empty() && ints.empty(); }
};

// ascii: readable, for debugging; base64: inline binary (format="binary", UInt64 byte-count
// header); appended: raw binary in an <AppendedData encoding="raw"> block (smallest, fastest).
enum class VtkEncoding { ascii, base64, appended };

struct VtkOptions {
  VtkEncoding encoding = VtkEncoding::appended;
};

}  // namespace frazil::io
