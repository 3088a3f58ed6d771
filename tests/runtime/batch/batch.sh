#!/bin/sh
# batch.sh - the batch driver (runtime/batch.c) run for real on the
# oscillator: every instance's final outputs and trace against the
# single-process program, text for text (brt_dtoa, so bit for bit), the
# ways of giving each instance its parameters, threads, statistics, the
# GPU path (on a fake GPU that runs the CPU code) and bad command lines.
#
#   sh batch.sh <osc> <osc batch> <osc fake-GPU batch> <scratch directory>
set -u
osc=$1
batch=$2
gpu=$3
mkdir -p "$4" && cd "$4" || exit 1
fail=0
nl='
'

# expect STATUS CMD...: runs CMD, stdout to out.txt, stderr to err.txt
expect() {
	want=$1
	shift
	"$@" > out.txt 2> err.txt
	got=$?
	if [ "$got" != "$want" ]; then
		echo "FAIL: '$*' exited $got, expected $want"
		sed 's/^/  | /' err.txt | head -20
		fail=1
	fi
}
# has FILE TEXT: FILE holds the fixed string TEXT
has() {
	grep -qF -- "$2" "$1" || {
		echo "FAIL: $1 lacks '$2'"
		sed 's/^/  | /' "$1" | head -20
		fail=1
	}
}
empty() {
	[ ! -s "$1" ] || { echo "FAIL: $1 is not empty"; sed 's/^/  | /' "$1"; fail=1; }
}
same() {
	[ "$1" = "$2" ] || { echo "FAIL: $3: got '$1', expected '$2'"; fail=1; }
}
# column FILE N: field N of every data row, space-separated
column() {
	awk -F, -v n="$2" 'NR > 1 { printf "%s%s", sep, $n; sep = " " }' "$1"
}
# field FILE INSTANCE N: field N of the row of INSTANCE
field() {
	awk -F, -v k="$2" -v n="$3" 'NR > 1 && $1 == k { print $n }' "$1"
}
# outputs FILE INSTANCE NPARAM: the output columns of INSTANCE's row
outputs() {
	awk -F, -v k="$2" -v np="$3" 'NR > 1 && $1 == k {
		s = ""; for (i = np + 2; i <= NF; i++) s = s (s == "" ? "" : ",") $i
		print s }' "$1"
}
# single ARGS...: the single process's last row without its time
single() {
	"$osc" --quiet --out single.csv "$@" || { echo "FAIL: $osc $*"; fail=1; }
	tail -1 single.csv | cut -d, -f2-
}
# against FILE NPARAM INSTANCE ARGS...: INSTANCE's outputs in FILE equal
# those of the single process run with ARGS
against() {
	f=$1 np=$2 k=$3
	shift 3
	same "$(outputs "$f" "$k" "$np")" "$(single "$@")" "$f instance $k ($*)"
}

hdr="pos,state[1],state[2],area,uin,din[1],din[2]"

# ---- one instance, --param as every instance's default ----
expect 0 "$batch" --quiet
same "$(cat out.txt)" "instance,$hdr${nl}0,$(single)" "default instance"
empty err.txt
expect 0 "$batch" --param w=2 --param "x0=[0.5 1]" --instances 3 --out pd.csv
empty out.txt
has err.txt "osc: 3 instances, 500 steps of 0.01 (rk4) in "
same "$(head -1 pd.csv)" "instance,$hdr" "header without parameters"
for k in 0 1 2; do
	against pd.csv 0 $k --param w=2 --param "x0=[0.5 1]"
done

# ---- --sweep: the values, and each instance against the single process ----
expect 0 "$batch" --sweep w=1:3:5 --out sweep.csv
same "$(head -1 sweep.csv)" "instance,w,$hdr" "sweep header"
same "$(column sweep.csv 1)" "0 1 2 3 4" "instance column"
same "$(column sweep.csv 2)" "1 1.5 2 2.5 3" "sweep values"
for k in 0 1 2 3 4; do
	against sweep.csv 1 $k --param "w=$(field sweep.csv $k 2)"
done
# two sweeps: the product, the first slowest; values that are not short
# in decimal; another method; a last short step
args="--solver heun --step 0.03 --stop 2"
expect 0 "$batch" --sweep w=0.5:2.5:7 --sweep x0[2]=-1:0.3:3 $args --out sw2.csv
same "$(head -1 sw2.csv)" "instance,w,x0[2],$hdr" "two sweeps' header"
same "$(column sw2.csv 2 | cut -d' ' -f1-4)" \
     "0.5 0.5 0.5 0.8333333333333333" "first sweep slowest"
