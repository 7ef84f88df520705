// Soft-sphere contact models composed from sub-models, in the manner of LAMMPS GRANULAR:
// a normal model, a damping model, a tangential model, a rolling model and a twisting
// model, each chosen by name from its registry (contact_submodels.hpp, which also lists
// each sub-model's parameters, the material properties it reads and the history it keeps);
// the kernel of each combination is compiled separately (contact_force.hpp), so the
// choice costs nothing per contact.
//
// normal: hertz   F_n = 4/3 E* sqrt(R* d) d - g_n v_n  (Hertz 1882; Johnson 1985, ch. 4),
//                 tangent stiffness S_n = 2 E* sqrt(R* d).
//         linear  F_n = k_n d - g_n v_n, S_n = k_n (Cundall & Strack 1979).
// damping: g_n = C sqrt(S_n m*) and g_t = C sqrt(S_t m*) with b = -ln(e)/sqrt(ln(e)^2 + pi^2)
//          tsuji           C = 2 sqrt(5/6) b, after Tsuji et al. (1992, Powder Technol.
//                          71:239) as documented for LIGGGHTS' Hertz model: with Hertz it
//                          reproduces the restitution e independently of the impact velocity
//                          (the default of hertz);
//          linear_dashpot  C = 2 b, exact for a linear spring-dashpot (the default of linear).
//          With the viscous force allowed to pull at the end of the contact (the default, as
//          in LIGGGHTS) the restitution is e exactly for the matching pair; `limit_force: true`
//          clips F_n at zero, which raises the effective restitution (e = 0.3 gives about 0.40).
// tangential: history  Mindlin (1949) no-slip spring with history, S_t = k_t = 8 G* sqrt(R* d)
//                 for hertz (k_t = tangential_stiffness_ratio k_n for linear); Coulomb limit
//                 |F_t| <= mu F_n with the spring reset to the limit when sliding.
//             none
// rolling: constant_torque  M_r = -mu_r R* F_n w_r/|w_r|   (model A of Ai et al. 2011,
//                 Powder Technol. 206:269-282)
//          epsd   elastic-plastic spring-dashpot (model C of Ai et al. 2011): spring
//                 k_r = 2.25 k_n mu_r^2 R*^2 (Iwashita & Oda 1998), limit mu_r R* F_n,
//                 viscous part 2 eta_r sqrt(I_r k_r) below the limit
//          none
// twisting: none  (no resistance to relative spin about the contact normal)
//
//   contact: {normal: hertz, damping: tsuji, tangential: history, rolling: epsd, rolling_damping: 0.3,
//             twisting: none, limit_force: false}
//   contact: {normal: linear, stiffness: 1e5 N/m, tangential_stiffness_ratio: 0.2857}
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "dem/material.hpp"

namespace xdem::dem {

// The values the compiled kernels are templated on; names and docs are in the registries.
enum class NormalModel { Hertz, Linear };
enum class DampingModel { Tsuji, LinearDashpot };
enum class TangentialModel { None, History };
enum class RollingModel { None, ConstantTorque, Epsd };
enum class TwistingModel { None };

struct ContactSettings {
  NormalModel normal = NormalModel::Hertz;
  // Empty: the damping the normal model declares as its own (tsuji for hertz,
  // linear_dashpot for linear), so that choosing a normal model alone keeps its results.
  std::optional<DampingModel> damping;
  TangentialModel tangential = TangentialModel::History;
  RollingModel rolling = RollingModel::None;
  TwistingModel twisting = TwistingModel::None;
  bool limit_force = false;            // clip the normal force at zero (no viscous pull)
  double stiffness = 0.0;              // N/m, linear normal spring
  double tangential_stiffness_ratio = 2.0 / 7.0;  // k_t / k_n, linear model
  double rolling_damping = 0.0;        // eta_r of the epsd rolling model
};

// Damping ratio b = -ln(e)/sqrt(ln(e)^2 + pi^2) >= 0 (0 for e = 1).
double damping_ratio(double restitution);

// Everything the kernel needs about a material pair, precomputed once.
struct PairCoefficients {
  double youngs = 0.0;          // E*, Pa
  double shear = 0.0;           // G*, Pa
  double beta = 0.0;            // damping ratio b
  double damping = 0.0;         // C of the damping model: g = C sqrt(S m*)
  double tangential_damping_ratio = 0.0;  // g_t / g_n for hertz: sqrt(S_t / S_n) = sqrt(4 G*/E*)
  double kn = 0.0, kt = 0.0;    // linear springs, N/m
  double friction = 0.0, rolling_friction = 0.0;
  double restitution = 1.0;
};

class ContactModel {
 public:
  // Throws std::invalid_argument when the linear model has no positive stiffness.
  ContactModel(const ContactSettings& settings, const MaterialTable& materials);

  // The settings with the damping resolved (never empty).
  const ContactSettings& settings() const { return settings_; }
  DampingModel damping() const { return *settings_.damping; }
  std::size_t materials() const { return n_; }
  const PairCoefficients& pair(int a, int b) const {
    return table_[static_cast<std::size_t>(a) * n_ + static_cast<std::size_t>(b)];
  }
  const PairCoefficients* table() const { return table_.data(); }
  // Doubles of history per contact, the sum of what the chosen sub-models declare
  // (tangential spring first, then the rolling spring).
  std::size_t history_size() const { return history_size_; }
  std::string describe() const;  // "hertz + tsuji + history + none + none"

 private:
  ContactSettings settings_;
  std::size_t n_ = 0;
  std::size_t history_size_ = 0;
  std::vector<PairCoefficients> table_;
};

}  // namespace xdem::dem
