#include "core/strings.hpp"

#include <algorithm>
#include <cctype>
#include <numeric>

namespace xdem {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), std::size_t{0});
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                        std::tolower(static_cast<unsigned char>(b[j - 1]));
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::vector<std::string> closest_first(const std::string& name, std::vector<std::string> candidates) {
  // Case-insensitive distance first; ties go to the candidate that also matches in case.
  auto exact = [](const std::string& a, const std::string& b) {
    std::size_t d = 0;
    for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) d += a[i] != b[i];
    return d + (a.size() > b.size() ? a.size() - b.size() : b.size() - a.size());
  };
  std::stable_sort(candidates.begin(), candidates.end(), [&](const std::string& x, const std::string& y) {
    const auto dx = edit_distance(name, x), dy = edit_distance(name, y);
    if (dx != dy) return dx < dy;
    return exact(name, x) < exact(name, y);
  });
  return candidates;
}

std::string join(const std::vector<std::string>& items, const std::string& sep) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i) out += sep;
    out += items[i];
  }
  return out;
}

std::string suggest(const std::string& name, const std::vector<std::string>& candidates) {
  if (candidates.empty()) return "there are no valid names here";
  auto sorted = closest_first(name, candidates);
  std::vector<std::string> quoted;
  for (const auto& c : sorted) quoted.push_back("'" + c + "'");
  std::string out;
  // Only hint when the closest name is plausibly a misspelling.
  if (edit_distance(name, sorted.front()) <= std::max<std::size_t>(2, sorted.front().size() / 3))
    out = "did you mean '" + sorted.front() + "'? ";
  return out + "valid: " + join(quoted, ", ");
}

bool is_lower_identifier(const std::string& n) {
  if (n.empty() || !std::islower(static_cast<unsigned char>(n[0]))) return false;
  return std::all_of(n.begin(), n.end(), [](char c) {
    return std::islower(static_cast<unsigned char>(c)) || std::isdigit(static_cast<unsigned char>(c)) || c == '_';
  });
}

}  // namespace xdem
