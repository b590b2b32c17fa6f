// Code-generation attribute for the loops that read every pixel of a frame.
#pragma once

// Those loops are written to vectorise, but a distribution build targets plain x86-64
// (SSE2): clone them for AVX2 as well, picked at load time by the CPU's features. Not with
// clang (the libFuzzer build), whose clones are not needed there.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define DIVERTRACK_PIXEL_LOOP __attribute__((target_clones("avx2", "default")))
#else
#define DIVERTRACK_PIXEL_LOOP
#endif
