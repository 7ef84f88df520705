// What a particle host sees of its `surroundings` port: one batched sample of the fluid
// at the particles' positions (flowsheet/port.hpp), turned into the interior host's
// environment (particle/interior_batch.hpp): fluid temperature, pressure, radiation
// temperature, gas composition, the speed of the fluid relative to each particle, and
// the heat transfer coefficient alpha = Nu k / d of a Nusselt correlation evaluated with
// the fluid's properties at the free-stream temperature (Ranz & Marshall 1952, Whitaker
// 1972 with its viscosity ratio at the surface temperature, Wakao & Kaguei 1982, Gunn
// 1978 with the bed's void fraction, Churchill & Bernstein 1977, the laminar flat plate),
// or given (`constant`). One schema and one evaluation for particles/single and
// particles/bed:
//   heat_transfer: {correlation: whitaker}        # or {correlation: constant, alpha: 50 W/(m2 K)}
//   heat_transfer: {correlation: gunn, void_fraction: 0.4}
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "core/schema.hpp"
#include "flowsheet/port.hpp"
#include "particle/heat_transfer_correlations.hpp"
#include "particle/process.hpp"

namespace xdem::flowsheet {

struct HeatTransferModel {
  std::optional<particle::NusseltCorrelation> correlation;  // none: constant
  double alpha = 0.0;                                       // W/(m2 K), for constant
  double void_fraction = 1.0;                               // Gunn's bed void fraction

  static std::shared_ptr<Schema> schema();
  // From a `heat_transfer:` map checked against schema(); located errors for a parameter
  // that belongs to another correlation.
  static HeatTransferModel parse(const Parameters& p);
};

// Fills env (resized to the particles) from one batched sample of the spheres at
// `positions` with `radii` (the diameter of the correlation, and the sphere a fluid of
// cells averages over); `velocities` (empty: at rest) give the relative speed,
// `surface_temperature` Whitaker's viscosity ratio. `samples` is scratch.
void sample_surroundings(const SurroundingsData& surroundings, std::span<const Position> positions,
                         std::span<const std::array<double, 3>> velocities, std::span<const double> radii,
                         std::span<const double> surface_temperature, const HeatTransferModel& model,
                         particle::ParticleEnvironment& env, std::vector<FluidSample>& samples);

}  // namespace xdem::flowsheet
