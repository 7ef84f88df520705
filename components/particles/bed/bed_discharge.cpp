#include "components/particles/bed/bed_discharge.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "dem/walls.hpp"

namespace xdem::plugins {
namespace {

Vec3 vec3(const std::vector<double>& v) { return {v.at(0), v.at(1), v.at(2)}; }

}  // namespace

BedDrum parse_drum(const Parameters& w, const Vec3& gravity) {
  BedDrum d{dem::DrumSpec{}, w};
  dem::DrumSpec& s = d.spec;
  s.point = vec3(w.vector("point"));
  Vec3 axis = vec3(w.vector("axis"));
  if (!(norm(axis) > 0.0)) w.fail("axis", "the drum's axis needs a direction (not [0, 0, 0])");
  axis = normalized(axis);
  if (w.given("inclination")) {
    try {
      axis = dem::inclined_axis(axis, w.quantity("inclination"), gravity);
    } catch (const dem::DrumError& e) {
      w.fail(e.key(), e.what());
    }
  }
  s.axis = axis;
  s.radius = w.quantity("radius");
  s.length = w.quantity("length");
  s.speed = w.quantity("speed");
  s.inlet_opening = w.nested("inlet").quantity("opening");
  s.outlet_opening = w.nested("outlet").quantity("opening");
  const Parameters l = w.nested("lifters");
  s.lifters.count = static_cast<int>(l.integer("count"));
  s.lifters.thickness = l.quantity("thickness");
  s.lifters.phase = l.quantity("angle");
  if (l.given("file")) {
    if (l.integer("count") > 0 || l.given("height"))
      l.fail("file", "lifters come either from an STL file or as generated flights {count, height}, not both");
    std::filesystem::path file = l.string("file");
    if (file.is_relative()) file = std::filesystem::path(w.node().file()).parent_path() / file;
    try {
      s.lifters.mesh = dem::read_stl(file.string(), l.quantity("scale"));
    } catch (const std::runtime_error& e) {
      l.fail("file", e.what());
    }
  } else if (s.lifters.count > 0) {
    if (!l.given("height")) l.fail("count", "generated lifters need a 'height'");
    s.lifters.height = l.quantity("height");
  }
  if (l.given("length")) {
    const auto len = l.vector("length");
    if (!(len[1] > len[0])) l.fail("length", "the lifters' axial range [s0, s1] needs s0 < s1");
    s.lifters.s0 = len[0];
    s.lifters.s1 = len[1];
  }
  return d;
}

void fail_drum(const Parameters& w, const dem::DrumError& e) {
  const std::string& key = e.key();
  const auto dot_at = key.find('.');
  if (dot_at == std::string::npos) w.fail(key, e.what());
  const std::string outer = key.substr(0, dot_at), inner = key.substr(dot_at + 1);
  if (!w.given(outer)) w.fail("type", e.what());
  const Parameters n = w.nested(outer);
  if (n.given(inner)) n.fail(inner, e.what());
  w.fail(outer, e.what());
}

void check_drum(const BedDrum& d, double largest, const std::optional<dem::Box>& domain) {
  try {
    dem::check_drum_particles(d.spec, largest);
  } catch (const dem::DrumError& e) {
    fail_drum(d.input, e);
  }
  if (!domain) return;
  // The drum, and one largest particle past the outlet (where it is discharged), inside.
  Vec3 lo, hi;
  dem::drum_bounds(d.spec, 2.0 * largest, lo, hi);
  const double tol = 1e-9 * std::max(d.spec.radius, d.spec.length);
  const auto l = lo.array(), h = hi.array(), dl = domain->lo.array(), dh = domain->hi.array();
  for (std::size_t k = 0; k < 3; ++k)
    if (l[k] < dl[k] - tol || h[k] > dh[k] + tol) {
      std::ostringstream os;
      os.precision(4);
      os << "the drum does not fit the domain: in " << "xyz"[k] << " it spans " << l[k] << " ... " << h[k]
         << " m (with room for one particle of " << largest << " m past the outlet), the domain " << dl[k] << " ... "
         << dh[k] << " m";
      d.input.fail("radius", os.str());
    }
}

std::optional<double> discharge_probe(const dem::System& s, const std::string& q, double window) {
  const auto& out = s.discharged();
  if (q == "fed") return static_cast<double>(s.particles().next_id());
  if (q == "discharged") return static_cast<double>(out.size());
  if (q == "discharged_mass") {
    double m = 0.0;
    for (const auto& p : out) m += p.mass;
    return m;
  }
  if (q == "held_mass") {
    double m = 0.0;
    for (double mi : s.particles().mass()) m += mi;
    return m;
  }
  if (q == "discharge_rate" || q == "discharge_mass_rate") {
    // What left within the last window (the list is in the order of leaving).
    const double since = s.time() - window;
    double sum = 0.0;
    for (auto it = out.rbegin(); it != out.rend() && it->time > since; ++it) sum += q == "discharge_rate" ? 1.0 : it->mass;
    return sum / window;
  }
  if (q == "mean_residence_time") {
    double sum = 0.0;
    for (const auto& p : out) sum += p.time - p.inserted;
    return out.empty() ? 0.0 : sum / static_cast<double>(out.size());
  }
  return std::nullopt;
}

void write_residence_times(const dem::System& s, const std::string& file, const std::string& bed, double t) {
  std::ofstream os(file);
  if (!os) throw std::runtime_error("cannot write " + file);
  os << "# residence times of the particles discharged from particles/bed '" << bed << "' by t = " << t
     << " s (simulation output): residence time = discharge time - insertion time; a particle is discharged at the "
        "first neighbour build at which it lies wholly beyond a discharge plane (the drum's outlet)\n";
  os << "id [1],insertion_time [s],discharge_time [s],residence_time [s],diameter [m],mass [kg]\n"
     << std::setprecision(12);
  for (const auto& p : s.discharged())
    os << p.id << "," << p.inserted << "," << p.time << "," << p.time - p.inserted << "," << 2.0 * p.radius << ","
       << p.mass << "\n";
  if (!os) throw std::runtime_error("cannot write " + file);
}

std::vector<std::string> discharge_summary(const dem::System& s, std::size_t fed) {
  std::vector<std::string> lines;
  const auto& out = s.discharged();
  lines.push_back("particle balance: fed " + std::to_string(fed) + " = held " + std::to_string(s.particles().size()) +
                  " + discharged " + std::to_string(out.size()) + " + lost " + std::to_string(s.lost_count()));
  if (out.empty()) return lines;
  std::vector<double> tau;
  for (const auto& p : out) tau.push_back(p.time - p.inserted);
  std::sort(tau.begin(), tau.end());
  double mean = 0.0, var = 0.0;
  for (double x : tau) mean += x / static_cast<double>(tau.size());
  for (double x : tau) var += (x - mean) * (x - mean) / static_cast<double>(tau.size());
  auto quantile = [&](double f) { return tau[static_cast<std::size_t>(f * static_cast<double>(tau.size() - 1))]; };
  std::ostringstream os;
  os.precision(4);
  os << "residence times of the " << tau.size() << " discharged particles: mean " << mean << " s, std "
     << std::sqrt(var) << " s, min " << tau.front() << " s, median " << quantile(0.5) << " s, 90 % " << quantile(0.9)
     << " s, max " << tau.back() << " s";
  lines.push_back(os.str());
  // A text histogram of ten bins from 0 to the longest.
  const int bins = 10;
  std::vector<std::size_t> count(bins, 0);
  const double width = tau.back() > 0.0 ? tau.back() / bins : 1.0;
  for (double x : tau) ++count[static_cast<std::size_t>(std::min(bins - 1, static_cast<int>(x / width)))];
  std::ostringstream h;
  h.precision(4);
  h << "residence time histogram (" << width << " s bins from 0):";
  for (std::size_t c : count) h << ' ' << c;
  lines.push_back(h.str());
  return lines;
}

}  // namespace xdem::plugins
