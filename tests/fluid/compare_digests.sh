#!/bin/sh
# Runs the fluid state digest built at two x86-64 levels and fails unless the bits agree.
a=$("$1") || { echo "FAIL: $1 did not run"; exit 1; }
b=$("$2") || { echo "FAIL: $2 did not run"; exit 1; }
echo "$(basename "$1"): $a"
echo "$(basename "$2"): $b"
if [ "$a" != "$b" ]; then
  echo "FAIL: the fluid's state differs between the x86-64 levels (simd.hpp lanes, FMA contraction?)"
  exit 1
fi
