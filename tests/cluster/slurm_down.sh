#!/usr/bin/env bash
# Stop the test cluster that slurm_up.sh started in STATE_DIR: every daemon by the PID that
# slurm_up.sh saved (STATE_DIR/pids/<daemon>.pid), in the reverse order of starting, SIGTERM
# first and SIGKILL after 20 s.  A PID is signalled only while it is still the process that
# was started (its command line names the daemon); no other process is ever touched.
#
#   tests/cluster/slurm_down.sh STATE_DIR
#
# Prints one line per daemon stopped; exit status 0 when none is left running.
set -uo pipefail
[ $# -eq 1 ] || { echo "usage: $0 STATE_DIR" >&2; exit 2; }
STATE=$1
[ -d "$STATE/pids" ] || exit 0
status=0
# The daemons' command names, as slurm_up.sh starts them.
declare -A COMMAND=([slurmd]=slurmd [slurmctld]=slurmctld [slurmdbd]=slurmdbd
    [mariadbd]=mariadbd [munged]=munged)
for name in slurmd slurmctld slurmdbd mariadbd munged; do
    file="$STATE/pids/$name.pid"
    [ -f "$file" ] || continue
    pid=$(cat "$file")
    # runuser (munged's parent) execs nothing: the daemon is its child; signal the pair.
    pids=("$pid")
    for child in $(pgrep -P "$pid" 2>/dev/null); do pids+=("$child"); done
    alive=()
    for p in "${pids[@]}"; do
        if [ -r "/proc/$p/cmdline" ] && tr '\0' ' ' <"/proc/$p/cmdline" | grep -q "${COMMAND[$name]}"; then
            alive+=("$p")
        fi
    done
    if [ ${#alive[@]} -eq 0 ]; then rm -f "$file"; continue; fi
    kill -TERM "${alive[@]}" 2>/dev/null
    end=$((SECONDS + 20))
    while :; do
        left=()
        for p in "${alive[@]}"; do kill -0 "$p" 2>/dev/null && left+=("$p"); done
        [ ${#left[@]} -eq 0 ] && break
        if [ $SECONDS -ge $end ]; then
            kill -KILL "${left[@]}" 2>/dev/null; sleep 0.5
            echo "slurm_down: $name (pid ${left[*]}) killed after 20 s" >&2
            break
        fi
        sleep 0.1
    done
    for p in "${alive[@]}"; do kill -0 "$p" 2>/dev/null && status=1; done
    echo "slurm_down: stopped $name (pid ${alive[*]})" >&2
    rm -f "$file"
done
# The link slurm_up.sh made at the default config path, if it still points here.
if [ "$(readlink /etc/slurm/slurm.conf 2>/dev/null)" = "$(cd "$STATE" && pwd)/slurm.conf" ]; then
    rm -f /etc/slurm/slurm.conf
fi
exit $status
