// The contact sub-model registries (dem/contact_submodels.hpp) and the contact YAML
// (dem/input_schema.hpp): every registry lists its names, each entry's declared history
// equals what its compiled kernel keeps, an unknown name or a parameter of a sub-model
// that is not chosen is a located error, and every combination of sub-models runs an
// oblique two-particle impact plus a sphere-on-plane impact. With each normal model's own
// damping the results are bit for bit those of the engine before the registries (the
// reference bits below were printed by that engine, commit beb3ee6, for the same setup).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/error.hpp"
#include "dem/contact_force.hpp"
#include "dem/contact_submodels.hpp"
#include "dem/input_schema.hpp"
#include "dem/system.hpp"

using namespace xdem::dem;
using xdem::Vec3;
using xdem::Config;

namespace {

std::vector<std::string> sorted(std::vector<std::string> v) {
  std::sort(v.begin(), v.end());
  return v;
}

ContactSettings parse(const std::string& yaml) { return parse_contact(Config::parse_string(yaml, "contact.yaml")); }

std::string error_of(const std::string& yaml) {
  try {
    parse(yaml);
  } catch (const xdem::InputError& e) {
    return e.what();
  }
  return "";
}

// Calls f.template operator()<Kernel>() for every compiled kernel.
template <class F>
void for_each_kernel(F&& f) {
  auto roll = [&]<NormalModel N, TangentialModel T>() {
    f.template operator()<ContactKernel<N, T, RollingModel::None>>();
    f.template operator()<ContactKernel<N, T, RollingModel::ConstantTorque>>();
    f.template operator()<ContactKernel<N, T, RollingModel::Epsd>>();
  };
  auto tang = [&]<NormalModel N>() {
    roll.template operator()<N, TangentialModel::None>();
    roll.template operator()<N, TangentialModel::History>();
  };
  tang.template operator()<NormalModel::Hertz>();
  tang.template operator()<NormalModel::Linear>();
}

struct Reference {
  int normal, tangential, rolling;
  double values[20];  // v and w of the three particles, peak overlap, peak normal force
};

// Printed with %a by the engine before the registries (see the header).
const Reference kReferences[] = {
{0, 0, 0, {-0x1.1cd7a2fd65a03p-2, 0x1.bb34839386b0dp-5, 0x0p+0, 0x0p+0, 0x0p+0, 0x1.ep+4, 0x1.1cd7a2fd65a03p-2, -0x1.bb34839386b0dp-5, 0x0p+0, 0x1.4p+3, 0x0p+0, -0x1.4p+4, 0x1.3333333333333p-2, 0x0p+0, 0x1.99962edf95fbcp-3, 0x0p+0, 0x1.4p+4, 0x0p+0, 0x1.2ada312ad422p-12, 0x1.e86125cde4069p+0}},
{0, 0, 1, {-0x1.1cd7a2fd65a03p-2, 0x1.bb34839386b0dp-5, 0x0p+0, 0x1.155f15422848ep-3, -0x1.725b7f96ba15fp-1, 0x1.31baa8da693d9p+3, 0x1.1cd7a2fd65a03p-2, -0x1.bb34839386b0dp-5, 0x0p+0, 0x1.3baa83aaf75dep+3, 0x1.725b7f96ba15fp-1, 0x1.c8aae4b2d8519p-2, 0x1.3333333333333p-2, 0x0p+0, 0x1.99962edf95fbcp-3, 0x0p+0, 0x1.657c3334ef488p-18, 0x0p+0, 0x1.2ada312ad422p-12, 0x1.e86125cde4069p+0}},
{0, 0, 2, {-0x1.1cd7a2fd65a03p-2, 0x1.bb34839386b0dp-5, 0x0p+0, 0x1.a03b7fb84fe84p-5, -0x1.17d1ca65782eap-2, 0x1.6614ba0952e9cp+4, 0x1.1cd7a2fd65a03p-2, -0x1.bb34839386b0dp-5, 0x0p+0, 0x1.3e5fc48047b2p+3, 0x1.17d1ca65782eap-2, -0x1.8c297412a5d4cp+3, 0x1.3333333333333p-2, 0x0p+0, 0x1.99962edf95fbcp-3, 0x0p+0, 0x1.16c420a52faeep+3, 0x0p+0, 0x1.2ada312ad422p-12, 0x1.e86125cde4069p+0}},
{0, 1, 0, {-0x1.16ed57bb4ddc8p-2, 0x1.3e50949d7820ep-6, -0x1.454dcef1f61c2p-10, -0x1.d4a177444bebap-4, 0x1.26f030d3cbf8ep-1, 0x1.aa34677df2fbap+3, 0x1.16ed57bb4ddc8p-2, -0x1.3e50949d7820ep-6, 0x1.454dcef1f61c2p-10, 0x1.3c56bd1177672p+3, 0x1.26f030d3cbf8ep-1, -0x1.2572e62083408p+5, 0x1.d0a67bfbcabfep-3, 0x0p+0, 0x1.99962edf95fbcp-3, 0x0p+0, 0x1.c47ad5d837ffap+5, 0x0p+0, 0x1.2afb05bdf44ep-12, 0x1.e8a5c72c42058p+0}},
{0, 1, 1, {-0x1.16ed57bb4ddc6p-2, 0x1.3e50949d781c7p-6, -0x1.454dcef1f61e4p-10, 0x1.c7ca4501ac244p-6, -0x1.5037be453787cp-3, -0x1.c9a1da611eacdp+2, 0x1.16ed57bb4ddc6p-2, -0x1.3e50949d781c7p-6, 0x1.454dcef1f61e4p-10, 0x1.37c995006dfa8p+3, 0x1.50f7289c72eb9p+0, -0x1.036321e9c5586p+4, 0x1.731b65e210152p-3, 0x0p+0, 0x1.99962edf95fbcp-3, 0x0p+0, 0x1.83239a634081dp+5, 0x0p+0, 0x1.2afb05bdf44ep-12, 0x1.e8a5c72c42058p+0}},
{0, 1, 2, {-0x1.16ed57bb4ddc9p-2, 0x1.3e50949d78237p-6, -0x1.454dcef1f61dep-10, -0x1.f471ec77966eap-5, 0x1.31901b0e82406p-2, 0x1.6c9282f60b891p+2, 0x1.16ed57bb4ddc9p-2, -0x1.3e50949d78237p-6, 0x1.454dcef1f61dep-10, 0x1.3aa1ec0f6667p+3, 0x1.b518542056d56p-1, -0x1.d0f0393f8fe6ep+4, 0x1.91848a75bcb2ap-3, 0x0p+0, 0x1.99962edf95fbcp-3, 0x0p+0, 0x1.8f160ddec7b14p+5, 0x0p+0, 0x1.2afb05bdf44ep-12, 0x1.e8a5c72c42058p+0}},
{1, 0, 0, {-0x1.1cf80d4c01fa7p-2, 0x1.942678103510ap-5, 0x0p+0, 0x0p+0, 0x0p+0, 0x1.ep+4, 0x1.1cf80d4c01fa7p-2, -0x1.942678103510ap-5, 0x0p+0, 0x1.4p+3, 0x0p+0, -0x1.4p+4, 0x1.3333333333333p-2, 0x0p+0, 0x1.98eee21e62d26p-3, 0x0p+0, 0x1.4p+4, 0x0p+0, 0x1.09aa1ecb0258p-14, 0x1.bf7773f36919dp+2}},
{1, 0, 1, {-0x1.1cf80d4c01fa7p-2, 0x1.942678103510ap-5, 0x0p+0, 0x1.2cf83ee531dacp-3, -0x1.84dffeb26690fp-1, 0x1.30ee93a21094p+3, 0x1.1cf80d4c01fa7p-2, -0x1.942678103510ap-5, 0x0p+0, 0x1.3b4c1f046b38ap+3, 0x1.84dffeb26690fp-1, 0x1.e22d8bbded872p-2, 0x1.3333333333333p-2, 0x0p+0, 0x1.98eee21e62d26p-3, 0x0p+0, -0x1.688add2fcdb9p-13, 0x0p+0, 0x1.09aa1ecb0258p-14, 0x1.bf7773f36919dp+2}},
{1, 0, 2, {-0x1.1cf80d4c01fa7p-2, 0x1.942678103510cp-5, 0x0p+0, 0x1.f542ddda859c1p-5, -0x1.445ad0b16a05bp-2, 0x1.57def83f84e8ep+4, 0x1.1cf80d4c01fa7p-2, -0x1.942678103510cp-5, 0x0p+0, 0x1.3e0abd22257aap+3, 0x1.445ad0b16a05bp-2, -0x1.6fbdf07f09d36p+3, 0x1.3333333333333p-2, 0x0p+0, 0x1.98eee21e62d26p-3, 0x0p+0, 0x1.dea8fbd2ea968p+2, 0x0p+0, 0x1.09aa1ecb0258p-14, 0x1.bf7773f36919dp+2}},
{1, 1, 0, {-0x1.13aca041dcb97p-2, 0x1.4daef9c632924p-10, -0x1.e2b302d68be8ep-10, -0x1.64f34bdc3df2fp-3, 0x1.cc1f9c31d97dap-1, 0x1.6bae1f0c2b0c1p+2, 0x1.13aca041dcb97p-2, -0x1.4daef9c632924p-10, 0x1.e2b302d68be8ep-10, 0x1.3a6c32d08f08ep+3, 0x1.cc1f9c31d97dap-1, -0x1.628a3c1e7a9f4p+5, 0x1.c8093177270d7p-3, 0x0p+0, 0x1.98eee21e62d26p-3, 0x0p+0, 0x1.d54e0b6347b91p+5, 0x0p+0, 0x1.09af8fa9002p-14, 0x1.bf7e3ad45dd5dp+2}},
{1, 1, 1, {-0x1.13aca041dcb97p-2, 0x1.4daef9c6327e8p-10, -0x1.e2b302d68be84p-10, -0x1.ac156e94f17dep-6, 0x1.16c300b3a8d08p-3, -0x1.d95dbdfd3c55bp+3, 0x1.13aca041dcb97p-2, -0x1.4daef9c6327e8p-10, 0x1.e2b302d68be84p-10, 0x1.35ae70586889ep+3, 0x1.a9473c1b64644p+0, -0x1.7d7a117b4c50cp+4, 0x1.6a95029e6780ep-3, 0x0p+0, 0x1.98eee21e62d26p-3, 0x0p+0, 0x1.93fef2b69a17bp+5, 0x0p+0, 0x1.09af8fa9002p-14, 0x1.bf7e3ad45dd5dp+2}},
{1, 1, 2, {-0x1.13aca041dcb97p-2, 0x1.4daef9c63281ap-10, -0x1.e2b302d68be98p-10, -0x1.cd35e91deac24p-4, 0x1.2983c401af18fp-1, -0x1.69b9b522164efp+1, 0x1.13aca041dcb97p-2, -0x1.4daef9c63281ap-10, 0x1.e2b302d68be98p-10, 0x1.3872d17359e76p+3, 0x1.375dba3101f25p+0, -0x1.1e78dcead3d8cp+5, 0x1.7e12084c2e38p-3, 0x0p+0, 0x1.98eee21e62d26p-3, 0x0p+0, 0x1.7a93f17555662p+5, 0x0p+0, 0x1.09af8fa9002p-14, 0x1.bf7e3ad45dd5dp+2}},
};

MaterialTable glass() {
  MaterialTable mats;
  Material m;
  m.name = "glass";
  m.youngs_modulus = 1e7;
  m.poisson_ratio = 0.3;
  m.density = 2500;
  m.restitution = 0.5;
  m.friction = 0.3;
  m.rolling_friction = 0.1;
  mats.add(m);
  return mats;
}

// Oblique impact of two spinning spheres, and of a third sphere on a plane, 3000 steps.
std::vector<double> impact(const ContactSettings& c) {
  const MaterialTable mats = glass();
  SystemSettings ss;
  ss.gravity = {};
  ss.time_step = 1e-6;
  System s(mats, c, ss);
  const double r = 5e-3;
  s.add_particle({{-r - 1e-5, -1e-3, 0}, {0.5, 0.2, 0}, {0, 0, 30}, r, 2500, 0});
  s.add_particle({{r + 1e-5, 1e-3, 0}, {-0.5, -0.2, 0}, {10, 0, -20}, r, 2500, 0});
  s.add_wall(std::make_unique<PlaneWall>(Vec3{0, 0, -2 * r}, Vec3{0, 0, 1}));
  s.add_particle({{0.05, 0, -r + 1e-5}, {0.3, 0, -0.4}, {0, 20, 0}, r, 2500, 0});
  s.run(3000);
  std::vector<double> out;
  for (std::size_t i = 0; i < 3; ++i) {
    const Vec3 v = s.particles().velocity()[i], w = s.particles().angular_velocity()[i];
    out.insert(out.end(), {v.x, v.y, v.z, w.x, w.y, w.z});
  }
  out.push_back(s.contact_statistics().peak_overlap);
  out.push_back(s.contact_statistics().peak_normal_force);
  return out;
}

}  // namespace

