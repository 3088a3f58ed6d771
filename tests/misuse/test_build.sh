#!/bin/sh
# test_build.sh BLOCKC ROOT - blockc test builds any model with any
# compiler command: a model named main (whose main.c the driver once
# overwrote), and a CC or --cc of more than 8 words, every word reaching
# the compiler (a wrapper logs the words it gets, then runs cc).
. "$(dirname "$0")/lib.sh"

sed 's/<diagram name="mass_spring_damper">/<diagram name="main">/' "$msd" \
	>"$tmp/main.xml"
grep -q '<diagram name="main">' "$tmp/main.xml" || bad "no model named main"
if run 0 "$blockc" test "$tmp/main.xml" --golden "$tmp/main.csv" --update -- \
    --decimate 10 &&
   run 0 "$blockc" test "$tmp/main.xml" --golden "$exact" --atol 1e-8 \
    --rtol 0 -- --decimate 10; then
	ok "a model named main builds, runs and passes"
else
	bad "a model named main"
fi
if run 0 "$blockc" test "$tmp/main.xml" --golden "$exact" --atol 1e-8 \
    --rtol 0 --target batch -- --decimate 10; then
	ok "... on the batch target too"
else
	bad "a model named main, batch target"
fi

# the wrapper runs the compiler that CC names (scripts/sanitize.sh's, with
# its flags), else cc
cat >"$tmp/cc.sh" <<EOT
#!/bin/sh
for w in "\$@"; do case \$w in -DWORD*) echo "\$w" >>"$tmp/words";; esac; done
exec ${CC:-cc} "\$@"
EOT
chmod +x "$tmp/cc.sh"
words="-DWORD1 -DWORD2 -DWORD3  -DWORD4 -DWORD5 -DWORD6 -DWORD7 -DWORD8 -DWORD9 -DWORD10 -DWORD11"
expected=$(printf -- '-DWORD%s\n' 1 2 3 4 5 6 7 8 9 10 11)
rm -f "$tmp/words"
if CC="$tmp/cc.sh $words" run 0 "$blockc" test "$msd" --golden "$exact" \
    --atol 1e-8 --rtol 0 -- --decimate 10 &&
   [ "$(cat "$tmp/words" 2>/dev/null)" = "$expected" ]; then
	ok "CC of 12 words: every word reaches the compiler"
else
	bad "CC of 12 words: the compiler got $(cat "$tmp/words" 2>/dev/null | tr '\n' ' ')"
fi
rm -f "$tmp/words"
if run 0 "$blockc" test "$msd" --golden "$exact" --cc "$tmp/cc.sh $words" \
    --atol 1e-8 --rtol 0 -- --decimate 10 &&
   [ "$(cat "$tmp/words" 2>/dev/null)" = "$expected" ]; then
	ok "--cc of 12 words: every word reaches the compiler"
else
	bad "--cc of 12 words: the compiler got $(cat "$tmp/words" 2>/dev/null | tr '\n' ' ')"
fi
if run 2 "$blockc" test "$msd" --golden "$exact" --cc "   " &&
   grep -qF "blockc test: error: --cc names no compiler" "$tmp/stderr"; then
	ok "--cc of blanks only: refused"
else
	bad "--cc of blanks only"
fi
finish
