#!/usr/bin/env bash
# Bring up a single-node SLURM cluster on this machine from Debian's packages, for the tests of
# tests/test_slurm_*.py and for trying the profiles by hand.
#
#   tests/cluster/slurm_up.sh [--accounting] STATE_DIR
#   . STATE_DIR/env.sh        # SLURM_CONF: sbatch, squeue, sacct, ... find this cluster
#   tests/cluster/slurm_down.sh STATE_DIR
#
# Root, without systemd, non-interactive.  It installs slurmctld, slurmd, slurm-client and munge
# (with --accounting also slurmdbd and mariadb-server) with apt-get when they are missing, writes
# every config, key, socket, log, spool and state file into STATE_DIR, and starts munged,
# slurmctld and slurmd (with --accounting first mariadbd and slurmdbd), each in the foreground
# of its own background process, its PID in STATE_DIR/pids/<daemon>.pid.  slurm_down.sh stops
# exactly those PIDs; a daemon this script did not start is never touched.  It refuses to start
# when a SLURM daemon already listens on its ports (set SLURM_UP_PORT_BASE to move them).
#
# Exit status: 0 with the node idle; 2 where it cannot run (not root, no apt-get, a package
# that will not install), with one line on stderr saying why; 1 on any other failure, after
# stopping what it had started.
set -euo pipefail

