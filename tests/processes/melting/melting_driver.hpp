// Drives a HeatConductionBatch with the melting/enthalpy process the way a particle
// component does (components/particles/single: before_heat_step, step, after_heat_step),
// and keeps the books of what left: released mass and heat, surface and source heat.
#pragma once

#include <algorithm>
#include <functional>
#include <memory>
#include <span>
#include <string>

#include "core/config.hpp"
#include "particle/heat_conduction.hpp"
#include "particle/process.hpp"
#include "processes/melting/enthalpy/melting_enthalpy.hpp"
#include "thermo/condensed_phase.hpp"

namespace xdem::test {

inline void register_melting() {
  static bool done = false;
  if (done) return;
  done = true;
  plugins::register_melting_enthalpy();
}

// The process from a YAML map (`yaml` without the type), for the batch as it is now.
inline std::unique_ptr<particle::Process> make_melting(particle::HeatConductionBatch& heat,
                                                       const thermo::CondensedPhase& material, const std::string& yaml,
                                                       const thermo::CondensedPhaseDatabase* condensed = nullptr) {
  register_melting();
  const Config node = Config::parse_string("{type: melting/enthalpy" + (yaml.empty() ? "" : ", " + yaml) + "}",
                                           "process.yaml");
  particle::ProcessBuildContext ctx;
  ctx.component = "test";
  ctx.particles = heat.size();
  ctx.cells = heat.cells();
  ctx.shape = heat.shape();
  ctx.material = &material;
  ctx.condensed = condensed;
  ctx.heat = &heat;
  return particle::process_registry().create("melting/enthalpy", node, ctx);
}

// Material properties of the batch from the material (and the process), as the host does.
inline void use_material(particle::HeatConductionBatch& heat, const thermo::CondensedPhase& material,
                         const particle::Process* process) {
  heat.set_property_evaluator([&material, process](const double* T, std::size_t n, double* rho_cp, double* k) {
    for (std::size_t i = 0; i < n; ++i) {
      rho_cp[i] = material.density(T[i]) * material.cp(T[i]);
      k[i] = material.conductivity(T[i]);
    }
    if (process) process->adjust_properties(T, n, rho_cp, k);
  });
}

// source_heat: of the sources the test gives (not the process's latent-heat sink).
struct MeltingBooks {
  double released_mass = 0.0, released_heat = 0.0, surface_heat = 0.0, source_heat = 0.0;
};

// One step as particles/single takes it: sources zeroed (then `sources` may add its own,
// W/m3), before_heat_step, the heat step, after_heat_step.
inline void melting_step(particle::HeatConductionBatch& heat, const thermo::CondensedPhase& material,
                         particle::Process& process, double dt, MeltingBooks& books,
                         const std::function<void(std::span<double>)>& sources = {}) {
  std::fill(heat.heat_source().begin(), heat.heat_source().end(), 0.0);
  if (sources) {
    sources(heat.heat_source());
    // the energy of these sources over the step; the process adds its own (latent) sink
    for (std::size_t p = 0; p < heat.size(); ++p)
      for (std::size_t i = 0; i < heat.cells(); ++i)
        books.source_heat += particle::angle_factor(heat.shape()) * dt * heat.heat_source()[heat.index(p, i)] *
                             heat.grid().cell_volume(i, heat.radius()[p]);
  }
  particle::ParticleEnvironment environment;
  particle::ReleasedSources released;
  released.reset(heat.size());
  particle::ProcessContext ctx{heat, material, environment, released, heat.time()};
  process.before_heat_step(ctx, dt);
  heat.step(dt);
  process.after_heat_step(ctx, dt);
  books.released_mass += released.total_mass();
  books.released_heat += released.total_heat();
  for (std::size_t p = 0; p < heat.size(); ++p) books.surface_heat += heat.surface_heat()[p];
}

}  // namespace xdem::test
