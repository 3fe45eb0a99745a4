#include "run/scenario_run.h"

#include <algorithm>

namespace amr {

std::vector<ScenarioWarning> ScenarioRun::warnings() const {
  std::vector<ScenarioWarning> all;
  if (sizing.undersized()) {  // the sizing report's lines, one message
    std::string figures = sizingReport(sizing, scenario->run.name, scenario->motor_path);
    std::replace(figures.begin(), figures.end(), '\n', ' ');
    figures.pop_back();
    all.push_back({"", {"undersized_motor", figures}});
  }
  for (const auto& r : results)
    for (const auto& w : r.warnings) all.push_back({r.backend, w});
  return all;
}

std::vector<ScenarioWarning> ScenarioRun::notes() const {
  std::vector<ScenarioWarning> all;
  for (const auto& r : results)
    for (const auto& n : r.notes) all.push_back({r.backend, n});
  return all;
}

}  // namespace amr
