// "Did you mean": the closest of a set of names to a misspelt word, for
// scenario keys and values and for command-line subcommands and options.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace dexcube::scenarios {

// Levenshtein distance (insertions, deletions and substitutions).
std::size_t edit_distance(std::string_view a, std::string_view b);

// The name nearest `word`, when it is near enough to be a typo (at most 2
// edits, or a third of the name's length; a prefix of two or more letters
// counts as one edit): "" otherwise.
std::string closest(std::string_view word, const std::vector<std::string>& names);

}  // namespace dexcube::scenarios
