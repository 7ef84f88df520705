#include "flowsheet/flowsheet.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <functional>
#include <iomanip>
#include <map>
#include <sstream>
#include <tuple>

#include "core/schema.hpp"
#include "core/strings.hpp"
#include "core/units.hpp"
#include "flowsheet/resources.hpp"
#include "flowsheet/step_clock.hpp"

namespace xdem::flowsheet {
namespace {

std::shared_ptr<Schema> time_schema() {
  auto s = std::make_shared<Schema>();
  s->quantity("start", "s", "simulated start time").defaults("0 s").min(0.0);
  s->quantity("end", "s", "simulated end time").required().positive();
  s->quantity("coupling", "s",
              "coupling interval: port data are exchanged this often, and nowhere else (default: 1/100 of the "
              "simulated time, rounded down to 1, 2 or 5 x 10^k)")
      .positive();
  s->quantity("output_every", "s", "default interval of the outputs that give no 'every'").positive();
  return s;
}

std::shared_ptr<Schema> connection_schema() {
  auto s = std::make_shared<Schema>();
  s->string("from", "providing port, as component.port").required();
  s->string("to", "receiving port, as component.port").required();
  s->quantity("every", "s", "coupling interval of this connection, a multiple of time.coupling (default: time.coupling)")
      .positive();
  s->choice("order", {"parallel", "sequential"},
            "parallel: both sides advance with the data of the interval's start (Jacobi); sequential: the provider "
            "advances first and the receiver uses its data at the interval's end (Gauss-Seidel)")
      .defaults("parallel");
  return s;
}

std::shared_ptr<Schema> output_schema(const std::string& type) {
  auto s = std::make_shared<Schema>();
  s->quantity("every", "s",
              type == "checkpoint" ? "checkpoint interval, a multiple of every connection's (default: time.output_every; "
                                     "0: only the one at the end, which every run writes)"
                                   : "output interval (default: time.output_every; 0: only at the start and at the end)")
      .min(0.0);
  if (type == "probe") {
    s->string("quantity", "component.quantity to record, e.g. wood.T_centre");
    s->list("quantities", "several component.quantity names");
  }
  return s;
}

std::shared_ptr<Schema> top_schema() {
  auto s = std::make_shared<Schema>();
  s->string("flowsheet", "name of the flowsheet (default output folder out/<name>/)").required();
  s->string("description", "one line on what the flowsheet models");
  s->map("time", "simulated time span and coupling interval").required().with(time_schema());
  s->map("materials",
         "condensed phases of this flowsheet besides data/thermo/condensed.yaml, by name: the keys of a data-file "
         "entry (density, cp, conductivity constant or {table: [[T, value], ...]}, emissivity, composition, "
         "melting, source, ...); a name of the data folder needs 'override: true'");
  s->map("components", "the units of the flowsheet, by name").required();
  s->list("connections", "port connections").with(connection_schema());
  ParamSpec& outputs = s->list("outputs", "VTK series, probes, checkpoints, fluid zones as OpenFOAM cases (type: openfoam), "
                                          "and the profiles components declare (type: profile, e.g. a bed's radial "
                                          "porosity) as CSV files");
  for (const char* type : {"vtk", "probe", "checkpoint", "openfoam", "profile"})
    outputs.form(std::string("type: ") + type, output_schema(type));
  return s;
}

std::string seconds(double t) {
  std::ostringstream os;
  os << std::setprecision(6) << t << " s";
  return os.str();
}

// "comp.port" -> (comp, port), located errors.
std::pair<std::string, std::string> split_port(const Config& node) {
  const std::string s = node.scalar();
  const auto dot = s.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == s.size() || s.find('.', dot + 1) != std::string::npos)
    node.fail("expected component.port, found '" + s + "'");
  return {s.substr(0, dot), s.substr(dot + 1)};
}

void flatten(const YAML::Node& node, const std::string& path, std::vector<std::pair<std::string, std::string>>& out) {
  const auto child = [&](const std::string& key) { return path.empty() ? key : path + "." + key; };
  if (node.IsMap())
    for (const auto& kv : node) flatten(kv.second, child(kv.first.Scalar()), out);
  else if (node.IsSequence())
    for (std::size_t i = 0; i < node.size(); ++i) flatten(node[i], child(std::to_string(i)), out);
  else
    out.emplace_back(path, node.IsScalar() ? node.Scalar() : "");
}

}  // namespace

