#include "flowsheet/component.hpp"

#include <stdexcept>

namespace xdem::flowsheet {

const char* to_string(PortKind kind) {
  switch (kind) {
    case PortKind::Surroundings: return "surroundings";
    case PortKind::Sources: return "sources";
    case PortKind::Particles: return "particles";
    case PortKind::Stream: return "stream";
  }
  return "?";
}

void SurroundingsData::sample(std::span<const Position> positions, std::span<const double>,
                              std::span<FluidSample> out, std::span<double> mole_fractions) const {
  for (std::size_t i = 0; i < positions.size(); ++i) out[i] = at(positions[i]);
  if (mole_fractions.empty()) return;
  const auto x = composition();
  const std::size_t S = species().size();
  for (std::size_t i = 0; i < positions.size(); ++i)
    for (std::size_t s = 0; s < S; ++s) mole_fractions[i * S + s] = s < x.size() ? x[s] : 0.0;
}

const std::vector<std::string>& SurroundingsData::species() const {
  static const std::vector<std::string> none;
  return none;
}

std::array<double, 3> SourcesData::total_momentum() const {
  std::array<double, 3> s{0.0, 0.0, 0.0};
  for (const auto& m : momentum)
    for (int k = 0; k < 3; ++k) s[k] += m[k];
  return s;
}

std::shared_ptr<const PortData> Component::publish(const std::string& port) {
  throw std::logic_error("component '" + name() + "' declares port '" + port + "' but does not publish it");
}

void Component::receive(const std::string& port, std::shared_ptr<const PortData>) {
  throw std::logic_error("component '" + name() + "' declares port '" + port + "' but does not receive it");
}

double Component::probe(const std::string& quantity) const {
  throw std::logic_error("component '" + name() + "' has no probe quantity '" + quantity + "'");
}

ComponentRegistry& component_registry() {
  static ComponentRegistry registry("component type");
  return registry;
}

}  // namespace xdem::flowsheet
