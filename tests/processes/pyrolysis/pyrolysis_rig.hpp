// The pyrolysis (and char) tests' host: the shared interior rig with the default
// condensed-phase database (tests/support/interior_rig.hpp).
#pragma once

#include "support/interior_rig.hpp"

namespace pyrolysis_test {

using namespace xdem;

inline const thermo::SpeciesDatabase& species() { return test::species_database(); }

struct Rig : test::InteriorRig {
  Rig(thermo::CondensedPhase solid, particle::Shape shape, std::size_t cells, std::size_t particles = 1)
      : InteriorRig(std::move(solid), thermo::CondensedPhaseDatabase::load_default(), shape, cells, particles) {}

  // Surroundings without radiation (the pyrolysis and char cases).
  void surroundings(const std::string& name, double T, double p, double alpha,
                    const std::map<std::string, double>& composition = {}) {
    InteriorRig::surroundings(name, T, p, alpha, 0.0, composition);
  }
};

}  // namespace pyrolysis_test