same "$(column sw2.csv 3 | cut -d' ' -f1-4)" \
     "-1 -0.35 0.3 -1" "second sweep fastest"
same "$(field sw2.csv 20 2)" "2.5" "last point of a sweep is HI"
for k in 0 4 11 20; do
	against sw2.csv 2 $k $args --param "w=$(field sw2.csv $k 2)" \
		--param "x0=[1 $(field sw2.csv $k 3)]"
done
expect 0 "$batch" --sweep tkick=0.25:0.25:1 --quiet
same "$(column out.txt 2)" "0.25" "a sweep of one point"

# ---- --params: an ignored instance column, blanks, CRLF, a blank line ----
printf 'instance, zeta ,x0[1]\r\n7,0.3,2\r\n\r\n9, 0.05 ,-1.5e0\r\n' > p.csv
expect 0 "$batch" --params p.csv --out pr.csv --quiet
same "$(head -1 pr.csv)" "instance,zeta,x0[1],$hdr" "--params header"
same "$(column pr.csv 2)" "0.3 0.05" "zeta"
same "$(column pr.csv 3)" "2 -1.5" "x0[1]"
for k in 0 1; do
	against pr.csv 2 $k --param "zeta=$(field pr.csv $k 2)" \
		--param "x0=[$(field pr.csv $k 3) 0]"
done
# --random fills further parameters
expect 0 "$batch" --params p.csv --random kick=-1:1 --seed 5 --out prr.csv
same "$(head -1 prr.csv)" "instance,zeta,x0[1],kick,$hdr" "--params + --random"
against prr.csv 3 1 --param "zeta=$(field prr.csv 1 2)" \
	--param "x0=[$(field prr.csv 1 3) 0]" --param "kick=$(field prr.csv 1 4)"

# ---- --random: reproducible, documented, seed-dependent ----
expect 0 "$batch" --random w=1:2 --random zeta=0:0.5 --instances 100 --seed 7 --out r1.csv
expect 0 "$batch" --random w=1:2 --random zeta=0:0.5 --instances 100 --seed 7 --out r2.csv
cmp -s r1.csv r2.csv || { echo "FAIL: the same seed gave different files"; fail=1; }
expect 0 "$batch" --random w=1:2 --random zeta=0:0.5 --instances 100 --seed 8 --out r3.csv
cmp -s r1.csv r3.csv && { echo "FAIL: seeds 7 and 8 gave the same file"; fail=1; }
# xoshiro256** seeded by splitmix64(7), worked out independently
same "$(column r1.csv 2 | cut -d' ' -f1-3)" \
     "1.7005764821796896 1.83962746187642 1.9908602788330683" "draws of w"
same "$(column r1.csv 3 | cut -d' ' -f1-3)" \
     "0.13937561473689214 0.49054886250746754 0.436386969372566" "draws of zeta"
bad=$(awk -F, 'NR > 1 && ($2 < 1 || $2 >= 2 || $3 < 0 || $3 >= 0.5)' r1.csv)
same "$bad" "" "draws out of range"
expect 0 "$batch" --random w=1:2 --random zeta=0:0.5 --instances 10 --seed 7 --out r10.csv
same "$(cat r10.csv)" "$(head -11 r1.csv)" "the first 10 of 100"
against r1.csv 2 57 --param "w=$(field r1.csv 57 2)" --param "zeta=$(field r1.csv 57 3)"

# ---- --threads: the same files on 1 and 2 threads (300: several chunks) ----
targs="--random w=1:2 --random zeta=0:0.5 --instances 300 --seed 3 --trace 299,0,150"
expect 0 "$batch" $targs --threads 1 --out t1.csv --trace-out tt1.csv
has err.txt "instance-steps/s on 1 CPU threads"
expect 0 "$batch" $targs --threads 2 --out t2.csv --trace-out tt2.csv
# the line the benchmarks read
re='^osc: 300 instances, 500 steps of 0\.01 \(rk4\) in [0-9]+\.[0-9]{6} s: '
re="$re"'[0-9.e+]+ instance-steps/s on [12] CPU threads$'
if ! grep -qE "$re" err.txt; then
	echo "FAIL: summary line"; sed 's/^/  | /' err.txt; fail=1
fi
cmp -s t1.csv t2.csv || { echo "FAIL: --threads 1 and 2 differ"; fail=1; }
cmp -s tt1.csv tt2.csv || { echo "FAIL: --threads 1 and 2 traces differ"; fail=1; }

