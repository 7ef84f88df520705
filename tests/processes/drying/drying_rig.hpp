// The drying tests' host: the shared interior rig (tests/support/interior_rig.hpp), which
// drives the process as particles/single does, with the drying processes registered.
#pragma once

#include <map>
#include <memory>
#include <string>

#include "support/interior_rig.hpp"
#include "processes/drying/kinetic/kinetic_drying.hpp"
#include "processes/drying/moisture.hpp"
#include "processes/drying/thermal/thermal_drying.hpp"
#include "thermo/condensed_phase.hpp"
#include "thermo/fluid.hpp"
#include "thermo/species.hpp"

namespace drying_test {

using namespace xdem;

inline void register_processes() {
  if (!particle::process_registry().contains("drying/thermal")) plugins::register_drying_thermal();
  if (!particle::process_registry().contains("drying/kinetic")) plugins::register_drying_kinetic();
}

inline const thermo::SpeciesDatabase& species() { return test::species_database(); }

struct Rig : test::InteriorRig {
  Rig(thermo::CondensedPhase solid, thermo::CondensedPhaseDatabase db, particle::Shape shape, std::size_t cells,
      std::size_t particles = 1)
      : InteriorRig(std::move(solid), std::move(db), shape, cells, particles) {
    register_processes();
  }

  double released_h2o() const { return total("H2O"); }  // kg of water vapour released since the start
  const processes::drying::MoistureProcess& drying() const {
    return dynamic_cast<const processes::drying::MoistureProcess&>(*process);
  }
};

// Liquid water with constant properties (enthalpy exactly linear in T) and the formation
// enthalpy of the real one: closed energy balances then hold to round-off.
inline thermo::CondensedPhaseDatabase constant_water_database() {
  thermo::CondensedPhaseDatabase db;
  db.add(thermo::CondensedPhase::constant("water", 1000.0, 4200.0, 0.6).with_formation_enthalpy(-285.83e3));
  return db;
}

}  // namespace drying_test
