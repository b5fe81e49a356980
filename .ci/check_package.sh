#!/usr/bin/env bash
# Run by .ci/run inside a second brand-new Debian 12 root holding only the .deb: installs it as a
# user would, checks that the installed programs work with nothing else installed, then removes
# it and checks that none of its files are left.
# Usage: check_package.sh THE.deb
set -euo pipefail
deb=$1
name=apfm-plotter
share=/usr/share/$name
work=$(mktemp -d)
fail() { echo "check_package: $*" >&2; exit 1; }

echo "== apt-get install $deb"
apt-get update -qq
DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "$deb" >"$work/install.log" 2>&1 \
  || { tail -n 40 "$work/install.log"; fail "apt-get install failed"; }
echo "   Depends: $(dpkg-query -W -f='${Depends}' $name)"
dpkg-query -L $name | sort >"$work/files"

echo "== what it put where"
for f in /usr/bin/apfm /usr/bin/apfm-plotter /usr/share/applications/$name.desktop \
  /usr/share/icons/hicolor/scalable/apps/$name.svg /usr/share/mime/packages/$name.xml \
  /usr/share/doc/$name/copyright /usr/share/man/man1/apfm.1.gz /usr/share/man/man1/apfm-plotter.1.gz \
  /usr/share/man/man1/apfm-simulate.1.gz $share/samples/rooms/paper_room.json \
  $share/samples/worlds/turtlebot3/worlds/turtlebot3_world.world $share/samples/benchmarks/barn/world_0.world \
  $share/samples/styles/paper.json $share/samples/runs/paper_room.json; do
  [ -e "$f" ] || fail "$f is not installed"
done
[ "$(find $share/samples/benchmarks/barn -name 'world_*.world' | wc -l)" -eq 12 ] || fail "not BARN's 12 worlds"
find /usr/lib -name 'libapfm_sdf_world.so' | grep -q . || fail "the SDFormat world module is not installed"
grep -q 'application/x-mcap' /usr/share/mime/packages/$name.xml
grep -q 'Apache-2.0' /usr/share/doc/$name/copyright
zcat /usr/share/man/man1/apfm-simulate.1.gz | grep -q -- '--room' || fail "apfm-simulate(1) lacks --room"

echo "== the installed programs, with nothing else installed"
cd "$work"
apfm --version
apfm simulate --room $share/samples/rooms/paper_room.json --out "$work/run.json"
apfm inspect "$work/run.json" >/dev/null
apfm import-world $share/samples/worlds/turtlebot3/worlds/turtlebot3_world.world --start -2.0,-0.5,0 \
  --out "$work/world.json" 2>"$work/import.log" || { cat "$work/import.log"; fail "import-world"; }
apfm simulate --room "$work/world.json" --out "$work/world_run.json" >/dev/null
apfm evaluate --benchmark barn --rooms $share/samples/benchmarks/barn --out "$work/barn.csv" >/dev/null 2>"$work/evaluate.log"
[ "$(tail -n +2 "$work/barn.csv" | wc -l)" -ge 12 ] || fail "evaluate over the installed BARN worlds"
unset DISPLAY WAYLAND_DISPLAY QT_QPA_PLATFORM
apfm-plotter --export "$work/figures" --frames 0,27 --format png,svg "$work/run.json" >"$work/figures.txt"
[ "$(wc -l <"$work/figures.txt")" -ge 4 ] || fail "apfm-plotter --export wrote $(wc -l <"$work/figures.txt") files"
head -c 8 "$(head -n 1 "$work/figures.txt")" | od -An -c | grep -q 'P   N   G' || fail "not a PNG"
apfm-plotter --report "$work/report.pdf" "$work/run.json" >/dev/null
[ -s "$work/report.pdf" ] || fail "no report"
if [ -d /usr/lib/python3/dist-packages/apfm ]; then
  echo "== the Python module"
  /usr/bin/python3 -c "import apfm; r = apfm.load('$work/run.json'); print('   apfm.load:', len(r), 'frames')"
fi

echo "== apt-get remove $name"
DEBIAN_FRONTEND=noninteractive apt-get remove -y -qq $name >/dev/null
left=0
while read -r f; do
  if [ -e "$f" ] && [ ! -d "$f" ]; then echo "left behind: $f" >&2; left=1; fi
done <"$work/files"
for d in $share /usr/lib/python3/dist-packages/apfm /usr/share/doc/$name; do
  if [ -e "$d" ]; then echo "left behind: $d" >&2; find "$d" | head >&2; left=1; fi
done
[ "$left" -eq 0 ] || fail "apt-get remove left files behind"
rm -rf "$work"
echo "   package: installed, used and removed cleanly"
