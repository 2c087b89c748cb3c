#!/usr/bin/env bash
# Runs a ParaView client against a pvserver of its own, on loopback:
#
#   peelaway_client_server.sh <pvserver> <server log> -- <client command>...
#
# The server listens on a free port (--server-port=0, which it prints); the
# client command gets localhost:<port> as its last argument. The server is
# stopped when the client ends, and the client's exit status is the result.
set -uo pipefail

server="$1" log="$2"
shift 2
[ "${1:-}" = "--" ] && shift

"$server" --server-port=0 > "$log" 2>&1 &
pid=$!
port=
for _ in $(seq 300); do
  port="$(sed -n 's/.*Accepting connection(s): .*:\([0-9][0-9]*\).*/\1/p' "$log" | head -n 1)"
  [ -n "$port" ] && break
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.2
done
if [ -z "$port" ]; then
  echo "peelaway_client_server.sh: pvserver did not start listening:" >&2
  cat "$log" >&2
  kill "$pid" 2>/dev/null
  exit 1
fi
"$@" "localhost:$port"
status=$?
kill "$pid" 2>/dev/null
wait "$pid" 2>/dev/null
exit "$status"
