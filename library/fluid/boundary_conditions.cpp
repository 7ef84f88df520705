#include "fluid/boundary_conditions.hpp"

#include <cmath>

#include "core/error.hpp"

namespace xdem::fluid {

double boundary_delta(const Mesh& mesh, long face) {
  const Vec3 n = normalized(mesh.face_areas()[face]);
  const Vec3 d = mesh.face_centres()[face] - mesh.cell_centres()[mesh.owner()[face]];
  return 1.0 / dot(n, d);
}

template <class T>
void BoundaryCondition<T>::attach(const Mesh& mesh, const Patch& patch) {
  if (patch.type == "empty")
    throw InputError({mesh.source()}, "patch '" + patch.name + "' is of type empty (the front and back of a 2D mesh); "
                                      "it takes the condition empty, not " + type());
}

template <class T>
BoundaryCoeffs<T> FixedValue<T>::coeffs(const Mesh&, long, long k, const T&, double delta) const {
  const T v = values_[static_cast<std::size_t>(k)];
  return {T{}, v, -delta * FieldTraits<T>::one(), delta * v};
}

template <class T>
void FixedValue<T>::attach(const Mesh& mesh, const Patch& patch) {
  BoundaryCondition<T>::attach(mesh, patch);
  values_.assign(static_cast<std::size_t>(patch.size), uniform_);
}

template <class T>
BoundaryCoeffs<T> ZeroGradient<T>::coeffs(const Mesh&, long, long, const T&, double) const {
  return {FieldTraits<T>::one(), T{}, T{}, T{}};
}

template <class T>
BoundaryCoeffs<T> FixedGradient<T>::coeffs(const Mesh&, long, long, const T&, double delta) const {
  return {FieldTraits<T>::one(), (1.0 / delta) * gradient_, T{}, gradient_};
}

BoundaryCoeffs<double> FixedFluxPressure::coeffs(const Mesh&, long, long k, const double&, double delta) const {
  const double g = gradients_[static_cast<std::size_t>(k)];
  return {1.0, g / delta, 0.0, g};
}

void FixedFluxPressure::attach(const Mesh& mesh, const Patch& patch) {
  BoundaryCondition<double>::attach(mesh, patch);
  gradients_.assign(static_cast<std::size_t>(patch.size), 0.0);
}

template <>
BoundaryCoeffs<double> Symmetry<double>::coeffs(const Mesh&, long, long, const double&, double) const {
  return {1.0, 0.0, 0.0, 0.0};
}
template <>
bool Symmetry<double>::fixes_value() const { return false; }

// u_b = u_P - (u_P . n) n; component i: (1 - n_i^2) u_i on the diagonal, the other
// components' share explicit.
template <>
BoundaryCoeffs<Vec3> Symmetry<Vec3>::coeffs(const Mesh& mesh, long face, long, const Vec3& u,
                                            double delta) const {
  const Vec3 n = normalized(mesh.face_areas()[face]);
  const double un = dot(u, n);
  BoundaryCoeffs<Vec3> c;
  for (int i = 0; i < 3; ++i) {
    const double ni = n[i];
    const double rest = -ni * (un - ni * u[i]);
    FieldTraits<Vec3>::c(c.vi, i) = 1.0 - ni * ni;
    FieldTraits<Vec3>::c(c.vb, i) = rest;
    FieldTraits<Vec3>::c(c.gi, i) = -ni * ni * delta;
    FieldTraits<Vec3>::c(c.gb, i) = rest * delta;
  }
  return c;
}
template <>
bool Symmetry<Vec3>::fixes_value() const { return true; }

template <class T>
void Empty<T>::attach(const Mesh& mesh, const Patch& patch) {
  if (patch.type != "empty")
    throw InputError({mesh.source()}, "patch '" + patch.name + "' is of type " + patch.type +
                                          "; only a patch of type empty takes the condition empty");
}

template class BoundaryCondition<double>;
template class BoundaryCondition<Vec3>;
template class FixedValue<double>;
template class FixedValue<Vec3>;
template class ZeroGradient<double>;
template class ZeroGradient<Vec3>;
template class FixedGradient<double>;
template class FixedGradient<Vec3>;
template class Symmetry<double>;
template class Symmetry<Vec3>;
template class Empty<double>;
template class Empty<Vec3>;

namespace {

double read_value(const Parameters& p, const std::string& key, const std::string& unit, double) {
  return p.node(key).quantity(unit);
}
Vec3 read_value(const Parameters& p, const std::string& key, const std::string& unit, Vec3) {
  const Config n = p.node(key);
  const std::vector<double> v = n.quantity_vector(unit);
  if (v.size() != 3) n.fail("a vector value has three components");
  return {v[0], v[1], v[2]};
}

template <class T, class R>
void register_common(R& r) {
  using Ptr = std::unique_ptr<BoundaryCondition<T>>;
  auto with_value = [](const std::string& doc) {
    auto s = std::make_shared<Schema>();
    s->any("value", doc).required();
    return s;
  };
  r.add("fixed_value", "a prescribed value (inlet velocity, lid, outlet pressure, wall temperature)",
        with_value("the boundary value, in the field's unit"),
        [](const Parameters& p, const std::string& unit) -> Ptr {
          return std::make_unique<FixedValue<T>>(read_value(p, "value", unit, T{}));
        });
  r.add("fixed_gradient", "a prescribed normal gradient (heat flux / conductivity), outward",
        with_value("the outward normal gradient, in the field's unit per metre"),
        [](const Parameters& p, const std::string& unit) -> Ptr {
          return std::make_unique<FixedGradient<T>>(read_value(p, "value", unit + "/m", T{}));
        });
  auto none = std::make_shared<Schema>();
  r.add("zero_gradient", "no normal gradient (outlet, pressure at walls and inlets, adiabatic wall)", none,
        [](const Parameters&, const std::string&) -> Ptr { return std::make_unique<ZeroGradient<T>>(); });
  r.add("symmetry", "a symmetry (slip) plane", none,
        [](const Parameters&, const std::string&) -> Ptr { return std::make_unique<Symmetry<T>>(); });
  r.add("empty", "the front and back of a 2D mesh: no flux", none,
        [](const Parameters&, const std::string&) -> Ptr { return std::make_unique<Empty<T>>(); });
}

}  // namespace

const ScalarBcRegistry& scalar_boundary_conditions() {
  static const ScalarBcRegistry r = [] {
    ScalarBcRegistry reg("boundary condition");
    register_common<double>(reg);
    reg.add("fixed_flux_pressure",
            "pressure where the velocity is given: the normal gradient that balances the body force (set by the "
            "flow solver)",
            std::make_shared<Schema>(),
            [](const Parameters&, const std::string&) -> std::unique_ptr<BoundaryCondition<double>> {
              return std::make_unique<FixedFluxPressure>();
            });
    return reg;
  }();
  return r;
}

const VectorBcRegistry& vector_boundary_conditions() {
  static const VectorBcRegistry r = [] {
    VectorBcRegistry reg("boundary condition");
    register_common<Vec3>(reg);
    reg.add("no_slip", "a wall at rest: zero velocity", std::make_shared<Schema>(),
            [](const Parameters&, const std::string&) -> std::unique_ptr<BoundaryCondition<Vec3>> {
              return std::make_unique<NoSlip>();
            });
    return reg;
  }();
  return r;
}

namespace {
template <class R>
auto make_bc(const R& registry, const Config& node, const std::string& unit) {
  if (!node.has("type")) node.fail("a boundary condition needs a type; " + suggest("", registry.names()));
  return registry.create(node["type"].scalar(), node, unit);
}
}  // namespace

std::unique_ptr<BoundaryCondition<double>> make_scalar_bc(const Config& node, const std::string& unit) {
  return make_bc(scalar_boundary_conditions(), node, unit);
}
std::unique_ptr<BoundaryCondition<Vec3>> make_vector_bc(const Config& node, const std::string& unit) {
  return make_bc(vector_boundary_conditions(), node, unit);
}

}  // namespace xdem::fluid
