#!/bin/sh
# errors.sh BLOCKC DIR - DAVE-ML files blockc must refuse.
#
# Each DIR/bad/NAME.dml, given to `blockc import-dml` and to a diagram's
# DaveML block, must give exit status 1, write nothing, and report first
# the line of DIR/bad/NAME.err (file:line: error: ...; through the block,
# the same file and line).  Then files made
# here: a table of more numbers than a parameter may hold, MathML nested
# deeper than libxml2 reads, and a chain of 20 000 variableDefs (which
# must import: no recursion over the chain), and names and units that
# would break the generated code's comments.  Every file here has
# one input, x, which the diagram feeds.
set -u
blockc=$1 dir=$2
tmp=$(mktemp -d "${TMPDIR:-/tmp}/blockc-dml.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT
pass=0 fail=0
bad() { echo "FAIL $1: $2"; fail=$((fail + 1)); }

# refuse FILE.dml EXPECTED - both routes refuse it with EXPECTED first
refuse() {
	f=$1 want=$2 name=$(basename "$1" .dml)
	(cd "$(dirname "$f")" && "$blockc" import-dml "$name.dml" \
		-o "$tmp/out.xml") >"$tmp/log" 2>&1
	rc=$?
	got=$(head -n 1 "$tmp/log")
	if [ $rc -ne 1 ]; then bad "$name" "import-dml exit $rc, not 1"; return; fi
	if [ -e "$tmp/out.xml" ]; then bad "$name" "import-dml wrote output"; rm -f "$tmp/out.xml"; return; fi
	if [ "$got" != "$want" ]; then bad "$name" "import-dml said '$got', expected '$want'"; return; fi
	cat >"$tmp/d.xml" <<XML
<?xml version="1.0" encoding="UTF-8"?>
<diagram name="d">
  <block type="Inport" name="x"/>
  <block type="DaveML" name="model" file="$f"/>
  <line from="x" to="model:1"/>
</diagram>
XML
	"$blockc" "$tmp/d.xml" -o "$tmp/gen" >"$tmp/log" 2>&1
	rc=$?
	if [ $rc -ne 1 ]; then bad "$name" "DaveML block: exit $rc, not 1"; return; fi
	if [ -e "$tmp/gen" ]; then bad "$name" "DaveML block: wrote $tmp/gen"; rm -rf "$tmp/gen"; return; fi
	# the same place (a block's path there has the DaveML block's name)
	if ! head -n 1 "$tmp/log" | grep -qF "/${want%%: error:*}: error:"; then
		bad "$name" "DaveML block said '$(head -n 1 "$tmp/log")'"; return
	fi
	pass=$((pass + 1))
}

for f in "$dir"/bad/*.dml; do
	refuse "$f" "$(cat "${f%.dml}.err")"
done

head='<?xml version="1.0"?>
<DAVEfunc xmlns="http://daveml.org/2010/DAVEML">
  <variableDef name="x" varID="x" units="nd"><isInput/></variableDef>'

# a breakpoint set of 1 000 001 numbers
{ echo "$head"; printf '  <breakpointDef bpID="B"><bpVals>'
  awk 'BEGIN { for (i = 0; i <= 1000000; i++) printf "%d,", i }'
  echo '</bpVals></breakpointDef>'; echo '</DAVEfunc>'; } >"$tmp/huge.dml"
refuse "$tmp/huge.dml" "huge.dml:4: error: 'bpVals' holds more than 1000000 numbers, the limit of a parameter value"

# 300 nested applies
{ echo "$head"; echo '  <variableDef name="y" varID="y"><isOutput/><calculation><math>'
  awk 'BEGIN { for (i = 0; i < 300; i++) print "<apply><minus/>"; print "<ci>x</ci>";
               for (i = 0; i < 300; i++) print "</apply>" }'
  echo '</math></calculation></variableDef>'; echo '</DAVEfunc>'; } >"$tmp/deep.dml"
(cd "$tmp" && "$blockc" import-dml deep.dml -o "$tmp/out.xml") >"$tmp/log" 2>&1
if [ $? -eq 1 ] && grep -q 'deep.dml:[0-9]*: error: elements nested more than 256 deep' "$tmp/log" &&
   [ ! -e "$tmp/out.xml" ]; then pass=$((pass + 1)); else bad deep "$(head -n 1 "$tmp/log")"; fi

# a chain of 20 000 variables, each the one before plus 1
{ echo "$head"
  awk 'BEGIN { p = "x"; for (i = 1; i <= 20000; i++) {
        printf "  <variableDef name=\"v%d\" varID=\"v%d\"%s><calculation><math><apply><plus/><ci>%s</ci><cn>1</cn></apply></math></calculation></variableDef>\n", i, i, "", p; p = "v" i }
        print "  <variableDef name=\"y\" varID=\"y\"><isOutput/><calculation><math><ci>v20000</ci></math></calculation></variableDef>" }'
  echo '</DAVEfunc>'; } >"$tmp/chain.dml"
if "$blockc" import-dml "$tmp/chain.dml" -o "$tmp/chain.xml" >"$tmp/log" 2>&1 &&
   [ "$(grep -c '<block' "$tmp/chain.xml")" -eq 20003 ]; then pass=$((pass + 1))
else bad chain "$(head -n 3 "$tmp/log")"; fi

# units and names that would end a C comment, or hold control
# characters, in the generated code's comments (the variable's note):
# the C must still compile, with the text made harmless
printf '%s\n' "$head" '  <variableDef name="y */ int evil; /*" varID="y" units="*/ x" ><isOutput/><calculation><math><apply><times/><ci>x</ci><cn>2</cn></apply></math></calculation></variableDef>' '</DAVEfunc>' >"$tmp/units.dml"
cat >"$tmp/u.xml" <<XML
<?xml version="1.0" encoding="UTF-8"?>
<diagram name="u">
  <solver method="rk4" step="0.1" stop="1"/>
  <block type="Constant" name="c" value="1"/>
  <block type="DaveML" name="m" file="units.dml"/>
  <block type="Outport" name="o"/>
  <line from="c" to="m:x"/>
  <line from="m" to="o"/>
</diagram>
XML
mkdir "$tmp/ugen"
if "$blockc" -q "$tmp/u.xml" -o "$tmp/ugen" >"$tmp/log" 2>&1 &&
   ${CC:-cc} -fsyntax-only -Wall -Werror -I"$dir/../../runtime" "$tmp/ugen/u.c" \
	>>"$tmp/log" 2>&1 && grep -q 'int evil' "$tmp/ugen/u.c" &&
   ! grep -q '\*/ int evil' "$tmp/ugen/u.c" && ! grep -q '\*/ x' "$tmp/ugen/u.c"
then pass=$((pass + 1))
else bad units-comment "$(head -n 3 "$tmp/log")"; fi

echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
