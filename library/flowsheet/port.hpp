// Ports: how components talk (DESIGN.md section 6b). A port has a kind, a direction and
// the quantities it carries (name, unit, extensive or intensive); the flowsheet checks
// every connection against these declarations before anything runs. At each coupling
// time the scheduler asks the providing side to publish() a PortData and hands it to
// the consuming side's receive(); a DEM bed, a CFD zone or a uniform stream can thus
// replace one another behind the same port. The data are batched: `surroundings`
// answers many positions in one call and carries the gas composition; `sources` carries
// each particle's contribution with its position (a CFD zone deposits it cell by cell,
// a uniform stream sums it: the totals are the sums); `particles` is a copy of the
// positions, velocities, radii and ids at the exchange, with a slot the receiver fills
// with external forces (drag) that the particles' owner applies until the next exchange.
//
//   connections:
//     - {from: gas.fluid, to: wood.surroundings}      # surroundings: fluid state seen by particles
//     - {from: wood.sources, to: gas.sources}         # sources: heat/mass given back (extensive)
//     - {from: bed.particles, to: zone.particles}     # particles: where they are, forces back
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/particle_amounts.hpp"

namespace xdem::thermo {
class Fluid;
}

namespace xdem::flowsheet {

enum class PortKind { Surroundings, Sources, Particles, Stream };
enum class Direction { Out, In };  // Out publishes data, In receives it

const char* to_string(PortKind kind);

struct CarriedQuantity {
  std::string name;
  std::string unit;       // SI unit
  bool extensive = false; // extensive: summed and conserved in transfer; intensive: sampled
};

struct PortSpec {
  std::string name;
  PortKind kind = PortKind::Surroundings;
  Direction direction = Direction::In;
  bool required = false;
  std::vector<CarriedQuantity> quantities;
  std::string doc;
};

// Base of everything that travels through a port.
struct PortData {
  virtual ~PortData() = default;
  virtual PortKind kind() const = 0;
};

// The local state of the fluid around a point, with the properties heat and mass
// transfer correlations need. Temperatures in K, pressure in Pa, SI throughout.
struct FluidSample {
  double temperature = 0.0;
  double pressure = 0.0;
  std::array<double, 3> velocity{0.0, 0.0, 0.0};
  double density = 0.0;
  double cp = 0.0;            // J/(kg K)
  double viscosity = 0.0;     // Pa s
  double conductivity = 0.0;  // W/(m K)
  double radiation_temperature = 0.0;  // K, of the enclosure the particle sees
  // Void fraction around the particle: 1 for a free stream; a fluid zone holding the
  // particles gives its cell's, and then `velocity` is the interstitial one.
  double porosity = 1.0;
};

using Position = std::array<double, 3>;

// `surroundings` port: the fluid state as a function of position.
struct SurroundingsData : PortData {
  PortKind kind() const override { return PortKind::Surroundings; }
  virtual FluidSample at(const Position& position) const = 0;
  // The state around many particles in one call: out[i] around the sphere of radius
  // radii[i] at positions[i] (radii empty: at the points); with species(), the mole
  // fractions around it at mole_fractions[i * species().size() + s] (when mole_fractions
  // is not empty). A fluid of cells averages them over the sphere with the weights it
  // deposits the particle's sources with. The default asks at() at the centres and the
  // composition() of the whole fluid.
  virtual void sample(std::span<const Position> positions, std::span<const double> radii,
                      std::span<FluidSample> out, std::span<double> mole_fractions = {}) const;
  // The gas species whose mole fractions sample() gives (empty for a liquid), and the
  // composition of a fluid the same everywhere.
  virtual const std::vector<std::string>& species() const;
  virtual std::vector<double> composition() const { return {}; }
  // Properties at another temperature (film or surface temperature for correlations).
  virtual const thermo::Fluid& fluid() const = 0;
};

// `sources` port: what particles gave back since the last exchange, extensive, per
// particle and where it was at the exchange.
// heat [J] and mass per species [kg] per particle, into the fluid (ParticleAmounts, with
// its totals), with each particle's position and momentum.
struct SourcesData : PortData, ParticleAmounts {
  PortKind kind() const override { return PortKind::Sources; }
  std::vector<Position> positions;              // m, of each particle at the exchange
  std::vector<std::array<double, 3>> momentum;  // N s per particle, into the fluid (empty: none)
  // For a fluid that takes the heat exchange implicitly (a CFD zone, where the particles
  // can take more heat from a cell in one interval than flows through it): per particle,
  // the conductance G [W/K] of its surface to the fluid (alpha A) and the fluid
  // temperature T* [K] its heat was computed with, so that the heat rate at another fluid
  // temperature T is heat / interval - G (T - T*). Empty when the particles do not say.
  std::vector<double> conductance, fluid_temperature;
  std::array<double, 3> total_momentum() const;
};

// `particles` port: the particle set at the exchange, and a slot for external forces.
struct ParticlesData : PortData {
  PortKind kind() const override { return PortKind::Particles; }
  std::vector<Position> positions;                // m
  std::vector<std::array<double, 3>> velocities;  // m/s
  std::vector<double> radii;                      // m
  std::vector<std::int64_t> ids;
  // N per particle (same order), held until the next exchange: the receiver writes it,
  // the owner applies it. Shared so that the owner sees what the receiver wrote.
  std::shared_ptr<std::vector<std::array<double, 3>>> external_force;
  // J per particle (same order) into each particle, written by a receiver that took the
  // particles' heat implicitly at its own temperature: the difference between the heat it
  // booked and the heat the particles computed, over the interval after this exchange,
  // which the owner adds to the particles over the following one (not as a source: the
  // receiver has booked it), so that the exchange conserves energy. Null: none wanted.
  std::shared_ptr<std::vector<double>> external_heat;
};

// `stream` port: a 0D gas flow between reactors, inlets and outlets, extensive in its
// molar flows.
struct StreamData : PortData {
  PortKind kind() const override { return PortKind::Stream; }
  double temperature = 0.0;                  // K
  double pressure = 0.0;                     // Pa
  std::map<std::string, double> molar_flow;  // mol/s per species (averaged over the last exchange)
};

}  // namespace xdem::flowsheet
