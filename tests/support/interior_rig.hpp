// A host for processes in unit tests: the component's own particle-interior host
// (particle/interior_batch.hpp: batch property evaluation, processes around the implicit
// heat step, sources per particle), with the surroundings given directly and the
// released sources summed up.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "particle/interior_batch.hpp"
#include "thermo/condensed_phase.hpp"
#include "thermo/fluid.hpp"
#include "thermo/gas_mixture.hpp"
#include "thermo/species.hpp"

namespace xdem::test {

inline const thermo::SpeciesDatabase& species_database() {
  static const thermo::SpeciesDatabase db = thermo::SpeciesDatabase::load_default();
  return db;
}

struct InteriorRig {
  thermo::CondensedPhaseDatabase condensed;
  thermo::CondensedPhase material;
  std::unique_ptr<thermo::Fluid> fluid;
  particle::InteriorBatch interior;
  particle::HeatConductionBatch& heat;
  particle::ParticleEnvironment& env;
  particle::Process* process = nullptr;
  double time = 0.0;
  double heat_in = 0.0;        // J through the surfaces, summed over the steps
  double released_heat = 0.0;  // J the processes released, summed over the steps
  std::map<std::string, double> released_total;  // kg per species since the start

  InteriorRig(thermo::CondensedPhase solid, thermo::CondensedPhaseDatabase db, particle::Shape shape, std::size_t cells,
              std::size_t particles = 1)
      : condensed(std::move(db)), material(std::move(solid)), interior(shape, cells, particles, material),
        heat(interior.heat()), env(interior.environment()) {}
  virtual ~InteriorRig() = default;  // the process tests' rigs derive from it and are held as InteriorRig

  // Surroundings of every particle: a named fluid (or a mixture) at T, p with alpha.
  void surroundings(const std::string& name, double T, double p, double alpha, double emissivity = 0.0,
                    const std::map<std::string, double>& composition = {}) {
    fluid = thermo::make_fluid(species_database(), name, composition);
    const std::size_t n = heat.size();
    env.temperature.assign(n, T);
    env.pressure.assign(n, p);
    env.speed.assign(n, 1.0);
    env.alpha.assign(n, alpha);
    env.radiation_temperature.assign(n, T);
    env.fluid = fluid.get();
    env.species.clear();
    env.mole_fraction.clear();
    if (const auto* mix = dynamic_cast<const thermo::GasMixture*>(fluid.get())) {
      env.species = mix->species_names();
      for (std::size_t k = 0; k < n; ++k)
        env.mole_fraction.insert(env.mole_fraction.end(), mix->mole_fractions().begin(), mix->mole_fractions().end());
    }
    heat.set_radiation(emissivity, T);
    interior.set_surroundings();
  }

  // Builds the process from one YAML map, e.g. "{type: drying/thermal, moisture: 60 %}".
  void build(const std::string& yaml, double radius, double T0) {
    heat.set_radius(radius);
    heat.set_temperature(T0);
    const Config node = Config::parse_string(yaml, "process.yaml");
    process = &interior.add_process(node, {"wood", &species_database(), &condensed});
    heat.update_outputs();
  }

  // The same with particle p of radius radii[p] at temperatures[p] (one entry a particle).
  void build(const std::string& yaml, const std::vector<double>& radii, const std::vector<double>& temperatures) {
    for (std::size_t p = 0; p < heat.size(); ++p) {
      heat.radius()[p] = radii.at(p);
      for (std::size_t i = 0; i < heat.cells(); ++i) heat.temperature()[heat.index(p, i)] = temperatures.at(p);
    }
    const Config node = Config::parse_string(yaml, "process.yaml");
    process = &interior.add_process(node, {"wood", &species_database(), &condensed});
    heat.update_outputs();
  }

  void step(double dt) {
    interior.step(time, dt);
    for (double q : heat.surface_heat()) heat_in += q;
    released_heat += interior.released().total_heat();
    for (const auto& [name, _] : interior.released().mass) released_total[name] += interior.released().total_mass(name);
    time += dt;
  }

  const particle::ReleasedSources& released() const { return interior.released(); }
  double probe(const std::string& q, std::size_t p = 0) const { return process->probe(q, p); }
  double total(const std::string& name) const {
    auto it = released_total.find(name);
    return it == released_total.end() ? 0.0 : it->second;
  }
};

}  // namespace xdem::test
