# servers.sh: sourced by tests/diff/run and scripts/bench. Starts X servers
# on free display numbers and kills exactly the ones it started (by PID) when
# the calling script exits.
#
#   start_server NAME BINARY "EXTRA ARGS"   -> sets STARTED_DISPLAY (":n") and STARTED_PID
#   server_alive PID
#   stop_server PID
#
# Display numbers are tried from a random start in 100..499 (clear of the
# :20-:39 manual range); taken ones (/tmp/.X11-unix/X<n>, /tmp/.X<n>-lock)
# are skipped and a lost race is retried on the next number. A server that
# does not answer xdpyinfo within XSERVER_WAIT seconds (default 60) fails.

# Sanitized builds (build-asan): ASan stops the server at its first report
# (leaks are not checked: a server exits through FatalError paths), UBSan
# prints a stack and goes on, with upstream xorg-server's known benign
# reports suppressed (tests/sanitize/ubsan.supp). The callers grep the logs.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=0:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:suppressions=$(cd "$(dirname "${BASH_SOURCE[0]}")/../sanitize" && pwd)/ubsan.supp}

SERVER_PIDS=()
SERVER_LOGDIR=$(mktemp -d /tmp/xservers.XXXXXX)
SERVER_KEEP_LOGS=${SERVER_KEEP_LOGS:-0}
STARTED_DISPLAY=""
STARTED_PID=""

servers_cleanup() {
  local p
  for p in "${SERVER_PIDS[@]}"; do kill "$p" 2>/dev/null || true; done
  for p in "${SERVER_PIDS[@]}"; do wait "$p" 2>/dev/null || true; done
  SERVER_PIDS=()
  if [ "$SERVER_KEEP_LOGS" = 1 ]; then
    echo "server logs kept in $SERVER_LOGDIR" >&2
  else
    rm -rf "$SERVER_LOGDIR"
  fi
}
trap servers_cleanup EXIT
trap 'exit 130' INT TERM

_drop_pid() {
  local keep=() p
  for p in "${SERVER_PIDS[@]}"; do [ "$p" = "$1" ] || keep+=("$p"); done
  SERVER_PIDS=("${keep[@]}")
}

_display_free() {
  [ ! -e "/tmp/.X11-unix/X$1" ] && [ ! -e "/tmp/.X$1-lock" ]
}

stop_server() {
  kill "$1" 2>/dev/null || true
  wait "$1" 2>/dev/null || true
  _drop_pid "$1"
}

server_alive() {
  kill -0 "$1" 2>/dev/null
}

# server_serves PID DISPLAY: the server is alive and answers a new client.
# A server without -noreset resets when its last client leaves and can drop
# a connection that arrives meanwhile, so the client is retried (for up to
# 5 s) while the process lives; a dead or hung server still fails.
server_serves() {
  local i
  for i in 1 2 3 4 5 6 7 8 9 10; do
    server_alive "$1" || return 1
    xdpyinfo -display "$2" >/dev/null 2>&1 && return 0
    sleep 0.5
  done
  return 1
}

start_server() {
  local name=$1 bin=$2 extra=$3 n tries=0 limit=$(( ${XSERVER_WAIT:-60} * 10 ))
  n=$((100 + RANDOM % 400))
  while [ $tries -lt 40 ]; do
    tries=$((tries + 1))
    n=$(( (n - 100 + 1) % 400 + 100 ))
    _display_free "$n" || continue
    local log=$SERVER_LOGDIR/$name.log
    # shellcheck disable=SC2086
    "$bin" ":$n" -screen 0 1280x1024x24 -ac $extra >"$log" 2>&1 &
    local pid=$! waited=0
    SERVER_PIDS+=("$pid")
    while [ $waited -lt "$limit" ] && server_alive "$pid"; do
      if xdpyinfo -display ":$n" >/dev/null 2>&1; then
        STARTED_DISPLAY=:$n
        STARTED_PID=$pid
        echo "started $name: $bin :$n -screen 0 1280x1024x24 -ac $extra (pid $pid)" >&2
        return 0
      fi
      sleep 0.1
      waited=$((waited + 1))
    done
    if server_alive "$pid"; then
      echo "$bin :$n did not answer within ${XSERVER_WAIT:-60} s; its log:" >&2
      tail -20 "$log" >&2
      return 1
    fi
    wait "$pid" 2>/dev/null || true
    _drop_pid "$pid"
    if grep -q "already active\|Could not create server lock file\|Cannot establish any listening sockets" "$log"; then
      continue # another process took :$n first; try the next number
    fi
    echo "$bin :$n exited at start-up; its log:" >&2
    tail -20 "$log" >&2
    return 1
  done
  echo "found no free display for $name" >&2
  return 1
}
