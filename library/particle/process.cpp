#include "particle/process.hpp"

#include <stdexcept>

namespace xdem::particle {

void ParticleEnvironment::resize(std::size_t particles) {
  temperature.resize(particles, 300.0);
  pressure.resize(particles, 101325.0);
  speed.resize(particles, 0.0);
  alpha.resize(particles, 0.0);
  radiation_temperature.resize(particles, 0.0);
  mole_fraction.resize(particles * species.size(), 0.0);
}

double ParticleEnvironment::mole_fraction_of(std::size_t particle, const std::string& name) const {
  for (std::size_t s = 0; s < species.size(); ++s)
    if (species[s] == name) return mole_fraction.at(particle * species.size() + s);
  return 0.0;
}

double Process::probe(const std::string& quantity, std::size_t) const {
  throw std::logic_error("process has no probe quantity '" + quantity + "'");
}

ProcessRegistry& process_registry() {
  static ProcessRegistry registry("process type");
  return registry;
}

}  // namespace xdem::particle
