#pragma once
// DEFVOL_WIDE_SIMD: compile a hot loop twice, for AVX2 and for the baseline x86-64 (SSE2), and
// pick one at load time (GCC/Clang function multiversioning). Only for loops whose entries are
// computed independently (axpy-like, no reductions): the compiler does not reassociate
// floating-point arithmetic and AVX2 here implies no fused multiply-add, so both versions round
// every operation alike and give the same bits. Measured on the finite elements' Hessian kernel
// and the envelope factorization (docs/model.md "Finite elements"). Not a template (Clang cannot
// multiversion those): wrap a template body marked DEFVOL_INLINE instead.
//
// Off under the sanitizers: the clones are chosen by an ifunc resolver that runs while the
// program is relocated, before ThreadSanitizer's runtime is up (the TSan test binary died at
// start).
#if defined(__SANITIZE_THREAD__) || defined(__SANITIZE_ADDRESS__)
#define DEFVOL_NO_MULTIVERSION
#endif
#if defined(__has_feature)
#if __has_feature(thread_sanitizer) || __has_feature(address_sanitizer) || \
    __has_feature(memory_sanitizer)
#define DEFVOL_NO_MULTIVERSION
#endif
#endif

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__)) && \
    !defined(DEFVOL_NO_MULTIVERSION)
#define DEFVOL_WIDE_SIMD __attribute__((target_clones("avx2", "default")))
#else
#define DEFVOL_WIDE_SIMD
#endif

// Inlined into each clone, so the body is compiled for each clone's instruction set.
#if defined(__GNUC__) || defined(__clang__)
#define DEFVOL_INLINE inline __attribute__((always_inline))
#else
#define DEFVOL_INLINE inline
#endif
