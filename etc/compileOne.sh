#!/usr/bin/env bash
# This file is part of cpmSloshFoam.
# Developer aid: compile one library source file with the library's flags
# (syntax/type check only, object to /tmp), without touching Make/files.
#   etc/compileOne.sh src/cpmParticles/path/to/X.C
set -eo pipefail
cd "$(dirname "$0")/.."
source etc/bashrc
f="$1"
inc=""
for d in $(find src/cpmParticles -type d -not -path '*/Make*' -not -path '*/lnInclude*'); do inc="$inc -I$d"; done
warn="$(awk '/^CPM_WARNINGS/ {on = 1} on {line = $0; sub(/CPM_WARNINGS =/, "", line); cont = (line ~ /\\$/); sub(/\\$/, "", line); printf "%s ", line; if (!cont) exit}' etc/wmake/cpmOptions)"
g++ -std=c++14 -O1 -g0 -fPIC -fopenmp -DUSE_OMP $warn -Wno-attributes \
  -DWM_DP -DWM_LABEL_SIZE=32 -DNoRepository -ftemplate-depth-100 -DOPENFOAM=1912 \
  -isystem /usr/include/eigen3 -isystem /usr/include/suitesparse \
  -I$WM_PROJECT_DIR/src/OpenFOAM/lnInclude -I$WM_PROJECT_DIR/src/OSspecific/POSIX/lnInclude \
  -I$WM_PROJECT_DIR/src/meshTools/lnInclude -I$WM_PROJECT_DIR/src/dynamicMesh/lnInclude \
  -I$WM_PROJECT_DIR/src/surfMesh/lnInclude -I$WM_PROJECT_DIR/src/fileFormats/lnInclude \
  $inc -c "$f" -o /tmp/compileOne.$$.o && rm -f /tmp/compileOne.$$.o && echo "compiled $f"
