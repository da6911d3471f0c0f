// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

/*!
  \file VectorClones.h
  P2PVS_VECTOR_CLONES marks a hot loop to be compiled twice, for AVX2 and for the baseline x86-64, the loader
  choosing one at start (GCC's and clang's `target_clones`, resolved through an ifunc).

  Under ThreadSanitizer the ifunc's resolver is itself instrumented, and the dynamic loader calls it while
  relocating the program, before the sanitizer's runtime is initialised: the program dies in `__tsan_func_entry`
  before main. So a ThreadSanitizer build keeps only the baseline version. Both versions compute the same values:
  the AVX2 target does not include FMA, so no multiply-add is contracted differently.
*/

#if defined(__SANITIZE_THREAD__)
#define P2PVS_NO_VECTOR_CLONES
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define P2PVS_NO_VECTOR_CLONES
#endif
#endif

#if defined(P2PVS_NO_VECTOR_CLONES) || !defined(__x86_64__)
#define P2PVS_VECTOR_CLONES
#else
#define P2PVS_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#endif