# ---- --trace: the single process's trace, row for row ----
targs="--sweep w=1:3:5 --stop 1 --step 0.03 --decimate 7"
expect 0 "$batch" $targs --trace 3,0 --trace-out tr.csv --out trf.csv
i3=$(echo "$hdr" | sed 's/\([^,]*\)/3:\1/g')
i0=$(echo "$hdr" | sed 's/\([^,]*\)/0:\1/g')
same "$(head -1 tr.csv)" "time,$i3,$i0" "trace header"
"$osc" $(echo "$targs" | cut -d' ' -f3-) --param "w=$(field trf.csv 3 2)" --quiet --out s3.csv
"$osc" $(echo "$targs" | cut -d' ' -f3-) --param "w=$(field trf.csv 0 2)" --quiet --out s0.csv
same "$(tail -n +2 tr.csv | cut -d, -f1-8)" "$(tail -n +2 s3.csv)" "trace of instance 3"
same "$(tail -n +2 tr.csv | cut -d, -f1,9-15)" "$(tail -n +2 s0.csv)" "trace of instance 0"
same "$(wc -l < tr.csv)" "$(wc -l < s3.csv)" "trace rows"
same "$(tail -1 tr.csv | cut -d, -f2-8)" "$(outputs trf.csv 3 1)" "last trace row"
for d in 1 2 3 4 5 34 35 100; do   # 34 steps: every row count there is
	"$batch" --stop 1 --step 0.03 --decimate $d --trace 0 --trace-out td.csv --quiet --out /dev/null
	"$osc" --stop 1 --step 0.03 --decimate $d --quiet --out sd.csv
	same "$(tail -n +2 td.csv)" "$(tail -n +2 sd.csv)" "trace with --decimate $d"
done
expect 0 "$batch" --stop 0 --trace 0 --trace-out t0.csv --quiet
same "$(tail -n +2 t0.csv)" "0,1,1,0,0,0,0,0" "trace of --stop 0"

# ---- --stats ----
expect 0 "$batch" --sweep "x0[1]=0:2:3" --stop 0 --stats
same "$(grep '^pos ' err.txt | tr -s ' ')" "pos 0 1 2" "stats of pos"
same "$(grep '^state\[2\] ' err.txt | tr -s ' ')" "state[2] 0 0 0" "stats of state[2]"
has err.txt "column"
expect 0 "$batch" --sweep "x0[1]=0:2:3" --stop 0 --stats-out st.txt --quiet
empty err.txt
same "$(grep '^pos ' st.txt | tr -s ' ')" "pos 0 1 2" "--stats-out"

# ---- the help ----
expect 0 "$batch" --help
has out.txt "usage: osc [options]"
has out.txt "--sweep NAME=LO:HI:N"
has out.txt "x0 = [1 0]"
empty err.txt

# ---- bad command lines exit 2, with a message and nothing on stdout ----
# usage STDERR-TEXT ARGS...
usage() {
	msg=$1
	shift
	expect 2 "$batch" "$@"
	has err.txt "$msg"
	empty out.txt
}
printf 'zeta,nope\n0.1,2\n' > bad1.csv
usage "bad1.csv:1: error: column 'nope': no tunable parameter 'nope'" --params bad1.csv
has err.txt "osc: note: the parameter columns are: w, zeta, x0[1], x0[2], tkick, kick, cap"
printf 'x0\n1\n' > bad2.csv
usage "bad2.csv:1: error: column 'x0': 'x0' has 2 elements: name one, x0[1] to x0[2]" --params bad2.csv
printf 'w,w\n1,2\n' > bad3.csv
usage "bad3.csv:1: error: column 'w' appears twice (columns 1 and 2)" --params bad3.csv
printf 'w,zeta\n1,2\nabc,1\n1\nnan,2\n' > bad4.csv
usage "bad4.csv:3: error: column 1 ('w') is not a number" --params bad4.csv
has err.txt "bad4.csv:4: error: 1 fields, expected 2 as in the header"
has err.txt "bad4.csv:5: error: column 1 ('w') is not a number"
printf 'w\n' > bad5.csv
usage "bad5.csv: error: no data rows after the header" --params bad5.csv
usage "osc: error: --sweep: no tunable parameter 'nope'" --sweep nope=1:2:3
usage "osc: error: --sweep: 'x0' has 2 elements" --sweep x0=1:2:3
usage "osc: error: --sweep: 'x0[3]': 'x0' has 2 elements" --sweep "x0[3]=1:2:3"
usage "osc: error: --sweep: 'w' is a scalar: name it 'w', not 'w[1]'" --sweep "w[1]=1:2:3"
usage "osc: error: --sweep: expected NAME=LO:HI:N" --sweep w=1:2
usage "osc: error: --sweep w=1:2:0: N must be >= 1" --sweep w=1:2:0
usage "osc: error: --random w=2:1: LO must not exceed HI" --random w=2:1 --instances 2
usage "osc: error: the number of instances comes from one of --params (its rows), --sweep (their product) and --instances; got --sweep and --instances" \
	--sweep w=1:3:5 --instances 5
