// SSE pieces shared by the hand-written lane kernels: a four-float lerp, and rows stored as columns.
#pragma once

#if defined(__SSE2__)
#include <immintrin.h>

namespace vs::sse {

// a + (b - a) t, per component.
[[gnu::always_inline]] inline __m128 lerp(__m128 a, __m128 b, __m128 t) { return _mm_add_ps(a, _mm_mul_ps(_mm_sub_ps(b, a), t)); }

// For k from `from` (0 unless the caller did the first rows itself), stores the four
// components of row(k) (an __m128) at c0[k], c1[k], c2[k], c3[k], four rows transposed at a
// time; returns where it stopped (the rows left, fewer than 4, are the caller's). With AVX
// eight rows go at a time with 32-byte stores: the kernels that read these arrays load 32
// bytes, and a load spanning two 16-byte stores cannot be forwarded from them (a stall of over
// ten cycles, 7% of a re-composite).
template <class Row>
[[gnu::always_inline]] inline int store_rows_as_columns(Row&& row, int n, float* c0, float* c1, float* c2, float* c3,
                                                        int from = 0) {
    int j = from;
#if defined(__AVX__)
    for (; j + 8 <= n; j += 8) {
        __m128 v0 = row(j), v1 = row(j + 1), v2 = row(j + 2), v3 = row(j + 3);
        __m128 w0 = row(j + 4), w1 = row(j + 5), w2 = row(j + 6), w3 = row(j + 7);
        _MM_TRANSPOSE4_PS(v0, v1, v2, v3);
        _MM_TRANSPOSE4_PS(w0, w1, w2, w3);
        _mm256_storeu_ps(c0 + j, _mm256_set_m128(w0, v0));
        _mm256_storeu_ps(c1 + j, _mm256_set_m128(w1, v1));
        _mm256_storeu_ps(c2 + j, _mm256_set_m128(w2, v2));
        _mm256_storeu_ps(c3 + j, _mm256_set_m128(w3, v3));
    }
#endif
    for (; j + 4 <= n; j += 4) {
        __m128 v0 = row(j), v1 = row(j + 1), v2 = row(j + 2), v3 = row(j + 3);
        _MM_TRANSPOSE4_PS(v0, v1, v2, v3);
        _mm_storeu_ps(c0 + j, v0);
        _mm_storeu_ps(c1 + j, v1);
        _mm_storeu_ps(c2 + j, v2);
        _mm_storeu_ps(c3 + j, v3);
    }
    return j;
}

}  // namespace vs::sse
#endif
