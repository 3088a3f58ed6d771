#!/bin/sh
# tables.sh - table files (the lookup blocks' file=, read by blockc at
# compile time, blockc/blocks/lookup_csv.c) under misuse: a UTF-8 byte-order
# mark, NUL bytes, files that are not regular (a FIFO, /dev/zero,
# /dev/urandom), a file over 64 MiB and one over 10^6 rows.  Each refusal
# must be quick, located, exit 1 and write nothing; the mark must be
# skipped, so that the first row stays a data row (checked on the built
# model: y(0.5) = 5 exactly, half way between 0 and 10).
#
#   tables.sh BLOCKC
set -u
blockc=$1
LC_ALL=C
export LC_ALL
tmp=$(mktemp -d "${TMPDIR:-/tmp}/blockc-tables.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 2
fail=0

# diagram NAME FILE: NAME.xml, a Clock through a linear Lookup1D whose
# table is FILE, to the Outport y; 0.5 s in one step.
diagram() {
	cat > "$1.xml" <<EOD
<diagram name="m">
  <solver method="rk4" step="0.5" stop="0.5"/>
  <block type="Clock" name="c"/>
  <block type="Lookup1D" name="f" file="$2" interp="linear"/>
  <block type="Outport" name="y"/>
  <line from="c" to="f"/>
  <line from="f" to="y"/>
</diagram>
EOD
}
# refused NAME SECONDS LINE...: blockc on NAME.xml exits 1 within SECONDS,
# writes nothing, and its stderr has every LINE
refused() {
	name=$1 limit=$2
	shift 2
	rm -rf out && mkdir out
	timeout "$((limit * 4))" "$blockc" -o out "$name.xml" > stdout.txt 2> err.txt
	st=$?
	[ "$st" = 1 ] || { echo "FAIL $name: exit $st, not 1"; sed 's/^/  | /' err.txt; fail=1; }
	[ -z "$(ls -A out)" ] || { echo "FAIL $name: wrote files"; fail=1; }
	for l in "$@"; do
		grep -qxF -- "$l" err.txt || {
			echo "FAIL $name: stderr lacks '$l'"
			sed 's/^/  | /' err.txt
			fail=1
		}
	done
}

# ---- a byte-order mark: skipped, the first row is data ----
printf '\357\273\2770,0\n1,10\n2,20\n' > bom.csv
diagram bom bom.csv
rm -rf bom.d
if "$blockc" test bom.xml --golden bom.golden.csv --update --keep bom.d -q \
	> /dev/null 2> err.txt; then
	bom.d/model --quiet --out bom.trace.csv 2> err.txt
	last=$(tail -n 1 bom.trace.csv)
	[ "$last" = "0.5,5" ] || { echo "FAIL bom: last row '$last', expected '0.5,5'"; fail=1; }
else
	echo "FAIL bom: blockc test failed"; sed 's/^/  | /' err.txt; fail=1
fi
# a header after the mark is still a header
printf '\357\273\277u,y\n0,0\n1,10\n' > bomhdr.csv
diagram bomhdr bomhdr.csv
"$blockc" -o . bomhdr.xml 2> err.txt || { echo "FAIL bomhdr"; sed 's/^/  | /' err.txt; fail=1; }

# ---- NUL bytes: refused at their line (the rest of a 4 KiB chunk used
# to vanish) ----
printf '0,0\n1,1\0\n2,2\n' > nul.csv
diagram nul nul.csv
refused nul 5 "nul.csv:2: error: NUL byte in column 4: a table file is text"
# a NUL after 5000 bytes: rows beyond it were dropped silently before
awk 'BEGIN { for (i = 0; i < 500; i++) printf "%d,%d\n", i, i }' > nul2.csv
printf '500,5\0000\n501,501\n' >> nul2.csv
diagram nul2 nul2.csv
refused nul2 5 "nul2.csv:501: error: NUL byte in column 6: a table file is text"

# ---- not regular files: refused at once, never read ----
mkfifo fifo.csv
diagram fifo fifo.csv
refused fifo 5 "fifo.csv: error: not a regular file"
diagram zero /dev/zero
refused zero 5 "/dev/zero: error: not a regular file"
diagram urandom /dev/urandom
refused urandom 5 "/dev/urandom: error: not a regular file"
diagram dir .
refused dir 5 ".: error: not a regular file"

# ---- the diagram's bounds: 64 MiB, 10^6 rows ----
head -c 67108865 /dev/zero | tr '\0' '\n' > big.csv
diagram big big.csv
refused big 5 "big.csv: error: file is more than the limit of 67108864 bytes"
awk 'BEGIN { for (i = 0; i <= 1000000; i++) print i "," i }' > rows.csv
diagram rows rows.csv
refused rows 10 "rows.csv:1000001: error: more than the limit of 1000000 rows"

[ "$fail" -eq 0 ] && echo "tables: all passed"
exit "$fail"