TEST_CASE("each sub-model registry lists its names", "[dem][contact][registry]") {
  using V = std::vector<std::string>;
  CHECK(normal_models().names() == sorted(V{"hertz", "linear"}));
  CHECK(damping_models().names() == sorted(V{"tsuji", "linear_dashpot"}));
  CHECK(tangential_models().names() == sorted(V{"none", "history"}));
  CHECK(rolling_models().names() == sorted(V{"none", "constant_torque", "epsd"}));
  CHECK(twisting_models().names() == V{"none"});
  // Every kernel value has its entry, and the entry names it back.
  for (auto m : {NormalModel::Hertz, NormalModel::Linear}) CHECK(entry_of(m).extra.kernel == static_cast<int>(m));
  for (auto m : {DampingModel::Tsuji, DampingModel::LinearDashpot}) CHECK(entry_of(m).extra.kernel == static_cast<int>(m));
  for (auto m : {TangentialModel::None, TangentialModel::History}) CHECK(entry_of(m).extra.kernel == static_cast<int>(m));
  for (auto m : {RollingModel::None, RollingModel::ConstantTorque, RollingModel::Epsd})
    CHECK(entry_of(m).extra.kernel == static_cast<int>(m));
  CHECK(to_string(TwistingModel::None) == "none");
  CHECK_THROWS_AS(entry_of(static_cast<NormalModel>(7)), std::logic_error);
  CHECK(to_string(default_damping(NormalModel::Hertz)) == "tsuji");
  CHECK(to_string(default_damping(NormalModel::Linear)) == "linear_dashpot");
  // Declared parameters and material properties.
  CHECK(normal_models().entry("linear", {}).schema->find("stiffness"));
  CHECK(normal_models().entry("linear", {}).schema->find("tangential_stiffness_ratio"));
  CHECK(normal_models().entry("hertz", {}).schema->params().empty());
  CHECK(rolling_models().entry("epsd", {}).schema->find("rolling_damping"));
  ContactSettings s;
  s.rolling = RollingModel::Epsd;
  CHECK(material_properties(s) ==
        V{"youngs_modulus", "poisson_ratio", "restitution", "friction", "rolling_friction"});
}