usage "got --params and --sweep" --params p.csv --sweep w=1:3:5
usage "osc: error: --random needs the number of instances" --random w=1:2
usage "osc: error: parameter column 'w' is set twice (--sweep and --random)" \
	--sweep w=1:2:3 --random w=0:1
usage "osc: error: --input: a batch has no inputs" --input in.csv
usage "osc: error: --interp: a batch has no inputs" --interp hold
usage "osc: error: the cvode solver does not run in a batch" --solver cvode
usage "osc: error: --rtol: the cvode solver does not run in a batch" --rtol 1e-3
usage "osc: error: --realtime does not run in a batch" --realtime
usage "osc: error: --format: a batch writes CSV only (--out, --trace-out)" --format mat
usage "osc: error: --signals: a batch writes every output" --signals pos
usage "osc: error: --trace needs --trace-out FILE" --trace 0
usage "osc: error: --trace-out needs --trace LIST" --trace-out t.csv
usage "osc: error: --trace: there is no instance 5; there are 3, from 0 to 2" \
	--instances 3 --trace 5 --trace-out t.csv
usage "osc: error: --trace: instance 1 is listed twice" --instances 3 --trace 1,0,1 --trace-out t.csv
usage "osc: error: --trace: '1x' is not an instance number" --instances 3 --trace 1x --trace-out t.csv
usage "osc: error: --check compares the GPU with the CPU; this is a CPU build" --check 3
usage "osc: error: --instances: expected a whole number >= 1, not '0'" --instances 0
usage "osc: error: --instances: expected a whole number >= 1, not '-3'" --instances -3
usage "osc: error: --threads: expected a whole number >= 1, not '0'" --threads 0
usage "osc: error: --seed: expected a whole number" --seed 18446744073709551616
usage "osc: error: --step: must be > 0, not 0" --step 0
usage "osc: error: --instances: missing N" --instances
usage "osc: error: --cpu takes no value" --cpu=1
usage "osc: error: --out and --trace-out both name 'a.csv'" --out a.csv --trace 0 --trace-out a.csv
usage "only one of --out (by default), --trace-out and --stats-out can go to standard output" \
	--trace 0 --trace-out -
usage "osc: error: unknown option '--nope'" --nope
usage "osc: error: unexpected argument 'extra'" extra
# every error, not just the first
usage "osc: error: --param: no tunable parameter 'q'" --sweep nope=1:2:3 --param q=1
has err.txt "osc: error: --sweep: no tunable parameter 'nope'"

# ---- failures at run time exit 1 ----
expect 1 "$batch" --params no-such.csv
has err.txt "osc: error: cannot open --params 'no-such.csv': No such file or directory"
if [ -w /dev/full ]; then
	expect 1 "$batch" --instances 3 --out /dev/full
	has err.txt "osc: error: cannot write outputs '/dev/full': No space left on device"
	expect 1 "$batch" --instances 3 --trace 1 --trace-out /dev/full --out /dev/null
	has err.txt "osc: error: cannot write trace '/dev/full': No space left on device"
fi
expect 1 "$batch" --out no-such-dir/x.csv
has err.txt "osc: error: cannot create outputs 'no-such-dir/x.csv'"

# whole rows, whatever stops the writing (runtime/trace.c): a closed pipe
# is an error with a message (SIGPIPE used to kill the batch unreported)
{ "$batch" --instances 100000 --out - 2> err.txt; echo $? > status.txt; } | head -n 1 > out.txt
same "$(cat status.txt)" 1 "--out - | head -1"
has err.txt "osc: error: writing the outputs to stdout: Broken pipe"
has err.txt " whole lines of the outputs reached stdout, no part of a line after them"
# a full disk part way (a 64 KiB tmpfs, as root): cut back to a whole row
if [ "$(id -u)" = 0 ] && mkdir -p disk && mount -t tmpfs -o size=64k tmpfs disk 2>/dev/null; then
	expect 1 "$batch" --instances 2000 --out disk/o.csv
	has err.txt "osc: error: cannot write outputs 'disk/o.csv': No space left on device"
	same "$(tail -c 1 disk/o.csv | od -An -c | tr -d ' ')" '\n' "the full disk's last byte"
	same "$(awk -F, 'NR == 1 { n = NF } NF != n { bad++ } END { print bad + 0 }' disk/o.csv)" 0 \
		"rows of the full disk's file with the header's field count"
	umount disk
