#pragma once
// A multi-stage mission as the planners see it (docs/missions.md): the survey sites in
// visiting order, each with its survey time and arrival window, then the recovery area with
// its window. Plain data in the plane of the solver's grid.
#include <limits>
#include <vector>

#include "core/clock.hpp"
#include "core/target.hpp"

namespace tideplan {

// Arrivals allowed in [start, end] (UTC seconds); the default allows any.
struct ArrivalWindow {
  UtcSeconds start = -std::numeric_limits<double>::infinity();
  UtcSeconds end = std::numeric_limits<double>::infinity();
};

struct SurveySite {
  TargetDisc disc;
  double survey_s = 0;
  bool may_wait = false;  // may start the survey later than it arrives
  ArrivalWindow arrive;   // an early arrival waits for the window only when may_wait
};

struct Mission {
  std::vector<SurveySite> sites;  // in the order they are visited
  TargetDisc recovery;
  ArrivalWindow recovery_window;
  bool wait_for_recovery = true;  // an early arrival waits for the window to open
};

}  // namespace tideplan
