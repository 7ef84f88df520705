// The exchange between the particles of a DEM bed and the cells of a fluid zone at one
// coupling time, as CFDEMcoupling splits it into stages: locate the particles and weigh
// them over the cells (void_fraction.hpp), the porosity per cell, the fluid state each
// particle sees (interpolated with the same weights), the drag and pressure-gradient
// forces on each particle and the momentum exchange term of each cell, and the particles'
// heat and mass deposited with the same weights. Using one set of weights for all of it
// makes the exchange exact: the drag the cells receive, D_c = -sum_p w_pc beta_p (u_f,p -
// v_p), sums to minus the drag the particles gain, to round-off; and where the fluid
// velocities given are the cell velocities of the momentum equation, so does its implicit
// form sum_c (K_c u_c - S_c), because u_f,p is the weighted mean of the cell velocities.
// The fluid momentum equation in either of its usual forms (Zhou et al. 2010, J. Fluid
// Mech. 661, 482, "model A" and "model B"):
//   pressure: shared      the fluid carries eps grad p; each particle feels the drag
//                         F_d = beta_p (u_f - v_p) and -V_p grad p (buoyancy included);
//   pressure: fluid_only  the fluid carries grad p; each particle feels beta_p/eps (u_f -
//                         v_p) and the buoyancy of the fluid it displaces, -rho_f V_p g.
// The cell terms: the drag D_c [N] the particles' drag puts on cell c at the exchange (what
// a zone holds, as the particles hold theirs, until the next exchange), and its implicit
// form -(K_c u_c - S_c) [N], with K_c = sum_p w_pc beta'_p and S_c = sum_p w_pc beta'_p v_p
// (a zone takes K_c to keep the held drag stable: fluid/pressure_velocity.hpp, held_drag).
// The user writes, under a CFD zone coupled to a bed:
//   coupling: {void_fraction: {type: void_fraction/divided}, drag: {type: drag/beetstra},
//              pressure: shared}
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "core/vec3.hpp"
#include "coupling/cell_locator.hpp"
#include "coupling/drag.hpp"
#include "coupling/void_fraction.hpp"

namespace xdem::coupling {

enum class PressureForm { Shared, FluidOnly };

// Views of a zone's cell fields, one value per cell (SI).
struct CellFluidState {
  std::span<const Vec3> velocity;
  std::span<const Vec3> pressure_gradient;  // Pa/m
  std::span<const double> density;          // kg/m3
  std::span<const double> viscosity;        // Pa s
};

// What one particle sees, interpolated from the cells.
struct ParticleView {
  double porosity = 1.0;
  Vec3 velocity{};
  Vec3 pressure_gradient{};
  double density = 0.0;
  double viscosity = 0.0;
};

class ParticleFluidExchange {
 public:
  ParticleFluidExchange(const fluid::Mesh& mesh, std::unique_ptr<VoidFractionScheme> void_fraction,
                        std::unique_ptr<DragLaw> drag, PressureForm form, Vec3 gravity);

  // Stage 1, locate and weigh: returns the index of the first particle outside every cell
  // (the caller reports it), or -1. Sets the weights and the porosity of every cell (kept
  // as they are when the particles have not moved since the last call).
  long locate(std::span<const Vec3> positions, std::span<const double> radii);
  const ParticleCellWeights& weights() const { return weights_; }
  // The weights of other spheres with the same scheme (the surroundings particles see
  // between exchanges, where they have moved on), into `out`; returns the index of the
  // first one outside every cell, or -1. The spheres of the last locate() get its weights.
  long weigh(std::span<const Vec3> positions, std::span<const double> radii, ParticleCellWeights& out) const;
  const std::vector<double>& porosity() const { return porosity_; }      // per cell
  const std::vector<double>& solid_volume() const { return solid_volume_; }  // m3 per cell

  // Stage 2, what every particle sees (porosity, velocity, pressure gradient, density,
  // viscosity), with the weights of stage 1.
  void view(const CellFluidState& cells, std::span<ParticleView> out) const;

  // Stage 3, forces: the force on every particle [N] (drag and pressure or buoyancy), the
  // drag on each cell D_c [N] and the implicit cell exchange terms K_c [kg/s] and S_c [N]
  // (see the header). Particles in the order of locate(); velocities of the particles v_p.
  void forces(const CellFluidState& cells, std::span<const Vec3> particle_velocities, std::span<Vec3> force,
              std::span<double> cell_coefficient, std::span<Vec3> cell_source, std::span<Vec3> cell_drag) const;

  // Stage 4, heat and mass: per-particle amounts (J, kg, or rates) into the cells.
  void deposit(std::span<const double> per_particle, std::span<double> per_cell) const {
    coupling::deposit(weights_, per_particle, per_cell);
  }

  const CellLocator& locator() const { return locator_; }
  PressureForm form() const { return form_; }

 private:
  const fluid::Mesh& mesh_;
  CellLocator locator_;
  std::unique_ptr<VoidFractionScheme> void_fraction_;
  std::unique_ptr<DragLaw> drag_;
  PressureForm form_;
  Vec3 gravity_;
  ParticleCellWeights weights_;
  std::vector<double> radii_, porosity_, solid_volume_;
  std::vector<Vec3> positions_;  // of the last weighing
  long outside_ = -1;
  // Whether these are the spheres of the last locate(), bit for bit.
  bool weighed(std::span<const Vec3> positions, std::span<const double> radii) const;
};

}  // namespace xdem::coupling
