// Drives the melting/enthalpy process through the particle-interior host
// (particle/interior_batch.hpp) the way the particle components do (property evaluation,
// sources zeroed, the host's own volumetric sources, before_heat_step, the heat step,
// after_heat_step), and keeps the books of what left: released mass and heat, surface and
// source heat.
#pragma once

#include <functional>
#include <span>
#include <string>

#include "core/config.hpp"
#include "particle/interior_batch.hpp"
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

// source_heat: of the sources the test gives (not the process's latent-heat sink).
struct MeltingBooks {
  double released_mass = 0.0, released_heat = 0.0, surface_heat = 0.0, source_heat = 0.0;
};

// A batch of `particles` particles of `material` (which must outlive the rig): set up
// heat (radii, temperatures, surface condition), then build() the process (or none, for
// the plain heat step) and step().
struct MeltingRig {
  particle::InteriorBatch interior;
  particle::HeatConductionBatch& heat;
  particle::Process* process = nullptr;
  MeltingBooks books;
  // The test's own volumetric sources [W/m3], added into Q (zeroed) before every step;
  // none when empty.
  std::function<void(std::span<double> Q)> sources;

  MeltingRig(particle::Shape shape, std::size_t cells, std::size_t particles, const thermo::CondensedPhase& material)
      : interior(shape, cells, particles, material), heat(interior.heat()) {
    // through the host's hook for its own sources, with the energy they put in over the step
    // (the process adds its own latent-heat sink after them)
    interior.set_volumetric_sources([this](double, double dt, std::span<double> Q) {
      if (!sources) return;
      sources(Q);
      for (std::size_t p = 0; p < heat.size(); ++p)
        for (std::size_t i = 0; i < heat.cells(); ++i)
          books.source_heat += particle::angle_factor(heat.shape()) * dt * Q[heat.index(p, i)] *
                               heat.grid().cell_volume(i, heat.radius()[p]);
    });
  }
  MeltingRig(const MeltingRig&) = delete;  // the sources hook points back here
  MeltingRig& operator=(const MeltingRig&) = delete;

  // The process from a YAML map (`yaml` without the type), for the batch as it is now.
  particle::Process& build(const std::string& yaml, const thermo::CondensedPhaseDatabase* condensed = nullptr) {
    register_melting();
    const Config node = Config::parse_string("{type: melting/enthalpy" + (yaml.empty() ? "" : ", " + yaml) + "}",
                                             "process.yaml");
    process = &interior.add_process(node, {"test", nullptr, condensed});
    return *process;
  }

  void step(double dt) {
    interior.step(heat.time(), dt);
    books.released_mass += interior.released().total_mass();
    books.released_heat += interior.released().total_heat();
    for (std::size_t p = 0; p < heat.size(); ++p) books.surface_heat += heat.surface_heat()[p];
  }

  double probe(const std::string& quantity, std::size_t particle) const { return process->probe(quantity, particle); }
};

}  // namespace xdem::test
