#pragma once
// MOBMAN_UNROLL before a loop of compile-time trip count asks for its
// complete unrolling: GCC and Clang leave the nested triangular loops of the
// fixed-size factorisations (ldlt.hpp, lu.hpp) rolled at -O3, which made them
// 2-3x slower at 6 x 6 (measured, bench/RESULTS.md).
#if defined(__clang__)
#define MOBMAN_UNROLL _Pragma("unroll")
#elif defined(__GNUC__)
#define MOBMAN_UNROLL _Pragma("GCC unroll 16")
#else
#define MOBMAN_UNROLL
#endif
