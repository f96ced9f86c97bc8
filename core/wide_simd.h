#pragma once
// DEFVOL_WIDE_SIMD: compile a hot loop twice, for AVX2 and for the baseline x86-64 (SSE2), and
// pick one at load time (GCC/Clang function multiversioning). Only for loops whose entries are
// computed independently (axpy-like, no reductions): the compiler does not reassociate
// floating-point arithmetic and AVX2 here implies no fused multiply-add, so both versions round
// every operation alike and give the same bits. Measured on the finite elements' Hessian kernel
// and the envelope factorization (docs/model.md "Finite elements").
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__)) && \
    !defined(DEFVOL_NO_MULTIVERSION)
#define DEFVOL_WIDE_SIMD __attribute__((target_clones("avx2", "default")))
#else
#define DEFVOL_WIDE_SIMD
#endif
