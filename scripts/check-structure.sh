#!/usr/bin/env bash
# The structure's checkable facts (issue #14), as a test: no source file over 15 KB; no function
# in core/ over 60 lines nor in app/ over 80 (universal-ctags measures them); population.h and learner.h do not
# include experiment.h (the learner does not depend on the file format); one include root, so
# every project include names its layer (core/, app/, editor/, simview/, tests/); the Studio's
# rooms depend one way (a room uses common/ and itself; only shell/ uses the rooms); no folder
# under app/ or core/ holds more than 22 source files.
#   scripts/check-structure.sh [ROOT]
set -euo pipefail
root="${1:-$(dirname "$0")/..}"
cd "$root"
status=0
while read -r size file; do
  echo "too large: $file ($size bytes, at most 15000)"; status=1
done < <(find app core simview editor tests -name '*.cpp' -o -name '*.h' | xargs stat -c '%s %n' |
         awk '$1 > 15000')
command -v ctags >/dev/null || { echo "check-structure: ctags (universal-ctags) is missing"; exit 1; }
while read -r lines file name; do
  echo "too long: $name in $file ($lines lines, at most 60)"; status=1
done < <(ctags --fields=+ne --c++-kinds=f -o - -R core 2>/dev/null |
         awk -F'\t' '{l=""; e=""; for (i = 4; i <= NF; i++) { if ($i ~ /^line:/) l = substr($i, 6);
                     if ($i ~ /^end:/) e = substr($i, 5) }
                     if (l != "" && e != "" && e - l + 1 > 60) print e - l + 1, $2, $1}')
while read -r lines file name; do
  echo "too long: $name in $file ($lines lines, at most 80)"; status=1
done < <(ctags --fields=+ne --c++-kinds=f -o - -R app 2>/dev/null |
         awk -F'\t' '{l=""; e=""; for (i = 4; i <= NF; i++) { if ($i ~ /^line:/) l = substr($i, 6);
                     if ($i ~ /^end:/) e = substr($i, 5) }
                     if (l != "" && e != "" && e - l + 1 > 80) print e - l + 1, $2, $1}')
for h in core/learn/ga/population.h core/learn/ga/learner.h; do
  if grep -q '#include "core/learn/run/experiment.h"' "$h"; then echo "$h includes experiment.h"; status=1; fi
done
while read -r hit; do
  echo "include without its layer: $hit"; status=1
done < <(grep -rnE '^#include "' app core simview editor tests --include='*.cpp' --include='*.h' |
         grep -vE '#include "(core|app|editor|simview|tests)/|#include "[^"/]+\.moc"')
# The Studio's rooms: common/ uses no room; a room uses common/ and itself; shell/ uses all.
while read -r file inc; do
  room=$(cut -d/ -f3 <<<"$file"); used=$(cut -d/ -f3 <<<"$inc")
  [[ $room == shell || $used == "$room" || ($used == common && $room != common) ]] && continue
  echo "room $room depends on room $used: $file includes $inc"; status=1
done < <(grep -rHoE '#include "app/studio/[a-z_]+/[a-z_]+\.h"' app/studio |
         sed -E 's/:#include "(.*)"/ \1/')
while read -r n dir; do
  echo "too many source files: $dir ($n, at most 22)"; status=1
done < <(find app core -type d | while read -r d; do
           echo "$(find "$d" -maxdepth 1 \( -name '*.cpp' -o -name '*.h' \) | wc -l) $d"; done |
         awk '$1 > 22')
[[ $status -eq 0 ]] && echo "check-structure: files under 15 KB, core functions under 60 lines, app functions under 80, learner apart from the file format, one include root, the Studio's rooms one way, app/ and core/ folders of at most 22 sources"
exit $status
