#!/bin/sh
# Runs the fluid state digest built at x86-64-v2 ($1) and at v3 ($2): the first must run the
# pair loops with 2 lanes and the second with 4, and the state's bits must agree.
a=$("$1") || { echo "FAIL: $1 did not run"; exit 1; }
b=$("$2") || { echo "FAIL: $2 did not run"; exit 1; }
echo "$(basename "$1"): $a"
echo "$(basename "$2"): $b"
la=$(echo "$a" | sed -n 's/^lanes //p')
lb=$(echo "$b" | sed -n 's/^lanes //p')
if [ "$la" != 2 ] || [ "$lb" != 4 ]; then
  echo "FAIL: expected 2 lanes at v2 and 4 at v3, got $la and $lb (simd.hpp's choice of width)"
  exit 1
fi
if [ "$(echo "$a" | tail -n 1)" != "$(echo "$b" | tail -n 1)" ]; then
  echo "FAIL: the fluid's state differs between the x86-64 levels (simd.hpp lanes, FMA contraction?)"
  exit 1
fi
