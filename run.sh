#!/usr/bin/env bash
# Run the errand node graph, one process per node, on the default office (or the one you name).
#
#   ./run.sh [--office NAME] [--scenario FILE] [--seed N] [--rtf X] [--duration S] [--run-dir DIR]
#
#   --office NAME     office under config/offices (default: default), or an office file (.yaml)
#   --scenario FILE   scenario YAML (default: config/scenarios/default_three_tasks.yaml in the
#                     default office; in another office a random scenario from the seed)
#   --seed N          seed of the simulator and the nodes (default: the scenario's, 0 if generated)
#   --rtf X           real-time factor; 0 = as fast as possible (default 1)
#   --duration S      stop cleanly after S sim seconds (default: run until Ctrl-C)
#   --return-after S  a person leaves an object handed to them back in the office S sim seconds
#                     later, where such objects are kept, so it can be asked for again (default 0:
#                     never; sim parameter return_after_s)
#   --filter TYPE     tracker filter: region (default) or bootstrap
#   --policy NAME     who decides: sarsa (Smoothed Sarsa with the weights of --weights, default),
#                     manual (the thesis' manual policy), pouct (POUCT planning on the tracker's
#                     beliefs), rollout (the rollout planner over the manual policy), guided
#                     (POUCT with the learned Q of --weights as its root's prior) or none (you
#                     send /robot/command action goals)
#   --pouct-time S    pouct: wall seconds of search a decision (default 0.5)
#   --pouct-sims N    pouct: N simulations a decision instead (reproducible; --pouct-time unused)
#   --rollout-time S  rollout: wall seconds of simulation a decision (default 0.5; 0: samples only)
#   --rollout-samples N  rollout: draws from the belief per candidate, at most (default 32)
#   --guided-time S   guided: wall seconds of search a decision (default 0.2)
#   --think-ahead     pouct, rollout, guided: plan the next decision while each command runs
#                     (policy_node parameter ahead.enabled)
#   --weights FILE    the sarsa and guided policies' weights (default config/policy/learned.yaml, shipped)
#   --learn           sarsa: keep learning online (Smoothed Sarsa backups); the weights are saved
#                     to RUN_DIR/weights.online.yaml when the run stops
#   --smoothing k|mu  sarsa, --learn: the delayed backup, k (Algorithm 3, k = 2) or mu
#                     (Algorithm 4, mu = 0.9; policy_node parameters smoothing, k, mu)
#   --shaped-reward FILE  add a trained reward over the task's abstract states to the policy's
#                     reward (config/rewards/delivery_brs.yaml: ./errand train brs --task delivery)
#   --shaped-scale X  that reward times X (default 10)
#   --record NAME     also record every graph topic into bags/NAME (rosbag2 MCAP); a path with a
#                     '/' records there instead
#   --replay BAG      replay a recorded run's sensing (sim topics and /observations) from BAG,
#                     with the downstream nodes (the tracker) live; stops at the end of the bag
#   --rerun           show the run live in the Rerun viewer (spawns it; needs a display)
#   --rerun-save FILE write the run to a Rerun recording FILE.rrd
#   --rerun-web       serve the Rerun web viewer on http://127.0.0.1:WEB_PORT (loopback only)
#   --web-port N      the web viewer's port (default 9090)
#   --grpc-port N     the port of the viewer's gRPC proxy the bridge sends to (default 9876)
#   --server-memory M what the gRPC proxy of --rerun-web buffers for late viewers, at most, e.g.
#                     512MiB (default 1GiB; the oldest is dropped first)
#   --foxglove [PORT] serve every graph topic live to Foxglove on ws://127.0.0.1:PORT (default
#                     8765; loopback only); a port in use stops the run naming it
#   --run-dir DIR     where the node logs go (default: runs/<date-time>)
#   --input NAME      what observation_node reads: depth_scan (the simulator's labelled depth
#                     scan, default) or detections (a detector's /detections, docs/robot.md); with
#                     detections no scenario is loaded unless --scenario names one (a robot of
#                     your own: ./run.sh --nodes observation,tracker,task_queue,policy --input
#                     detections --office YOURS.yaml, tasks by ./errand task add)
#   --nodes LIST      start only these nodes, comma-separated, of sim, observation, tracker,
#                     task_queue, policy (default: all); the others run on other hosts of the same
#                     ROS_DOMAIN_ID. A partial graph discovers over the subnet unless
#                     ROS_AUTOMATIC_DISCOVERY_RANGE says otherwise (docs/scale.md)
#
# Exit status: 0 when every node stopped cleanly; otherwise non-zero, naming the node that died.
set -uo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
cd "$ROOT"