usage() { echo "usage: $0 [--accounting] STATE_DIR" >&2; exit 2; }
ACCOUNTING=0
case "${1:-}" in --accounting) ACCOUNTING=1; shift ;; esac
[ $# -eq 1 ] || usage
STATE=$(mkdir -p "$1" && cd "$1" && pwd)
HERE=$(cd "$(dirname "$0")" && pwd)

cannot() { echo "slurm_up: cannot run here: $*" >&2; exit 2; }
[ "$(id -u)" = 0 ] || cannot "needs root (to run slurmd and the daemons' own users), running as $(id -un)"

PACKAGES=(slurmctld slurmd slurm-client munge)
[ "$ACCOUNTING" = 1 ] && PACKAGES+=(slurmdbd mariadb-server)
missing=()
for pkg in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
done
if [ ${#missing[@]} -gt 0 ]; then
    command -v apt-get >/dev/null 2>&1 || cannot "no apt-get to install ${missing[*]}"
    echo "slurm_up: installing ${missing[*]}" >&2
    # policy-rc.d keeps Debian's maintainer scripts from starting the services they install.
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq >/dev/null || cannot "apt-get update failed"
    apt-get install -y -qq --no-install-recommends "${missing[@]}" >"$STATE/apt.log" 2>&1 \
        || cannot "apt-get install ${missing[*]} failed (see $STATE/apt.log)"
fi

PORT_BASE=${SLURM_UP_PORT_BASE:-6817}
CTLD_PORT=$PORT_BASE; SLURMD_PORT=$((PORT_BASE + 1)); DBD_PORT=$((PORT_BASE + 2))
DB_PORT=$((PORT_BASE + 10))
busy=""
for port in $CTLD_PORT $SLURMD_PORT $DBD_PORT; do
    if (exec 3<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null; then busy="$busy $port"; fi
done
[ -z "$busy" ] || { echo "slurm_up: ports$busy are in use (another SLURM?); set SLURM_UP_PORT_BASE" >&2; exit 1; }

NODE=$(hostname -s)
getent hosts "$NODE" >/dev/null || cannot "the host name $NODE does not resolve (slurmd needs it)"
CPUS=$(nproc)
# RealMemory a little below the machine's, MB: slurmd refuses a node that has less than it says.
MEM_MB=$(awk '/MemTotal/ {print int($2 / 1024 * 0.9)}' /proc/meminfo)

# munged and mariadbd run as their own users and keep their files in STATE_DIR.
if ! runuser -u munge -- test -x "$STATE"; then
    echo "slurm_up: $STATE is not reachable by the munge user (a parent folder is private); use a folder under /tmp" >&2
    exit 1
fi
mkdir -p "$STATE"/{pids,log,spool,state,munge}
rm -f "$STATE"/pids/*.pid
started=()
READY=0
# On any failure (set -e exits from inside functions too), stop what this script started.
on_exit() {
    local status=$?
    if [ "$READY" != 1 ] && [ ${#started[@]} -gt 0 ]; then
        echo "slurm_up: failed; stopping what it started (logs in $STATE/log)" >&2
        "$HERE/slurm_down.sh" "$STATE" >&2 || true
    fi
    exit $status
}
trap on_exit EXIT

# Start "$@" in the background with its output in log/<name>.out and its PID in pids/<name>.pid.
start() {
    local name=$1; shift
    "$@" >"$STATE/log/$name.out" 2>&1 &
    echo $! >"$STATE/pids/$name.pid"
    started+=("$name")
}
# Wait up to $2 seconds for the command "${@:3}" to succeed; fail naming $1 with its log.
wait_until() {
    local name=$1 timeout=$2; shift 2
    local end=$((SECONDS + timeout))
    until "$@" >/dev/null 2>&1; do
        if ! kill -0 "$(cat "$STATE/pids/$name.pid")" 2>/dev/null; then
            echo "slurm_up: $name exited:" >&2; tail -n 20 "$STATE/log/$name.out" >&2
            [ -f "$STATE/log/$name.log" ] && tail -n 20 "$STATE/log/$name.log" >&2
            false
        fi
        if [ $SECONDS -ge $end ]; then
            echo "slurm_up: $name not ready after ${timeout}s" >&2; false
        fi
        sleep 0.2
    done
}

# munge: a key and a socket of this cluster's own, so that a munged already running is left be.
chown munge:munge "$STATE/munge"
chmod 700 "$STATE/munge"
if [ ! -s "$STATE/munge/munge.key" ]; then
    runuser -u munge -- mungekey --create --keyfile="$STATE/munge/munge.key"
fi
MUNGE_SOCKET="$STATE/munge/munge.socket"
start munged runuser -u munge -- /usr/sbin/munged --foreground --force \
    --socket="$MUNGE_SOCKET" --key-file="$STATE/munge/munge.key" \
    --pid-file="$STATE/munge/munged.pid" --seed-file="$STATE/munge/munged.seed" \
    --log-file="$STATE/log/munged.log"
wait_until munged 20 munge --socket="$MUNGE_SOCKET" -n

if [ "$ACCOUNTING" = 1 ]; then
    ACCOUNTING_LINES="AccountingStorageType=accounting_storage/slurmdbd
AccountingStorageHost=localhost
AccountingStoragePort=$DBD_PORT
AccountingStorageEnforce=associations
AccountingStoreFlags=job_comment
# The munge socket of connections to slurmdbd (AuthInfo covers the others only).
AccountingStoragePass=$MUNGE_SOCKET"
else
    ACCOUNTING_LINES="AccountingStorageType=accounting_storage/none"
fi

sed -e "s|@STATE@|$STATE|g" -e "s|@NODE@|$NODE|g" -e "s|@CPUS@|$CPUS|g" \
    -e "s|@MEM_MB@|$MEM_MB|g" -e "s|@CTLD_PORT@|$CTLD_PORT|g" \
    -e "s|@SLURMD_PORT@|$SLURMD_PORT|g" -e "s|@MUNGE_SOCKET@|$MUNGE_SOCKET|g" \
    "$HERE/slurm.conf.in" >"$STATE/slurm.conf"
printf '%s\n' "$ACCOUNTING_LINES" >>"$STATE/slurm.conf"
export SLURM_CONF="$STATE/slurm.conf"
# The job step of snakemake-executor-plugin-slurm-jobstep removes SLURM_CONF (with every SLURM_*
# variable it does not keep) before it calls srun, so srun inside a job finds the config only at
# the default path: /etc/slurm/slurm.conf, a link to this one while the cluster is up (made only
# where no slurm.conf is; slurm_down.sh removes it when it still points here).
ETC_CONF=/etc/slurm/slurm.conf
if [ -e "$ETC_CONF" ] || [ -L "$ETC_CONF" ]; then
    if [ "$(readlink "$ETC_CONF")" != "$SLURM_CONF" ]; then
        echo "slurm_up: $ETC_CONF exists and is not this cluster's: a SLURM is configured here already" >&2
        false
    fi
else
    mkdir -p /etc/slurm
    ln -s "$SLURM_CONF" "$ETC_CONF"
fi
cat >"$STATE/env.sh" <<ENV
# Source this to talk to the cluster in $STATE.
export SLURM_CONF="$SLURM_CONF"
ENV

if [ "$ACCOUNTING" = 1 ]; then
    mkdir -p "$STATE/mysql" "$STATE/mysql-run"
    chown mysql:mysql "$STATE/mysql" "$STATE/mysql-run"
    DB_SOCKET="$STATE/mysql-run/mysqld.sock"
    if [ ! -d "$STATE/mysql/mysql" ]; then
        mariadb-install-db --user=mysql --datadir="$STATE/mysql" --auth-root-authentication-method=socket \
            --skip-test-db >"$STATE/log/mariadb-install.out" 2>&1
    fi
    start mariadbd /usr/sbin/mariadbd --no-defaults --user=mysql --datadir="$STATE/mysql" \
        --socket="$DB_SOCKET" --port="$DB_PORT" --bind-address=127.0.0.1 \
        --pid-file="$STATE/mysql-run/mariadbd.pid" --log-error="$STATE/log/mariadbd.log" \
        --skip-log-bin
    wait_until mariadbd 60 mariadb --no-defaults --socket="$DB_SOCKET" -u root -e "select 1"
    mariadb --no-defaults --socket="$DB_SOCKET" -u root <<SQL
CREATE DATABASE IF NOT EXISTS slurm_acct_db;
CREATE USER IF NOT EXISTS 'slurm'@'127.0.0.1' IDENTIFIED BY 'arcmax-ci';
CREATE USER IF NOT EXISTS 'slurm'@'localhost' IDENTIFIED BY 'arcmax-ci';
GRANT ALL ON slurm_acct_db.* TO 'slurm'@'127.0.0.1';
GRANT ALL ON slurm_acct_db.* TO 'slurm'@'localhost';
SQL
    sed -e "s|@STATE@|$STATE|g" -e "s|@DBD_PORT@|$DBD_PORT|g" -e "s|@DB_PORT@|$DB_PORT|g" \
        -e "s|@MUNGE_SOCKET@|$MUNGE_SOCKET|g" "$HERE/slurmdbd.conf.in" >"$STATE/slurmdbd.conf"
    chmod 600 "$STATE/slurmdbd.conf"
    start slurmdbd /usr/sbin/slurmdbd -D
    wait_until slurmdbd 60 sacctmgr -n list cluster
    sacctmgr -i add cluster arcmax >/dev/null
    sacctmgr -i add account arcmax Description=tests Organization=arcmax >/dev/null
    sacctmgr -i add user root DefaultAccount=arcmax >/dev/null
fi

start slurmctld /usr/sbin/slurmctld -D -i -f "$SLURM_CONF"
wait_until slurmctld 30 scontrol ping
start slurmd /usr/sbin/slurmd -D -f "$SLURM_CONF" -N "$NODE"
node_idle() { sinfo -h -n "$NODE" -o %T | grep -qx idle; }
wait_until slurmd 60 node_idle
READY=1
echo "slurm_up: node $NODE idle ($CPUS CPUs, $MEM_MB MB); daemons: ${started[*]}; SLURM_CONF=$SLURM_CONF" >&2
