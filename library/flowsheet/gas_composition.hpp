// A gas composition as a user writes it in a component's YAML, {N2: 0.79, O2: 0.21}: mole
// fractions, each in [0, 1], summing to 1 within 1e-6 (a composition that does not is a
// typing error, not something to normalise away), and, with `valid`, only the species a
// component carries (cfd/porous_zone's inlets, reactors/rotary_drum's inlet). Located
// errors at the key or value at fault.
//   fluid: {name: humid_air, composition: {N2: 0.78, O2: 0.21, H2O: 0.01}}
#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/config.hpp"

namespace xdem::flowsheet {

// `owner` names what carries the species in the message for one it does not ("the zone").
std::map<std::string, double> read_mole_fractions(const Config& node, const std::vector<std::string>* valid,
                                                  const std::string& owner);

}  // namespace xdem::flowsheet