WEIGHTS="$ROOT/config/policy/learned.yaml"
POUCT_TIME=0.5 POUCT_SIMS=-1 ROLLOUT_TIME=0.5 ROLLOUT_SAMPLES=32 GUIDED_TIME=0.2
OFFICE=default SCENARIO="" POLICY=sarsa SEED=-1 RTF=1.0 DURATION=0.0 RETURN_AFTER=0.0 RUN_DIR="" FILTER=region RECORD="" REPLAY="" RERUN=""
AHEAD=false NODES="" INPUT=depth_scan ALL_NODES="sim observation tracker task_queue policy"
RERUN_FILE="" WEB_PORT=9090 GRPC_PORT=9876 LEARN=false SMOOTHING=k SHAPED="" SHAPED_SCALE=10.0
FOXGLOVE="" SERVER_MEMORY=1GiB
usage() { sed -n '2,/^# Exit status/p' "$0" | sed 's/^# \{0,1\}//'; }
while [[ $# -gt 0 ]]; do
  case "$1" in
    --office) OFFICE="$2"; [[ "$2" == *.yaml || "$2" == *.yml ]] && OFFICE="$(realpath -m "$2")"; shift 2 ;;
    --scenario) SCENARIO="$(realpath "$2")"; shift 2 ;;
    --seed) SEED="$2"; shift 2 ;;
    --rtf) RTF="$2"; shift 2 ;;
    --duration) DURATION="$2"; shift 2 ;;
    --return-after) RETURN_AFTER="$2"; shift 2 ;;
    --run-dir) RUN_DIR="$2"; shift 2 ;;
    --filter) FILTER="$2"; shift 2 ;;
    --policy) POLICY="$2"; shift 2 ;;
    --weights) WEIGHTS="$(realpath -m "$2")"; shift 2 ;;
    --pouct-time) POUCT_TIME="$2"; shift 2 ;;
    --pouct-sims) POUCT_SIMS="$2"; shift 2 ;;
    --rollout-time) ROLLOUT_TIME="$2"; shift 2 ;;
    --rollout-samples) ROLLOUT_SAMPLES="$2"; shift 2 ;;
    --guided-time) GUIDED_TIME="$2"; shift 2 ;;
    --think-ahead) AHEAD=true; shift ;;
    --record) RECORD="$2"; shift 2 ;;
    --replay) REPLAY="$(realpath "$2")"; shift 2 ;;
    --rerun) RERUN=viewer; shift ;;
    --learn) LEARN=true; shift ;;
    --smoothing) SMOOTHING="$2"; shift 2 ;;
    --shaped-reward) SHAPED="$(realpath -m "$2")"; shift 2 ;;
    --shaped-scale) SHAPED_SCALE="$2"; shift 2 ;;
    --rerun-save) RERUN=save; RERUN_FILE="$(realpath -m "$2")"; shift 2 ;;
    --rerun-web) RERUN=connect; shift ;;
    --web-port) WEB_PORT="$2"; shift 2 ;;
    --grpc-port) GRPC_PORT="$2"; shift 2 ;;
    --server-memory) SERVER_MEMORY="$2"; shift 2 ;;
    --foxglove) FOXGLOVE=8765; [[ "${2:-}" =~ ^[0-9]+$ ]] && { FOXGLOVE="$((10#$2))"; shift; }; shift ;;
    --nodes) NODES="$2"; shift 2 ;;
    --input) INPUT="$2"; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    *) echo "run.sh: unknown option '$1'" >&2; usage >&2; exit 2 ;;
  esac
done
num() { [[ "$2" =~ ^-?[0-9]+([.][0-9]+)?$ ]] || { echo "run.sh: $1 must be a number, got '$2'" >&2; exit 2; }; }
num --seed "$SEED"; num --rtf "$RTF"; num --duration "$DURATION"; num --shaped-scale "$SHAPED_SCALE"
num --pouct-time "$POUCT_TIME"; num --rollout-time "$ROLLOUT_TIME"; num --guided-time "$GUIDED_TIME"
[[ "$ROLLOUT_SAMPLES" =~ ^[1-9][0-9]*$ ]] || {
  echo "run.sh: --rollout-samples must be a positive integer, got '$ROLLOUT_SAMPLES'" >&2; exit 2; }
