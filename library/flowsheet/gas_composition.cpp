#include "flowsheet/gas_composition.hpp"

#include <algorithm>
#include <cmath>

#include "core/strings.hpp"
#include "io/text_files.hpp"

namespace xdem::flowsheet {

std::map<std::string, double> read_mole_fractions(const Config& node, const std::vector<std::string>* valid,
                                                  const std::string& owner) {
  if (!node.is_map() || node.keys().empty())
    node.fail("a composition is a map of mole fractions, e.g. {N2: 0.79, O2: 0.21}");
  std::map<std::string, double> x;
  double sum = 0.0;
  for (const auto& key : node.keys()) {
    if (valid && std::find(valid->begin(), valid->end(), key) == valid->end())
      throw InputError(node.key_location(key), owner + " does not carry species '" + key +
                                                   "' (its species are those of fluid.composition); " + suggest(key, *valid));
    const double v = node[key].number();
    if (!(v >= 0.0 && v <= 1.0)) node[key].fail("a mole fraction lies in [0, 1], not " + io::format_double(v));
    x[key] = v;
    sum += v;
  }
  if (std::abs(sum - 1.0) > 1e-6) node.fail("the mole fractions sum to " + io::format_double(sum) + ", not 1");
  return x;
}

}  // namespace xdem::flowsheet
