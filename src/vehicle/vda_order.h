// A VDA 5050 2.0 order or instantActions message as a vehicle receives it. An order is read once,
// by the scenario's reader (io/vda5050_order.h: the ids, the nodes and edges with their actions
// for nodeStates, edgeStates and actionStates, and the route the twin drives; it refuses what a
// skid-steer robot cannot follow); a message must also carry orderId and orderUpdateId. What is
// wrong with a message is a VDA 5050 error for the state, never an exception.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "io/vda5050_order.h"

namespace amr {

// An entry of state.errors.
struct VdaError {
  std::string type;         // errorType: validationError, noRouteError, orderUpdateError, ...
  std::string description;  // errorDescription
  std::string level = "WARNING";
  std::vector<std::pair<std::string, std::string>> references;  // referenceKey, referenceValue
};

struct VdaAction {
  std::string id, type;
  std::vector<std::pair<std::string, std::string>> text_parameters;  // key, value as text
  std::vector<std::pair<std::string, double>> number_parameters;
};

struct VdaOrder {
  std::string order_id;
  long long update_id = 0;
  std::vector<Vda5050Node> nodes;  // in sequenceId order, the base first
  std::vector<Vda5050Edge> edges;  // in sequenceId order
  RouteFile route;                 // the base as amrtwin drives it (its waypoints: the base nodes)
};

struct VdaInstantActions {
  std::vector<VdaAction> actions;
};

// A message whose JSON is broken, whose fields the schema does not allow or whose version is not
// 2.x: a validationError; an order the twin cannot drive: a noRouteError naming why.
std::variant<VdaOrder, VdaError> parseOrder(const std::string& payload);
std::variant<VdaInstantActions, VdaError> parseInstantActions(const std::string& payload);

}  // namespace amr
