#!/usr/bin/env bash
# `amrtwin vehicle` against a real broker: Mosquitto on 127.0.0.1 on a free port, a scripted master
# control (mosquitto_pub, mosquitto_sub), the vehicle at 50x real time. The shipped order driven;
# its horizon released by an update; a second order paused and resumed, the broker killed and
# restarted under it (the vehicle reconnects, says ONLINE again and the order goes on); a broken
# order (an error in the state, nothing else changes); a third order cancelled; charging; SIGTERM
# (OFFLINE, exit 143); "reconnected" said on stderr; a second vehicle's will after a reconnection
# (that connection's headerId and timestamp); a scenario with an ideal battery refused (exit 2);
# a broker that is not there (a clear error, exit 2). Every message the vehicle
# published validates against the VDA 5050 2.0.0 schemas (tests/data/vda5050_schemas/); the charge
# after the shipped order equals `amrtwin run`'s SoC for it; each node is reached within its
# allowedDeviationXY. Waits are bounded (generous, never a pass criterion). Exit 77 (skipped)
# only when Mosquitto is not installed (tools/setup.sh installs it).
set -eu
amrtwin=$(realpath "$1")
src=$2
command -v mosquitto >/dev/null || [ -x /usr/sbin/mosquitto ] || { echo "no mosquitto: skipped"; exit 77; }
command -v mosquitto_pub >/dev/null || { echo "no mosquitto_pub: skipped"; exit 77; }
mosquitto_bin=$(command -v mosquitto || echo /usr/sbin/mosquitto)
# Debian's python3 (python3-jsonschema, tools/setup.sh) before any other on the PATH.
py=/usr/bin/python3
[ -x "$py" ] || py=python3
work=$(mktemp -d)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
port=$("$py" -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
printf 'listener %s 127.0.0.1\nallow_anonymous true\npersistence false\n' "$port" >"$work/broker.conf"
base=uagv/v2/amrtwin/T1

start_broker() {
  "$mosquitto_bin" -c "$work/broker.conf" >>"$work/broker.log" 2>&1 &
  broker=$!
  pids+=("$broker")
  for _ in $(seq 100); do  # up to 5 s
    mosquitto_pub -h 127.0.0.1 -p "$port" -t probe -m x 2>/dev/null && return 0
    sleep 0.05
  done
  echo "the broker did not start: $(cat "$work/broker.log")"
  exit 1
}
# Records every message of the vehicle, one "topic payload" line each, into $1.
start_sub() {
  mosquitto_sub -h 127.0.0.1 -p "$port" -v -t "$base/#" >>"$1" 2>/dev/null &
  pids+=("$!")
  sleep 0.2
}
# Waits (at most $3 s) until a line of file $1 holds every &&-separated part of $2.
matches() {  # file, "a&&b&&c": a line holding every part
  local rest=$2 part lines
  lines=$(cat "$1")
  while [ -n "$rest" ]; do
    part=${rest%%&&*}
    [ "$part" = "$rest" ] && rest="" || rest=${rest#*&&}
    lines=$(grep -F -- "$part" <<<"$lines") || return 1
  done
}
wait_for() {
  local file=$1 what=$2 limit=$3 i
  [ -z "${VEHICLE_TEST_TRACE:-}" ] || echo "$(date +%T.%N | cut -c1-12) waiting for $what"
  for i in $(seq $((limit * 20))); do
    if matches "$file" "$what"; then return 0; fi
    sleep 0.05
  done
  echo "timed out after $limit s waiting for: $what"
  tail -3 "$file"
  exit 1
}
send() {  # topic, payload file
  mosquitto_pub -h 127.0.0.1 -p "$port" -q 1 -t "$base/$1" -f "$2"
}
instant() {  # id, type
  printf '{"headerId":1,"timestamp":"2026-12-22T06:00:00.000Z","version":"2.0.0","manufacturer":"amrtwin","serialNumber":"T1","actions":[{"actionId":"%s","actionType":"%s","blockingType":"HARD"}]}' "$1" "$2" >"$work/ia.json"
  send instantActions "$work/ia.json"
}

start_broker
log1=$work/before.log
log2=$work/after.log
start_sub "$log1"
"$amrtwin" vehicle "$src/worlds/vehicle_serpentine.yaml" --broker "mqtt://127.0.0.1:$port" \
  --manufacturer amrtwin --serial T1 --time-scale 50 >"$work/vehicle.out" 2>"$work/vehicle.err" &
vehicle=$!
pids+=("$vehicle")
wait_for "$log1" "$base/connection &&\"ONLINE\"" 10
wait_for "$log1" "$base/factsheet " 10

# The orders: the shipped one for T1; the update releasing its horizon; a second order back from
# the outfeed; a third to cancel.
"$py" - "$src/worlds/orders/route_serpentine.json" "$work" <<'PY'
import json, sys, copy
o = json.load(open(sys.argv[1]))
o["serialNumber"] = "T1"
w = sys.argv[2]
json.dump(o, open(w + "/order1.json", "w"))
u = copy.deepcopy(o)
u["orderUpdateId"] = 1
u["nodes"] = [n for n in o["nodes"] if n["sequenceId"] >= 18]
u["edges"] = [e for e in o["edges"] if e["sequenceId"] > 18]
for x in u["nodes"] + u["edges"]:
    x["released"] = True
json.dump(u, open(w + "/update1.json", "w"))
nodes = {n["nodeId"]: n for n in o["nodes"]}
def order(oid, ids):
    r = {k: o[k] for k in ["headerId", "timestamp", "version", "manufacturer", "serialNumber"]}
    r.update({"orderId": oid, "orderUpdateId": 0, "nodes": [], "edges": []})
    for i, nid in enumerate(ids):
        n = copy.deepcopy(nodes[nid]); n["sequenceId"] = 2 * i; n["released"] = True
        n["nodePosition"].pop("theta", None)
        r["nodes"].append(n)
        if i:
            r["edges"].append({"edgeId": ids[i-1] + "-" + nid, "sequenceId": 2 * i - 1,
                               "released": True, "startNodeId": ids[i-1], "endNodeId": nid,
                               "actions": []})
    return r
json.dump(order("back", ["outfeed", "pick_station", "aisle5_west", "aisle4_west"]), open(w + "/order2.json", "w"))
json.dump(order("cancelled", ["aisle4_west", "aisle4_east", "aisle3_east"]), open(w + "/order3.json", "w"))
PY

send order "$work/order1.json"
wait_for "$log1" "$base/state &&\"lastNodeId\":\"pick_station\"&&\"driving\":false" 20
send order "$work/update1.json"
wait_for "$log1" "$base/state &&\"lastNodeId\":\"outfeed\"&&\"driving\":false&&\"nodeStates\":[]" 20

send order "$work/order2.json"
wait_for "$log1" "$base/state &&\"orderId\":\"back\"&&\"driving\":true" 10
instant pause1 startPause
wait_for "$log1" "$base/state &&\"paused\":true&&\"driving\":false&&\"actionStatus\":\"FINISHED\"" 10
instant resume1 stopPause
wait_for "$log1" "$base/state &&\"paused\":false&&\"driving\":true" 10
# The broker killed under the order: the vehicle keeps driving its twin, reconnects, announces
# itself again and its order goes on.
kill "$broker"
wait "$broker" 2>/dev/null || true
sleep 0.5
start_broker
start_sub "$log2"
wait_for "$log2" "$base/state &&\"orderId\":\"back\"" 20
wait_for "$log2" "$base/state &&\"lastNodeId\":\"aisle4_west\"&&\"driving\":false&&\"nodeStates\":[]" 30
grep -q "connection lost" "$work/vehicle.err" || { echo "no reconnect reported"; exit 1; }
wait_for "$work/vehicle.err" "broker 127.0.0.1:$port: reconnected" 5

# A broken order: an error in the state, the order unchanged.
printf '{"headerId": 9, "orderId": "broken", "nodes": [' >"$work/broken.json"
send order "$work/broken.json"
wait_for "$log2" "$base/state &&\"validationError\"&&\"orderId\":\"back\"" 10

send order "$work/order3.json"
wait_for "$log2" "$base/state &&\"orderId\":\"cancelled\"&&\"driving\":true" 10
instant cancel1 cancelOrder
wait_for "$log2" "$base/state &&\"orderId\":\"cancelled\"&&\"nodeStates\":[]&&\"driving\":false&&\"cancel1\"" 10

instant charge1 startCharging
wait_for "$log2" "$base/state &&\"charging\":true" 10

kill -TERM "$vehicle"
status=0
wait "$vehicle" || status=$?
[ "$status" = 143 ] || { echo "SIGTERM: exit $status, not 143: $(cat "$work/vehicle.err")"; exit 1; }
wait_for "$log2" "$base/connection &&\"OFFLINE\"" 5

# The same order offline.
"$amrtwin" run "$src/worlds/vehicle_serpentine.yaml" --backend analytic --variant extended \
  --no-feasibility --no-pictures --out "$work/run" >/dev/null 2>"$work/run.err" ||
  { echo "amrtwin run failed: $(cat "$work/run.err")"; exit 1; }

"$py" - "$src" "$work" "$base" <<'PY'
import json, math, sys
import jsonschema
src, work, base = sys.argv[1:4]
schemas = {t: json.load(open(f"{src}/tests/data/vda5050_schemas/{t}.schema"))
           for t in ["connection", "factsheet", "state", "visualization"]}
msgs = []
for f in ["before.log", "after.log"]:
    for line in open(f"{work}/{f}"):
        topic, _, payload = line.rstrip("\n").partition(" ")
        if topic.rsplit("/", 1)[1] in schemas:  # not the master's own order, instantActions
            msgs.append((f, topic, json.loads(payload)))
counts = {}
for f, topic, m in msgs:
    t = topic.rsplit("/", 1)[1]
    jsonschema.Draft202012Validator(schemas[t]).validate(m)  # raises on the first bad message
    counts[t] = counts.get(t, 0) + 1
for t in schemas:
    assert counts.get(t, 0) > 0, f"no {t} message"
print("validated", counts)

# The charge when the shipped order's base is done, against amrtwin run's final SoC. The twin
# steps as the run does (tests/vehicle/test_vehicle.cpp: equal bit for bit); summary.json writes
# 15 significant digits, hence the tolerance.
run = json.load(open(f"{work}/run/summary.json"))
def find(o, key):
    if isinstance(o, dict):
        for k, v in o.items():
            if k == key: return v
            r = find(v, key)
            if r is not None: return r
    if isinstance(o, list):
        for v in o:
            r = find(v, key)
            if r is not None: return r
soc_run = find(run, "soc_end")
states = [m for f, t, m in msgs if t == base + "/state"]
done = next(s for s in states if s["lastNodeId"] == "pick_station" and not s["driving"])
soc = done["batteryState"]["batteryCharge"] / 100
assert abs(soc - soc_run) < 1e-12, (soc, soc_run)
print(f"batteryCharge {100 * soc:.12f} %, amrtwin run {100 * soc_run:.12f} %")

# Each node reached within its allowedDeviationXY: the state published when lastNodeId changed.
order = json.load(open(f"{src}/worlds/orders/route_serpentine.json"))
# (the horizon's node gives none: the 5 cm of the others)
allowed = {n["nodeId"]: n["nodePosition"].get("allowedDeviationXy", 0.05) for n in order["nodes"]}
where = {n["nodeId"]: (n["nodePosition"]["x"], n["nodePosition"]["y"]) for n in order["nodes"]}
last, worst = None, 0.0
for s in states:
    if s["lastNodeId"] != last and s["lastNodeId"] in where and s["orderId"] == "serpentine-1":
        last = s["lastNodeId"]
        x, y = where[last]
        d = math.hypot(s["agvPosition"]["x"] - x, s["agvPosition"]["y"] - y)
        assert d <= allowed[last], (last, d)
        worst = max(worst, d)
assert last == "outfeed", last
print(f"worst node deviation {worst:.2e} m")
assert not any(e["errorType"] == "nodeMissed" for s in states for e in s["errors"])
conn = [m["connectionState"] for f, t, m in msgs if t == base + "/connection"]
assert conn[-1] == "OFFLINE" and conn.count("ONLINE") >= 2, conn
PY

# Each connection's own last will: a vehicle T3 reconnected once and then killed (no clean
# disconnect) leaves the will of its second connection, a later headerId and timestamp than its
# first ONLINE's.
log3=$work/will.log
mosquitto_sub -h 127.0.0.1 -p "$port" -v -t "uagv/v2/amrtwin/T3/connection" >>"$log3" 2>/dev/null &
pids+=("$!")
sleep 0.2
"$amrtwin" vehicle "$src/worlds/vehicle_serpentine.yaml" --broker "mqtt://127.0.0.1:$port" \
  --manufacturer amrtwin --serial T3 >/dev/null 2>"$work/t3.err" &
t3=$!
pids+=("$t3")
wait_for "$log3" "T3/connection &&\"ONLINE\"" 10
kill "$broker"
wait "$broker" 2>/dev/null || true
sleep 0.5
start_broker
mosquitto_sub -h 127.0.0.1 -p "$port" -v -t "uagv/v2/amrtwin/T3/connection" >>"$log3" 2>/dev/null &
pids+=("$!")
wait_for "$work/t3.err" "reconnected" 20
wait_for "$log3" "T3/connection &&\"ONLINE\"&&\"headerId\":3" 10
kill -KILL "$t3"
wait "$t3" 2>/dev/null || true
wait_for "$log3" "T3/connection &&\"CONNECTIONBROKEN\"" 10
"$py" - "$log3" <<'PY'
import json, sys
msgs = [json.loads(l.split(" ", 1)[1]) for l in open(sys.argv[1])]
online = next(m for m in msgs if m["connectionState"] == "ONLINE")
will = [m for m in msgs if m["connectionState"] == "CONNECTIONBROKEN"][-1]
# headerIds of the connection topic: will 0, ONLINE 1, (reconnected) will 2, ONLINE 3.
assert will["headerId"] == 2, will
assert will["timestamp"] > online["timestamp"], (will, online)
print("the second connection's will:", will["headerId"], will["timestamp"])
PY

# A scenario without a battery model (an ideal bus: batteryCharge 100 % for ever): refused with
# what to add, exit 2, before any connection.
status=0
"$amrtwin" vehicle "$src/worlds/route_sharp_turns.yaml" --broker "mqtt://127.0.0.1:$port" \
  --manufacturer amrtwin --serial T4 --duration 5 >/dev/null 2>"$work/ideal.err" || status=$?
[ "$status" = 2 ] && grep -q "route_sharp_turns.yaml:[0-9]*.*battery" "$work/ideal.err" &&
  grep -q "battery: {preset: NAME}" "$work/ideal.err" ||
  { echo "ideal battery: exit $status, $(cat "$work/ideal.err")"; exit 1; }

# A broker that is not there: a clear error after the bounded retries, exit 2.
kill "$broker"
wait "$broker" 2>/dev/null || true
status=0
"$amrtwin" vehicle "$src/worlds/vehicle_serpentine.yaml" --broker "mqtt://127.0.0.1:$port" \
  --manufacturer amrtwin --serial T2 --connect-attempts 2 --duration 5 >/dev/null \
  2>"$work/none.err" || status=$?
[ "$status" = 2 ] || { echo "no broker: exit $status, not 2: $(cat "$work/none.err")"; exit 1; }
grep -q "cannot reach the broker" "$work/none.err" || { echo "no clear error: $(cat "$work/none.err")"; exit 1; }
echo "vehicle over MQTT: ok"
