#!/usr/bin/env bash
# Writes the manual pages from the programs' own --help, so that they never drift from it:
# apfm.1, one apfm-COMMAND.1 per subcommand, and apfm-plotter.1, gzipped, into OUT_DIR.
# Usage: tools/make_man.sh OUT_DIR APFM APFM_PLOTTER VERSION
set -euo pipefail
out=$1 apfm=$2 plotter=$3 version=$4
mkdir -p "$out"
export QT_QPA_PLATFORM=offscreen

# roff_page NAME SUMMARY: the help text on stdin as a preformatted page.
roff_page() {
  local name=$1 summary=$2 upper
  upper=$(printf '%s' "$name" | tr '[:lower:]' '[:upper:]')
  printf '.TH %s 1 "" "%s %s" "User Commands"\n' "$upper" "apfm-plotter" "$version"
  printf '.SH NAME\n%s \\- %s\n' "$name" "$summary"
  printf '.SH DESCRIPTION\n.nf\n'
  # Backslashes are roff's escape; a line that starts with . or ' would be read as a request.
  sed -e 's/\\/\\e/g' -e "s/^\([.']\)/\\\\\&\1/"
  printf '.fi\n'
  if [ "$name" = apfm ]; then
    printf '.SH SEE ALSO\n'
    printf '%s\n' "$commands" | sed 's/.*/.BR apfm-& (1),/'
    printf '.BR apfm-plotter (1)\n'
  fi
  printf '.SH FILES\n/usr/share/apfm-plotter/samples: rooms, worlds, BARN, styles and runs.\n'
}

# The programs print the path they were started by; a manual page names them.
help=$("$apfm" --help | sed "s|$apfm|apfm|g")
commands=$(printf '%s\n' "$help" | awk 'tolower($0) ~ /^subcommands:/ { on = 1; next } on && /^  [a-z]/ { print $1 }')
printf '%s\n' "$help" | roff_page apfm "the Laplace artificial potential field method on LiDAR scans, rooms and bags" \
  | gzip -n9 >"$out/apfm.1.gz"
for c in $commands; do
  summary=$(printf '%s\n' "$help" | awk -v c="$c" '$1 == c { $1 = ""; sub(/^ +/, ""); sub(/[:;(].*/, ""); print; exit }')
  "$apfm" "$c" --help | sed "s|$apfm|apfm|g" | roff_page "apfm-$c" "${summary:-apfm $c}" | gzip -n9 >"$out/apfm-$c.1.gz"
done
"$plotter" --help | sed "s|$plotter|apfm-plotter|g" | roff_page apfm-plotter "replay, compare and export Laplace APFM runs, bags and simulations" \
  | gzip -n9 >"$out/apfm-plotter.1.gz"
