#pragma once
// A property every fuzzer asserts: a violation must crash so libFuzzer keeps
// the input (assert() would vanish under NDEBUG).
#define FUZZ_CHECK(cond)        \
  do {                          \
    if (!(cond)) __builtin_trap(); \
  } while (0)
