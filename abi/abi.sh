#!/usr/bin/env bash
# The ABI guard: compare libcoil.so with the committed baseline, or renew it.
#
#   abi/abi.sh check  [BUILD_DIR]   fail on any change the policy does not allow
#   abi/abi.sh update [BUILD_DIR]   rewrite abi/libcoil.abi from the build (on purpose
#                                   only: see docs/ABI.md)
#
# BUILD_DIR is a configured and built libcoil tree with debug information
# (the default RelWithDebInfo build; default: $COIL_BUILD_DIR or build/).
# Needs libabigail's abidw and abidiff (Debian: abigail-tools), installed here
# if missing.  The experimental functions (include/coil/coil_experimental.h)
# are dropped from both corpora by abi/experimental.abignore: never pinned.
# Allowed: new functions, and fields appended to the structs
# listed in abi/growable-structs.txt when every old field kept its offset
# and type (abi/layout.py checks that and tells abidiff to accept exactly
# those structs' growth).  Everything else abidiff reports fails the check.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
mode=${1:-check}
build=${2:-${COIL_BUILD_DIR:-$root/build}}
baseline=$root/abi/libcoil.abi
growable=$root/abi/growable-structs.txt
experimental=$root/abi/experimental.abignore

say() { echo "abi.sh: $*"; }
die() { echo "abi.sh: FAILED: $*" >&2; exit 1; }

case $mode in check | update) ;; *) die "usage: abi/abi.sh check|update [BUILD_DIR]" ;; esac

command -v python3 >/dev/null || "$root/scripts/setup-debian.sh" python3
if ! command -v abidw >/dev/null || ! command -v abidiff >/dev/null; then
  if [[ -x $root/scripts/setup-debian.sh ]]; then
    "$root/scripts/setup-debian.sh" abigail-tools
  else
    apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
      abigail-tools
  fi
fi

abi_major=$(sed -n 's/^set(COIL_ABI_MAJOR \([0-9]*\)).*/\1/p' "$root/CMakeLists.txt")
[[ -n $abi_major ]] || die "cannot read COIL_ABI_MAJOR from CMakeLists.txt"
lib=$build/libcoil.so.$abi_major
[[ -f $lib ]] || lib=$(find "$build" -maxdepth 3 -name "libcoil.so.$abi_major" -print -quit)
[[ -n $lib && -f $lib ]] || die "no libcoil.so.$abi_major in $build (build it first)"
if ! readelf -S "$lib" | grep -q '\.debug_info'; then
  die "$lib has no debug information: build with -g (RelWithDebInfo or Debug)"
fi

work=$(mktemp -d "${TMPDIR:-/tmp}/coil-abi.XXXXXX")
trap 'rm -rf "$work"' EXIT
# Only what the library exports and the public header declares; no paths,
# so that the file does not depend on where the tree was built.
abidw --exported-interfaces-only --headers-dir "$root/include/coil" --drop-private-types \
  --no-show-locs --no-comp-dir-path --no-corpus-path --drop-undefined-syms \
  --type-id-style hash --suppressions "$experimental" --out-file "$work/current.abi" "$lib" ||
  die "abidw $lib"

if [[ $mode == update ]]; then
  cp "$work/current.abi" "$baseline"
  say "wrote ${baseline#"$root"/} from $lib ($(grep -c '<elf-symbol ' "$baseline") symbols)"
  exit 0
fi

[[ -f $baseline ]] || die "no baseline ${baseline#"$root"/}: run abi/abi.sh update (docs/ABI.md)"
soname_of() { sed -n "s/.*soname='\([^']*\)'.*/\1/p" "$1" | head -n 1; }
old_soname=$(soname_of "$baseline")
new_soname=$(soname_of "$work/current.abi")
if [[ $old_soname != "$new_soname" ]]; then
  die "the soname moved from $old_soname to $new_soname but the baseline did not:" \
    "a new major version renews the baseline in the same change (abi/abi.sh update)"
fi

# The structs that only grew at the end, as abidiff suppressions.
python3 "$root/abi/layout.py" "$baseline" "$work/current.abi" "$growable" >"$work/grown.abignore" ||
  die "abi/layout.py"
status=0
abidiff --suppressions "$work/grown.abignore" --suppressions "$experimental" --no-added-syms \
  "$baseline" "$work/current.abi" >"$work/report.txt" 2>&1 || status=$?
if [[ $status -ne 0 ]]; then
  cat "$work/report.txt"
  (( status & 1 )) && die "abidiff could not compare (exit $status)"
  (( status & 8 )) && die "incompatible ABI change against ${baseline#"$root"/} (exit $status)"
  die "ABI change outside the policy (docs/ABI.md) against ${baseline#"$root"/} (exit $status)"
fi
# Allowed, but worth a word: new functions the baseline does not cover yet.
abidiff --suppressions "$work/grown.abignore" --suppressions "$experimental" \
  "$baseline" "$work/current.abi" \
  >"$work/added.txt" 2>&1 || true
added=$(grep -cE "^  \[A\] " "$work/added.txt" || true)
if [[ $added -gt 0 ]]; then
  grep -E "^  \[A\] " "$work/added.txt"
  say "note: $added added function(s), allowed in a minor release; renew the baseline at the" \
    "release (abi/abi.sh update)"
fi
if grep -q suppress_type "$work/grown.abignore"; then
  say "note: structs grew at the end (allowed; renew the baseline at the release):" \
    "$(sed -n 's/^  name = //p' "$work/grown.abignore" | tr '\n' ' ')"
fi
say "ok: $new_soname matches ${baseline#"$root"/} ($(grep -c '<elf-symbol ' "$baseline") symbols)"
