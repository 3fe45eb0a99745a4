#include "vehicle/vda_order.h"

#include <nlohmann/json.hpp>

#include "io/vda5050_order.h"

namespace amr {
namespace {

using json = nlohmann::json;

// Thrown inside this file for a field the reader of the route does not look at (actions, the
// instant actions' message): caught into a validationError.
struct Invalid {
  std::string what;
};

const json& field(const json& o, const char* key, const std::string& where) {
  if (!o.is_object()) throw Invalid{where + ": an object {...}"};
  const auto it = o.find(key);
  if (it == o.end()) throw Invalid{where + "." + key + ": missing"};
  return *it;
}

std::string text(const json& o, const char* key, const std::string& where) {
  const json& v = field(o, key, where);
  if (!v.is_string()) throw Invalid{where + "." + key + ": a string"};
  return v.get<std::string>();
}

// The schema's action: actionId, actionType, blockingType required; parameters {key, value}.
VdaAction action(const json& a, const std::string& where) {
  VdaAction out{text(a, "actionId", where), text(a, "actionType", where), {}, {}};
  const std::string blocking = text(a, "blockingType", where);
  if (blocking != "NONE" && blocking != "SOFT" && blocking != "HARD")
    throw Invalid{where + ".blockingType: NONE, SOFT or HARD, not '" + blocking + "'"};
  if (!a.contains("actionParameters")) return out;
  const json& ps = a["actionParameters"];
  if (!ps.is_array()) throw Invalid{where + ".actionParameters: an array"};
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const std::string w = where + ".actionParameters[" + std::to_string(i) + "]";
    const std::string key = text(ps[i], "key", w);
    const json& v = field(ps[i], "value", w);
    if (v.is_number())
      out.number_parameters.emplace_back(key, v.get<double>());
    else if (v.is_string())
      out.text_parameters.emplace_back(key, v.get<std::string>());
  }
  return out;
}

VdaError invalid(const std::string& what) { return {"validationError", what, "WARNING", {}}; }

}  // namespace

std::variant<VdaOrder, VdaError> parseOrder(const std::string& payload) {
  try {
    // Every field the schema knows is checked there; the route is what the twin drives.
    Vda5050Order m = readVda5050OrderText(TextFile{"order", payload});
    if (!m.order_id) throw Invalid{"order.orderId: missing"};
    if (!m.update_id) throw Invalid{"order.orderUpdateId: missing"};
    return VdaOrder{*m.order_id, *m.update_id, std::move(m.nodes), std::move(m.edges),
                    std::move(m.route)};
  } catch (const InputError& e) {
    return invalid(e.what());
  } catch (const Invalid& e) {
    return invalid(e.what);
  }
}

std::variant<VdaInstantActions, VdaError> parseInstantActions(const std::string& payload) {
  try {
    const json m = json::parse(payload);
    VdaInstantActions ia;
    const json& as = field(m, "actions", "instantActions");
    if (!as.is_array()) throw Invalid{"instantActions.actions: an array"};
    for (std::size_t i = 0; i < as.size(); ++i)
      ia.actions.push_back(action(as[i], "instantActions.actions[" + std::to_string(i) + "]"));
    return ia;
  } catch (const json::exception& e) {
    return invalid(std::string("instantActions: ") + e.what());
  } catch (const Invalid& e) {
    return invalid(e.what);
  }
}

}  // namespace amr
