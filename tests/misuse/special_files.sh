#!/bin/sh
# special_files.sh BLOCKC ROOT - an output that is a FIFO or a device is
# written into, never replaced: blockc graph -o, blockc test --plot and
# blockc test --update --golden, and diff-trace --plot.  The FIFO is read
# by cat in the background and must still be a FIFO afterwards.  The
# device is a null device made in $tmp with mknod (when that is allowed:
# as root), else /dev/null itself, which only root could replace: the
# real /dev/null is never given to a blockc run as root.
. "$(dirname "$0")/lib.sh"
dt=$root/tests/difftrace

"$blockc" graph "$msd" >"$tmp/graph.dot" || bad "blockc graph"

# fifo WHAT EXPECT-STATUS COMMAND...: runs COMMAND (whose output is
# $tmp/fifo) while cat reads the FIFO into $tmp/got; the timeouts end a
# reader that nothing opens, or a writer that waits for a reader.
fifo() {
	what=$1 want=$2
	shift 2
	rm -f "$tmp/fifo" "$tmp/got"
	mkfifo "$tmp/fifo" || { bad "$what: mkfifo"; return; }
	timeout 20 cat "$tmp/fifo" >"$tmp/got" &
	reader=$!
	timeout 120 "$@" >"$tmp/stdout" 2>"$tmp/stderr"
	got=$?
	wait "$reader"
	if [ "$got" -ne "$want" ]; then
		bad "$what: exit status $got, not $want"
	elif [ ! -p "$tmp/fifo" ]; then
		bad "$what: the FIFO was replaced"
	elif [ ! -s "$tmp/got" ]; then
		bad "$what: nothing was written into the FIFO"
	else
		ok "$what: written into the FIFO, which is still one"
		return 0
	fi
	return 1
}

fifo "graph -o FIFO" 0 "$blockc" graph "$msd" -o "$tmp/fifo" &&
	check "graph -o FIFO: the graph came through" cmp -s "$tmp/got" "$tmp/graph.dot"
fifo "diff-trace --plot FIFO" 1 "$blockc" diff-trace "$dt/off.csv" \
	"$dt/golden.csv" --plot "$tmp/fifo" &&
	check "diff-trace --plot FIFO: an SVG came through" grep -q '</svg>' "$tmp/got"
fifo "test --plot FIFO" 1 "$blockc" test "$msd" --golden "$exact" \
	--atol 1e-9 --rtol 0 --plot "$tmp/fifo" -- --decimate 10 &&
	check "test --plot FIFO: an SVG came through" grep -q '</svg>' "$tmp/got"
fifo "test --update --golden FIFO" 0 "$blockc" test "$msd" --golden \
	"$tmp/fifo" --update -- --decimate 10 &&
	check "test --update --golden FIFO: the golden trace came through" \
		grep -q '^# diagram: mass_spring_damper, canonical hash' "$tmp/got"

# a device
dev=
if mknod "$tmp/null" c 1 3 2>/dev/null; then
	dev=$tmp/null
elif [ "$(id -u)" -ne 0 ] && [ -c /dev/null ]; then
	dev=/dev/null
fi
if [ -z "$dev" ]; then
	echo "skip: no null device that is safe to use"
else
	if run 0 "$blockc" graph "$msd" -o "$dev" && [ -c "$dev" ]; then
		ok "graph -o $dev: written, still a device"
	else
		bad "graph -o $dev"
	fi
	if run 0 "$blockc" test "$msd" --golden "$dev" --update -- \
	    --decimate 10 && [ -c "$dev" ]; then
		ok "test --update --golden $dev: written, still a device"
	else
		bad "test --update --golden $dev"
	fi
	if run 1 "$blockc" diff-trace "$dt/off.csv" "$dt/golden.csv" \
	    --plot "$dev" && [ -c "$dev" ]; then
		ok "diff-trace --plot $dev: written, still a device"
	else
		bad "diff-trace --plot $dev"
	fi
fi
# a link to a pipe (as /dev/stdout is, which is not used here: the code
# before this test replaced such a link, as root even in /dev)
ln -s /proc/self/fd/1 "$tmp/stdout-link"
"$blockc" graph "$msd" -o "$tmp/stdout-link" 2>"$tmp/stderr" | cat >"$tmp/piped"
if cmp -s "$tmp/piped" "$tmp/graph.dot" && [ -L "$tmp/stdout-link" ]; then
	ok "graph -o a link to standard output, a pipe: written into the pipe"
else
	bad "graph -o a link to standard output, a pipe"
fi

# a directory is not written into
mkdir "$tmp/dir"
if run 1 "$blockc" graph "$msd" -o "$tmp/dir" &&
   has "$tmp/stderr" "blockc: error: cannot write '$tmp/dir': it is a directory" &&
   [ -z "$(ls -A "$tmp/dir")" ]; then
	ok "graph -o DIRECTORY: refused"
else
	bad "graph -o DIRECTORY"
fi
ls "$tmp" | grep '\.tmp\.' && bad "temporaries left behind"
finish
