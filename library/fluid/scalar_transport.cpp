#include "fluid/scalar_transport.hpp"

#include <algorithm>
#include <stdexcept>

namespace xdem::fluid {

ScalarTransport::ScalarTransport(const FvGeometry& geometry, ScalarField& phi, const std::string& convection,
                                 LinearSolverSettings solver)
    : g_(&geometry),
      phi_(&phi),
      scheme_(convection_scheme(convection)),
      solver_(make_linear_solver(solver)),
      m_(*geometry.mesh) {
  const auto nc = static_cast<std::size_t>(geometry.mesh->n_cells());
  const auto nf = static_cast<std::size_t>(geometry.mesh->n_faces());
  capacity_.assign(nc, 1.0);
  capacity_old_.assign(nc, 1.0);
  flux_factor_.assign(nc, 1.0);
  diffusivity_.assign(nc, 0.0);
  s_c_.assign(nc, 0.0);
  s_p_.assign(nc, 0.0);
  face_flux_.assign(nf, 0.0);
  face_gamma_.assign(nf, 0.0);
  grad_.assign(nc, Vec3{});
  div_.assign(nc, 0.0);
}

SolveReport<double> ScalarTransport::pass(const std::vector<double>& mass_flux, double dt, long iteration) {
  fvc::interpolate(*g_, flux_factor_, face_flux_);
  for (std::size_t f = 0; f < face_flux_.size(); ++f) face_flux_[f] *= mass_flux[f];
  fvc::interpolate(*g_, diffusivity_, face_gamma_);
  fvc::grad(*g_, *phi_, grad_);
  m_.reset();
  if (dt > 0.0) fvm::ddt(m_, *g_, capacity_, capacity_old_, *phi_, dt);
  fvm::div(m_, *g_, face_flux_, *phi_, grad_, scheme_);
  // Take out phi times the continuity error, d(capacity)/dt + div(s m), which vanishes
  // only as far as the pressure solve converged (to its relative tolerance): without it a
  // uniform temperature drifts wherever the porosity changes (particles moving), by that
  // error; steady, it also keeps the matrix dominant while the fluxes are not yet conservative.
  fvc::div(*g_, face_flux_, div_);
  const auto& vol = g_->mesh->cell_volumes();
  for (std::size_t c = 0; c < div_.size(); ++c) {
    double error = div_[c];
    if (dt > 0.0) error += (capacity_[c] - capacity_old_[c]) * vol[c] / dt;
    if (!s_m_.empty()) error -= flux_factor_[c] * s_m_[c] * vol[c];
    m_.diag()[c] -= error;
  }
  fvm::laplacian(m_, *g_, face_gamma_, *phi_, &grad_);
  fvm::source(m_, *g_, s_c_);
  fvm::sp(m_, *g_, s_p_);
  return m_.solve(*phi_, *solver_, iteration);
}

SolveReport<double> ScalarTransport::solve_steady(const std::vector<double>& mass_flux, double tolerance,
                                                  int max_iterations) {
  SolveReport<double> r;
  for (int it = 0; it < max_iterations; ++it) {
    r = pass(mass_flux, 0.0, it);
    if (r.initial_residual < tolerance) break;
  }
  return r;
}

SolveReport<double> ScalarTransport::advance(const std::vector<double>& mass_flux, double dt, int corrections) {
  if (!started_) {
    capacity_old_ = capacity_;
    started_ = true;
  }
  phi_->store_old();
  SolveReport<double> r;
  for (int k = 0; k < std::max(1, corrections); ++k) r = pass(mass_flux, dt, k);
  capacity_old_ = capacity_;
  return r;
}

void ScalarTransport::diffusion_flux(std::vector<double>& flux) {
  fvc::interpolate(*g_, diffusivity_, face_gamma_);
  fvc::grad(*g_, *phi_, grad_);
  flux.resize(face_gamma_.size());
  fvm::laplacian_flux(*g_, face_gamma_, *phi_, &grad_, flux);
}

std::vector<double> ScalarTransport::save_state() const {
  std::vector<double> out{started_ ? 1.0 : 0.0};
  out.insert(out.end(), capacity_old_.begin(), capacity_old_.end());
  out.insert(out.end(), phi_->cells().begin(), phi_->cells().end());
  return out;
}

void ScalarTransport::restore_state(const std::vector<double>& s) {
  const std::size_t n = capacity_old_.size();
  if (s.size() != 1 + 2 * n)
    throw std::invalid_argument("scalar transport state of " + std::to_string(s.size()) + " values, expected " +
                                std::to_string(1 + 2 * n));
  started_ = s[0] != 0.0;
  std::copy(s.begin() + 1, s.begin() + 1 + static_cast<std::ptrdiff_t>(n), capacity_old_.begin());
  std::copy(s.begin() + 1 + static_cast<std::ptrdiff_t>(n), s.end(), phi_->cells().begin());
  phi_->correct_boundary();
}

}  // namespace xdem::fluid
