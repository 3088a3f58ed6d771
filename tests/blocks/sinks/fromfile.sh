#!/bin/sh
# fromfile.sh FROMWS - fromws.xml's FromFile blocks give their
# FromWorkspace twins' values bit for bit: ffvec (fromws_vec.csv, a
# header row) is vec with its g = 2, ffjump (fromws_jump.csv, a comment
# and a blank line) is lin; columns 9, 10 and 11 of the trace against
# 4, 5 and 2, as printed.
set -u
"$1" --quiet | awk -F, '
	NR == 1 && ($9 != "ffvec_out[1]" || $10 != "ffvec_out[2]" || $11 != "ffjump_out") { bad = 1 }
	NR > 1 && ($4 != $9 || $5 != $10 || $2 != $11) { bad = 1 }
	END {
		if (bad) { print "FAIL: a FromFile differs from its FromWorkspace"; exit 1 }
		print "ok: ffvec == vec, ffjump == lin on " NR - 1 " rows, bit for bit"
	}'