TEST_CASE("each sub-model's history size is what its kernel keeps", "[dem][contact][registry]") {
  const MaterialTable mats = glass();
  int kernels = 0;
  for_each_kernel([&]<class K>() {
    ContactSettings s;
    s.normal = K::normal_model;
    s.tangential = K::tangential_model;
    s.rolling = K::rolling_model;
    s.twisting = K::twisting_model;
    s.stiffness = 1e5;
    INFO(ContactModel(s, mats).describe());
    CHECK(ContactModel(s, mats).history_size() == K::history_size);
    // The rolling spring sits behind the tangential one: the tangential model's share.
    CHECK(entry_of(K::tangential_model).extra.history_size == K::rolling_offset);
    CHECK(entry_of(K::normal_model).extra.history_size + entry_of(K::tangential_model).extra.history_size +
              entry_of(K::rolling_model).extra.history_size + entry_of(K::twisting_model).extra.history_size ==
          K::history_size);
    ++kernels;
  });
  CHECK(kernels == 12);
  for (const auto& [name, e] : damping_models().entries()) CHECK(e.extra.history_size == 0);
}

TEST_CASE("contact YAML: sub-models by name, located errors", "[dem][contact][registry]") {
  const ContactSettings d = parse("{}");
  CHECK(d.normal == NormalModel::Hertz);
  CHECK(d.damping == DampingModel::Tsuji);
  CHECK(d.tangential == TangentialModel::History);
  CHECK(d.rolling == RollingModel::None);
  CHECK(d.twisting == TwistingModel::None);
  const ContactSettings l = parse("{normal: linear, stiffness: 2 kN/m, rolling: epsd, rolling_damping: 0.3}");
  CHECK(l.normal == NormalModel::Linear);
  CHECK(l.damping == DampingModel::LinearDashpot);  // the linear model's own
  CHECK(l.stiffness == 2000.0);
  CHECK(l.tangential_stiffness_ratio == 2.0 / 7.0);
  CHECK(l.rolling_damping == 0.3);
  CHECK(parse("{normal: hertz, damping: linear_dashpot}").damping == DampingModel::LinearDashpot);

  // An unknown name: located, with the valid names.
  const std::string unknown = error_of("{tangential: none,\n normal: hertzz}");
  CHECK(unknown.find("contact.yaml:2:10") == 0);
  CHECK(unknown.find("unknown normal 'hertzz'; did you mean 'hertz'? valid: 'hertz', 'linear'") != std::string::npos);
  CHECK(error_of("{rolling: epsdd}").find("valid: 'epsd', 'none', 'constant_torque'") != std::string::npos);
  CHECK(error_of("{twisting: spring}").find("unknown twisting 'spring'; valid: 'none'") != std::string::npos);
  CHECK(error_of("{damping: tsuij}").find("did you mean 'tsuji'") != std::string::npos);
  // A parameter of a sub-model that is not chosen: located at the key, naming its owner.
  const std::string other = error_of("{normal: hertz, stiffness: 1e5 N/m}");
  CHECK(other.find("contact.yaml:1:17") == 0);
  CHECK(other.find("'stiffness' is a parameter of the normal model 'linear', but this contact uses normal: hertz") !=
        std::string::npos);
  CHECK(error_of("{tangential_stiffness_ratio: 0.3}").find("normal model 'linear'") != std::string::npos);
  CHECK(error_of("{rolling: none, rolling_damping: 0.1}").find("rolling model 'epsd'") != std::string::npos);
  CHECK(error_of("{normal: linear}").find("missing required key 'stiffness'") != std::string::npos);
  CHECK(error_of("{normal: linear, stiffness: -1 N/m}").find("greater than") != std::string::npos);
  CHECK(error_of("{stifness: 1}").find("did you mean 'stiffness'") != std::string::npos);
}

