// Small string helpers shared by every module: edit distance for "did you mean" hints,
// and joining names for error messages.
#pragma once

#include <string>
#include <vector>

namespace xdem {

// Levenshtein distance (insert, delete, substitute; case-insensitive).
std::size_t edit_distance(const std::string& a, const std::string& b);

// The candidates ordered by edit distance to `name`, closest first (stable for ties).
std::vector<std::string> closest_first(const std::string& name, std::vector<std::string> candidates);

// "did you mean 'x'? valid: 'x', 'y', 'z'" — used on every unknown-name error.
std::string suggest(const std::string& name, const std::vector<std::string>& candidates);

std::string join(const std::vector<std::string>& items, const std::string& sep);

// Whether `name` is lower_case_with_underscores: a lower-case letter, then lower-case
// letters, digits and '_' (the names of flowsheets, components and profiles).
bool is_lower_identifier(const std::string& name);

}  // namespace xdem