[[ "$POUCT_SIMS" =~ ^(-1|[1-9][0-9]*)$ ]] || {
  echo "run.sh: --pouct-sims must be a positive integer, got '$POUCT_SIMS'" >&2; exit 2; }
[[ "$SERVER_MEMORY" =~ ^[1-9][0-9]*(KiB|MiB|GiB|KB|MB|GB|%)$ ]] || {
  echo "run.sh: --server-memory must be a size such as 512MiB, 2GB or 25%, got '$SERVER_MEMORY'" >&2; exit 2; }
[[ -z "$SHAPED" || -f "$SHAPED" ]] || {
  echo "run.sh: --shaped-reward $SHAPED: no such file (train one: ./errand train brs --task delivery)" >&2; exit 2; }
[[ "$SMOOTHING" == k || "$SMOOTHING" == mu ]] || {
  echo "run.sh: --smoothing must be k or mu, got '$SMOOTHING'" >&2; exit 2; }
[[ "$POLICY" =~ ^(manual|sarsa|pouct|rollout|guided|none)$ ]] || {
  echo "run.sh: --policy must be manual, sarsa, pouct, rollout, guided or none, got '$POLICY'" >&2; exit 2; }
[[ ( "$POLICY" != sarsa && "$POLICY" != guided ) || -f "$WEIGHTS" ]] || {
  echo "run.sh: --weights $WEIGHTS: no such file (train one: ./errand train policy)" >&2; exit 2; }
[[ "$AHEAD" == false || "$POLICY" =~ ^(pouct|rollout|guided)$ ]] || {
  echo "run.sh: --think-ahead is for the planners (--policy pouct, rollout or guided), not $POLICY" >&2; exit 2; }
[[ "$SEED" =~ ^-?[0-9]+$ ]] || { echo "run.sh: --seed must be an integer, got '$SEED'" >&2; exit 2; }
for port in "--web-port $WEB_PORT" "--grpc-port $GRPC_PORT"; do
  set -- $port
  [[ "$2" =~ ^[0-9]+$ ]] && (( $2 >= 1 && $2 <= 65535 )) || {
    echo "run.sh: $1 must be a port number in [1, 65535], got '$2'" >&2; exit 2; }
done
port_busy() { (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }
if [[ "$RERUN" == connect ]]; then
  for port in "--web-port $WEB_PORT" "--grpc-port $GRPC_PORT"; do
    set -- $port
    if port_busy "$2"; then
      echo "run.sh: port $2 on 127.0.0.1 is in use (another Rerun viewer?); choose a free one with $1" >&2
      exit 2
    fi
  done
fi
if [[ -n "$FOXGLOVE" ]]; then
  (( FOXGLOVE >= 1 && FOXGLOVE <= 65535 )) || {
    echo "run.sh: --foxglove must be a port number in [1, 65535], got '$FOXGLOVE'" >&2; exit 2; }
  if port_busy "$FOXGLOVE"; then
    echo "run.sh: port $FOXGLOVE on 127.0.0.1 is in use (another Foxglove server?); choose a free one with --foxglove PORT" >&2
    exit 2
  fi
fi
float() { [[ "$1" == *.* ]] && echo "$1" || echo "$1.0"; }
if [[ -n "$NODES" ]]; then
  for n in ${NODES//,/ }; do
    [[ " $ALL_NODES " == *" $n "* ]] || {
      echo "run.sh: --nodes: unknown node '$n' (the nodes: ${ALL_NODES// /, })" >&2; exit 2; }
  done
  [[ -n "${NODES//,/}" ]] || { echo "run.sh: --nodes: name at least one node" >&2; exit 2; }
  [[ -z "$REPLAY" ]] || { echo "run.sh: --nodes and --replay together are not supported" >&2; exit 2; }
fi
here() {  # here NAME: the node runs on this host (--nodes names it, or --nodes was not given)
  [[ -z "$NODES" || ",$NODES," == *",$1,"* ]]
}

./setup.sh || exit 1
# shellcheck disable=SC1091
source scripts/env.sh
if [[ "${ROS_SECURITY_ENABLE:-false}" == true ]]; then
  # Every node would die creating its participant; say why once (docs/scale.md, "Who may add tasks").
  echo "run.sh: ROS_SECURITY_ENABLE=true, but the Fast DDS of the pinned ROS wheels is built without its security libraries (DDS-Security needs -DSECURITY=ON); unset it, and keep the graph on a network you trust (docs/scale.md)" >&2
  exit 2
fi
# The whole graph on this machine keeps discovery to it; a part of one (--nodes) looks for the rest
# on the subnet. Either way ROS_AUTOMATIC_DISCOVERY_RANGE and ROS_STATIC_PEERS, if set, decide.
if [[ -n "$NODES" ]]; then
  export ROS_AUTOMATIC_DISCOVERY_RANGE="${ROS_AUTOMATIC_DISCOVERY_RANGE:-SUBNET}"
else
  export ROS_AUTOMATIC_DISCOVERY_RANGE="${ROS_AUTOMATIC_DISCOVERY_RANGE:-LOCALHOST}"
fi

RUN_DIR="${RUN_DIR:-runs/$(date +%Y%m%d-%H%M%S)}"
mkdir -p "$RUN_DIR"
RUN_DIR_ABS="$(realpath "$RUN_DIR")"
echo "run.sh: logs in $RUN_DIR (ROS_DOMAIN_ID=${ROS_DOMAIN_ID:-0}, discovery $ROS_AUTOMATIC_DISCOVERY_RANGE${ROS_STATIC_PEERS:+, static peers $ROS_STATIC_PEERS})"
[[ -n "$NODES" ]] && echo "run.sh: this host runs ${NODES//,/, }; the rest of the graph runs elsewhere"
case "$INPUT" in
  depth_scan|detections) ;;
  *) echo "run.sh: --input: '$INPUT' is not one of depth_scan, detections" >&2; exit 2 ;;
