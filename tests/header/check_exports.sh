#!/usr/bin/env bash
# check_exports.sh MODE NM OBJDUMP LIBRARY SONAME HEADER
#   MODE only:     the library's dynamic symbols are all coil_* (the version
#                  node COIL_1 aside) and its soname is SONAME.
#   MODE complete: every function HEADER declares with COIL_API is exported.
set -euo pipefail
mode=$1 nm=$2 objdump=$3 lib=$4 soname=$5 header=$6

exported=$("$nm" -D --defined-only "$lib" | awk 'NF >= 2 { print $NF }' | sed 's/@.*//' | sort -u)

case $mode in
only)
  bad=$(printf '%s\n' "$exported" | grep -Ev '^(coil_[A-Za-z0-9_]*|COIL_[0-9]+)$' || true)
  if [[ -n $bad ]]; then
    echo "$lib exports symbols other than coil_*:" >&2
    sed 's/^/  /' <<<"$bad" >&2
    exit 1
  fi
  actual=$("$objdump" -p "$lib" | awk '$1 == "SONAME" { print $2 }')
  if [[ $actual != "$soname" ]]; then
    echo "$lib has soname '$actual', expected '$soname'" >&2
    exit 1
  fi
  echo "$(printf '%s\n' "$exported" | grep -c '^coil_') coil_* symbols, soname $actual"
  ;;
complete)
  # Declarations start a line: COIL_API coil_status coil_step(coil_t *coil, ...
  declared=$(grep -E '^COIL_API ' "$header" | sed -E 's/\(.*//; s/.*[^A-Za-z0-9_]//' | sort -u)
  missing=$(comm -23 <(printf '%s\n' "$declared") <(printf '%s\n' "$exported"))
  if [[ -n $missing ]]; then
    echo "declared in $(basename "$header") but not exported by $lib:" >&2
    sed 's/^/  /' <<<"$missing" >&2
    exit 1
  fi
  echo "all $(printf '%s\n' "$declared" | wc -l) declared functions are exported"
  ;;
*)
  echo "unknown mode $mode" >&2
  exit 2
  ;;
esac