TEST_CASE("every combination of sub-models runs an impact, the defaults keep their bits", "[dem][contact][registry]") {
  int runs = 0, matched = 0;
  for (const auto& [n, ne] : normal_models().entries())
    for (const auto& [d, de] : damping_models().entries())
      for (const auto& [t, te] : tangential_models().entries())
        for (const auto& [r, re] : rolling_models().entries())
          for (const auto& [w, we] : twisting_models().entries()) {
            std::string yaml = "{normal: " + n + ", damping: " + d + ", tangential: " + t + ", rolling: " + r +
                               ", twisting: " + w;
            if (n == "linear") yaml += ", stiffness: 1e5 N/m";
            if (r == "epsd") yaml += ", rolling_damping: 0.3";
            const ContactSettings c = parse(yaml + "}");
            INFO(yaml);
            const std::vector<double> got = impact(c);
            ++runs;
            // Both spheres rebound, with less kinetic energy than they came with.
            CHECK(got[0] < 0.0);
            CHECK(got[14] > 0.0);
            for (double x : got) CHECK(std::isfinite(x));
            CHECK(got[18] > 0.0);
            if (*c.damping != default_damping(c.normal)) continue;
            for (const Reference& ref : kReferences)
              if (ref.normal == static_cast<int>(c.normal) && ref.tangential == static_cast<int>(c.tangential) &&
                  ref.rolling == static_cast<int>(c.rolling)) {
                ++matched;
                for (std::size_t k = 0; k < got.size(); ++k) {
                  INFO("value " << k);
                  CHECK(got[k] == ref.values[k]);
                }
              }
          }
  CHECK(runs == 24);
  CHECK(matched == 12);
}
