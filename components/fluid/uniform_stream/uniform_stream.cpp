#include "components/fluid/uniform_stream/uniform_stream.hpp"

#include <cmath>
#include <limits>

#include "flowsheet/component.hpp"
#include "io/checkpoint.hpp"
#include "thermo/fluid.hpp"
#include "thermo/gas_mixture.hpp"
#include "thermo/species.hpp"

namespace xdem::plugins {
namespace {

using namespace xdem::flowsheet;

struct UniformSurroundings final : SurroundingsData {
  FluidSample state;
  std::shared_ptr<const thermo::Fluid> model;
  std::vector<std::string> gas_species;  // of a gas mixture, with their mole fractions
  std::vector<double> mole_fractions;
  FluidSample at(const Position&) const override { return state; }
  const std::vector<std::string>& species() const override { return gas_species; }
  std::vector<double> composition() const override { return mole_fractions; }
  const thermo::Fluid& fluid() const override { return *model; }
};

class UniformStream final : public Component {
 public:
  UniformStream(const Parameters& p, const BuildContext& ctx) : Component(ctx.name) {
    std::map<std::string, double> composition;
    if (p.given("composition")) {
      Config c = p.node("composition");
      for (const auto& key : c.keys()) composition[key] = c[key].number();
    }
    const std::string fluid_name = p.string("fluid");
    try {
      model_ = thermo::make_fluid(*ctx.species, fluid_name, composition, p.location("fluid"));
    } catch (const InputError& e) {
      // make_fluid words the message; make sure it points at the YAML.
      if (e.where().known()) throw;
      p.fail("fluid", e.message());
    }
    auto data = std::make_shared<UniformSurroundings>();
    data->model = model_;
    if (const auto* mix = dynamic_cast<const thermo::GasMixture*>(model_.get())) {
      data->gas_species = mix->species_names();
      data->mole_fractions = mix->mole_fractions();
    }
    FluidSample& s = data->state;
    s.temperature = p.quantity("temperature");
    s.pressure = p.quantity("pressure");
    const auto u = p.vector("velocity");
    s.velocity = {u[0], u[1], u[2]};
    s.radiation_temperature = p.has("radiation_temperature") ? p.quantity("radiation_temperature") : s.temperature;
    if (s.temperature < model_->t_min() || s.temperature > model_->t_max())
      p.fail("temperature", "temperature " + std::to_string(s.temperature) + " K is outside the range of the '" +
                                model_->name() + "' model [" + std::to_string(model_->t_min()) + ", " +
                                std::to_string(model_->t_max()) + "] K");
    const auto props = model_->properties(s.temperature, s.pressure);
    s.density = props.density;
    s.cp = props.cp;
    s.viscosity = props.viscosity;
    s.conductivity = props.conductivity;
    data_ = std::move(data);
  }

  std::shared_ptr<const PortData> publish(const std::string& port) override {
    if (port == "fluid") return data_;
    return Component::publish(port);
  }

  void receive(const std::string& port, std::shared_ptr<const PortData> data) override {
    if (port != "sources") return Component::receive(port, std::move(data));
    const auto& s = static_cast<const SourcesData&>(*data);
    heat_received_ += s.total_heat();
    mass_received_ += s.total_mass();
  }

  double preferred_step() const override { return std::numeric_limits<double>::infinity(); }
  void advance(double, double, long) override {}

  double probe(const std::string& q) const override {
    if (q == "heat_received") return heat_received_;
    if (q == "mass_received") return mass_received_;
    if (q == "temperature") return data_->state.temperature;
    return Component::probe(q);
  }

  void save(io::CheckpointWriter& out, const std::string& group) const override {
    out.write(group + "/received", std::vector<double>{heat_received_, mass_received_});
  }
  void restore(const io::CheckpointReader& in, const std::string& group) override {
    const auto v = in.read_doubles(group + "/received");
    if (v.size() != 2) throw InputError(SourceLocation{in.path(), 0, 0}, "'" + group + "/received' is malformed");
    heat_received_ = v[0];
    mass_received_ = v[1];
  }

  std::vector<std::string> summary() const override {
    return {"fluid '" + model_->name() + "', heat received from particles " + std::to_string(heat_received_) + " J"};
  }

 private:
  std::shared_ptr<const thermo::Fluid> model_;
  std::shared_ptr<const UniformSurroundings> data_;
  double heat_received_ = 0.0;
  double mass_received_ = 0.0;
};

}  // namespace

void register_fluid_uniform_stream() {
  auto s = std::make_shared<Schema>();
  s->string("fluid", "water (liquid), air, nitrogen, steam, hydrogen, oxygen, or a species of the database").required();
  s->map("composition", "mole fractions of a gas mixture, e.g. {H2: 0.999, H2O: 0.001}");
  s->quantity("temperature", "K", "stream temperature").required().positive();
  s->quantity("pressure", "Pa", "stream pressure").defaults("1 atm").positive();
  s->vector("velocity", "m/s", "stream velocity").defaults("[0, 0, 0]").size(3);
  s->quantity("radiation_temperature", "K", "temperature of the enclosure particles radiate to (default: temperature)").positive();

  std::vector<PortSpec> ports{
      {"fluid", PortKind::Surroundings, Direction::Out, false,
       {{"temperature", "K", false}, {"pressure", "Pa", false}, {"velocity", "m/s", false}},
       "the stream state, the same at every position"},
      {"sources", PortKind::Sources, Direction::In, false,
       {{"heat", "J", true}, {"mass", "kg", true}},
       "heat and mass given back by particles (tallied; the stream state does not change)"}};

  component_registry().add(
      "fluid/uniform_stream",
      "A fluid of given composition, temperature, pressure and velocity, uniform and unchanged: the free stream "
      "of a single-particle experiment. Liquid water or an ideal-gas mixture (NASA polynomials, kinetic-theory "
      "transport). Tallies the heat and mass particles give back.",
      s, [](const Parameters& p, const BuildContext& ctx) { return std::make_unique<UniformStream>(p, ctx); },
      ComponentInfo{ports, {{"heat_received", "J", "heat received from the particles since the start"},
            {"mass_received", "kg", "mass received from the particles since the start"},
            {"temperature", "K", "stream temperature"}}});
}

}  // namespace xdem::plugins
