#ifndef FCOMB_BENCH_KEEP_VECTOR_GLSL
#define FCOMB_BENCH_KEEP_VECTOR_GLSL
// Benchmark plumbing, not library code: the value a throughput kernel stores, passed through an operation that
// keeps the kernel's arithmetic 8 lanes wide on lavapipe.
//
// Why: llvmpipe writes an SSBO element lane by lane (a scalar loop over the SIMD lanes with a bounds check), and
// LLVM's instcombine rewrites extractelement(op(a, b)) as op(extract(a), extract(b)) through every single-use
// generic float op. Without this, the kernel's last operations sank into that scalar loop: in the u-form Schlick
// kernel all 64 divisions and their adds ran as vdivss/vaddss, 8 times each, and the kernel timed the store, not
// the model (docs/lavapipe-costs.md; tools/lavapipe_jit.py reads the JIT code, ctest bench_kernels_vector checks
// it). max lowers to an x86 intrinsic that LLVM does not scalarise. The stored sums are >= 0, so max(x, -1) = x.
// Cost: 1 max per invocation (64 evaluations).
float fcomb_bench_keep_vector(float x) {
  return max(x, -1.0);
}

#endif  // FCOMB_BENCH_KEEP_VECTOR_GLSL
