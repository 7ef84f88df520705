// Boundary conditions of the finite-volume fields, one named object per patch, chosen by
// name from a registry: fixed_value (a Dirichlet value: a velocity inlet, a moving lid,
// the fixed pressure of an outlet, a wall temperature), zero_gradient (an outlet for
// velocity and scalars, a wall for pressure, an adiabatic wall), fixed_gradient (a heat
// flux), no_slip (a wall at rest), symmetry (a slip plane: no normal velocity, no normal
// gradient of the tangential part or of a scalar), empty (the front and back of a 2D
// mesh: no flux at all) and fixed_flux_pressure (the pressure on a patch whose velocity
// is given: the normal gradient that balances the body force there, set by the flow
// solver, as OpenFOAM's fixedFluxPressure). Each condition gives, per face, the boundary value as a linear
// function of the owner cell's value, phi_b = vi phi_P + vb, and the normal gradient as
// (dphi/dn)_b = gi phi_P + gb, so that the operators can put the part proportional to
// phi_P on the matrix diagonal (Jasak 1996, PhD thesis, section 3.6; Moukalled, Mangani &
// Darwish 2016, The Finite Volume Method in CFD, ch. 8). Symmetry couples the velocity
// components; its part along the cell's own component is implicit and the rest explicit.
// In a zone's YAML (future work), per field and patch:
//   boundary: {inlet: {type: fixed_value, value: [1 m/s, 0, 0]}, outlet: {type: zero_gradient},
//              walls: {type: no_slip}, front_back: {type: empty}, top: {type: symmetry}}
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/registry.hpp"
#include "fluid/field.hpp"

namespace xdem::fluid {

// 1 / (n . (x_f - x_P)): the inverse normal distance of a boundary face from its cell.
double boundary_delta(const Mesh& mesh, long face);

template <class T>
struct BoundaryCoeffs {
  T vi{}, vb{};  // phi_b = vi phi_P + vb (component-wise)
  T gi{}, gb{};  // (dphi/dn)_b = gi phi_P + gb
};

template <class T>
class BoundaryCondition {
 public:
  virtual ~BoundaryCondition() = default;
  virtual std::string type() const = 0;
  // Face `face` of the patch, its index `k` within the patch, the owner value and the
  // inverse normal distance (boundary_delta).
  virtual BoundaryCoeffs<T> coeffs(const Mesh& mesh, long face, long k, const T& phi_P,
                                   double delta) const = 0;
  // Called by Field::set_bc: sizes per-face data; throws InputError if it does not fit.
  virtual void attach(const Mesh& mesh, const Patch& patch);
  // No flux of any kind through the patch (2D front and back).
  virtual bool is_empty() const { return false; }
  // The value (for velocity: the normal flux) is prescribed, not computed: a pressure
  // with no such patch needs a reference value; a velocity patch that fixes it fixes the
  // mass flux through it.
  virtual bool fixes_value() const { return false; }
};

template <class T>
class FixedValue : public BoundaryCondition<T> {
 public:
  explicit FixedValue(T value = T{}) : uniform_(value) {}
  std::string type() const override { return "fixed_value"; }
  BoundaryCoeffs<T> coeffs(const Mesh&, long, long k, const T&, double delta) const override;
  void attach(const Mesh& mesh, const Patch& patch) override;
  bool fixes_value() const override { return true; }
  // Per-face values (a parabolic inlet, a manufactured solution): values()[k] for face
  // start + k of the patch; sized when attached.
  std::vector<T>& values() { return values_; }
  const std::vector<T>& values() const { return values_; }

 private:
  T uniform_;
  std::vector<T> values_;
};

// A wall at rest: fixed_value zero, for velocity.
class NoSlip : public FixedValue<Vec3> {
 public:
  NoSlip() : FixedValue<Vec3>(Vec3{}) {}
  std::string type() const override { return "no_slip"; }
};

template <class T>
class ZeroGradient : public BoundaryCondition<T> {
 public:
  std::string type() const override { return "zero_gradient"; }
  BoundaryCoeffs<T> coeffs(const Mesh&, long, long, const T&, double) const override;
};

template <class T>
class FixedGradient : public BoundaryCondition<T> {
 public:
  explicit FixedGradient(T gradient) : gradient_(gradient) {}
  std::string type() const override { return "fixed_gradient"; }
  BoundaryCoeffs<T> coeffs(const Mesh&, long, long, const T&, double delta) const override;

 private:
  T gradient_;
};

// The pressure on a patch whose velocity (and so mass flux) is prescribed: the normal
// gradient per face that the flow solver sets to the body force there, rho g . n, so
// that the pressure force and the weight of the fluid balance across the face and the
// hydrostatic pressure continues through the boundary cells (a zero gradient would put
// half a cell's weight of spurious force into every cell on an inlet or a floor). The
// prescribed flux is untouched: the solver adds the same body force to the face's flux.
class FixedFluxPressure : public BoundaryCondition<double> {
 public:
  std::string type() const override { return "fixed_flux_pressure"; }
  BoundaryCoeffs<double> coeffs(const Mesh&, long, long k, const double&, double delta) const override;
  void attach(const Mesh& mesh, const Patch& patch) override;
  // Outward normal gradient of face start + k of the patch; zero when attached.
  std::vector<double>& gradients() { return gradients_; }
  const std::vector<double>& gradients() const { return gradients_; }

 private:
  std::vector<double> gradients_;
};

template <class T>
class Symmetry : public BoundaryCondition<T> {
 public:
  std::string type() const override { return "symmetry"; }
  BoundaryCoeffs<T> coeffs(const Mesh& mesh, long face, long, const T& phi_P, double delta) const override;
  bool fixes_value() const override;  // for velocity: the normal flux is zero
};

template <class T>
class Empty : public BoundaryCondition<T> {
 public:
  std::string type() const override { return "empty"; }
  BoundaryCoeffs<T> coeffs(const Mesh&, long, long, const T&, double) const override { return {}; }
  void attach(const Mesh& mesh, const Patch& patch) override;
  bool is_empty() const override { return true; }
};

// The registries: a factory gets the patch's YAML ({type: fixed_value, value: 300 K})
// and the field's SI unit. Unknown names raise InputError listing the valid ones.
using ScalarBcRegistry = Registry<BoundaryCondition<double>, NoExtra, const std::string&>;
using VectorBcRegistry = Registry<BoundaryCondition<Vec3>, NoExtra, const std::string&>;
const ScalarBcRegistry& scalar_boundary_conditions();
const VectorBcRegistry& vector_boundary_conditions();

// The condition a patch's YAML names (its key `type`).
std::unique_ptr<BoundaryCondition<double>> make_scalar_bc(const Config& node, const std::string& unit);
std::unique_ptr<BoundaryCondition<Vec3>> make_vector_bc(const Config& node, const std::string& unit);

}  // namespace xdem::fluid
