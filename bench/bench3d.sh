# bench3d.sh: the --3d mode of scripts/bench (sourced by it; issue 8).
# Runs bench/t3d_bench on Xtitan, bench/gl_bench on the stock Xvfb with
# Mesa llvmpipe and bench/board_bench --table1, then prints the table (or,
# with --table1, one line per row) and writes the PNG plot (bench_plot).
# Uses scripts/bench's ROOT BUILD SERVER REFERENCE SERVER_ARGS
# REFERENCE_ARGS BUILD_IT TABLE1 MS BEST PLOT PROFILE.

# t3d_bench_rows T3D DISPLAY PID: t3d_bench's output, with PROFILE=1 one
# row at a time under perf record (the profiles' top symbols appended to
# the file $BENCH3D_PROFILES: this runs in a command substitution)
BENCH3D_PROFILES=""
t3d_bench_rows() {
  local t3d=$1 d=$2 pid=$3 r out all="" pf ppid
  if [ "$PROFILE" != 1 ]; then
    "$t3d" -display "$d" --ms "$MS" --best "$BEST" --server-pid "$pid"
    return
  fi
  for r in polyline aaline triangle quad sphere clear; do
    pf=$(mktemp /tmp/bench3d-perf.XXXXXX)
    perf record -F 999 -p "$pid" -o "$pf" >/dev/null 2>&1 &
    ppid=$!
    sleep 0.3
    out=$("$t3d" -display "$d" --ms "$MS" --best "$BEST" --server-pid "$pid" --rows "$r") || {
      kill -INT "$ppid" 2>/dev/null; wait "$ppid" 2>/dev/null; rm -f "$pf"; echo "$out"; return 1
    }
    kill -INT "$ppid" 2>/dev/null || true
    wait "$ppid" 2>/dev/null || true
    {
      echo "$r (Xtitan, perf record over the row: system and standalone):"
      perf report -i "$pf" --no-children --stdio 2>/dev/null |
        awk '/^ +[0-9.]+%/ { printf "    %7s  %-14s %s\n", $1, $3, $5; if (++n == 8) exit }'
    } >>"$BENCH3D_PROFILES"
    rm -f "$pf"
    if [ -z "$all" ]; then all=$out; else all+=$'\n'$(grep -v '^#' <<<"$out"); fi
  done
  echo "$all"
}

