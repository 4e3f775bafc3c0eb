#pragma once
// The hot loops' parallel regions (the pair loop, the h solve) compiled three times: for the
// x86-64 baseline that every build targets, and for AVX2 and AVX-512, one picked at run time
// where the CPU has it. The wider copies only widen the vectors of the loops the compiler
// already vectorises (square roots, divisions, kernel polynomials, gathers of the neighbours'
// fields). The build passes -ffp-contract=off, so no copy fuses a multiply and an add, and
// nothing here reorders a sum: every copy gives the same bits
// (tests/integration/determinism_test.cpp runs scenes through each). A build for the host CPU
// (-DBLASTSPH_NATIVE=ON, or any -mavx2) has the wide vectors everywhere and one copy.
//
// The region's body is a lambda that parallel_region inlines into each copy, so it must be
// marked BSPH_INLINE, and it may hold orphaned `omp for` loops. What it inlines is compiled
// for the copy's instruction set, what it calls out of line is not: the hot helpers it calls
// (the cell sweep, the batch's push, the h solve's sums) are BSPH_INLINE too, where GCC
// would otherwise keep them as calls (docs/performance.md, "The hot loops in the CPU's
// vector width").
#include <optional>
#include <string_view>

namespace bsph {

enum class VectorIsa { baseline, avx2, avx512 };

#if defined(__GNUC__) && defined(__x86_64__) && !defined(__AVX2__)
#define BSPH_ISA_DISPATCH 1
#else
#define BSPH_ISA_DISPATCH 0
#endif

// The instruction set the regions run on: the widest this CPU has, unless one was chosen.
VectorIsa vector_isa();
bool cpu_has(VectorIsa isa);
// Chooses the regions' instruction set (nullopt: the CPU's widest). Throws
// std::invalid_argument if the CPU lacks it. Call between runs, not during one.
void choose_vector_isa(std::optional<VectorIsa> isa);
std::string_view vector_isa_name(VectorIsa isa);
// The instruction set of that name ("baseline", "avx2", "avx512"); throws
// std::invalid_argument otherwise.
VectorIsa vector_isa_named(std::string_view name);

// Inlined into every caller, so that each copy of a region holds its own.
#define BSPH_INLINE __attribute__((always_inline))

namespace detail {
template <class Body>
void region_baseline(const Body& body) {
#pragma omp parallel
  body();
}
#if BSPH_ISA_DISPATCH
template <class Body>
[[gnu::target("avx2")]] void region_avx2(const Body& body) {
#pragma omp parallel
  body();
}
template <class Body>
[[gnu::target("avx512f,avx512vl,avx512dq")]] void region_avx512(const Body& body) {
#pragma omp parallel
  body();
}
#endif
}  // namespace detail

// `#pragma omp parallel` around body(), in the chosen instruction set's copy.
template <class Body>
void parallel_region(const Body& body) {
#if BSPH_ISA_DISPATCH
  switch (vector_isa()) {
    case VectorIsa::avx512:
      return detail::region_avx512(body);
    case VectorIsa::avx2:
      return detail::region_avx2(body);
    case VectorIsa::baseline:
      break;
  }
#endif
  detail::region_baseline(body);
}

}  // namespace bsph
