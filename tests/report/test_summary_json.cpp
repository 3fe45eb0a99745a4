// summary.json's figures as report/summary_json.h writes them.
#include <catch2/catch.hpp>

#include "report/summary_json.h"

using namespace amr;

TEST_CASE("summary: the paper block names the drive it used, its motors and its totals") {
  InverseTotals t;
  t.drive = DriveTopology::PerSide;
  t.energy_Wh = 1.25;
  t.within_supply = false;
  const nlohmann::json side = inverseTotalsJson(t);
  CHECK(side.at("drive") == "per_side");
  CHECK(side.at("motors") == 2);
  CHECK(side.at("energy_Wh") == 1.25);
  CHECK(side.at("within_supply") == false);
  t.drive = DriveTopology::PerWheel;
  CHECK(inverseTotalsJson(t).at("drive") == "per_wheel");
  CHECK(inverseTotalsJson(t).at("motors") == 4);
}
