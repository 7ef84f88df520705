// Transport of a scalar carried by the flow: the energy as temperature and the species
// mass fractions of the seed's eq. generic (Table t:values), with the operators of
// fluid/fvm_operators.hpp:
//   d(c phi)/dt + div(m_f s_f phi) = div(Gamma grad phi) + S_c + S_p phi,
// where c is the capacity per cell (eps rho cp for the temperature, eps rho for a mass
// fraction), m_f the mass flux of the flow solver through each face, s the flux factor
// (cp for the temperature, 1 for a mass fraction; interpolated linearly to the faces),
// Gamma the diffusivity (eps k, eps rho D) and S_c, S_p the explicit and implicit sources
// per unit volume (the particles' heat and mass, reaction heat; S_p <= 0). The steady
// solve iterates the deferred corrections (convection, non-orthogonality) until the
// residual falls below the tolerance. In a zone's YAML (future work):
//   energy: {conductivity: 0.026 W/m/K, heat_capacity: 1005 J/kg/K, schemes: {convection: van_leer}}
#pragma once

#include <string>
#include <vector>

#include "fluid/fvm_operators.hpp"

namespace xdem::fluid {

class ScalarTransport {
 public:
  ScalarTransport(const FvGeometry& geometry, ScalarField& phi, const std::string& convection = "van_leer",
                  LinearSolverSettings solver = transport_solver_defaults());

  // Per cell, allocated once; defaults: capacity 1, flux factor 1, diffusivity 0, no source.
  std::vector<double>& capacity() { return capacity_; }
  std::vector<double>& flux_factor() { return flux_factor_; }
  std::vector<double>& diffusivity() { return diffusivity_; }
  std::vector<double>& source() { return s_c_; }
  std::vector<double>& source_coefficient() { return s_p_; }
  // The mass the flow solver's continuity receives per cell, kg/(m3 s) (FlowSolver::
  // mass_source): the continuity error taken out below is then d(capacity)/dt + div(s m)
  // - s S_m, so that the equation solved stays the conservative one with the sources
  // given here (a released species' own mass in source(), not its share of S_m again).
  // Empty (the default): the continuity error is d(capacity)/dt + div(s m) whole, and the
  // equation solved is the non-conservative c Dphi/Dt = ... (what the temperature wants:
  // its source then takes out the released mass's enthalpy, cfd/porous_zone).
  std::vector<double>& mass_source() { return s_m_; }

  // Steady: up to `max_iterations` deferred-correction passes, until the normalised
  // residual is below `tolerance`; returns the last pass's report.
  SolveReport<double> solve_steady(const std::vector<double>& mass_flux, double tolerance = 1e-10,
                                   int max_iterations = 100);
  // One Euler step of dt (the capacity's old value is the one of the previous step),
  // with `corrections` passes of the deferred corrections.
  SolveReport<double> advance(const std::vector<double>& mass_flux, double dt, int corrections = 2);

  // The diffusive face fluxes Gamma_f (grad phi)_f . S_f of the current field (kg/s for a
  // mass fraction; owner to neighbour, outward on the boundary): with the convective
  // m_f phi_b they give what crosses a patch.
  void diffusion_flux(std::vector<double>& flux);

  // What the next step depends on (the field's values, the capacity of the last step) as
  // doubles, and back: a restart continues bit for bit. Throws std::invalid_argument for a
  // state of another mesh.
  std::vector<double> save_state() const;
  void restore_state(const std::vector<double>& state);

 private:
  SolveReport<double> pass(const std::vector<double>& mass_flux, double dt, long iteration);
  const FvGeometry* g_;
  ScalarField* phi_;
  ConvectionScheme scheme_;
  std::unique_ptr<LinearSolver> solver_;
  FvMatrix<double> m_;
  std::vector<double> capacity_, capacity_old_, flux_factor_, diffusivity_, s_c_, s_p_, s_m_;
  std::vector<double> face_flux_, face_gamma_, div_;
  std::vector<Vec3> grad_;
  bool started_ = false;
};

}  // namespace xdem::fluid
