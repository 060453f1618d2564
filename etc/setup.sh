#!/usr/bin/env bash
#------------------------------------------------------------------------------
# This file is part of cpmSloshFoam.
#
# Description
#     Makes sure that everything cpmSloshFoam needs to build and run is on the
#     machine, installing only what is missing:
#       - an ESI OpenFOAM environment with C++ headers and wmake. A user who
#         has already sourced one (WM_PROJECT_DIR with src/OpenFOAM and wmake)
#         keeps it and nothing is installed.
#       - otherwise Debian's openfoam package (v1912) plus its *source*
#         package of the same version (headers + wmake are not in the binary
#         package), unpacked into the git-ignored folder ThirdParty/.
#       - Eigen, SuiteSparse and hypre (libhypre-dev, built with OpenMPI)
#         headers.
#       - Debian's python3-matplotlib for the figures (bin/cpmPlot, run by the
#         tutorials' Allrun scripts); checked on every call, also on a
#         machine set up before, since the checks below return early. A
#         failed installation is only a warning: the figures are then
#         skipped with a note.
#     Idempotent: a second call only checks and returns within a second.
#
# Usage
#     etc/setup.sh              (called by Allrun, Alltest and Allwmake)
#     etc/setup.sh --paraview   the same, plus ParaView for
#                               tests/paraview/Alltest-paraview (Debian
#                               packages paraview, python3-paraview, xvfb;
#                               installed only when missing)
#------------------------------------------------------------------------------
set -euo pipefail

withParaview=
for arg in "$@"
do
    case "$arg" in
        --paraview) withParaview=1 ;;
        *) echo "Usage: etc/setup.sh [--paraview]" 1>&2; exit 2 ;;
    esac
done

projectDir="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
thirdParty="$projectDir/ThirdParty"
stamp="$thirdParty/.setup-done"

say() { echo "setup: $*"; }

# Optional ParaView (before the early exits below, which concern OpenFOAM)
if [ -n "$withParaview" ]
then
    pvNeed=()
    for pkg in paraview python3-paraview xvfb
    do
        dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" \
            || pvNeed+=("$pkg")
    done
    if [ "${#pvNeed[@]}" -gt 0 ]
    then
        pvRoot=(); [ "$(id -u)" = 0 ] || pvRoot=(sudo)
        pvLog="$(mktemp /tmp/cpmSetupParaview.XXXXXX)"
        say "installing ${pvNeed[*]} (about a minute)"
        if ! { "${pvRoot[@]}" apt-get update -qq \
               && DEBIAN_FRONTEND=noninteractive "${pvRoot[@]}" \
                  apt-get install -y -qq "${pvNeed[@]}"; } > "$pvLog" 2>&1
        then
            say "installing ${pvNeed[*]} failed; the end of its log ($pvLog):"
            tail -20 "$pvLog" 1>&2
            exit 1
        fi
        rm -f "$pvLog"
    fi
fi

# matplotlib for the figures (Debian's: the scripts run /usr/bin/python3, since a
# python3 first on PATH, e.g. pyenv's, does not see Debian's packages)
if ! dpkg-query -W -f='${Status}' python3-matplotlib 2>/dev/null | grep -q "install ok installed"
then
    mplRoot=(); [ "$(id -u)" = 0 ] || mplRoot=(sudo)
    mplLog="$(mktemp /tmp/cpmSetupMatplotlib.XXXXXX)"
    say "installing python3-matplotlib (for the figures)"
    if { "${mplRoot[@]}" apt-get update -qq \
         && DEBIAN_FRONTEND=noninteractive "${mplRoot[@]}" \
            apt-get install -y -qq python3-matplotlib; } > "$mplLog" 2>&1
    then
        rm -f "$mplLog"
    else
        say "warning: installing python3-matplotlib failed (log $mplLog): no figures"
    fi
fi

# An already sourced ESI OpenFOAM with headers and wmake: use it as it is.
if [ -n "${WM_PROJECT_DIR:-}" ] \
   && [ -d "$WM_PROJECT_DIR/src/OpenFOAM" ] \
   && command -v wmake >/dev/null 2>&1 \
   && [ "$WM_PROJECT_DIR" != "$thirdParty/OpenFOAM" ]
