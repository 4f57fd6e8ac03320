#pragma once
// The instruction set every SIMD path of tracelab is written for: AVX2 with
// FMA (x86-64-v3), which the build requires (TRACELAB_ARCH in CMakeLists.txt).
// There is no scalar fallback to keep in step with the SIMD code, so a build
// for an older target stops here rather than later with a missing intrinsic.
#if !defined(__AVX2__) || !defined(__FMA__)
#error "tracelab needs AVX2 and FMA: build with -march=x86-64-v3 or newer (TRACELAB_ARCH)"
#endif

#include <immintrin.h>
