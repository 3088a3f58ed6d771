#!/bin/sh
# outdir.sh BLOCKC ROOT - blockc -o DIR makes DIR when it is missing, as
# mkdir -p does (each directory made gets 0777 less the umask), once the
# diagram has compiled: a diagram with errors makes no directory.  A
# path through a regular file is refused before anything is read, with
# the file named, exit status 2.
. "$(dirname "$0")/lib.sh"
bad_xml=$root/tests/diagnostics/duplicate-block-name.xml

if (umask 022 && run 0 "$blockc" "$msd" -o "$tmp/a/b/c") &&
   [ -f "$tmp/a/b/c/mass_spring_damper.c" ] &&
   [ "$(stat -c %a "$tmp/a" "$tmp/a/b" "$tmp/a/b/c" | sort -u)" = 755 ]; then
	ok "-o a/b/c: made, 0755 under umask 022"
else
	bad "-o a/b/c"
fi
if (umask 077 && run 0 "$blockc" "$msd" -o "$tmp/p/q/") &&
   [ -f "$tmp/p/q/mass_spring_damper.h" ] &&
   [ "$(stat -c %a "$tmp/p" "$tmp/p/q" | sort -u)" = 700 ]; then
	ok "-o p/q/: made, 0700 under umask 077"
else
	bad "-o p/q/"
fi
if run 0 "$blockc" "$msd" -o "$tmp/a/b/c"; then
	ok "-o an existing directory"
else
	bad "-o an existing directory"
fi
if run 1 "$blockc" "$bad_xml" -o "$tmp/x/y" && [ ! -e "$tmp/x" ]; then
	ok "a diagram with errors: no directory made"
else
	bad "a diagram with errors made a directory"
fi
echo x >"$tmp/file"
if run 2 "$blockc" "$msd" -o "$tmp/file/sub/dir" &&
   has "$tmp/stderr" "blockc: error: cannot make output directory '$tmp/file/sub/dir': '$tmp/file' is not a directory" &&
   [ "$(cat "$tmp/file")" = x ]; then
	ok "-o through a regular file: refused, named"
else
	bad "-o through a regular file"
fi
if run 2 "$blockc" "$msd" -o "$tmp/file" &&
   has "$tmp/stderr" "blockc: error: output '$tmp/file' is not a directory"; then
	ok "-o a regular file: refused"
else
	bad "-o a regular file"
fi
mkdir "$tmp/ro"
chmod 555 "$tmp/ro"
if [ "$(id -u)" -ne 0 ]; then
	if run 2 "$blockc" "$msd" -o "$tmp/ro/sub" &&
	   has "$tmp/stderr" "blockc: error: cannot make output directory '$tmp/ro/sub': Permission denied"; then
		ok "-o in a read-only directory: refused"
	else
		bad "-o in a read-only directory"
	fi
fi
finish