then
    say "using the sourced OpenFOAM in $WM_PROJECT_DIR"
    if [ ! -f /usr/include/eigen3/Eigen/Dense ] || [ ! -f /usr/include/suitesparse/umfpack.h ] \
       || [ ! -f /usr/include/hypre/HYPRE.h ]
    then
        say "Eigen, SuiteSparse or hypre headers missing: install libeigen3-dev libsuitesparse-dev libhypre-dev"
        exit 1
    fi
    exit 0
fi

if [ -f "$stamp" ] && ls "$thirdParty"/OpenFOAM/platforms/tools/*/wmkdepend >/dev/null 2>&1 \
   && command -v foamDictionary >/dev/null 2>&1 && [ -f /usr/include/hypre/HYPRE.h ] \
   && command -v mpirun >/dev/null 2>&1
then
    exit 0
fi

asRoot() { if [ "$(id -u)" = 0 ]; then "$@"; else sudo "$@"; fi; }

# 1. Debian packages
need=()
for pkg in openfoam libeigen3-dev libsuitesparse-dev libhypre-dev openmpi-bin m4 dpkg-dev bzip2 patch flex g++ make
do
    dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" \
        || need+=("$pkg")
done

srcList=/etc/apt/sources.list.d/cpmSloshFoam-src.sources
if [ ! -f "$srcList" ] && ! grep -rqs '^Types:.*deb-src' /etc/apt/sources.list.d/ \
   && ! grep -qs '^deb-src' /etc/apt/sources.list
then
    say "adding a deb-src entry for bookworm main ($srcList)"
    asRoot tee "$srcList" >/dev/null <<SRC
Types: deb-src
URIs: http://deb.debian.org/debian
Suites: bookworm bookworm-updates
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
SRC
    newSrc=1
fi

if [ "${#need[@]}" -gt 0 ] || [ -n "${newSrc:-}" ] || [ ! -d "$thirdParty/OpenFOAM" ]
then
    say "apt-get update"
    asRoot apt-get update -qq
fi
if [ "${#need[@]}" -gt 0 ]
then
    say "installing ${need[*]}"
    aptLog="$(mktemp /tmp/cpmSetupApt.XXXXXX)"
    if ! DEBIAN_FRONTEND=noninteractive asRoot apt-get install -y -qq "${need[@]}" \
        > "$aptLog" 2>&1
    then
        say "installing ${need[*]} failed; the end of its log ($aptLog):"
        tail -20 "$aptLog" 1>&2
        exit 1
    fi
    rm -f "$aptLog"
fi

# 2. OpenFOAM source of exactly the installed version (headers + wmake)
mkdir -p "$thirdParty"
if [ ! -f "$thirdParty/OpenFOAM/etc/bashrc" ]
then
    debVer="$(dpkg-query -W -f='${Version}' openfoam)"
    say "fetching the Debian source package openfoam=$debVer"
    (
        cd "$thirdParty"
        rm -rf src-download && mkdir src-download && cd src-download
        apt-get source --download-only "openfoam=$debVer" >/dev/null
        orig="$(ls openfoam_*.orig.tar.* | head -1)"
        deb="$(ls openfoam_*.debian.tar.* | head -1)"
        rm -rf ../OpenFOAM.tmp && mkdir ../OpenFOAM.tmp
        tar -xf "$orig" -C ../OpenFOAM.tmp --strip-components=1
        tar -xf "$deb" -C ../OpenFOAM.tmp
        cd ../OpenFOAM.tmp
        # Same compiler flags as the Debian libraries we link against
        if [ -f debian/patches/30_hardening.patch ]
        then
            patch -p1 -s < debian/patches/30_hardening.patch
        fi
        cd ..
        mv OpenFOAM.tmp OpenFOAM
        rm -rf src-download
    )
fi

# 3. wmake helpers and lnInclude folders of the libraries we include
(
    cd "$thirdParty/OpenFOAM"
    set +eu
    export FOAM_INST_DIR="$thirdParty"
    source etc/bashrc >/dev/null 2>&1
    set -eu
    if ! ls platforms/tools/*/wmkdepend >/dev/null 2>&1
    then
        say "building wmake"
        wmake/src/Allmake >/dev/null
    fi
    for lib in OpenFOAM OSspecific/POSIX meshTools dynamicMesh dynamicFvMesh \
               surfMesh fileFormats triSurface lagrangian/basic sampling \
               finiteVolume
    do
        [ -d "src/$lib" ] || continue
        [ -d "src/$lib/lnInclude" ] || { say "lnInclude $lib"; wmakeLnInclude -u "src/$lib" >/dev/null; }
    done
)

touch "$stamp"
say "done"
