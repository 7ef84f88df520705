#include "dem/contact_submodels.hpp"

#include <algorithm>
#include <memory>
#include <stdexcept>

namespace xdem::dem {
namespace {

std::shared_ptr<const Schema> no_parameters() { return std::make_shared<Schema>(); }

void reads_nothing(const Parameters&, ContactSettings&) {}

template <class Enum>
void add(ContactSubModelRegistry& r, std::string name, std::string doc, std::shared_ptr<const Schema> schema, Enum value,
         std::size_t history, std::vector<std::string> properties,
         void (*configure)(const Parameters&, ContactSettings&) = reads_nothing, std::string damping = {}) {
  r.add(std::move(name), std::move(doc), std::move(schema), nullptr,
        ContactSubModel{static_cast<int>(value), history, std::move(properties), configure, std::move(damping)});
}

ContactSubModelRegistry make_normal() {
  ContactSubModelRegistry r("normal contact model");
  add(r, "hertz", "F_n = 4/3 E* sqrt(R* d) d (Hertz 1882), stiffness from the materials", no_parameters(),
      NormalModel::Hertz, 0, {"youngs_modulus", "poisson_ratio"}, reads_nothing, "tsuji");
  auto linear = std::make_shared<Schema>();
  linear->quantity("stiffness", "N/m", "normal spring k_n of the linear model").required().positive();
  linear->quantity("tangential_stiffness_ratio", "1", "k_t / k_n of the linear model")
      .defaults("0.2857142857142857")
      .positive();
  add(
      r, "linear", "F_n = k_n d, linear spring (Cundall & Strack 1979)", linear, NormalModel::Linear, 0, {},
      [](const Parameters& p, ContactSettings& s) {
        s.stiffness = p.quantity("stiffness");
        s.tangential_stiffness_ratio = p.quantity("tangential_stiffness_ratio");
      },
      "linear_dashpot");
  return r;
}

ContactSubModelRegistry make_damping() {
  ContactSubModelRegistry r("contact damping model");
  add(r, "tsuji", "dashpot 2 sqrt(5/6) b sqrt(S m*) from the restitution (Tsuji et al. 1992); exact e with hertz",
      no_parameters(), DampingModel::Tsuji, 0, {"restitution"});
  add(r, "linear_dashpot", "dashpot 2 b sqrt(S m*) from the restitution; exact e with linear", no_parameters(),
      DampingModel::LinearDashpot, 0, {"restitution"});
  return r;
}

ContactSubModelRegistry make_tangential() {
  ContactSubModelRegistry r("tangential contact model");
  add(r, "history", "Mindlin (1949) spring with history and Coulomb limit mu F_n", no_parameters(),
      TangentialModel::History, 3, {"friction"});
  add(r, "none", "no tangential force", no_parameters(), TangentialModel::None, 0, {});
  return r;
}

ContactSubModelRegistry make_rolling() {
  ContactSubModelRegistry r("rolling contact model");
  add(r, "none", "no rolling resistance", no_parameters(), RollingModel::None, 0, {});
  add(r, "constant_torque", "torque mu_r R* F_n against the rolling (Ai et al. 2011, model A)", no_parameters(),
      RollingModel::ConstantTorque, 0, {"rolling_friction"});
  auto epsd = std::make_shared<Schema>();
  epsd->quantity("rolling_damping", "1", "viscous damping ratio eta_r of the epsd rolling model").defaults("0").min(0.0);
  add(
      r, "epsd", "elastic-plastic spring-dashpot (Ai et al. 2011, model C)", epsd, RollingModel::Epsd, 3,
      {"rolling_friction"}, [](const Parameters& p, ContactSettings& s) { s.rolling_damping = p.quantity("rolling_damping"); });
  return r;
}

ContactSubModelRegistry make_twisting() {
  ContactSubModelRegistry r("twisting contact model");
  add(r, "none", "no resistance to relative spin about the normal", no_parameters(), TwistingModel::None, 0, {});
  return r;
}

template <class Enum>
const ContactSubModelRegistry::Entry& find(const ContactSubModelRegistry& r, Enum m) {
  for (const auto& [name, e] : r.entries())
    if (e.extra.kernel == static_cast<int>(m)) return e;
  throw std::logic_error("no " + r.family() + " is registered for value " + std::to_string(static_cast<int>(m)));
}

}  // namespace

const ContactSubModelRegistry& normal_models() {
  static const ContactSubModelRegistry r = make_normal();
  return r;
}
const ContactSubModelRegistry& damping_models() {
  static const ContactSubModelRegistry r = make_damping();
  return r;
}
const ContactSubModelRegistry& tangential_models() {
  static const ContactSubModelRegistry r = make_tangential();
  return r;
}
const ContactSubModelRegistry& rolling_models() {
  static const ContactSubModelRegistry r = make_rolling();
  return r;
}
const ContactSubModelRegistry& twisting_models() {
  static const ContactSubModelRegistry r = make_twisting();
  return r;
}

const ContactSubModelRegistry::Entry& entry_of(NormalModel m) { return find(normal_models(), m); }
const ContactSubModelRegistry::Entry& entry_of(DampingModel m) { return find(damping_models(), m); }
const ContactSubModelRegistry::Entry& entry_of(TangentialModel m) { return find(tangential_models(), m); }
const ContactSubModelRegistry::Entry& entry_of(RollingModel m) { return find(rolling_models(), m); }
const ContactSubModelRegistry::Entry& entry_of(TwistingModel m) { return find(twisting_models(), m); }

DampingModel default_damping(NormalModel m) {
  const auto& e = damping_models().entry(entry_of(m).extra.default_damping, {});
  return static_cast<DampingModel>(e.extra.kernel);
}

std::vector<const ContactSubModelRegistry::Entry*> chosen_submodels(const ContactSettings& s) {
  return {&entry_of(s.normal), &entry_of(s.damping ? *s.damping : default_damping(s.normal)), &entry_of(s.tangential),
          &entry_of(s.rolling), &entry_of(s.twisting)};
}

std::vector<std::string> material_properties(const ContactSettings& s) {
  std::vector<std::string> out;
  for (const auto* e : chosen_submodels(s))
    for (const auto& p : e->extra.material_properties)
      if (std::find(out.begin(), out.end(), p) == out.end()) out.push_back(p);
  return out;
}

}  // namespace xdem::dem
