// Kernels compiled three times on x86-64 (AVX-512, AVX2 and baseline, picked at load time); elsewhere (WebAssembly,
// ARM) once, for the target the build chose. The floats are the same either way: the clones do the same operations in
// the same order (and none fuses a multiply-add: -ffp-contract=off).
#pragma once
#if defined(__x86_64__) && defined(__ELF__)
#define COBRA_MULTIVERSIONED __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define COBRA_MULTIVERSIONED
#endif
