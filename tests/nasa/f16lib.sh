# f16lib.sh - sourced by the F-16 tests (f16*.sh), after they set blockc,
# root and tmp: what a user does to fly a case of diagrams/f16/cases/.
# shellcheck disable=SC2034,SC2154 # blockc, root and tmp are the caller's, cases is for it

cases=$root/diagrams/f16/cases

# f16_trim CASE: blockc trim of the F-16 with subsonic.trim and
# CASE.params into $tmp/trim.params, its report in $tmp/trim.txt; on a
# failure the report is shown and the test ends with status 1.
f16_trim() {
	"$blockc" trim "$root/diagrams/f16/f16.xml" --spec "$cases/subsonic.trim" \
		--params "$cases/$1.params" -o "$tmp/trim.params" \
		>"$tmp/trim.txt" 2>&1 || { cat "$tmp/trim.txt"; exit 1; }
}
