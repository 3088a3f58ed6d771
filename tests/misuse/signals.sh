#!/bin/sh
# signals.sh BLOCKC ROOT - SIGINT, SIGTERM or SIGHUP to blockc test while
# the model runs: the model is killed (not left running, writing its
# trace), the temporary build directory (under $TMPDIR) is removed, a
# message names the signal, and blockc ends with status 128 + the
# signal's number.  With --keep, the directory is kept.  env
# --default-signal undoes the SIG_IGN that a shell gives the SIGINT of a
# background job (blockc keeps a signal ignored that was ignored when it
# started, as nohup expects).
. "$(dirname "$0")/lib.sh"
mkdir "$tmp/t"

# the pid of the process running executable $1, if any
pid_of() {
	for p in /proc/[0-9]*; do
		[ "$(readlink "$p/exe" 2>/dev/null)" = "$1" ] && echo "${p#/proc/}" &&
			return 0
	done
	return 1
}

# the pids of the children of process $1
children_of() {
	for p in /proc/[0-9]*; do
		set -- "$1" $(sed 's/^.*) //' "$p/stat" 2>/dev/null)
		[ "${3:-}" = "$1" ] && echo "${p#/proc/}"
		set -- "$1"
	done
}

# interrupt SIG NUMBER [KEEP-DIR]
interrupt() {
	sig=$1 num=$2 keep=${3:-}
	set -- "$blockc" test "$msd" --golden "$tmp/g.csv" --update
	[ -n "$keep" ] && set -- "$@" --keep "$keep"
	TMPDIR=$tmp/t env --default-signal=INT,TERM,HUP "$@" -- --stop 100000 \
		--realtime >"$tmp/stdout" 2>"$tmp/stderr" &
	bpid=$!
	dir= mpid= i=0
	while [ $i -lt 300 ] && [ -z "$mpid" ]; do
		for d in ${keep:-"$tmp"/t/blockc-test.*}; do
			[ -s "$d/trace.csv" ] && dir=$d && mpid=$(pid_of "$d/model")
		done
		[ -z "$mpid" ] && sleep 0.1
		i=$((i + 1))
	done
	if [ -z "$mpid" ]; then
		bad "SIG$sig: the model never ran in a build directory under \$TMPDIR"
		for c in $(children_of "$bpid"); do kill -KILL "$c"; done
		kill -KILL "$bpid" 2>/dev/null
		wait "$bpid"
		return
	fi
	kill -"$sig" "$bpid"
	wait "$bpid"
	rc=$?
	i=0
	while [ $i -lt 50 ] && [ -e "/proc/$mpid" ]; do sleep 0.1; i=$((i + 1)); done
	if [ -e "/proc/$mpid" ]; then
		bad "SIG$sig: the model (pid $mpid) still runs after blockc ended"
		kill -KILL "$mpid"
	elif [ "$rc" -ne $((128 + num)) ]; then
		bad "SIG$sig: exit status $rc, not $((128 + num))"
	elif ! grep -q "^blockc test: error: stopped by SIG$sig" "$tmp/stderr"; then
		bad "SIG$sig: no message"
	elif [ -z "$keep" ] && [ -e "$dir" ]; then
		bad "SIG$sig: $dir is left behind"
	elif [ -n "$keep" ] && [ ! -s "$keep/trace.csv" ]; then
		bad "SIG$sig: the --keep directory was not kept"
	elif [ -e "$tmp/g.csv" ]; then
		bad "SIG$sig: a golden file was written"
	else
		ok "SIG$sig${keep:+ with --keep}: the model killed, $( [ -n "$keep" ] &&
		    echo "the directory kept" || echo "the directory removed"), status $rc"
	fi
}
interrupt INT 2
interrupt TERM 15
interrupt HUP 1
interrupt TERM 15 "$tmp/kept"
check "nothing left under \$TMPDIR" [ -z "$(ls -A "$tmp/t")" ]
finish
