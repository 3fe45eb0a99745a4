#include "vehicle/vda_order.h"

#include <algorithm>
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

VdaHeader header(const json& m) {
  VdaHeader h;
  if (m.contains("version") && m["version"].is_string()) h.version = m["version"];
  if (m.contains("manufacturer") && m["manufacturer"].is_string())
    h.manufacturer = m["manufacturer"];
  if (m.contains("serialNumber") && m["serialNumber"].is_string()) h.serial = m["serialNumber"];
  return h;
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

std::vector<VdaAction> actions(const json& owner, const std::string& where) {
  std::vector<VdaAction> out;
  if (!owner.contains("actions")) return out;
  const json& as = owner["actions"];
  for (std::size_t i = 0; i < as.size(); ++i)
    out.push_back(action(as[i], where + ".actions[" + std::to_string(i) + "]"));
  return out;
}

VdaError invalid(const std::string& what) { return {"validationError", what, "WARNING", {}}; }

}  // namespace

std::variant<VdaOrder, VdaError> parseOrder(const std::string& payload) {
  VdaOrder o;
  try {
    // The route first: it checks every field of the order the schema knows (io/vda5050_order.h).
    o.route = readVda5050OrderText(TextFile{"order", payload});
    const json m = json::parse(payload);
    o.header = header(m);
    o.order_id = text(m, "orderId", "order");
    if (!m.contains("orderUpdateId")) throw Invalid{"order.orderUpdateId: missing"};
    o.update_id = m["orderUpdateId"].get<long long>();
    for (std::size_t i = 0; i < m["nodes"].size(); ++i) {
      const json& n = m["nodes"][i];
      VdaNode v;
      v.id = n["nodeId"];
      v.sequence_id = n["sequenceId"];
      v.released = n["released"];
      if (n.contains("nodePosition")) {
        const json& p = n["nodePosition"];
        v.x_m = p["x"].get<double>();
        v.y_m = p["y"].get<double>();
        if (p.contains("theta")) v.theta_rad = p["theta"].get<double>();
        v.map_id = p["mapId"];
        for (const char* k : {"allowedDeviationXy", "allowedDeviationXY"})
          if (p.contains(k)) v.allowed_deviation_xy_m = p[k].get<double>();
      }
      v.actions = actions(n, "nodes[" + std::to_string(i) + "]");
      o.nodes.push_back(std::move(v));
    }
    for (std::size_t i = 0; i < m["edges"].size(); ++i) {
      const json& e = m["edges"][i];
      o.edges.push_back({e["edgeId"], e["sequenceId"], e["released"],
                         actions(e, "edges[" + std::to_string(i) + "]")});
    }
  } catch (const InputError& e) {
    return invalid(e.what());
  } catch (const json::exception& e) {
    return invalid(std::string("order: ") + e.what());
  } catch (const Invalid& e) {
    return invalid(e.what);
  }
  const auto bySequence = [](const auto& a, const auto& b) {
    return a.sequence_id < b.sequence_id;
  };
  std::stable_sort(o.nodes.begin(), o.nodes.end(), bySequence);
  std::stable_sort(o.edges.begin(), o.edges.end(), bySequence);
  return o;
}

std::variant<VdaInstantActions, VdaError> parseInstantActions(const std::string& payload) {
  try {
    const json m = json::parse(payload);
    VdaInstantActions ia{header(m), {}};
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
