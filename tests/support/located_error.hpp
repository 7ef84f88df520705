// The form of a bad-input message (DESIGN.md section 2): "<file>.yaml:<line>:<col>: error:
// <message>" with a positive line and column, as the xdem program prints it before exiting
// with status 2.
#pragma once

#include <cctype>
#include <string>

namespace xdem::testing {

inline bool is_located(const std::string& message) {
  const auto yaml = message.find(".yaml:");
  if (yaml == std::string::npos) return false;
  std::size_t pos = yaml + 6;
  for (int field = 0; field < 2; ++field) {
    const std::size_t start = pos;
    while (pos < message.size() && std::isdigit(static_cast<unsigned char>(message[pos]))) ++pos;
    if (pos == start || pos >= message.size() || message[pos] != ':' || std::stoi(message.substr(start, pos - start)) < 1)
      return false;
    ++pos;
  }
  return message.compare(pos, 8, " error: ") == 0 && message.size() > pos + 8;
}

}  // namespace xdem::testing