bench_3d() {
  local geometry="" # start_server's 1280x1024x24: the paper's 1M-pixel frame
  local bin=$BUILD/bench/t3d t3d gl board load out_t3d out_gl out_bb
  if [ -z "$SERVER" ]; then
    SERVER=$BUILD/ddx/Xtitan
    if [ "$BUILD_IT" = 1 ]; then
      echo "== building (scripts/build) ==" >&2
      BUILD=$BUILD "$ROOT/scripts/build" >&2 ||
        echo "scripts/bench: the build failed; benchmarking what is built" >&2
    fi
  fi
  t3d=$bin/t3d_bench gl=$bin/gl_bench board=$BUILD/bench/board_bench
  for s in "$REFERENCE" "$SERVER" "$t3d"; do
    [ -x "$s" ] || { echo "scripts/bench: $s not found or not executable" >&2; return 2; }
  done
  [ -n "$PLOT" ] || PLOT=$BUILD/bench-3d.png

  # shellcheck source=tests/diff/servers.sh
  . "$ROOT/tests/diff/servers.sh"
  export LIBGL_ALWAYS_SOFTWARE=1
  start_server xtitan "$SERVER" "$geometry $SERVER_ARGS" || return 2
  local dsrv=$STARTED_DISPLAY psrv=$STARTED_PID dref="" pref=""
  if [ -x "$gl" ]; then
    start_server xvfb "$REFERENCE" "$geometry +extension GLX $REFERENCE_ARGS" || return 2
    dref=$STARTED_DISPLAY pref=$STARTED_PID
  else
    echo "scripts/bench: no $gl (built only with dependency('gl')): mesa=-" >&2
  fi
  load=$(cut -d' ' -f1-3 /proc/loadavg)

  echo "== t3d_bench on Xtitan $dsrv ==" >&2
  if [ "$PROFILE" = 1 ] && ! command -v perf >/dev/null; then
    echo "scripts/bench: no perf: --profile ignored" >&2
    PROFILE=0
  fi
  [ "$PROFILE" != 1 ] || BENCH3D_PROFILES=$(mktemp /tmp/bench3d-prof.XXXXXX)
  out_t3d=$(t3d_bench_rows "$t3d" "$dsrv" "$psrv") || {
    echo "$out_t3d" >&2
    echo "scripts/bench: t3d_bench failed" >&2
    return 1
  }
  server_alive "$psrv" || { echo "scripts/bench: Xtitan died" >&2; return 1; }
  out_gl=""
  if [ -n "$dref" ]; then
    echo "== gl_bench on Xvfb $dref ==" >&2
    out_gl=$("$gl" -display "$dref" --ms "$MS" --best "$BEST") ||
      echo "scripts/bench: gl_bench failed: mesa=-" >&2
  fi
  out_bb=""
  if [ -x "$board" ]; then
    echo "== board_bench --table1 ==" >&2
    out_bb=$("$board" --table1 2>/dev/null) || out_bb=""
  fi
  local mp=$bin/t3d_mp_bench out_mp=""
  if [ -x "$mp" ]; then
    echo "== t3d_mp_bench (§4.7-§4.11) on Xtitan $dsrv ==" >&2
    out_mp=$("$mp" -display "$dsrv" --ms "$MS") || echo "scripts/bench: t3d_mp_bench failed" >&2
  fi
  stop_server "$psrv"
  [ -z "$pref" ] || stop_server "$pref"

  # one line per row: name system standalone model paper mesa unit bb_model
  # cpu_system cpu_standalone
  # (the t3d lines' order; mesa the faster of immediate and arrays)
  local rows
  rows=$(awk -v glout="$out_gl" -v bbout="$out_bb" '
    function field(line, key,   n, i, a, kv) {
      n = split(line, a, " ")
      for (i = 1; i <= n; i++) { split(a[i], kv, "="); if (kv[1] == key) return kv[2] }
      return ""
    }
    BEGIN {
      n = split(glout, g, "\n")
      for (i = 1; i <= n; i++) if (g[i] ~ /^gl /) {
        split(g[i], w, " "); im = field(g[i], "immediate"); ar = field(g[i], "arrays")
        mesa[w[2]] = (im + 0 > ar + 0) ? im : ar
      }
      n = split(bbout, b, "\n")
      for (i = 1; i <= n; i++) if (b[i] ~ /^table1 /) { split(b[i], w, " "); bb[w[2]] = field(b[i], "model") }
    }
    /^t3d / {
      name = $2
      printf "%s %s %s %s %s %s %s %s %s %s\n", name, field($0, "system"), field($0, "standalone"),
        field($0, "model"), field($0, "paper"), (name in mesa) ? mesa[name] : "-",
        field($0, "unit"), (name in bb) ? bb[name] : "-", field($0, "cpu_system"),
        field($0, "cpu_standalone")
    }' <<<"$out_t3d")

  if [ "$TABLE1" = 1 ]; then
    awk '{ printf "table1 %s system=%s standalone=%s model=%s paper=%s mesa=%s\n", $1, $2, $3, $4, $5, $6 }' <<<"$rows"
  else
    echo "Table 1 through TITAN-3D; load average before the run: $load; $(nproc) cores"
    grep '^#' <<<"$out_t3d" | sed 's/^# /t3d_bench: /'
    grep '^#' <<<"$out_gl" | sed 's/^# /gl_bench: /'
    echo "system: through libtitan3d (transform, light, clip, set up); standalone: prebuilt packets"
    echo "resubmitted; model: the cycle model's rate (board cycles / 40 MHz) for the standalone packets;"
    echo "paper: Table 1 standalone column; mesa: llvmpipe, the faster of immediate mode and vertex arrays;"
    echo "bb_model: bench/board_bench --table1's model on its own workload; cpu_sys, cpu_stand: the"
    echo "rates per CPU second (server's, or the busier of server and client for system): what an"
    echo "idle machine would give. Rates per second."
    printf '%-9s %11s %11s %11s %11s %11s %9s %9s %11s %11s %11s  %s\n' row system standalone model paper mesa \
      "stand/pap" "sys/mesa" bb_model cpu_sys cpu_stand unit
    awk '{
      sp = ($5 > 0) ? sprintf("%.2f", $3 / $5) : "-"
      om = ($6 != "-" && $6 > 0) ? sprintf("%.3g", $2 / $6) : "-"
      printf "%-9s %11.4g %11.4g %11.4g %11.4g %11s %9s %9s %11s %11.4g %11.4g  %s\n", $1, $2, $3, $4, $5,
        ($6 == "-") ? "-" : sprintf("%.4g", $6), sp, om, ($8 == "-") ? "-" : sprintf("%.4g", $8), $9, $10, $7
    }' <<<"$rows"
    echo "targets: standalone >= 20x paper on every row; triangle system rate ahead of mesa"
    awk '{ cpu = ($10 > 0) ? sprintf(", %.2fx per CPU second", $10 / $5) : ""
           if ($3 < 20 * $5) printf "  %s: standalone %.2fx the paper%s (target 20x: short by %.1fx)\n", $1, $3 / $5, cpu, 20 * $5 / $3
           else printf "  %s: standalone %.2fx the paper%s: met\n", $1, $3 / $5, cpu
           if ($1 == "triangle" && $6 != "-") printf "  triangle vs mesa: system %.3gx mesa, standalone %.3gx (%s)\n", $2 / $6, $3 / $6, ($2 > $6) ? "met" : "missed" }' <<<"$rows"
  fi
  # the multi-pass algorithms: frame time on the host and the cycle
  # model's for the real board, draw phases per frame; the hemi-cube
  # read-back against the paper's 64 MCells/s
  if [ -n "$out_mp" ]; then
    if [ "$TABLE1" = 1 ]; then
      grep '^mp ' <<<"$out_mp" | sed 's/^mp /multipass /'
    else
      echo
      echo "Multi-pass algorithms (§4.7-§4.11) through libtitan3d, 640x480 scenes like the demos';"
      grep '^#' <<<"$out_mp" | sed 's/^# /t3d_mp_bench: /'
      printf '%-13s %12s %12s %8s %12s %9s\n' algorithm host_ms model_ms passes pixels page_ins
      awk '/^mp / && $2 != "readback" {
        for (i = 3; i <= NF; i++) { split($i, kv, "="); v[kv[1]] = kv[2] }
        printf "%-13s %12.4g %12.4g %8.4g %12.4g %9.4g\n", $2, v["host_ms"], v["model_ms"], v["passes"], v["pixels"], v["page_ins"] }' <<<"$out_mp"
      awk '/^mp readback/ {
        for (i = 3; i <= NF; i++) { split($i, kv, "="); v[kv[1]] = kv[2] }
        printf "hemi-cube read-back: host %.4g MCells/s, model %.4g MCells/s, paper %s MCells/s (host %.3gx the paper)\n",
          v["host_mcells"], v["model_mcells"], v["paper_mcells"], v["host_mcells"] / v["paper_mcells"] }' <<<"$out_mp"
    fi
  fi
  if [ -n "$BENCH3D_PROFILES" ]; then
    if [ "$TABLE1" = 1 ]; then exec 3>&2; else exec 3>&1; fi
    { echo "server profiles (top symbols, % of Xtitan's samples):"; cat "$BENCH3D_PROFILES"; } >&3
    exec 3>&-
    rm -f "$BENCH3D_PROFILES"
  fi
  if [ -x "$bin/bench_plot" ]; then
    if "$bin/bench_plot" "$PLOT" <<<"$rows"; then
      echo "plot: $PLOT" >&2
    else
      echo "scripts/bench: bench_plot failed" >&2
    fi
  else
    echo "scripts/bench: no $bin/bench_plot (libpng): no plot" >&2
  fi
  return 0
}
