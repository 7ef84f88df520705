#include "dem/particle_store.hpp"

#include <algorithm>
#include <numbers>
#include <stdexcept>

#include "core/error.hpp"

namespace xdem::dem {
namespace {

// `scratch` keeps the previous array's memory, so that re-sorting at every neighbour
// build does not allocate (and fault in) fresh pages.
template <class T>
void permute_array(std::vector<T>& a, const std::vector<std::size_t>& order, std::vector<T>& scratch,
                   std::size_t stride = 1) {
  scratch.resize(a.size());
  for (std::size_t k = 0; k < order.size(); ++k)
    for (std::size_t c = 0; c < stride; ++c) scratch[k * stride + c] = a[order[k] * stride + c];
  a.swap(scratch);
}

template <class T>
void remove_flagged(std::vector<T>& a, const std::vector<std::uint8_t>& flags, std::size_t stride = 1) {
  std::size_t w = 0;
  for (std::size_t i = 0; i < flags.size(); ++i) {
    if (flags[i]) continue;
    for (std::size_t c = 0; c < stride; ++c) a[w * stride + c] = a[i * stride + c];
    ++w;
  }
  a.resize(w * stride);
}

std::vector<StateVec3> to_io(const std::vector<Vec3>& a) {
  std::vector<StateVec3> out(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) out[i] = a[i].array();
  return out;
}

std::vector<Vec3> from_io(const std::vector<StateVec3>& a) {
  std::vector<Vec3> out(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) out[i] = Vec3(a[i]);
  return out;
}

}  // namespace

double sphere_mass(double radius, double density) {
  return 4.0 / 3.0 * std::numbers::pi * density * radius * radius * radius;
}

double sphere_inertia(double radius, double density) { return 0.4 * sphere_mass(radius, density) * radius * radius; }

void ParticleStore::reserve(std::size_t n) {
  for (auto* a : {&x_, &v_, &w_, &f_, &t_, &fext_, &text_}) a->reserve(n);
  for (auto* a : {&r_, &m_, &inv_m_, &inertia_, &inv_inertia_}) a->reserve(n);
  id_.reserve(n);
  mat_.reserve(n);
}

std::size_t ParticleStore::add(const ParticleSpec& p) {
  if (!(p.radius > 0.0)) throw std::invalid_argument("particle radius must be positive");
  if (!(p.density > 0.0)) throw std::invalid_argument("particle density must be positive");
  x_.push_back(p.position);
  v_.push_back(p.velocity);
  w_.push_back(p.angular_velocity);
  f_.emplace_back();
  t_.emplace_back();
  fext_.emplace_back();
  text_.emplace_back();
  r_.push_back(p.radius);
  const double m = sphere_mass(p.radius, p.density);
  const double inertia = sphere_inertia(p.radius, p.density);
  m_.push_back(m);
  inv_m_.push_back(1.0 / m);
  inertia_.push_back(inertia);
  inv_inertia_.push_back(1.0 / inertia);
  id_.push_back(next_id_++);
  mat_.push_back(p.material);
  for (auto& f : fields_) f.values.insert(f.values.end(), f.components, f.initial);
  return id_.size() - 1;
}

void ParticleStore::set_radius(std::size_t i, double radius, double density) {
  if (!(radius > 0.0) || !(density > 0.0)) throw std::invalid_argument("radius and density must be positive");
  r_.at(i) = radius;
  m_[i] = sphere_mass(radius, density);
  inv_m_[i] = 1.0 / m_[i];
  inertia_[i] = sphere_inertia(radius, density);
  inv_inertia_[i] = 1.0 / inertia_[i];
}

void ParticleStore::permute(const std::vector<std::size_t>& order) {
  if (order.size() != size()) throw std::invalid_argument("permutation has the wrong length");
  for (auto* a : {&x_, &v_, &w_, &f_, &t_, &fext_, &text_}) permute_array(*a, order, scratch_vec3_);
  for (auto* a : {&r_, &m_, &inv_m_, &inertia_, &inv_inertia_}) permute_array(*a, order, scratch_double_);
  permute_array(id_, order, scratch_id_);
  permute_array(mat_, order, scratch_mat_);
  for (auto& f : fields_) permute_array(f.values, order, scratch_double_, f.components);
}

void ParticleStore::remove(const std::vector<std::uint8_t>& flags) {
  if (flags.size() != size()) throw std::invalid_argument("removal flags have the wrong length");
  for (auto* a : {&x_, &v_, &w_, &f_, &t_, &fext_, &text_}) remove_flagged(*a, flags);
  for (auto* a : {&r_, &m_, &inv_m_, &inertia_, &inv_inertia_}) remove_flagged(*a, flags);
  remove_flagged(id_, flags);
  remove_flagged(mat_, flags);
  for (auto& f : fields_) remove_flagged(f.values, flags, f.components);
}

std::optional<std::size_t> ParticleStore::find(std::int64_t id) const {
  const auto it = std::find(id_.begin(), id_.end(), id);
  if (it == id_.end()) return std::nullopt;
  return static_cast<std::size_t>(it - id_.begin());
}

FieldId ParticleStore::add_field(const std::string& name, std::size_t components, double initial) {
  if (name.empty() || components == 0) throw std::invalid_argument("a particle field needs a name and components");
  if (auto f = find_field(name)) {
    if (fields_[f->index].components != components)
      throw std::invalid_argument("particle field '" + name + "' exists with " +
                                  std::to_string(fields_[f->index].components) + " components, not " +
                                  std::to_string(components));
    return *f;
  }
  fields_.push_back(Field{name, components, initial, std::vector<double>(size() * components, initial)});
  return FieldId{fields_.size() - 1};
}

std::optional<FieldId> ParticleStore::find_field(const std::string& name) const {
  for (std::size_t k = 0; k < fields_.size(); ++k)
    if (fields_[k].name == name) return FieldId{k};
  return std::nullopt;
}

void ParticleStore::save(StateWriter& out, const std::string& group) const {
  const std::string g = group + "/";
  out.write(g + "position", to_io(x_));
  out.write(g + "velocity", to_io(v_));
  out.write(g + "angular_velocity", to_io(w_));
  out.write(g + "force", to_io(f_));
  out.write(g + "torque", to_io(t_));
  out.write(g + "external_force", to_io(fext_));
  out.write(g + "external_torque", to_io(text_));
  out.write(g + "radius", r_);
  out.write(g + "mass", m_);
  out.write(g + "inertia", inertia_);
  out.write(g + "id", id_);
  out.write(g + "material", std::vector<std::int64_t>(mat_.begin(), mat_.end()));
  out.write_int(g + "next_id", next_id_);
  out.write_int(g + "field_count", static_cast<std::int64_t>(fields_.size()));
  for (const auto& f : fields_) out.write(g + "fields/" + f.name, f.values);
}

void ParticleStore::restore(const StateReader& in, const std::string& group) {
  const std::string g = group + "/";
  const SourceLocation where{in.path(), 0, 0};
  auto x = from_io(in.read_vec3s(g + "position"));
  const std::size_t n = x.size();
  auto check = [&](std::size_t size, const std::string& name) {
    if (size != n) throw InputError(where, "checkpoint dataset '" + g + name + "' has " + std::to_string(size) +
                                               " entries, expected " + std::to_string(n));
  };
  auto v = from_io(in.read_vec3s(g + "velocity"));
  auto w = from_io(in.read_vec3s(g + "angular_velocity"));
  auto f = from_io(in.read_vec3s(g + "force"));
  auto t = from_io(in.read_vec3s(g + "torque"));
  auto fe = from_io(in.read_vec3s(g + "external_force"));
  auto te = from_io(in.read_vec3s(g + "external_torque"));
  auto r = in.read_doubles(g + "radius");
  auto m = in.read_doubles(g + "mass");
  auto inertia = in.read_doubles(g + "inertia");
  auto id = in.read_ints(g + "id");
  auto mat = in.read_ints(g + "material");
  check(v.size(), "velocity");
  check(w.size(), "angular_velocity");
  check(f.size(), "force");
  check(t.size(), "torque");
  check(fe.size(), "external_force");
  check(te.size(), "external_torque");
  check(r.size(), "radius");
  check(m.size(), "mass");
  check(inertia.size(), "inertia");
  check(id.size(), "id");
  check(mat.size(), "material");
  const auto stored_fields = in.has(g + "fields") ? in.children(g + "fields") : std::vector<std::string>{};
  for (const auto& name : stored_fields)
    if (!find_field(name))
      throw InputError(where, "checkpoint has the particle field '" + name + "' that no module of this run requests");
  std::vector<std::vector<double>> values(fields_.size());
  for (std::size_t k = 0; k < fields_.size(); ++k) {
    const std::string name = g + "fields/" + fields_[k].name;
    if (!in.has(name)) throw InputError(where, "checkpoint lacks the particle field '" + fields_[k].name + "'");
    values[k] = in.read_doubles(name);
    if (values[k].size() != n * fields_[k].components)
      throw InputError(where, "checkpoint particle field '" + fields_[k].name + "' has the wrong size");
  }
  x_ = std::move(x);
  v_ = std::move(v);
  w_ = std::move(w);
  f_ = std::move(f);
  t_ = std::move(t);
  fext_ = std::move(fe);
  text_ = std::move(te);
  external_loads_ = false;
  for (std::size_t i = 0; i < n; ++i)
    if (!(fext_[i] == Vec3{}) || !(text_[i] == Vec3{})) external_loads_ = true;
  r_ = std::move(r);
  m_ = std::move(m);
  inertia_ = std::move(inertia);
  inv_m_.resize(n);
  inv_inertia_.resize(n);
  // The reciprocals are recomputed exactly as add() computed them, so they are bit-identical.
  for (std::size_t i = 0; i < n; ++i) {
    inv_m_[i] = 1.0 / m_[i];
    inv_inertia_[i] = 1.0 / inertia_[i];
  }
  id_ = std::move(id);
  mat_.assign(mat.begin(), mat.end());
  next_id_ = in.read_int(g + "next_id");
  for (std::size_t k = 0; k < fields_.size(); ++k) fields_[k].values = std::move(values[k]);
}

}  // namespace xdem::dem
