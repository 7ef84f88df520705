// Continuous operation of a particles/bed: the rotary drum wall (dem/drum.hpp) read from
// the YAML, with its inclination against the bed's gravity and its located checks, and
// the discharge of the product: particles wholly beyond the drum's outlet plane, or past
// a `discharge` plane, are taken out (dem::System::add_discharge), counted and their
// residence times (discharge time - insertion time) recorded; the bed reports them as
// probes (discharged count and mass, rates over the last discharge_window, mean residence
// time) and, with the output {type: profile}, as OUTDIR/<bed>_residence_times.csv, one row
// per discharged particle; the end-of-run summary gives the distribution's moments and a
// histogram, and the balance fed = held + discharged + lost. The YAML:
//
//   walls:
//     - {type: drum, point: [0, 0, 0], axis: [1, 0, 0], inclination: 5 degree, radius: 5 cm, length: 25 cm,
//        speed: 40 rpm, outlet: {opening: 3 cm}, lifters: {count: 6, height: 8 mm}, material: steel}
//   discharge: [{point: [0.3, 0, 0], normal: [1, 0, 0]}]   # other geometries: a plane the product crosses
//   discharge_window: 1 s                                 # for the probes discharge_rate, discharge_mass_rate
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/schema.hpp"
#include "dem/drum.hpp"
#include "dem/system.hpp"

namespace xdem::plugins {

// A drum wall as read, kept for the checks that need the particles (after insertion).
struct BedDrum {
  dem::DrumSpec spec;
  Parameters input;  // the wall's entry: its keys locate the messages
};

// Reads `{type: drum, ...}`: the axis tilted by `inclination` against `gravity` (then the
// given axis must be horizontal), lifters generated or from an STL file. Located errors.
BedDrum parse_drum(const Parameters& w, const Vec3& gravity);
// A DrumError at the key it names ("lifters.height": the height in the lifters map).
[[noreturn]] void fail_drum(const Parameters& w, const dem::DrumError& e);
// After insertion: the largest particle passes the opening and the lifters' gap, and the
// drum, with room for that particle past the outlet, lies inside the domain.
void check_drum(const BedDrum& d, double largest_diameter, const std::optional<dem::Box>& domain);

// The discharge probes of a bed; nullopt for another quantity. `window` is discharge_window.
std::optional<double> discharge_probe(const dem::System& s, const std::string& q, double window);
// OUTDIR/<bed>_residence_times.csv: one row per discharged particle.
void write_residence_times(const dem::System& s, const std::string& file, const std::string& bed, double t);
// Summary lines: the balance and the residence time distribution (moments, histogram).
std::vector<std::string> discharge_summary(const dem::System& s, std::size_t fed);

}  // namespace xdem::plugins
