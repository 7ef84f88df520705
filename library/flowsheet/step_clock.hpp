// The time grid of one component in a flowsheet run. The scheduler cuts the run into
// coupling intervals [T_j, T_j+1] (T_j = start + j * time.coupling, the last one ending at
// time.end); inside each, a component takes n_j equal steps dt_j = (T_j+1 - T_j) / n_j with
// n_j = ceil((T_j+1 - T_j) / preferred step) (the preferred step itself where it divides
// the interval to round-off), so every coupling time is on its grid and the
// grid depends on nothing else: not on the outputs, nor on where the scheduler stops in
// between to sample the state (it then stops the component at the last grid point at or
// before the sample time). Grid times are computed from T_j and integer counts, never
// accumulated, so a run restarted at a coupling time takes exactly the same steps.
// round_step_down() gives components a default step from the 1-2-5 series, so that the
// usual output intervals (1 s, 0.05 s, 10 us) fall on their grids.
//
//   time: {end: 600 s, coupling: 5 s}     # components step on grids that contain 0, 5, 10, ... s
#pragma once

#include <functional>

namespace xdem::flowsheet {

// The largest 1, 2 or 5 x 10^k not above h (h > 0 and finite; otherwise h itself).
double round_step_down(double h);

// Relative tolerance on times (of the coupling interval) below which two times are equal.
inline constexpr double kTimeTolerance = 1e-9;

// x is a whole multiple (>= 1) of `of`, to round-off (intervals of outputs and connections).
bool is_whole_multiple(double x, double of);

class StepClock {
 public:
  // preferred: the component's step [s]; infinite (no dynamics of its own) means one step
  // per coupling interval.
  StepClock(double start, double end, double coupling, double preferred);

  double time() const;
  // The step inside the coupling interval that starts at t (a grid point).
  double step_at(double t) const;
  // Advances to the last grid point at or before t (nothing if the clock is there or
  // beyond). `advance(t0, dt, steps)` is called once per coupling interval crossed.
  void advance_to(double t, const std::function<void(double t0, double dt, long steps)>& advance);
  // Puts the clock at coupling time t (restart); throws std::invalid_argument when t is
  // not a coupling time.
  void reset(double t);

 private:
  struct Interval {
    double begin, end, dt;
    long steps;
  };
  Interval interval(long j) const;
  long interval_index(double t) const;  // the interval that holds t, t = its end counting as inside

  double start_, end_, coupling_, preferred_;
  long j_ = 0;  // current interval
  long k_ = 0;  // steps taken in it
};

}  // namespace xdem::flowsheet