esac
if [[ "$INPUT" == detections && -z "$REPLAY" ]] && here sim; then
  echo "run.sh: --input detections: the simulator publishes no /detections (its depth scan is" \
       "labelled); run the decision layer against your robot with --nodes (docs/robot.md)" >&2
  exit 2
fi
if [[ -z "$SCENARIO" && "$INPUT" == detections ]]; then
  :  # a robot of your own: its tasks come from ./errand task add
elif [[ -z "$SCENARIO" && -z "$REPLAY" && "$OFFICE" == default ]]; then
  SCENARIO="$ROOT/config/scenarios/default_three_tasks.yaml"
fi
if [[ -z "$SCENARIO" && -z "$REPLAY" && "$INPUT" != detections ]]; then
  # One generated scenario for every node of the run (the sim's world, the task queue's tasks).
  SCENARIO="$RUN_DIR_ABS/scenario.yaml"
  python -m office_sim scenario --office "$OFFICE" --seed "$([[ $SEED -ge 0 ]] && echo "$SEED" || echo 0)" \
    --out "$SCENARIO" || exit 2
fi
LIB="$ROOT/ros_ws/install/errand_ros/lib/errand_ros"

declare -A PIDS=()
declare -A CMDS=() RESPAWNS=()
# Nodes restarted when they die, like launch's respawn=True: they keep their state in files
# (the task queue its journal) or rebuild it from the latched topics (the tracker what the robot
# holds, from /robot/state), so a restart loses nothing that was accepted.
RESPAWN="observation tracker task_queue policy"
start() {  # start NAME EXECUTABLE ARGS...
  local name="$1"; shift
  CMDS[$name]="$(printf '%q ' "$@")"
  if [[ $name == rerun_web ]]; then
    "$@" >> "$RUN_DIR/$name.log" 2>&1 &
  else
    # A node starts with SIGTERM ignored until its entry point catches it (errand_ros.entry, a few
    # ms in): a stop that comes while the interpreter itself is starting is not an exit 143;
    # stop_all sends SIGTERM again until the node is gone.
    (trap '' TERM; exec "$@") >> "$RUN_DIR/$name.log" 2>&1 &
  fi
  PIDS[$name]=$!
  echo "run.sh: started $name (pid ${PIDS[$name]})"
}

