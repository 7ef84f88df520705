// The contact sub-models by name, one registry per role as LAMMPS GRANULAR composes them:
// normal (hertz, linear), damping (tsuji, linear_dashpot), tangential (none, history),
// rolling (none, constant_torque, epsd) and twisting (none); contact_model.hpp gives the
// equations and papers. Each entry declares its name, a doc line, the schema of the
// parameters it reads (linear: stiffness, tangential_stiffness_ratio; epsd:
// rolling_damping), the material properties it uses (hertz: youngs_modulus and
// poisson_ratio; the rolling models: rolling_friction) and the history it keeps per contact.
// A registry only selects: the kernel of every combination is compiled (contact_force.hpp),
// so an entry carries the enum value it stands for, not a factory. The YAML a user writes:
//
//   contact: {normal: linear, stiffness: 1e5 N/m, damping: linear_dashpot, tangential: history,
//             rolling: epsd, rolling_damping: 0.3, twisting: none}
#pragma once

#include <string>
#include <vector>

#include "core/registry.hpp"
#include "dem/contact_model.hpp"

namespace xdem::dem {

// What a sub-model declares beside its name, doc and parameter schema.
struct ContactSubModel {
  int kernel = 0;                                // its enum value (NormalModel, DampingModel, ...)
  std::size_t history_size = 0;                  // doubles per contact it keeps
  std::vector<std::string> material_properties;  // Material / PairProperties fields it reads
  // Copies its parameters from `p` (checked against a schema holding its own) into `s`.
  void (*configure)(const Parameters& p, ContactSettings& s) = nullptr;
  std::string default_damping;                   // normal models: the damping that reproduces e
};

// The registries create nothing (the factory stays empty): this tag only names their type.
struct ContactSubModelChoice {};
using ContactSubModelRegistry = Registry<ContactSubModelChoice, ContactSubModel>;

const ContactSubModelRegistry& normal_models();
const ContactSubModelRegistry& damping_models();
const ContactSubModelRegistry& tangential_models();
const ContactSubModelRegistry& rolling_models();
const ContactSubModelRegistry& twisting_models();

// The entry registered for an enum value; std::logic_error when there is none (a value
// outside the enum, or a kernel nobody registered).
const ContactSubModelRegistry::Entry& entry_of(NormalModel m);
const ContactSubModelRegistry::Entry& entry_of(DampingModel m);
const ContactSubModelRegistry::Entry& entry_of(TangentialModel m);
const ContactSubModelRegistry::Entry& entry_of(RollingModel m);
const ContactSubModelRegistry::Entry& entry_of(TwistingModel m);

inline const std::string& to_string(NormalModel m) { return entry_of(m).name; }
inline const std::string& to_string(DampingModel m) { return entry_of(m).name; }
inline const std::string& to_string(TangentialModel m) { return entry_of(m).name; }
inline const std::string& to_string(RollingModel m) { return entry_of(m).name; }
inline const std::string& to_string(TwistingModel m) { return entry_of(m).name; }

// The damping a normal model uses when the input names none.
DampingModel default_damping(NormalModel m);

// The entries of every sub-model `s` chooses (damping resolved), in the order normal,
// damping, tangential, rolling, twisting.
std::vector<const ContactSubModelRegistry::Entry*> chosen_submodels(const ContactSettings& s);
// The material properties they read, each once, in that order.
std::vector<std::string> material_properties(const ContactSettings& s);

}  // namespace xdem::dem
