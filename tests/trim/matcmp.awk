# matcmp.awk - compares a matrix CSV that blockc linearize wrote with an
# expected one, entry by entry, matched by row and column name (so the
# expected file may list them in any order):
#
#   awk -v tol=1e-9 -f matcmp.awk EXPECTED.csv GOT.csv
#
# Every entry of each file must be in the other and |got - expected| <=
# tol.  With -v modes=1 the files are modes.csv (real,imag,damping,
# natural_frequency): each expected eigenvalue is matched with the
# nearest one not yet matched, and all four columns compared.  Exits 0
# when they agree, 1 after printing each difference.
BEGIN { FS = ","; bad = 0 }
FNR == 1 { file++; for (j = 2; j <= NF; j++) col[file, j] = $j; next }
!modes {
	for (j = 2; j <= NF; j++) {
		key = $1 SUBSEP col[file, j]
		if (file == 1) { want[key] = $j + 0; nwant++ }
		else { got[key] = $j + 0; ngot++ }
	}
	next
}
{
	n[file]++
	for (j = 1; j <= 4; j++) ev[file, n[file], j] = $j + 0
}
function abs(v) { return v < 0 ? -v : v }
END {
	if (!modes) {
		for (k in want) {
			split(k, rc, SUBSEP)
			if (!(k in got)) { printf "missing %s,%s\n", rc[1], rc[2]; bad++ }
			else if (abs(got[k] - want[k]) > tol) {
				printf "%s,%s: got %.17g, expected %.17g (tolerance %g)\n",
				       rc[1], rc[2], got[k], want[k], tol
				bad++
			}
		}
		for (k in got)
			if (!(k in want)) {
				split(k, rc, SUBSEP)
				printf "unexpected %s,%s\n", rc[1], rc[2]; bad++
			}
	} else {
		if (n[1] != n[2]) { printf "%d eigenvalues, expected %d\n", n[2], n[1]; bad++ }
		for (i = 1; i <= n[1]; i++) {
			best = 0
			for (k = 1; k <= n[2]; k++) {
				if (used[k]) continue
				d = abs(ev[2, k, 1] - ev[1, i, 1]) + abs(ev[2, k, 2] - ev[1, i, 2])
				if (!best || d < bestd) { best = k; bestd = d }
			}
			if (!best) { printf "no eigenvalue for %g%+gi\n", ev[1, i, 1], ev[1, i, 2]; bad++; continue }
			used[best] = 1
			for (j = 1; j <= 4; j++)
				if (abs(ev[2, best, j] - ev[1, i, j]) > tol) {
					printf "eigenvalue %g%+gi: column %d got %.17g, expected %.17g (tolerance %g)\n",
					       ev[1, i, 1], ev[1, i, 2], j, ev[2, best, j], ev[1, i, j], tol
					bad++
				}
		}
	}
	exit bad ? 1 : 0
}