Flowsheet::Flowsheet() = default;
Flowsheet::Flowsheet(Flowsheet&&) noexcept = default;
Flowsheet& Flowsheet::operator=(Flowsheet&&) noexcept = default;
Flowsheet::~Flowsheet() = default;

Component& Flowsheet::component(const std::string& name) const {
  for (const auto& c : components_)
    if (c->name() == name) return *c;
  throw std::logic_error("no component '" + name + "'");
}

const thermo::CondensedPhaseDatabase& Flowsheet::materials() const { return *resources_->condensed; }

Flowsheet Flowsheet::load(const std::string& path, const std::vector<std::string>& overrides) {
  Config root = Config::load_file(path);
  if (!root.is_map()) root.fail("a flowsheet file is a map with keys flowsheet, time, components, ...");
  for (const auto& o : overrides) root.set(o);

  auto schema = top_schema();
  Parameters top(schema, root);

  Flowsheet fs;
  fs.file_ = path;
  flatten(root.raw(), "", fs.parameters_);
  fs.name_ = top.string("flowsheet");
  if (!is_lower_identifier(fs.name_)) top.fail("flowsheet", "flowsheet name '" + fs.name_ + "' must be lower_case_with_underscores");
  fs.description_ = top.has("description") ? top.string("description") : "";

  // --- time
  Parameters time = top.nested("time");
  fs.time_.start = time.quantity("start");
  fs.time_.end = time.quantity("end");
  if (fs.time_.end <= fs.time_.start) time.fail("end", "time.end must be after time.start");
  const double span = fs.time_.end - fs.time_.start;
  const double output_every = time.has("output_every") ? time.quantity("output_every") : 0.0;
  // The default does not depend on the outputs: what a run computes never depends on
  // what it writes.
  fs.time_.coupling = time.has("coupling") ? time.quantity("coupling") : round_step_down(span / 100);
  if (fs.time_.coupling > span) time.fail("coupling", "the coupling interval is longer than the simulated time");

  // --- components
  fs.resources_ = Resources::load_default();
  if (top.given("materials")) fs.resources_ = fs.resources_->with_materials(top.node("materials"));
  Config comps = top.node("components");
  const auto& registry = component_registry();
  for (const auto& cname : comps.keys()) {  // Config has rejected duplicate names
    if (!is_lower_identifier(cname))
      throw InputError(comps.key_location(cname),
                       "component name '" + cname + "' must be lower_case_with_underscores (it is used in port and probe paths)");
    Config node = comps[cname];
    if (!node.is_map()) node.fail("a component is a map with at least a 'type'");
    if (!node.has("type")) node.fail("missing required key 'type'; " + suggest("", registry.names()));
    BuildContext ctx{cname, fs.resources_->species.get(), fs.resources_->condensed.get()};
    fs.components_.push_back(registry.create(node["type"].scalar(), node, ctx));
  }
  if (fs.components_.empty()) comps.fail("a flowsheet needs at least one component");

  // --- connections
  std::map<std::string, std::vector<PortSpec>> ports;
  std::map<std::string, std::vector<ProbeQuantity>> probes;
  for (const auto& cname : comps.keys()) {
    const auto& info = registry.entry(comps[cname]["type"].scalar(), {}).extra;
    ports[cname] = info.ports;
    probes[cname] = info.probes;
  }
  auto find_port = [&](const Config& where, const std::string& comp, const std::string& port) -> const PortSpec& {
    if (!ports.count(comp)) {
      std::vector<std::string> names;
      for (const auto& [n, _] : ports) names.push_back(n);
      where.fail("no component '" + comp + "'; " + suggest(comp, names));
    }
    std::vector<std::string> names;
    for (const auto& p : ports[comp]) {
      if (p.name == port) return p;
      names.push_back(p.name);
    }
    where.fail("component '" + comp + "' has no port '" + port + "'; " + suggest(port, names));
  };
  std::map<std::string, SourceLocation> fed;  // "comp.port" of In ports already connected
  std::map<std::string, SourceLocation> handed;  // "comp.port" of Out ports with extensive quantities, connected
  if (top.given("connections")) {
    Config list = top.node("connections");
    for (std::size_t i = 0; i < list.size(); ++i) {
      Config c = list[i];
      const Parameters cp(connection_schema(), c);
      auto [fc, fp] = split_port(c["from"]);
      auto [tc, tp] = split_port(c["to"]);
      const PortSpec& from = find_port(c["from"], fc, fp);
      const PortSpec& to = find_port(c["to"], tc, tp);
      if (fc == tc) c.fail("a component cannot be connected to itself");
      for (const auto& [comp, port, key] : {std::tuple{fc, fp, "from"}, std::tuple{tc, tp, "to"}})
        if (fs.component(comp).port_unused(port))
          c[key].fail("component '" + comp + "' does not use its port '" + port + "' as configured (a surface held "
                      "by 'surface:' exchanges nothing with a fluid): remove this connection or that setting");
      if (from.direction != Direction::Out)
        c["from"].fail("port '" + fc + "." + fp + "' receives data; 'from' must name a providing port");
      if (to.direction != Direction::In)
        c["to"].fail("port '" + tc + "." + tp + "' provides data; 'to' must name a receiving port");
      if (from.kind != to.kind)
        c.fail(std::string("port kinds do not match: '") + fc + "." + fp + "' is " + to_string(from.kind) + ", '" + tc +
               "." + tp + "' is " + to_string(to.kind));
      // Intensive quantities the receiver needs must be provided; extensive quantities
      // the provider hands over must be accepted by the receiver (nothing is lost).
      auto check_carried = [&](const PortSpec& have, const std::string& have_name, const CarriedQuantity& q,
                               const std::string& q_owner) {
        auto it = std::find_if(have.quantities.begin(), have.quantities.end(),
                               [&](const CarriedQuantity& x) { return x.name == q.name; });
        if (it == have.quantities.end())
          c.fail(q.extensive ? "'" + have_name + "' does not accept '" + q.name + "' that '" + q_owner +
                                   "' hands over (it would be lost)"
                             : "'" + have_name + "' does not carry '" + q.name + "' that '" + q_owner + "' needs");
        if (!units::convertible(it->unit, q.unit))
          c.fail("'" + q.name + "' is in " + it->unit + " on one side and in " + q.unit + " on the other: the dimensions differ");
        if (it->extensive != q.extensive)
          c.fail("'" + q.name + "' is " + (it->extensive ? "extensive" : "intensive") + " on one side and " +
                 (q.extensive ? "extensive" : "intensive") + " on the other");
      };
      const std::string from_name = fc + "." + fp, to_name = tc + "." + tp;
      for (const auto& q : to.quantities)
        if (!q.extensive) check_carried(from, from_name, q, to_name);
      for (const auto& q : from.quantities)
        if (q.extensive) check_carried(to, to_name, q, from_name);
      const std::string key = tc + "." + tp;
      if (fed.count(key)) c["to"].fail("port '" + key + "' is already fed by the connection at " + fed[key].str());
      fed[key] = c.location();
      // An extensive quantity is handed over once: a second receiver would get nothing.
      std::string extensive;
      for (const auto& q : from.quantities)
        if (q.extensive) extensive += (extensive.empty() ? "" : ", ") + q.name;
      if (!extensive.empty()) {
        if (handed.count(from_name))
          c["from"].fail("port '" + from_name + "' hands over extensive quantities (" + extensive +
                         ") and already feeds the connection at " + handed[from_name].str() +
                         "; each amount leaves once, so a second receiver would get nothing: connect it to one receiver");
        handed[from_name] = c.location();
      }
      Connection conn{fc, fp, tc, tp, fs.time_.coupling, ExchangeOrder::Parallel, c.location()};
      if (cp.has("every")) {
        conn.every = cp.quantity("every");
        if (!is_whole_multiple(conn.every, fs.time_.coupling))
          cp.fail("every", "the coupling interval " + seconds(conn.every) + " of a connection must be a whole multiple of "
                           "time.coupling (" + seconds(fs.time_.coupling) + "), on whose multiples the components step");
        if (conn.every > span) cp.fail("every", "the coupling interval is longer than the simulated time");
      }
      if (cp.string("order") == "sequential") conn.order = ExchangeOrder::Sequential;
      fs.connections_.push_back(conn);
    }
  }
  // Sequential connections order the components' advance (provider first): no cycles.
  {
    std::map<std::string, std::vector<const Connection*>> out_edges;
    for (const auto& c : fs.connections_)
      if (c.order == ExchangeOrder::Sequential) out_edges[c.from_component].push_back(&c);
    std::map<std::string, int> mark;  // 0 new, 1 on the chain, 2 done
    std::vector<const Connection*> chain;
    std::function<void(const std::string&)> visit = [&](const std::string& n) {
      mark[n] = 1;
      for (const Connection* c : out_edges[n]) {
        chain.push_back(c);
        if (mark[c->to_component] == 1) {
          std::string cycle;
          bool in_cycle = false;
          for (const Connection* e : chain) {
            in_cycle = in_cycle || e->from_component == c->to_component;
            if (in_cycle) cycle += (cycle.empty() ? "" : ", ") + e->label();
          }
          throw InputError(c->where, "sequential connections form a cycle (" + cycle +
                                         "): the providing side cannot advance first in both; make one of them parallel");
        }
        if (mark[c->to_component] == 0) visit(c->to_component);
        chain.pop_back();
      }
      mark[n] = 2;
    };
    for (const auto& [n, _] : out_edges)
      if (mark[n] == 0) visit(n);
  }
  for (const auto& cname : comps.keys())
    for (const auto& p : ports[cname])
      if (p.required && p.direction == Direction::In && !fed.count(cname + "." + p.name) &&
          !fs.component(cname).port_unused(p.name))
        throw InputError(comps[cname].location(), "required port '" + cname + "." + p.name + "' (" +
                                                      to_string(p.kind) + ") is not connected; add a connection {from: ..., to: " +
                                                      cname + "." + p.name + "}");

  // --- outputs
  if (top.given("outputs")) {
    Config list = top.node("outputs");
    for (std::size_t i = 0; i < list.size(); ++i) {
      Config o = list[i];
      if (!o.is_map() || !o.has("type")) o.fail("an output is a map with a 'type': vtk, probe, checkpoint, openfoam or profile");
      const std::string type = o["type"].scalar();
      const std::vector<std::string> types{"vtk", "probe", "checkpoint", "openfoam", "profile"};
      if (std::find(types.begin(), types.end(), type) == types.end())
        o["type"].fail("unknown output type '" + type + "'; " + suggest(type, types));
      Parameters p(output_schema(type), o);
      OutputSpec base;
      base.type = type == "vtk"          ? OutputType::Vtk
                  : type == "probe"      ? OutputType::Probe
                  : type == "openfoam"   ? OutputType::OpenFoam
                  : type == "profile"    ? OutputType::Profile
                                         : OutputType::Checkpoint;
      base.every = p.has("every") ? p.quantity("every") : output_every;
      base.where = o.location();
      // Nothing in the run changes faster than its finest step: a finer output would write
      // the same state again and again.
      if (base.every > 0)
        for (const auto& c : fs.components_)
          if (std::isfinite(c->preferred_step()) && base.every < c->preferred_step())
            throw InputError(p.given("every") ? o["every"].location() : o.location(),
                             "the output interval " + seconds(base.every) + " is below the time step of '" + c->name() +
                                 "' (" + seconds(c->preferred_step()) + "), the run's finest time resolution; use every >= " +
                                 seconds(c->preferred_step()));
      // A restart continues bit for bit from a state in which every connection has just
      // exchanged: checkpoints fall on coupling times of all of them.
      if (base.type == OutputType::Checkpoint && base.every > 0 && base.every < span) {
        const SourceLocation at = p.given("every") ? o["every"].location() : o.location();
        if (!is_whole_multiple(base.every, fs.time_.coupling))
          throw InputError(at, "checkpoints are written at coupling times (a restart continues bit for bit from there): "
                               "every " + seconds(base.every) + " is not a multiple of time.coupling (" +
                               seconds(fs.time_.coupling) + ")");
        for (const auto& c : fs.connections_)
          if (!is_whole_multiple(base.every, c.every))
            throw InputError(at, "checkpoints are written at coupling times (a restart continues bit for bit from there): "
                                 "every " + seconds(base.every) + " is not a multiple of the interval " + seconds(c.every) +
                                 " of the connection " + c.label() + " at " + c.where.str());
      }
      if (base.type == OutputType::Profile &&
          std::none_of(fs.components_.begin(), fs.components_.end(), [](const auto& c) { return !c->profile_files().empty(); }))
        o.fail("the output {type: profile} writes the profiles that components declare, and none declares one "
               "(e.g. particles/bed: profiles: {wall: {type: radial_porosity, ...}})");
      if (base.type != OutputType::Probe) {
        fs.outputs_.push_back(base);
        continue;
      }
      std::vector<Config> names;
      if (p.given("quantity")) names.push_back(o["quantity"]);
      if (p.given("quantities"))
        for (std::size_t k = 0; k < o["quantities"].size(); ++k) names.push_back(o["quantities"][k]);
      if (names.empty()) o.fail("a probe needs 'quantity' (or 'quantities')");
      for (const auto& n : names) {
        const std::string s = n.scalar();
        const auto dot = s.find('.');
        if (dot == std::string::npos) n.fail("expected component.quantity, found '" + s + "'");
        OutputSpec spec = base;
        spec.component = s.substr(0, dot);
        spec.quantity = s.substr(dot + 1);
        spec.where = n.location();
        if (!ports.count(spec.component)) {
          std::vector<std::string> cn;
          for (const auto& [c, _] : ports) cn.push_back(c);
          n.fail("no component '" + spec.component + "'; " + suggest(spec.component, cn));
        }
        // The registry's patterns (x_out_<gas>) document names that extra_probes() spells out.
        std::vector<ProbeQuantity> offered;
        for (const auto& q : probes[spec.component])
          if (q.name.find('<') == std::string::npos) offered.push_back(q);
        for (const auto& q : fs.component(spec.component).extra_probes()) offered.push_back(q);
        std::vector<std::string> qn;
        bool found = false;
        for (const auto& q : offered) {
          qn.push_back(q.name);
          if (q.name == spec.quantity) {
            found = true;
            spec.unit = q.unit;
          }
        }
        if (!found) n.fail("component '" + spec.component + "' has no probe quantity '" + spec.quantity + "'; " + suggest(spec.quantity, qn));
        fs.outputs_.push_back(spec);
      }
    }
  }
  return fs;
}

std::shared_ptr<const Schema> Flowsheet::schema() { return top_schema(); }

}  // namespace xdem::flowsheet
