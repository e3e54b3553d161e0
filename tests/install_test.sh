#!/usr/bin/env bash
# Install.ThePackageBuildsTheExampleAndRunsFromElsewhere: `cmake --install BUILD` into a temporary
# prefix; nothing installed names the source tree; docs/examples/ configured with
# find_package(feedsim) against the prefix, built out of tree and run; feedsim.pc gives the
# library; the installed `feedsim demo` and `feedsim run` work from another folder.
# Usage: tests/install_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$(realpath "$1")
source=$(realpath "$2")
tmp=$(mktemp -d /tmp/feedsim-install-test.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix
fail() { echo "install test: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$prefix" >"$tmp/install.log" || { cat "$tmp/install.log"; fail "cmake --install failed"; }
for f in bin/feedsim include/feedsim/feedsim.hpp include/feedsim/session.hpp share/feedsim/scripts/feeding/mode.lua \
         share/feedsim/assets/scenes/default.lua share/feedsim/bench/scenarios/bite.lua; do
  [[ -e $prefix/$f ]] || fail "PREFIX/$f is not installed"
done
ls "$prefix"/lib*/libfeedsim_core.a "$prefix"/lib*/libfeedsim_session.a "$prefix"/lib*/cmake/feedsim/feedsimConfig.cmake "$prefix"/lib*/pkgconfig/feedsim.pc >/dev/null ||
  fail "the layer libraries, the CMake package or feedsim.pc is not installed"
if refs=$(grep -rlF "$source" "$prefix"); then fail "installed files name the source tree $source: $refs"; fi

# docs/examples against the installed package, out of tree, a fresh CMake cache
cmake -S "$source/docs/examples" -B "$tmp/example" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release >"$tmp/example.log" 2>&1 ||
  { cat "$tmp/example.log"; fail "docs/examples: find_package(feedsim) against the prefix failed"; }
cmake --build "$tmp/example" >>"$tmp/example.log" 2>&1 || { cat "$tmp/example.log"; fail "docs/examples does not build"; }
out=$(cd "$tmp" && FEEDSIM_DATA_DIR="$prefix/share/feedsim" "$tmp/example/scoop_report") || fail "the example exited $?: $out"
echo "$out"
grep -q "trace sha256 [0-9a-f]\{64\}" <<<"$out" || fail "the example printed no trace hash"

# pkg-config: the flags name the installed headers and library
pc=$(PKG_CONFIG_PATH=$(echo "$prefix"/lib*/pkgconfig) pkg-config --static --cflags --libs feedsim) || fail "pkg-config feedsim failed"
# every layer's library, the highest first (a static link resolves downwards)
grep -q -- "-lfeedsim_session .*-lfeedsim_scene .*-lfeedsim_core" <<<"$pc" ||
  fail "pkg-config --libs feedsim does not list the layers session ... scene ... core in that order: $pc"
incdir=$(PKG_CONFIG_PATH=$(echo "$prefix"/lib*/pkgconfig) pkg-config --variable=includedir feedsim)
[[ -f $incdir/feedsim/feedsim.hpp ]] || fail "feedsim.pc's includedir $incdir has no feedsim/feedsim.hpp"

# the installed command, from another folder, finds its data beside it (no FEEDSIM_DATA_DIR)
mkdir "$tmp/elsewhere"
cd "$tmp/elsewhere"
env -u FEEDSIM_DATA_DIR "$prefix/bin/feedsim" demo >"$tmp/demo.log" 2>&1 || { cat "$tmp/demo.log"; fail "installed feedsim demo failed"; }
env -u FEEDSIM_DATA_DIR "$prefix/bin/feedsim" run "$prefix/share/feedsim/scripts/scenarios/record_points.lua" --quiet --report r.json >"$tmp/run.log" 2>&1 ||
  { cat "$tmp/run.log"; fail "installed feedsim run record_points.lua failed"; }
grep -q '"scene": "assets/scenes/default.lua"' r.json || fail "the report's scene is not the data folder's default scene: $(grep '"scene"' r.json)"
echo "install test: ok ($prefix)"