else
	echo "note: no tmpfs (not root?): the part-way full disk is not tested"
fi
# SIGTERM during the run: the instances that finished are written, whole
# rows, and the status says the signal (a signal used to lose them all)
rm -f pid.txt
( while [ ! -s pid.txt ]; do sleep 0.05; done; sleep 0.5; kill -TERM "$(cat pid.txt)" ) &
killer=$!
sh -c 'echo $$ > pid.txt; exec "$@"' sh "$batch" --threads 1 --instances 20000 \
	--stop 100 --out sig.csv > out.txt 2> err.txt
got=$?
wait "$killer"
same "$got" 143 "SIGTERM during a batch run"
has err.txt "osc: interrupted: "
has err.txt " of 20000 instances finished; the outputs list those"
nk=$(sed -n 's/.*interrupted: \([0-9]*\) of.*/\1/p' err.txt)
same "$(($(wc -l < sig.csv) - 1))" "$nk" "rows of the interrupted outputs"
[ "${nk:-0}" -gt 0 ] && [ "$nk" -lt 20000 ] || { echo "FAIL: $nk instances finished"; fail=1; }
# each finished instance's row is the one a whole run gives
k=$(sed -n 2p sig.csv | cut -d, -f1)
expect 0 "$batch" --instances 1 --stop 100 --out one.csv
same "$(sed -n 2p one.csv | cut -d, -f2-)" "$(sed -n 2p sig.csv | cut -d, -f2-)" "instance $k's row"
# an absurd instance count fails at once, before any loop over them
expect 1 timeout 10 "$batch" --instances 9223372036854775807
has err.txt "osc: error: 9223372036854775807 instances need at least "
has err.txt "more than this machine's memory"
# a --params file with a byte-order mark: the header is read as such
printf '\357\273\277w\n2\n' > bom.csv
expect 0 "$batch" --params bom.csv --out bom.out.csv
same "$(sed -n 1p bom.out.csv | cut -d, -f1,2)" "instance,w" "--params with a byte-order mark"

# ---- the GPU path, on a fake GPU that runs the CPU code ----
expect 0 "$gpu" --sweep w=1:3:5 --out g.csv
has err.txt "osc: 5 instances, 500 steps of 0.01 (rk4) in "
has err.txt " instance-steps/s on the GPU"
cmp -s g.csv sweep.csv || { echo "FAIL: the fake GPU's outputs differ"; fail=1; }
expect 0 "$gpu" --sweep w=1:3:5 --out g.csv --cpu
has err.txt "instance-steps/s on 1 CPU threads"
expect 0 "$gpu" --sweep w=1:3:5 --check 3 --trace 4,1 --trace-out gt.csv --out g.csv
has err.txt "osc: check: the first 3 instances (1 traced) on the CPU against the GPU: largest difference 0, relative 0"
[ "$(tail -1 err.txt | cut -d' ' -f1-3)" = "osc: 5 instances," ] ||
	{ echo "FAIL: the summary is not the last line"; fail=1; }
expect 0 "$gpu" --sweep w=1:3:5 --check 100 --quiet --out g.csv
empty err.txt
expect 1 env OSC_FAKEGPU_ERROR=1e-6 "$gpu" --sweep w=1:3:5 --check 3 --out g.csv
has err.txt "osc: error: --check: the final 'pos' of instance 0 differs between the GPU and the CPU by "
expect 0 env OSC_FAKEGPU_ERROR=1e-6 "$gpu" --sweep w=1:3:5 --check 3 --check-tol 1e-5 --out g.csv
has err.txt "(column pos, instance 0)"
expect 1 env OSC_FAKEGPU_FAIL=1 "$gpu" --instances 4 --out g.csv
has err.txt "osc: error: the GPU run failed: no GPU: no CUDA-capable device is detected (a fake)"
has err.txt "osc: note: --cpu runs the instances on the CPU"
expect 0 env OSC_FAKEGPU_FAIL=1 "$gpu" --instances 4 --out g.csv --cpu
expect 2 "$gpu" --check 3 --cpu
has err.txt "osc: error: --check compares the GPU with the CPU; not with --cpu"

[ "$fail" -eq 0 ] && echo "batch: all passed"
exit "$fail"
