#!/usr/bin/env bash
# How many vehicles amrtwin steps in real time: Mosquitto on a free local port, `amrtwin vehicle
# worlds/vehicle_serpentine.yaml --fleet N --backend B` for S seconds of wall time, the shipped
# order sent to each vehicle at the start. Prints the process's CPU time, the twins' worst lag
# behind the clock (the vehicle's own figure at exit), and checks every vehicle's last state: it
# drove (lastNodeId past the dock), no errors (a nodeMissed or a saturated motor would show there).
# Usage: tools/bench_fleet.sh BUILD_DIR N analytic|physics [SECONDS=20]
set -euo pipefail
cd "$(dirname "$0")/.."
build=$1 n=$2 backend=$3 seconds=${4:-20}
mosquitto_bin=$(command -v mosquitto || echo /usr/sbin/mosquitto)
work=$(mktemp -d)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
port=$(/usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
printf 'listener %s 127.0.0.1\nallow_anonymous true\npersistence false\n' "$port" >"$work/broker.conf"
"$mosquitto_bin" -c "$work/broker.conf" >"$work/broker.log" 2>&1 &
pids+=("$!")
for _ in $(seq 100); do
  mosquitto_pub -h 127.0.0.1 -p "$port" -t probe -m x 2>/dev/null && break
  sleep 0.05
done
mosquitto_sub -h 127.0.0.1 -p "$port" -v -t 'uagv/v2/amrtwin/+/state' >"$work/states.log" &
pids+=("$!")
/usr/bin/time -f '%U %S' -o "$work/cpu" "$build/amrtwin" vehicle worlds/vehicle_serpentine.yaml \
  --broker "mqtt://127.0.0.1:$port" --manufacturer amrtwin --serial F --fleet "$n" \
  --backend "$backend" --duration "$seconds" 2>"$work/vehicle.log" &
vehicle=$!
for _ in $(seq 200); do  # every vehicle online (up to 10 s)
  [ "$(grep -c ' online on ' "$work/vehicle.log" || true)" -ge "$n" ] && break
  sleep 0.05
done
/usr/bin/python3 - "$n" "$work" <<'PY'
import json, sys
o = json.load(open("worlds/orders/route_serpentine.json"))
for i in range(1, int(sys.argv[1]) + 1):
    o["serialNumber"] = "F-%d" % i
    json.dump(o, open("%s/order-%d.json" % (sys.argv[2], i), "w"))
PY
for i in $(seq "$n"); do
  mosquitto_pub -h 127.0.0.1 -p "$port" -q 1 -t "uagv/v2/amrtwin/F-$i/order" -f "$work/order-$i.json"
done
wait "$vehicle"
read -r user sys <"$work/cpu"
grep 'behind the clock' "$work/vehicle.log" | sed 's/^amrtwin vehicle: //'
echo "CPU ${user} s user + ${sys} s system in ${seconds} s wall; load average $(cut -d' ' -f1-3 /proc/loadavg)"
/usr/bin/python3 - "$work/states.log" "$n" <<'PY'
import json, sys
last = {}
for line in open(sys.argv[1]):
    topic, _, payload = line.partition(" ")
    try:
        last[topic.split("/")[3]] = json.loads(payload)
    except ValueError:
        pass
bad = 0
for i in range(1, int(sys.argv[2]) + 1):
    s = last.get("F-%d" % i)
    if s is None or s.get("orderId") != "serpentine-1" or s.get("lastNodeId") == "dock" or s.get("errors"):
        bad += 1
        print("F-%d: %s" % (i, "no state" if s is None else
              "last node %s, errors %s" % (s.get("lastNodeId"), s.get("errors"))))
nodes = sorted(last[k]["lastNodeSequenceId"] for k in last)
print("%d vehicles: %d drove their order without an error (last node sequenceId %d to %d)"
      % (int(sys.argv[2]), int(sys.argv[2]) - bad, nodes[0], nodes[-1]))
sys.exit(1 if bad else 0)
PY
