#pragma once
/// Closest-name suggestions for misspelled keys and enum values.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace seaforce::config_detail {

/// Optimal string alignment distance: insertions, deletions, substitutions and transpositions of
/// adjacent characters each cost 1 ("stifness" -> "stiffness" is 1, "frist" -> "first" is 1).
[[nodiscard]] std::size_t edit_distance(std::string_view a, std::string_view b);

/// The candidate closest to word, if it is close enough to be a plausible typo: at most
/// max(2, |word| / 3) edits. Ties go to the first candidate.
[[nodiscard]] std::optional<std::string> closest_name(std::string_view word,
                                                      const std::vector<std::string>& candidates);

}  // namespace seaforce::config_detail
