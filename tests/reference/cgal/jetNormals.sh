#!/bin/bash
#----------------------------------------------------------------------------
# nagataContact: CGAL's jet fitting as an independent reference for the
# core's jet vertex normals (jetNormals.cpp says what is compared)
#
#     tests/reference/cgal/jetNormals.sh [-dir DIR]
#
# Installs Debian's libcgal-dev and libeigen3-dev when missing (as root),
# builds jetNormals.cpp against libnagata and libnagataShapes (slowly: CGAL
# is header-only) and prints its table: per irregular mesh, the largest
# interior normal error of the core's jet and of CGAL's, in degrees.
#----------------------------------------------------------------------------
here="$(cd "${0%/*}" && pwd)"
top="${NAGATA_DIR:-$(cd "$here/../../.." && pwd)}"
dir="$PWD"
while [ "$#" -gt 0 ]
do
    case "$1" in
        -dir) dir="$2"; shift 2 ;;
        *) echo "usage: $0 [-dir DIR]" 1>&2; exit 1 ;;
    esac
done
"$top/Allwmake" > /dev/null || exit 1
. "$top/Make/bashrc" || exit 1
. "$top/Make/setup"
nagata_need_packages libcgal-dev libeigen3-dev 1>&2   # progress to stderr: stdout is the table
mkdir -p "$dir" && cd "$dir" || exit 1
g++ -std=c++17 -O2 -I/usr/include/eigen3 -I"$top/src/nagata/include" \
    -I"$top/src/nagataShapes/include" "$here/jetNormals.cpp" -o jetNormals \
    -L"$NAGATA_LIBBIN" -lnagataShapes -lnagata -lm -Wl,-rpath,"$NAGATA_LIBBIN" \
    > log.build 2>&1 || { tail -n 20 log.build; exit 1; }
./jetNormals