ignores_term() {  # PID: the process ignores SIGTERM (bit 15 of SigIgn in /proc/PID/status)
  local mask
  mask=$(awk '/^SigIgn:/ {print $2}' "/proc/$1/status" 2>/dev/null) || return 1
  [[ -n "$mask" ]] && (( (16#$mask >> 14) & 1 ))
}

stop_all() {
  # SIGTERM (background children of a non-interactive script ignore SIGINT). In stages: the nodes,
  # then the sinks a second later (the recorder and the Rerun bridge, so they drain what the nodes
  # sent), then the Rerun web server (so the bridge can flush to it).
  local stage name deadline
  for stage in nodes recorder rerun_web; do
    local group=()
    for name in "${!PIDS[@]}"; do
      case "$stage:$name" in
        nodes:recorder|nodes:rerun|nodes:rerun_web|recorder:*|rerun_web:*) ;;
        *) group+=("$name") ;;
      esac
      [[ $stage == recorder && ( $name == recorder || $name == rerun ) ]] && group+=("$name")
      [[ $stage == rerun_web && $name == rerun_web ]] && group+=("$name")
    done
    [[ ${#group[@]} -eq 0 ]] && continue
    [[ $stage == recorder ]] && sleep 1
    # A node still starting ignores SIGTERM (see start): it gets the signal again once it catches
    # it, and only then (a second one while it exits would end it with 143).
    declare -A unheard=()
    for name in "${group[@]}"; do
      unheard[$name]=0
      ignores_term "${PIDS[$name]}" && unheard[$name]=1
      kill -TERM "${PIDS[$name]}" 2>/dev/null
    done
    deadline=$((SECONDS + 10))
    for name in "${group[@]}"; do
      while kill -0 "${PIDS[$name]}" 2>/dev/null && (( SECONDS < deadline )); do
        if ignores_term "${PIDS[$name]}"; then
          unheard[$name]=1
        elif (( unheard[$name] )); then
          kill -TERM "${PIDS[$name]}" 2>/dev/null; unheard[$name]=0
        fi
        sleep 0.05
      done
      if kill -0 "${PIDS[$name]}" 2>/dev/null; then
        echo "run.sh: $name did not stop within 10 s; killing it" >&2
        kill -KILL "${PIDS[$name]}" 2>/dev/null
      fi
    done
  done
}

# A node whose DDS teardown hangs after a clean stop is ended by its own watchdog with SIGALRM
# (status 142, errand_ros.runtime.TEARDOWN_CUT): what it keeps was written before, so it counts
# as a clean stop.
counted_rc() {  # NAME RC: the status that counts (on stdout), a note when it was cut
  if [[ $2 -eq 142 && $1 != rerun_web ]]; then
    echo "run.sh: $1 stopped cleanly; its DDS teardown hung and its watchdog ended it" >&2
    echo 0
  else
    echo "$2"
  fi
}

STATUS=0
finish() {  # collect every exit status; a non-zero one names its node
  for name in "${!PIDS[@]}"; do
    wait "${PIDS[$name]}" 2>/dev/null; local rc=$?
    rc=$(counted_rc "$name" "$rc")
    # The Rerun web server (not a ROS node) ends on SIGTERM with 143: that is its clean stop.
    [[ $name == rerun_web && ( $rc -eq 143 || $rc -eq 130 ) ]] && rc=0
    if [[ $rc -ne 0 ]]; then
      echo "run.sh: node '$name' exited with status $rc (log: $RUN_DIR/$name.log)" >&2
      tail -5 "$RUN_DIR/$name.log" >&2
      STATUS=1
    fi
  done
}

on_signal() {
  echo "run.sh: stopping every node"
  stop_all; finish
  echo "run.sh: stopped (status $STATUS)"
  exit $STATUS
}
trap on_signal INT TERM

if [[ -n "$RECORD" && -n "$REPLAY" ]]; then
  echo "run.sh: --record and --replay together are not supported yet" >&2; exit 2
fi
if [[ -n "$RECORD" ]]; then
  if [[ "$RECORD" == */* ]]; then BAG="$(realpath -m "$RECORD")"; else BAG="$ROOT/bags/$RECORD"; fi
  [[ -e "$BAG" ]] && { echo "run.sh: $BAG exists already; choose another name" >&2; exit 2; }
fi
if [[ -n "$REPLAY" ]]; then
  ./errand bag info "$REPLAY" > "$RUN_DIR/replay-bag-info.txt" 2>&1 || {
    echo "run.sh: --replay $REPLAY: the bag has problems:" >&2; cat "$RUN_DIR/replay-bag-info.txt" >&2
    grep -q "^  /" "$RUN_DIR/replay-bag-info.txt" || exit 2; }
  # Play the recorded sensing the bag holds; the downstream nodes run live.
  SENSING="/clock|/map|/office|/scan|/depth/scan|/detections|/odom|/tf|/tf_static|/ground_truth/entities|/robot/events|/observations"
  PLAYER_TOPICS=$(grep -oE "^  /[^ ]+" "$RUN_DIR/replay-bag-info.txt" | tr -d ' ' | grep -xE "$SENSING" \
                  | sed "s/.*/'&'/" | paste -sd, -)
fi

# The sim starts sim time once this host's other nodes are up (the scenario's tasks accepted at
# t = 0, a policy there to act on them): the topics it waits for, as a YAML list ("" = none).
quoted_list() { local out="" t; for t in "$@"; do out+="${out:+, }\"$t\""; done; echo "${out:-\"\"}"; }
# Command-line settings as node-specific parameter files (a bare -p rule would lose to the
# node-specific entries of config/params/*.yaml). They also record how this run was started.
NODE_SEED=$([[ $SEED -ge 0 ]] && echo "$SEED" || echo 0)
cat > "$RUN_DIR/overrides.yaml" <<YAML
sim:
  ros__parameters:
    office: "$OFFICE"
    scenario: "$SCENARIO"
    seed: $SEED
    real_time_factor: $(float "$RTF")
    duration_s: $(float "$DURATION")
    return_after_s: $(float "$RETURN_AFTER")
    wait_for_subscribers: $([[ -n "$RECORD" ]] && echo 1 || echo 0)
    wait_for_topics: [$(quoted_list ${RECORD:+/recorder/ready} $(here task_queue && echo /tasks))]
    wait_for_publishers: [$(quoted_list $(here observation && echo /observations) $(here tracker && echo /beliefs) $([[ "$POLICY" != none ]] && here policy && echo /robot/command))]
observation:
  ros__parameters:
    seed: $NODE_SEED
    input: "$INPUT"
tracker:
  ros__parameters:
    seed: $NODE_SEED
    filter_type: "$FILTER"
task_queue:
  ros__parameters:
    journal: "$RUN_DIR_ABS/tasks.jsonl"
    scenario: "$SCENARIO"
policy:
  ros__parameters:
    policy: "$POLICY"
    weights: "$WEIGHTS"
    learning: $LEARN
    smoothing: "$SMOOTHING"
    weights_out: "$RUN_DIR_ABS/weights.online.yaml"
    shaped_reward:
      file: "$SHAPED"
      scale: $(float "$SHAPED_SCALE")
    pouct:
      planning_time_s: $(float "$([[ "$POLICY" == guided ]] && echo "$GUIDED_TIME" || echo "$POUCT_TIME")")
      num_sims: $POUCT_SIMS
    rollout:
      planning_time_s: $(float "$ROLLOUT_TIME")
      num_samples: $ROLLOUT_SAMPLES
    ahead:
      enabled: $AHEAD
recorder:
  ros__parameters:
    use_sim_time: true
    bag: "${BAG:-}"
    # Start the sim only once every producer of the run is matched (nothing is missed at start).
    ready_when_matched: "/scan,/depth/scan,/odom,/tf,/ground_truth/entities,/robot/command/_action/feedback,/robot/events,/observations,/beliefs,/beliefs/smoothed,/tasks$([[ "$POLICY" != none ]] && echo ,/policy/decision)"
player:
  ros__parameters:
    bag: "$REPLAY"
    rate: $(float "$RTF")
    topics: [${PLAYER_TOPICS:-"all"}]
    # The live tracker's input: play nothing before it has subscribed.
    wait_for_topics: ["/observations"]
YAML
if [[ -n "$RECORD" ]]; then
  # Every producer holds its first message on a recorded topic until the recorder has it matched.
  cat >> "$RUN_DIR/overrides.yaml" <<YAML
/**:
  ros__parameters:
    await_subscriber: "recorder"
YAML
fi
cat >> "$RUN_DIR/overrides.yaml" <<YAML
rerun:
  ros__parameters:
    mode: "${RERUN:-save}"
    file: "${RERUN_FILE:-errand.rrd}"
    url: "rerun+http://127.0.0.1:$GRPC_PORT/proxy"
foxglove:
  ros__parameters:
    port: ${FOXGLOVE:-8765}
YAML
params() { echo --params-file "config/params/$1.yaml" --params-file "$RUN_DIR/overrides.yaml"; }

if [[ "$RERUN" == connect ]]; then
  # The web viewer and its gRPC proxy, on loopback only (never 0.0.0.0). The proxy keeps what the
  # bridge sent for viewers that connect late, up to SERVER_MEMORY (oldest dropped first); the
  # browser's viewer has its own limit (docs/bags_and_rerun.md).
  start rerun_web "$ROOT/.venv/lib/python3.12/site-packages/rerun_cli/rerun" --serve-web --bind 127.0.0.1 --web-viewer-port "$WEB_PORT" --port "$GRPC_PORT" --server-memory-limit "$SERVER_MEMORY"
  sleep 2
  echo "run.sh: Rerun web viewer: http://127.0.0.1:$WEB_PORT/?url=rerun%2Bhttp%3A%2F%2F127.0.0.1%3A$GRPC_PORT%2Fproxy"
fi

# The sinks first (the recorder, the Rerun bridge), so that they hear the nodes from the start.
if [[ -n "$RECORD" ]]; then
  start recorder "$LIB/recorder_node" --ros-args --params-file "$RUN_DIR/overrides.yaml"
  echo "run.sh: recording into $BAG"
fi
if [[ -n "$RERUN" ]]; then
  start rerun "$LIB/rerun_node" --ros-args $(params rerun)
  [[ "$RERUN" == save ]] && echo "run.sh: Rerun recording: $RERUN_FILE"
fi
if [[ -n "$REPLAY" ]]; then
  # The player's /clock (made from the bag's log times) drives sim time.
  start player "$LIB/player_node" --ros-args --params-file "$RUN_DIR/overrides.yaml"
  CLOCK_NODE=player
else
  here sim && start sim "$LIB/sim_node" --ros-args $(params sim)
  here observation && start observation "$LIB/observation_node" --ros-args $(params observation)
  CLOCK_NODE=sim
fi
here tracker && start tracker "$LIB/tracker_node" --ros-args $(params tracker)
[[ -z "$REPLAY" ]] && here task_queue && start task_queue "$LIB/task_queue_node" --ros-args $(params task_queue)
[[ -z "$REPLAY" && "$POLICY" != none ]] && here policy && start policy "$LIB/policy_node" --ros-args $(params policy)
if [[ -n "$FOXGLOVE" ]]; then
  start foxglove "$LIB/foxglove_node" --ros-args $(params foxglove)
  echo "run.sh: Foxglove: open a connection to ws://127.0.0.1:$FOXGLOVE (Foxglove WebSocket)"
fi

# Wait until some node exits. The sim exiting 0 means the duration was reached: stop the rest.
while true; do
  for name in "${!PIDS[@]}"; do
    if ! kill -0 "${PIDS[$name]}" 2>/dev/null; then
      wait "${PIDS[$name]}"; rc=$?
      rc=$(counted_rc "$name" "$rc")
      unset "PIDS[$name]"
      if [[ $name == "$CLOCK_NODE" && $rc -eq 0 ]]; then
        echo "run.sh: $name finished (duration or end of bag); stopping the other nodes"
        stop_all; finish
        echo "run.sh: done (status $STATUS)"
        exit $STATUS
      fi
      # Exit 2 is a refused configuration (a parameter out of range): a restart would be refused
      # again, so it stops the run like any other node's death.
      if [[ " $RESPAWN " == *" $name "* && $rc -ne 2 ]]; then
        RESPAWNS[$name]=$(( ${RESPAWNS[$name]:-0} + 1 ))
        echo "run.sh: node '$name' died with status $rc; respawning it (respawn ${RESPAWNS[$name]}, log: $RUN_DIR/$name.log)" >&2
        echo "run.sh: respawn ${RESPAWNS[$name]} after status $rc" >> "$RUN_DIR/$name.log"
        eval "start $name ${CMDS[$name]}"
        continue
      fi
      echo "run.sh: node '$name' died with status $rc (log: $RUN_DIR/$name.log)" >&2
      tail -5 "$RUN_DIR/$name.log" >&2
      stop_all; finish
      exit 1
    fi
  done
  sleep 0.2 &
  wait $! 2>/dev/null
done
