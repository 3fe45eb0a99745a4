// The report's ledger table adds up: the rows it shows between the input and the residual,
// subtracted from the input, give the residual it prints under them, and that residual is the
// ledger's balance with every term.
#include <catch2/catch.hpp>
#include <string>
#include <utility>

#include "report/html_report.h"

using namespace amr;

namespace {
// Every value below is a multiple of 1/16 J: printed exactly by the table's %.4f and summed
// exactly in double, so the checks compare with ==.

using Row = std::pair<std::string, std::vector<double>>;  // label, one value per backend

// The text between each `open` and the next `close` in s, in order. (Not std::regex: gcc 12 warns
// inside <regex> under the sanitizers, and the checked build treats warnings as errors.)
std::vector<std::string> between(const std::string& s, const std::string& open,
                                 const std::string& close) {
  std::vector<std::string> out;
  for (size_t a = s.find(open); a != std::string::npos; a = s.find(open, a)) {
    a += open.size();
    const size_t b = s.find(close, a);
    if (b == std::string::npos) break;
    out.push_back(s.substr(a, b - a));
    a = b + close.size();
  }
  return out;
}

// The table's body rows (<td> cells; the header's <th> row has none): label, then the values.
std::vector<Row> rowsOf(const std::string& table) {
  std::vector<Row> rows;
  for (const std::string& tr : between(table, "<tr>", "</tr>")) {
    const std::vector<std::string> cells = between(tr, "<td>", "</td>");
    if (cells.empty()) continue;
    rows.push_back({cells[0], {}});
    for (size_t c = 1; c < cells.size(); ++c) rows.back().second.push_back(std::stod(cells[c]));
  }
  return rows;
}

size_t indexOf(const std::vector<Row>& rows, const std::string& label) {
  for (size_t i = 0; i < rows.size(); ++i)
    if (rows[i].first == label) return i;
  FAIL("no row " << label);
  return 0;
}

// The rows from `first` down to `total`: first − (every row between) == total, per column.
void checkAddsUp(const std::vector<Row>& rows, const std::string& first, const std::string& total,
                 size_t expected_terms) {
  const size_t a = indexOf(rows, first), b = indexOf(rows, total);
  REQUIRE(b - a - 1 == expected_terms);
  for (size_t k = 0; k < rows[a].second.size(); ++k) {
    double sum = rows[a].second[k];
    for (size_t i = a + 1; i < b; ++i) {
      CHECK(rows[i].first.rfind("&minus; ", 0) == 0);  // each is labelled as subtracted
      sum -= rows[i].second[k];
    }
    CHECK(sum == rows[b].second[k]);
  }
}

// A ledger with every term distinct and non-zero, so a row left out changes the sum.
EnergyLedger everyTerm(double scale) {
  EnergyLedger L;
  L.electrical_input_J = 100.0 * scale;
  L.copper_loss_J = 20.0 * scale;
  L.magnetic_energy_change_J = 0.0625 * scale;
  L.gear_friction_loss_J = 15.5 * scale;
  L.sliding_friction_J = 30.25 * scale;
  L.rolling_resistance_J = 8.125 * scale;
  L.viscous_J = 1.5 * scale;
  L.kinetic_energy_change_J = 2.75 * scale;
  L.potential_energy_change_J = -0.375 * scale;
  L.contact_normal_J = 4.1875 * scale;
  L.wheel_work_J = 60.0 * scale;
  L.regenerated_J = 3.0 * scale;
  L.battery_chemical_J = 130.0 * scale;
  L.battery_internal_loss_J = 12.5 * scale;
  L.standby_J = 9.0 * scale;
  L.brake_resistor_J = 0.25 * scale;
  return L;
}

std::vector<BackendResult> twoBackends(bool battery) {
  std::vector<BackendResult> r(2);
  r[0].backend = "analytic:extended";
  r[1].backend = "physics";
  r[0].ledger = everyTerm(1.0);
  r[1].ledger = everyTerm(2.0);
  r[1].battery.present = battery;
  return r;
}
}  // namespace

TEST_CASE("ledger table: every sink is a row, potential energy and soft-contact work included") {
  const auto results = twoBackends(false);
  const auto rows = rowsOf(ledgerTable(results));
  for (size_t k = 0; k < results.size(); ++k) {
    const EnergyLedger& L = results[k].ledger;
    INFO(results[k].backend);
    CHECK(rows[indexOf(rows, "&minus; potential energy change")].second[k] ==
          L.potential_energy_change_J);
    CHECK(rows[indexOf(rows, "&minus; soft-contact work")].second[k] == L.contact_normal_J);
    // The balance written out term by term here, not through kLedgerSinks: input = copper +
    // magnetic + gear + sliding + rolling + viscous + kinetic + potential + contact + residual.
    const double balance = L.electrical_input_J - L.copper_loss_J - L.magnetic_energy_change_J -
                           L.gear_friction_loss_J - L.sliding_friction_J - L.rolling_resistance_J -
                           L.viscous_J - L.kinetic_energy_change_J - L.potential_energy_change_J -
                           L.contact_normal_J;
    CHECK(rows[indexOf(rows, "= residual")].second[k] == balance);
  }
}

TEST_CASE("ledger table: the rows shown add up to the residual printed under them") {
  const auto plain = rowsOf(ledgerTable(twoBackends(false)));
  checkAddsUp(plain, "electrical input", "= residual", 9);
  for (const auto& [label, values] : plain) CHECK(label != "= battery residual");
  // With a battery, the cells' side above: its three sinks and the electrical input.
  const auto cells = rowsOf(ledgerTable(twoBackends(true)));
  checkAddsUp(cells, "chemical energy from the cells", "= battery residual", 4);
  checkAddsUp(cells, "electrical input", "= residual", 9);
}
