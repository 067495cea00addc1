#pragma once
// "Did you mean ...?" for misspelt names: the closest candidate by edit distance.
//
// Distance: optimal string alignment (Levenshtein plus transposition of adjacent characters),
// so "densty", "desnity" and "dens1ty" are all one edit from "density".

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace frazil {

// Number of single-character insertions, deletions, substitutions and adjacent transpositions
// that turn `a` into `b`.
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate closest to `name`, if it is close enough to be a plausible typo (at most about
// a third of the name's characters differ). Ties go to the earlier candidate.
std::optional<std::string> closest_match(std::string_view name,
                                         const std::vector<std::string>& candidates);

}  // namespace frazil
