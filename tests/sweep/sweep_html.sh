#!/bin/sh
# sweep.html escapes what comes from the user's sweep file: a level text with markup in it
# ('a<b>.csv') appears as text in the heat map's labels and titles and in the worst case's
# sentence, never as markup. usage: sweep_html.sh PITCHX
px=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1
printf '[sweep]\nbase = paper-knm\nrun.duration_s = 0.5\nterrain.file = a<b>.csv, c&d.csv\nterrain.speed_kmh = 10, 20\n' >s.ini
"$px" sweep s.ini --out o --jobs 2 >out.txt 2>err.txt || {
  echo "FAIL: sweep exit $?: $(cat err.txt)"
  exit 1
}
n=$(grep -c 'a<b>\|c&d' o/sweep.html)
[ "$n" -eq 0 ] || {
  echo "FAIL: $n lines of sweep.html hold the level text as markup:"
  grep -o '.\{30\}a<b>.\{10\}' o/sweep.html | head -3
  exit 1
}
grep -q 'a&lt;b&gt;.csv' o/sweep.html || {
  echo "FAIL: the escaped level text is not on the page"
  exit 1
}
echo "sweep.html: user text escaped"
