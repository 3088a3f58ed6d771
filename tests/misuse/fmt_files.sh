#!/bin/sh
# fmt_files.sh BLOCKC ROOT - blockc fmt rewrites a file as the file it
# was: its mode kept (0600 stays 0600), and its owner and group when
# blockc may set them (as root); a symbolic link stays a link and the
# file it points to is formatted; a file with several hard links is
# written in place, so every name sees the canonical text and the links
# stay one file.
. "$(dirname "$0")/lib.sh"
messy=$root/tests/fmt/messy.xml
canon=$root/tests/fmt/messy.expected
umask 022

cp "$messy" "$tmp/private.xml"
chmod 600 "$tmp/private.xml"
if run 0 "$blockc" fmt "$tmp/private.xml" &&
   cmp -s "$tmp/private.xml" "$canon" &&
   [ "$(stat -c %a "$tmp/private.xml")" = 600 ]; then
	ok "a 0600 file stays 0600"
else
	bad "a 0600 file: mode $(stat -c %a "$tmp/private.xml")"
fi
cp "$messy" "$tmp/shared.xml"
chmod 664 "$tmp/shared.xml"
if run 0 "$blockc" fmt "$tmp/shared.xml" &&
   [ "$(stat -c %a "$tmp/shared.xml")" = 664 ]; then
	ok "a 0664 file stays 0664 (umask 022)"
else
	bad "a 0664 file: mode $(stat -c %a "$tmp/shared.xml")"
fi
if [ "$(id -u)" -eq 0 ]; then
	cp "$messy" "$tmp/owned.xml"
	chown 4321:4322 "$tmp/owned.xml"
	if run 0 "$blockc" fmt "$tmp/owned.xml" &&
	   cmp -s "$tmp/owned.xml" "$canon" &&
	   [ "$(stat -c %u:%g "$tmp/owned.xml")" = 4321:4322 ]; then
		ok "its owner and group are kept"
	else
		bad "owner and group: $(stat -c %u:%g "$tmp/owned.xml")"
	fi
else
	echo "skip: owner and group (not root)"
fi

mkdir "$tmp/real"
cp "$messy" "$tmp/real/d.xml"
ln -s real/d.xml "$tmp/link.xml"
if run 0 "$blockc" fmt "$tmp/link.xml" && [ -L "$tmp/link.xml" ] &&
   [ "$(readlink "$tmp/link.xml")" = real/d.xml ] &&
   cmp -s "$tmp/real/d.xml" "$canon"; then
	ok "a symbolic link stays one, its target is formatted"
else
	bad "a symbolic link"
fi
ln -s "$tmp/link.xml" "$tmp/link2.xml"
cp "$messy" "$tmp/real/d.xml"
if run 0 "$blockc" fmt "$tmp/link2.xml" && [ -L "$tmp/link2.xml" ] &&
   [ -L "$tmp/link.xml" ] && cmp -s "$tmp/real/d.xml" "$canon"; then
	ok "a link to a link: both stay, the file at the end is formatted"
else
	bad "a link to a link"
fi
ls "$tmp/real" | grep -q '\.tmp\.' && bad "a temporary left in real/"
ln -s nowhere.xml "$tmp/dangling.xml"
run 1 "$blockc" fmt "$tmp/dangling.xml"
check "a dangling link: an error" [ -L "$tmp/dangling.xml" ]

cp "$messy" "$tmp/a.xml"
ln "$tmp/a.xml" "$tmp/b.xml"
ino=$(stat -c %i "$tmp/a.xml")
if run 0 "$blockc" fmt "$tmp/a.xml" && cmp -s "$tmp/a.xml" "$canon" &&
   cmp -s "$tmp/b.xml" "$canon" && [ "$(stat -c %i "$tmp/b.xml")" = "$ino" ] &&
   [ "$(stat -c %h "$tmp/a.xml")" = 2 ]; then
	ok "hard links: written in place, both names see it"
else
	bad "hard links: $(stat -c '%i %h' "$tmp/a.xml" "$tmp/b.xml" | tr '\n' ' ')"
fi
finish
