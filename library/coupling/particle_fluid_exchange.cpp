#include "coupling/particle_fluid_exchange.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace xdem::coupling {

ParticleFluidExchange::ParticleFluidExchange(const fluid::Mesh& mesh, std::unique_ptr<VoidFractionScheme> void_fraction,
                                             std::unique_ptr<DragLaw> drag, PressureForm form, Vec3 gravity)
    : mesh_(mesh), locator_(mesh), void_fraction_(std::move(void_fraction)), drag_(std::move(drag)), form_(form),
      gravity_(gravity), porosity_(mesh.n_cells(), 1.0), solid_volume_(mesh.n_cells(), 0.0) {
  if (!void_fraction_ || !drag_) throw std::invalid_argument("ParticleFluidExchange: a void-fraction scheme and a drag law");
}

bool ParticleFluidExchange::weighed(std::span<const Vec3> positions, std::span<const double> radii) const {
  return !positions_.empty() &&
         std::equal(positions.begin(), positions.end(), positions_.begin(), positions_.end(),
                    [](const Vec3& a, const Vec3& b) { return a.x == b.x && a.y == b.y && a.z == b.z; }) &&
         std::equal(radii.begin(), radii.end(), radii_.begin(), radii_.end());
}

long ParticleFluidExchange::weigh(std::span<const Vec3> positions, std::span<const double> radii,
                                  ParticleCellWeights& out) const {
  if (weighed(positions, radii)) {
    out = weights_;
    return outside_;
  }
  return void_fraction_->weigh(locator_, positions, radii, out);
}

long ParticleFluidExchange::locate(std::span<const Vec3> positions, std::span<const double> radii) {
  // Particles that have not moved since the last call (a bed held in place) keep their
  // weights: weighing is the costly stage, and it would give the same bits.
  if (weighed(positions, radii)) return outside_;
  const long outside = void_fraction_->weigh(locator_, positions, radii, weights_);
  outside_ = outside;
  positions_.assign(positions.begin(), positions.end());
  radii_.assign(radii.begin(), radii.end());
  solid_volume_ = coupling::solid_volume(weights_, radii, mesh_.n_cells());
  porosity_ = void_fraction(mesh_, solid_volume_);
  return outside;
}

void ParticleFluidExchange::view(const CellFluidState& cells, std::span<ParticleView> out) const {
  const auto& w = weights_;
  for (std::size_t p = 0; p < w.particles(); ++p) {
    ParticleView v;
    v.porosity = 0.0;
    for (long k = w.offsets[p]; k < w.offsets[p + 1]; ++k) {
      const long c = w.cells[k];
      const double a = w.weights[k];
      v.porosity += a * porosity_[c];
      v.velocity += a * cells.velocity[c];
      v.pressure_gradient += a * cells.pressure_gradient[c];
      v.density += a * cells.density[c];
      v.viscosity += a * cells.viscosity[c];
    }
    out[p] = v;
  }
}

void ParticleFluidExchange::forces(const CellFluidState& cells, std::span<const Vec3> vp, std::span<Vec3> force,
                                   std::span<double> K, std::span<Vec3> S, std::span<Vec3> D) const {
  const auto& w = weights_;
  std::fill(K.begin(), K.end(), 0.0);
  std::fill(S.begin(), S.end(), Vec3{});
  std::fill(D.begin(), D.end(), Vec3{});
  std::vector<ParticleView> seen(w.particles());
  view(cells, seen);
  for (std::size_t p = 0; p < w.particles(); ++p) {
    const ParticleView& v = seen[p];
    const double d = 2.0 * radii_[p];
    const double volume = std::numbers::pi * d * d * d / 6.0;
    // The drag law sees the porosity clipped into (0, 1]: an overfull cell (a coarse
    // centroid scheme) must not turn the drag negative; the zone reports such cells.
    const double eps = std::clamp(v.porosity, 1e-3, 1.0);
    const Vec3 slip = v.velocity - vp[p];
    double beta = drag_->coefficient(DragState{eps, v.density, v.viscosity, d, norm(slip)});
    Vec3 f{};
    if (form_ == PressureForm::Shared) {
      f = -volume * v.pressure_gradient;
    } else {
      beta /= eps;
      f = (-v.density * volume) * gravity_;
    }
    f += beta * slip;
    force[p] = f;
    for (long k = w.offsets[p]; k < w.offsets[p + 1]; ++k) {
      const long c = w.cells[k];
      K[c] += w.weights[k] * beta;
      S[c] += (w.weights[k] * beta) * vp[p];
      D[c] -= (w.weights[k] * beta) * slip;
    }
  }
}

}  // namespace xdem::coupling
