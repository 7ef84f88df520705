#include "dem/input_schema.hpp"

#include <algorithm>
#include <stdexcept>

#include "core/log.hpp"
#include "core/strings.hpp"
#include "dem/contact_submodels.hpp"

namespace xdem::dem {
namespace {

Vec3 vec3(const std::vector<double>& v) { return {v.at(0), v.at(1), v.at(2)}; }

// ------------------------------------------------------------------ contact

// One role of the composed contact model: its key in `contact:` and its registry.
struct Role {
  const char* key;
  const ContactSubModelRegistry& (*registry)();
  const char* doc;
  const char* default_name;  // nullptr: chosen by the normal model
};

const Role kRoles[] = {
    {"normal", normal_models, "normal force", "hertz"},
    {"damping", damping_models,
     "normal and tangential dashpots from the restitution (default: the normal model's own, hertz: tsuji, linear: "
     "linear_dashpot)",
     nullptr},
    {"tangential", tangential_models, "tangential force", "history"},
    {"rolling", rolling_models, "rolling resistance", "none"},
    {"twisting", twisting_models, "resistance to twisting", "none"},
};

// "normal force; hertz: <doc> [reads youngs_modulus, poisson_ratio]; linear: ..."
std::string role_doc(const Role& role) {
  std::string doc = role.doc;
  for (const auto& [name, e] : role.registry().entries()) {
    doc += "; " + name + ": " + e.doc;
    std::vector<std::string> notes;
    if (!e.extra.material_properties.empty()) notes.push_back("reads " + join(e.extra.material_properties, ", "));
    if (e.extra.history_size > 0) notes.push_back("keeps " + std::to_string(e.extra.history_size) + " values per contact");
    if (!notes.empty()) doc += " [" + join(notes, "; ") + "]";
  }
  return doc;
}

void add_selectors(Schema& s) {
  for (const Role& role : kRoles) {
    ParamSpec& p = s.choice(role.key, role.registry().names(), role_doc(role));
    if (role.default_name) p.defaults(role.default_name);
  }
  s.boolean("limit_force", "clip the normal force at zero (no viscous pull at the end of a contact)").defaults("false");
}

}  // namespace

std::shared_ptr<Schema> contact_schema() {
  auto s = std::make_shared<Schema>();
  add_selectors(*s);
  for (const Role& role : kRoles)
    for (const auto& [name, e] : role.registry().entries())
      for (ParamSpec p : e.schema->params()) {
        // Required only where its sub-model is chosen: parse_contact() checks that.
        p.doc = std::string(role.key) + ": " + name + " only" + (p.is_required ? ", required" : "") + "; " + p.doc;
        p.is_required = false;
        s->include(std::move(p));
      }
  return s;
}

ContactSettings parse_contact(const Config& node) {
  const Parameters all(contact_schema(), node);  // unknown keys, units and bounds of every parameter
  const ContactSubModelRegistry::Entry* chosen[std::size(kRoles)];
  for (std::size_t r = 0; r < std::size(kRoles); ++r) {
    const Role& role = kRoles[r];
    // Only the damping has no default of its own: the normal model (chosen first) names it.
    const std::string name = all.has(role.key) ? all.string(role.key) : chosen[0]->extra.default_damping;
    chosen[r] = &role.registry().entry(name, all.location(role.key));
  }
  // Only the chosen sub-models' parameters: another sub-model's is an error that names it.
  auto own = std::make_shared<Schema>();
  add_selectors(*own);
  for (const auto* e : chosen)
    for (const ParamSpec& p : e->schema->params()) own->include(p);
  if (node.defined())
    for (const auto& key : node.keys()) {
      if (own->find(key)) continue;
      for (std::size_t r = 0; r < std::size(kRoles); ++r)
        for (const auto& [name, e] : kRoles[r].registry().entries())
          if (e.schema->find(key))
            throw InputError(node.key_location(key), "'" + key + "' is a parameter of the " + kRoles[r].key +
                                                         " model '" + name + "', but this contact uses " +
                                                         kRoles[r].key + ": " + chosen[r]->name);
    }
  const Parameters p(own, node);
  ContactSettings s;
  s.normal = static_cast<NormalModel>(chosen[0]->extra.kernel);
  s.damping = static_cast<DampingModel>(chosen[1]->extra.kernel);
  s.tangential = static_cast<TangentialModel>(chosen[2]->extra.kernel);
  s.rolling = static_cast<RollingModel>(chosen[3]->extra.kernel);
  s.twisting = static_cast<TwistingModel>(chosen[4]->extra.kernel);
  s.limit_force = p.boolean("limit_force");
  for (const auto* e : chosen) e->extra.configure(p, s);
  if (*s.damping != default_damping(s.normal))
    log::warning(p.location("damping").str() + ": damping '" + chosen[1]->name + "' with normal model '" +
                 chosen[0]->name + "' does not reproduce the restitution exactly ('" +
                 chosen[0]->extra.default_damping + "' does)");
  return s;
}

// ------------------------------------------------------------------ walls

const std::vector<std::string>& wall_types() {
  static const std::vector<std::string> types{"plane", "box", "rectangle", "annulus", "cylinder", "mesh", "drum"};
  return types;
}

std::shared_ptr<Schema> wall_schema(const std::string& type) {
  auto s = std::make_shared<Schema>();
  s->choice("type", wall_types(), "wall kind").required();
  s->string("material", "material of the wall (default: the first material)");
  s->string("name", "name for messages");
  if (type == "plane") {
    s->vector("point", "m", "a point of the plane").required().size(3);
    s->vector("normal", "1", "normal towards the particles").required().size(3);
  } else if (type == "box") {
    s->vector("min", "m", "lower corner").required().size(3);
    s->vector("max", "m", "upper corner").required().size(3);
  } else if (type == "rectangle") {
    s->vector("centre", "m", "centre of the rectangle").required().size(3);
    s->vector("normal", "1", "normal of the rectangle").required().size(3);
    s->vector("u", "1", "direction of the first pair of edges").required().size(3);
    s->vector("half_sizes", "m", "half lengths along u and normal x u").required().size(2).positive();
    s->quantity("thickness", "m", "a slab: the points within half this of the rectangle (rounded edges)")
        .defaults("0")
        .min(0.0);
  } else if (type == "annulus") {
    s->vector("centre", "m", "centre of the ring").required().size(3);
    s->vector("normal", "1", "normal of its plane (the ring turns about it)").required().size(3);
    s->quantity("inner_radius", "m", "radius of the hole (0: a disc)").defaults("0").min(0.0);
    s->quantity("outer_radius", "m", "outer radius").required().positive();
  } else if (type == "cylinder") {
    s->vector("point", "m", "a point on the axis").required().size(3);
    s->vector("axis", "1", "axis direction").required().size(3);
    s->quantity("radius", "m", "radius").required().positive();
    s->choice("side", {"inside", "outside"}, "where the particles are").defaults("inside");
    s->vector("length", "m", "axial range [s0, s1] from 'point' (default: infinite)").size(2);
  } else if (type == "mesh") {
    s->string("file", "STL file (ASCII or binary), relative to the flowsheet").required();
    s->quantity("scale", "1", "factor from the file's coordinates to metres").defaults("1").positive();
  } else if (type == "drum") {
    auto end = std::make_shared<Schema>();
    end->quantity("opening", "m", "radius of the central opening of the end plate (0: closed; the drum's radius: no "
                                  "plate). At the outlet its edge is the weir the bed spills over")
        .defaults("0")
        .min(0.0);
    auto lifters = std::make_shared<Schema>();
    lifters->integer("count", "number of flights, evenly spaced round the mantle").defaults("0").min(0).max(1000);
    lifters->quantity("height", "m", "radial height of each flight, from the shell inwards (below the radius)").positive();
    lifters->quantity("thickness", "m", "thickness of each flight (0: thin plates; a slab with rounded edges)")
        .defaults("0")
        .min(0.0);
    lifters->vector("length", "m", "axial range [s0, s1] of the flights from the inlet end (default: the whole drum)")
        .size(2);
    lifters->quantity("angle", "rad", "angular position of the first flight about the axis (e.g. 15 degree)")
        .defaults("0");
    lifters->string("file", "STL file of the lifters instead of generated flights (drum frame at t = 0; every vertex "
                            "inside the shell), relative to the flowsheet");
    lifters->quantity("scale", "1", "factor from the STL file's coordinates to metres").defaults("1").positive();
    s->vector("point", "m", "the axis at the inlet end plate").required().size(3);
    s->vector("axis", "1", "axis direction from the inlet to the outlet; its tilt against gravity is the inclination")
        .required()
        .size(3);
    s->quantity("inclination", "rad",
                "tilt of the axis downwards towards the outlet (e.g. 3 degree); then 'axis' gives the horizontal "
                "direction")
        .min(0.0)
        .max(1.5);
    s->quantity("radius", "m", "inner radius of the mantle").required().positive();
    s->quantity("length", "m", "axial length between the end plates").required().positive();
    s->quantity("speed", "rad/s", "angular speed about the axis, right-handed (e.g. 20 rpm)").required();
    s->map("inlet", "the end plate at 'point': {opening}").with(end);
    s->map("outlet", "the end plate at point + length axis: {opening}; particles wholly beyond it are discharged")
        .with(end);
    s->map("lifters", "flights on the mantle: {count, height, thickness, length, angle} or {file, scale}").with(lifters);
    return s;
  } else {
    throw std::logic_error("wall_schema: unknown wall type '" + type + "'");
  }
  s->vector("velocity", "m/s", "translation velocity of the wall").size(3);
  s->vector("angular_velocity", "rad/s", "angular velocity of the wall about the axis through 'rotation_centre'").size(3);
  s->vector("rotation_centre", "m", "a point on the rotation axis at t = 0 (default: the origin)").size(3);
  return s;
}

// ------------------------------------------------------------------ insertion

std::shared_ptr<Schema> region_schema() {
  auto s = std::make_shared<Schema>();
  s->choice("shape", {"box", "cylinder"}, "region shape").defaults("box");
  s->vector("min", "m", "box: lower corner").size(3);
  s->vector("max", "m", "box: upper corner").size(3);
  s->vector("point", "m", "cylinder: a point on the axis").size(3);
  s->vector("axis", "1", "cylinder: axis direction").size(3);
  s->quantity("radius", "m", "cylinder: radius").positive();
  s->vector("length", "m", "cylinder: axial range [s0, s1] from 'point'").size(2);
  return s;
}

Region parse_region(const Parameters& p) {
  Region r;
  if (p.string("shape") == "box") {
    if (!p.given("min") || !p.given("max")) p.fail("shape", "a box region needs 'min' and 'max'");
    r.lo = vec3(p.vector("min"));
    r.hi = vec3(p.vector("max"));
    if (!(r.lo.x < r.hi.x && r.lo.y < r.hi.y && r.lo.z < r.hi.z)) p.fail("max", "a box needs min < max in x, y and z");
  } else {
    r.shape = Region::Shape::Cylinder;
    for (const char* k : {"point", "axis", "radius", "length"})
      if (!p.given(k)) p.fail("shape", std::string("a cylinder region needs '") + k + "'");
    r.point = vec3(p.vector("point"));
    r.axis = vec3(p.vector("axis"));
    if (!(norm(r.axis) > 0.0)) p.fail("axis", "the axis must not be zero");
    r.radius = p.quantity("radius");
    const auto len = p.vector("length");
    r.s0 = len[0];
    r.s1 = len[1];
    if (!(r.s0 < r.s1)) p.fail("length", "the axial range must increase");
  }
  return r;
}

std::shared_ptr<Schema> diameter_schema() {
  auto s = std::make_shared<Schema>();
  s->choice("distribution", {"constant", "uniform", "normal", "lognormal", "discrete"}, "size distribution (by number)")
      .defaults("constant");
  s->quantity("value", "m", "constant: the diameter").positive();
  s->quantity("min", "m", "uniform: lower bound; normal, lognormal: truncation").positive();
  s->quantity("max", "m", "uniform: upper bound; normal, lognormal: truncation").positive();
  s->quantity("mean", "m", "normal, lognormal: mean diameter").positive();
  s->quantity("std", "m", "normal, lognormal: standard deviation of the diameter").min(0.0);
  s->vector("diameters", "m", "discrete: the diameters").positive();
  s->vector("fractions", "1", "discrete: number fractions (normalised)").min(0.0);
  return s;
}

SizeDistribution parse_diameter(const Config& node) {
  SizeDistribution d;
  if (node.is_scalar()) {
    d.value = node.quantity("m");
    if (!(d.value > 0.0)) node.fail("the diameter must be positive");
    return d;
  }
  Parameters p(diameter_schema(), node);
  const std::string kind = p.string("distribution");
  auto need = [&](const char* key) {
    if (!p.given(key)) p.fail("distribution", "distribution '" + kind + "' needs '" + key + "'");
    return p.quantity(key);
  };
  if (kind == "constant") {
    d.value = need("value");
  } else if (kind == "uniform") {
    d.kind = SizeDistributionKind::Uniform;
    d.min = need("min");
    d.max = need("max");
  } else if (kind == "normal" || kind == "lognormal") {
    d.kind = kind == "normal" ? SizeDistributionKind::Normal : SizeDistributionKind::LogNormal;
    d.mean = need("mean");
    d.std = need("std");
    if (p.given("min")) d.min = p.quantity("min");
    if (p.given("max")) d.max = p.quantity("max");
  } else {
    d.kind = SizeDistributionKind::Discrete;
    if (!p.given("diameters") || !p.given("fractions"))
      p.fail("distribution", "distribution 'discrete' needs 'diameters' and 'fractions'");
    d.diameters = p.vector("diameters");
    d.fractions = p.vector("fractions");
  }
  try {
    d.check();
  } catch (const std::invalid_argument& e) {
    node.fail(e.what());
  }
  return d;
}

const std::vector<std::string>& insertion_types() {
  static const std::vector<std::string> types{"random", "lattice", "list", "inflow"};
  return types;
}

std::shared_ptr<Schema> insertion_schema(const std::string& type) {
  auto s = std::make_shared<Schema>();
  s->choice("type", insertion_types(), "insertion kind").required();
  s->any("diameter", "a diameter (3 mm) or a size distribution {distribution: normal, mean: .., std: .., min: .., max: ..}")
      .required()
      .form("a size distribution", diameter_schema());
  s->string("material", "material of the particles (default: the first material)");
  s->vector("velocity", "m/s", "initial velocity").defaults("[0, 0, 0]").size(3);
  s->vector("angular_velocity", "rad/s", "initial angular velocity").defaults("[0, 0, 0]").size(3);
  s->integer("seed", "random seed (sizes and positions)").defaults("1").min(0);
  s->quantity("temperature", "K", "initial temperature of these particles (thermal DEM)").positive();
  if (type == "random") {
    s->integer("count", "number of particles").required().min(1);
    s->map("region", "where the centres go: {min, max} or {shape: cylinder, point, axis, radius, length}")
        .required()
        .with(region_schema());
    s->integer("attempts", "failed candidates in a row before giving up").defaults("10000").min(1);
  } else if (type == "lattice") {
    s->map("region", "the region filled by the lattice").required().with(region_schema());
    s->quantity("spacing", "m", "distance of lattice neighbours").required().positive();
    s->integer("count", "at most this many particles (0: as many as fit)").defaults("0").min(0);
  } else if (type == "inflow") {
    s->map("region", "where new particles appear (a thin box over an inlet face, say)").required().with(region_schema());
    s->quantity("rate", "1/s", "particles inserted per second").required().positive();
    s->quantity("start", "s", "when the inflow starts").defaults("0").min(0.0);
    s->quantity("end", "s", "when it stops (default: never)").positive();
    s->integer("every", "DEM steps between insertions").defaults("100").min(1);
    s->integer("attempts", "failed candidates in a row before an insertion gives up").defaults("1000").min(1);
  } else if (type == "list") {
    s->list("positions", "centres [[x, y, z], ...]").required();
    s->list("velocities", "one initial velocity per particle (instead of 'velocity')");
    s->list("angular_velocities", "one initial angular velocity per particle");
  } else {
    throw std::logic_error("insertion_schema: unknown insertion type '" + type + "'");
  }
  return s;
}

}  // namespace xdem::dem
